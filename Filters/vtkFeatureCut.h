/**
 * @class   vtkFeatureCut
 * @brief   cuts a quad mesh open along its feature curves, so that the layout respects them
 *
 * DESIGN §8. Input: a valid quad mesh (see vtkQuadMeshValidator). The feature edges are found as
 * in vtkFeatureCurveExtractor (FeatureAngle, CornerAngle, line cells marked by `FeatureEdge`);
 * every point on a feature curve is split into one copy per fan of faces between consecutive
 * feature edges (a dangling curve end is not split), so the curves become boundary loops of the
 * output. Downstream stages (vtkSingularityExtractor, vtkPortGraphBuilder,
 * vtkConstrainedMatching) then treat them as boundaries: no separatrix or layout arc crosses a
 * feature curve, every feature curve is made of layout arcs, and feature corners and dangling
 * ends become layout nodes.
 *
 * Output: the same polygons in the same order (their cell data kept; vertex and line cells
 * dropped, as their point ids no longer apply), the input's points followed by the copies (point
 * data copied from the point they copy), and
 * - point array `InputPointId` (vtkIdTypeArray): the input point each output point copies;
 * - field data as vtkFeatureCurveExtractor's plus `NumberOfCutPoints` (copies added) and
 *   `NumberOfUncutFeatureEdges` (isolated feature edges, one edge between two dangling ends:
 *   there is no point to split, so they stay closed);
 * - the uncut input's figures with the prefix `Input`: `InputNumberOfBoundaryLoops`,
 *   `InputEulerCharacteristic`, `InputNumberOfSingularities`, `InputNumberOfInteriorSingularities`,
 *   `InputNumberOfBoundarySingularities`, `InputSingularitiesByValence` (the cut turns the
 *   curves' points into boundary points, so the cut mesh's own counts are not the input's).
 * Without feature edges the output is the input (plus those arrays): the layout is exactly the
 * one of the uncut mesh.
 *
 * vtkQuadLayoutRemesher glues the two sides of every cut back (DESIGN §8's shared counts per
 * curve piece), given the cut's `InputPointId`.
 *
 * @sa vtkFeatureCurveExtractor vtkSingularityExtractor
 */
#ifndef vtkFeatureCut_h
#define vtkFeatureCut_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

#include <array>
#include <vector>

class QUADLAYOUTFILTERS_EXPORT vtkFeatureCut : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureCut* New();
  vtkTypeMacro(vtkFeatureCut, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Dihedral angle (degrees) above which an interior edge is a feature edge; 0 turns the test
   * off. Default 35, range [0, 180].
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Turn angle (degrees) above which a curve vertex is a corner. Default 35, range [0, 180].
   */
  vtkSetClampMacro(CornerAngle, double, 0.0, 180.0);
  vtkGetMacro(CornerAngle, double);
  ///@}

  ///@{
  /**
   * Continue every curve that ends inside the surface straight on along its mesh line until the
   * boundary, a singular vertex or another curve, and cut along the continuation too
   * (ql::danglingEndExtensions: a dangling end cut open is a 360° slit end whose three
   * separatrices all become layout arcs). Default on.
   */
  vtkSetMacro(ExtendDanglingEnds, vtkTypeBool);
  vtkGetMacro(ExtendDanglingEnds, vtkTypeBool);
  vtkBooleanMacro(ExtendDanglingEnds, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Edges (point ids of the input) not to cut whatever their angle or FeatureEdge mark: the
   * curves a glue could not count (vtkQuadLayoutRemesher::GetUngluedFeatureEdgePoint), which
   * `quadlayout run` leaves to the smoothing. Pairs that are no feature edge are ignored.
   */
  void AddExcludedEdge(vtkIdType a, vtkIdType b);
  void RemoveAllExcludedEdges();
  vtkIdType GetNumberOfExcludedEdges() const;
  /// End 0 or 1 of excluded edge i (0 <= i < GetNumberOfExcludedEdges()).
  vtkIdType GetExcludedEdgePoint(vtkIdType i, int end) const;
  ///@}

protected:
  vtkFeatureCut();
  ~vtkFeatureCut() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeatureAngle = 35.0;
  double CornerAngle = 35.0;
  std::vector<std::array<vtkIdType, 2>> ExcludedEdges;
  vtkTypeBool ExtendDanglingEnds = 1;

private:
  vtkFeatureCut(const vtkFeatureCut&) = delete;
  void operator=(const vtkFeatureCut&) = delete;
};

#endif
