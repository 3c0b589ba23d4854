/**
 * @class   vtkQuadLayoutRemesher
 * @brief   turns the selected separatrices into a quad layout and remeshes every patch with a K×K
 * grid
 *
 * Last stage of QuadLayout (DESIGN §6). The selected separatrices are straight segments in
 * charts without singularities; their exact arrangement on the surface is the layout (nodes,
 * arcs, patches). Every patch must have exactly 4 convex corners (checked; an invalid layout is
 * an error naming the patch, which vtkConstrainedMatching's safety net prevents). Each patch is
 * developed into its flat integer-grid chart and sampled with a K×K grid; arcs are sampled once
 * and shared, so the output is conforming and watertight wherever the input is. It keeps every
 * singular vertex with its valence, χ and the boundary loops, and has patches × K² quads.
 *
 * Inputs: port 0 the quad mesh; port 1 the selected separatrices (output of
 * vtkConstrainedMatching: polylines with `PortFrom`, `PortTo`, `BaseLength`, `OffsetLength`,
 * `Side`, `InBaseComplex`). A mesh without singularity passes through unchanged (warning).
 *
 * Output port 0: the remeshed quad mesh with cell array `PatchId` (vtkIntArray) and point array
 * `PatchUV` (vtkDoubleArray, 2 components, (i/K, j/K) in the patch that made the point); field
 * data `NumberOfLayoutPatches`, `NumberOfBaseComplexPatches`, `NumberOfLayoutNodes`,
 * `NumberOfLayoutArcs`, `GridResolution` (vtkIntArray); `PatchAspectRatio`,
 * `PatchMinimumCornerAngle`, `PatchMaximumCornerAngle`, `PatchMeanCornerAngle` (vtkDoubleArray,
 * one tuple per patch, angles in degrees, measured on the surface) and `AspectRatioStatistics`,
 * `CornerAngleStatistics` (vtkDoubleArray, 3 components: min, max, mean).
 * Output port 1: the layout arcs as polylines with `ArcId`, `FromNode`, `ToNode`, `LineId`
 * (vtkIntArray; LineId indexes the selected separatrices, -1 on the boundary) and `IsBoundary`
 * (vtkUnsignedCharArray).
 * Output port 2: the input mesh with cell array `LayoutPatchId` (the patch containing each
 * face's centre).
 *
 * Parameter: GridResolution K (quads per patch side, default 9 as in the paper's Figure 1,
 * range [1, 256]).
 *
 * @sa vtkConstrainedMatching vtkOptimalBaseComplex
 */
#ifndef vtkQuadLayoutRemesher_h
#define vtkQuadLayoutRemesher_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

class QUADLAYOUTFILTERS_EXPORT vtkQuadLayoutRemesher : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadLayoutRemesher* New();
  vtkTypeMacro(vtkQuadLayoutRemesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Quads per patch side K. Default 9.
  vtkSetClampMacro(GridResolution, int, 1, 256);
  vtkGetMacro(GridResolution, int);
  ///@}

  /// Connect the selected separatrices (output of vtkConstrainedMatching).
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// The layout arcs (output port 1).
  vtkPolyData* GetLayoutOutput();
  /// The input mesh labelled by layout patch (output port 2).
  vtkPolyData* GetLabelledInputOutput();

protected:
  vtkQuadLayoutRemesher();
  ~vtkQuadLayoutRemesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int GridResolution = 9;

private:
  vtkQuadLayoutRemesher(const vtkQuadLayoutRemesher&) = delete;
  void operator=(const vtkQuadLayoutRemesher&) = delete;
};

#endif
