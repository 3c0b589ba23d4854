/**
 * @class   vtkQuadLayoutRemesher
 * @brief   turns the selected separatrices into a quad layout and remeshes it as a finite-element
 * mesh: sized elements on chords, smoothed on the surface, quality measured with Verdict
 *
 * Last stage of QuadLayout (DESIGN §6). The selected separatrices are straight segments in
 * charts without singularities; their exact arrangement on the surface is the layout (nodes,
 * arcs, patches). Every patch must have exactly 4 convex corners (checked; an invalid layout is
 * an error naming the patch, which vtkConstrainedMatching's safety net prevents). Each patch is
 * developed into its flat integer-grid chart and meshed; arcs are sampled once and shared, so
 * the output is conforming and watertight wherever the input is. It keeps every singular vertex
 * with its valence, χ and the boundary loops.
 *
 * Sizing (DESIGN §7), SizingMode:
 * - TargetEdgeLength (default): chords = classes of opposite arcs; a patch is meshed
 *   n(c1) × n(c2), n(c) = max(1, round(L(c) / h)), L(c) the mean surface length of the chord's
 *   arcs, h = TargetEdgeLength or, when that is 0, the input's mean edge length. Arcs are
 *   sampled by arc length, patches filled by Coons interpolation in their chart, then the whole
 *   mesh is smoothed on the input surface (nodes and arc samples move too; boundary points
 *   slide along their loop; no step lowers the worst element or inverts one). The input's
 *   feature curves (edges with a dihedral angle above FeatureAngle, as vtkFeatureCurveExtractor
 *   finds them, without curves shorter than 4 elements) are kept: points placed within half an
 *   element of a curve are first snapped onto it, points on a curve slide along it only, feature
 *   corners stay, and no point crosses a feature edge (DESIGN §8).
 * - TargetFaces: the same with the h that gives about TargetFaces faces.
 * - UniformGrid: the paper's K×K grid per patch (GridResolution), bilinear, not smoothed.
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
 * `CornerAngleStatistics` (vtkDoubleArray, 3 components: min, max, mean); `SizingMode`,
 * `TargetEdgeLength` (h used), `TargetFaces`, `NumberOfChords`, `SmoothingSweeps`, `PatchGrid`
 * (n1, n2 per patch), `PatchChordTaper` and `PatchShortestChord` (per patch: the larger of its
 * chords' longest / shortest arc, its shorter chord's length over h; 0 when not sized; why its
 * elements are small or thin, see ChordTaper.h). Element quality from vtkMeshQuality (Verdict):
 * cell arrays `ScaledJacobian`, `AspectRatio`, `Skew`, `Warpage`, `MinimumAngle`, `Area`; field
 * arrays
 * `<measure>ElementStatistics` (Minimum, P1, Median, P99, Maximum), `NumberOfInvertedElements`
 * (scaled Jacobian <= 0), `NumberOfPoorElements` (< 0.2), and the same for the input mesh with
 * the prefix `Input`.
 * Output port 1: the layout arcs as polylines with `ArcId`, `FromNode`, `ToNode`, `LineId`
 * (vtkIntArray; LineId indexes the selected separatrices, -1 on the boundary) and `IsBoundary`
 * (vtkUnsignedCharArray).
 * Output port 2: the input mesh with cell array `LayoutPatchId` (the patch containing each
 * face's centre) and the input's quality cell arrays.
 * `NumberOfBaseComplexPatches` is copied from the selection's field data (vtkConstrainedMatching
 * writes it), not recomputed.
 *
 * Parameters: SizingMode (default TargetEdgeLength), TargetEdgeLength h (0 = the input's mean
 * edge length), TargetFaces N (default 10000, used by the TargetFaces mode), GridResolution K
 * (UniformGrid: quads per patch side, default 9 as in the paper's Figure 1, range [1, 256]),
 * SmoothingSweeps (default 30; 0 switches smoothing off), FeatureAngle (default 35 degrees; 0
 * smooths across creases as if there were none).
 *
 * @sa vtkConstrainedMatching vtkOptimalBaseComplex
 */
#ifndef vtkQuadLayoutRemesher_h
#define vtkQuadLayoutRemesher_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

#include <array>
#include <vector>

class QUADLAYOUTFILTERS_EXPORT vtkQuadLayoutRemesher : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadLayoutRemesher* New();
  vtkTypeMacro(vtkQuadLayoutRemesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the patches are sized (DESIGN §7).
  enum SizingModes
  {
    SizingUniformGrid = 0,      ///< K×K per patch (GridResolution)
    SizingTargetEdgeLength = 1, ///< chord sizing with element size h (TargetEdgeLength)
    SizingTargetFaces = 2       ///< chord sizing for about N faces (TargetFaces)
  };

  ///@{
  /// Sizing mode. Default TargetEdgeLength.
  vtkSetClampMacro(SizingMode, int, SizingUniformGrid, SizingTargetFaces);
  vtkGetMacro(SizingMode, int);
  void SetSizingModeToUniformGrid() { this->SetSizingMode(SizingUniformGrid); }
  void SetSizingModeToTargetEdgeLength() { this->SetSizingMode(SizingTargetEdgeLength); }
  void SetSizingModeToTargetFaces() { this->SetSizingMode(SizingTargetFaces); }
  ///@}

  ///@{
  /// Element size h of the TargetEdgeLength mode; 0 (default) = the input's mean edge length.
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /// Face count N of the TargetFaces mode. Default 10000.
  vtkSetClampMacro(TargetFaces, int, 1, VTK_INT_MAX);
  vtkGetMacro(TargetFaces, int);
  ///@}

  ///@{
  /// Quads per patch side K of the UniformGrid mode. Default 9.
  vtkSetClampMacro(GridResolution, int, 1, 256);
  vtkGetMacro(GridResolution, int);
  ///@}

  ///@{
  /// Smoothing sweeps of the sized modes at most (they stop earlier when nothing moves).
  /// Default 12; 0: no smoothing.
  vtkSetClampMacro(SmoothingSweeps, int, 0, 1000);
  vtkGetMacro(SmoothingSweeps, int);
  ///@}

  ///@{
  /// Dihedral angle (degrees) above which an input edge is a feature edge that the smoothing
  /// keeps (the same test as vtkFeatureCurveExtractor's FeatureAngle). Default 35, range
  /// [0, 180]; 0: no feature is kept. A mesh without feature edges is remeshed the same either way.
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// With a cut input glued back (DESIGN §8): on a curved crease, a curve piece gets fewer
  /// segments than edges only at a higher cost in the glue's count program and skips its
  /// straightest vertices (FeatureGlue.h, setPieceCosts), so that its output edges stay on it.
  /// Off: every piece costs the same either way and keeps the vertices nearest to equal
  /// arc-length positions (what `quadlayout run` falls back to when the glued remesh misses the
  /// element-quality bounds: on a curved crease, its vertices cost the chords' sizing). Default on.
  vtkSetMacro(KeepCurvedCreaseVertices, bool);
  vtkGetMacro(KeepCurvedCreaseVertices, bool);
  vtkBooleanMacro(KeepCurvedCreaseVertices, bool);
  ///@}

  ///@{
  /// With a cut input glued back: the output points on a feature curve's edges at or below
  /// FeatureAngle (a cut curve continued over smooth edges, where no crease can be lost) slide
  /// along the curve during smoothing (off, the default), or stay at the input's curve vertices
  /// like those on sharp edges (on). Pinned on both sides, a thin strip between such a curve and
  /// a crease cannot shear back (crane_blub_quad: 23 poor elements pinned, 12 sliding); `quadlayout
  /// run` tries it on where the glued remesh misses the element-quality bounds (torus_f30000_s0's
  /// noise curves: area p99/p1 32 sliding, 15.4 pinned). Always pinned with user feature edges.
  vtkSetMacro(PinSmoothCurvePoints, bool);
  vtkGetMacro(PinSmoothCurvePoints, bool);
  vtkBooleanMacro(PinSmoothCurvePoints, bool);
  ///@}

  ///@{
  /// With a cut input glued back: a chord across an input quad that keeps a crease only whole
  /// (a bent quad whose half beside the crease is flatter than FeatureAngle against the face
  /// across, FeatureGlue.h's arcsAcrossCreaseQuads) is wanted at 1 segment, so that the output
  /// quad there is the input's, while its longest arc is shorter than
  /// RemeshOptions::maximumHeldChordElements target lengths (on); off: sized like
  /// every chord (crane_spot_quad: 100 % of its sharp-edge samples kept on, 98.4 % off). Default
  /// on.
  vtkSetMacro(KeepCreaseQuadsWhole, bool);
  vtkGetMacro(KeepCreaseQuadsWhole, bool);
  vtkBooleanMacro(KeepCreaseQuadsWhole, bool);
  ///@}

  /// Connect the selected separatrices (output of vtkConstrainedMatching).
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// The layout arcs (output port 1).
  vtkPolyData* GetLayoutOutput();
  /// The input mesh labelled by layout patch (output port 2).
  vtkPolyData* GetLabelledInputOutput();

  ///@{
  /// After an update that failed because the glue of a feature cut has no segment counts: the
  /// feature edges (point ids of the uncut mesh, vtkFeatureCut's input) of the curve pieces
  /// that cannot agree, end 0 or 1 of edge i. Cut without them (vtkFeatureCut::
  /// AddExcludedEdge), the layout may glue; `quadlayout run` does so. Empty otherwise.
  vtkIdType GetNumberOfUngluedFeatureEdges() const
  {
    return static_cast<vtkIdType>(this->UngluedFeatureEdges.size());
  }
  vtkIdType GetUngluedFeatureEdgePoint(vtkIdType i, int end) const
  {
    return this->UngluedFeatureEdges[i][end & 1];
  }
  ///@}

protected:
  vtkQuadLayoutRemesher();
  ~vtkQuadLayoutRemesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SizingMode = SizingTargetEdgeLength;
  double TargetEdgeLength = 0.0;
  int TargetFaces = 10000;
  int GridResolution = 9;
  int SmoothingSweeps = 30;
  double FeatureAngle = 35.0;
  bool KeepCurvedCreaseVertices = true;
  bool PinSmoothCurvePoints = false;
  bool KeepCreaseQuadsWhole = true;
  std::vector<std::array<vtkIdType, 2>> UngluedFeatureEdges;

private:
  vtkQuadLayoutRemesher(const vtkQuadLayoutRemesher&) = delete;
  void operator=(const vtkQuadLayoutRemesher&) = delete;
};

#endif
