/**
 * @class   vtkSingularityExtractor
 * @brief   finds the singular vertices of a quad mesh and traces its base complex
 *
 * Second stage of QuadLayout (DESIGN §2). Input: a valid quad mesh (see vtkQuadMeshValidator);
 * an invalid one is an error naming the first problem. An empty input gives empty outputs.
 *
 * Output port 0: the input mesh plus
 * - point arrays `Valence` (vtkIntArray, incident faces), `IsBoundary` and `IsSingular`
 *   (vtkUnsignedCharArray, 0/1; singular = interior valence != 4 or boundary valence != 2);
 * - cell array `BaseComplexPatchId` (vtkIntArray, patch of B containing the face; -1 on
 *   non-polygon cells);
 * - field data (vtkIntArray, one value each) `NumberOfSingularities`,
 *   `NumberOfInteriorSingularities`, `NumberOfBoundarySingularities`, `NumberOfSeparatrices`,
 *   `NumberOfTraces`, `NumberOfBaseComplexPatches`, `LongestSeparatrix`,
 *   `NumberOfBoundaryLoops`, `EulerCharacteristic`, `TotalTraceLength` (edges over all traces,
 *   the size that graph construction grows with), and
 *   `SingularitiesByValence` (2 components: valence, count; interior and boundary together).
 *
 * Output port 1: the singular vertices as vertex cells, with point arrays `PointId`
 * (vtkIdTypeArray, id in the input), `Valence`, `IsBoundary`.
 *
 * Output port 2: every separatrix of B once, as a polyline along mesh edges, with cell arrays
 * `SeparatrixId` (vtkIntArray), `PortFrom`/`PortTo` (vtkIdTypeArray: the start port as the
 * pair of point ids of its first edge), `EndKind` (vtkIntArray: 0 ends at a singular vertex,
 * 1 at a virtual node on the boundary) and `Length` (vtkIntArray, in edges).
 *
 * No parameters: the base complex is determined by the mesh.
 *
 * @sa vtkQuadMeshValidator vtkPortGraphBuilder
 */
#ifndef vtkSingularityExtractor_h
#define vtkSingularityExtractor_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

class QUADLAYOUTFILTERS_EXPORT vtkSingularityExtractor : public vtkPolyDataAlgorithm
{
public:
  static vtkSingularityExtractor* New();
  vtkTypeMacro(vtkSingularityExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The singular vertices (output port 1).
  vtkPolyData* GetSingularitiesOutput();
  /// The separatrices of B (output port 2).
  vtkPolyData* GetSeparatricesOutput();

protected:
  vtkSingularityExtractor();
  ~vtkSingularityExtractor() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSingularityExtractor(const vtkSingularityExtractor&) = delete;
  void operator=(const vtkSingularityExtractor&) = delete;
};

#endif
