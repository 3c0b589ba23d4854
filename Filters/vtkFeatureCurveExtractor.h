/**
 * @class   vtkFeatureCurveExtractor
 * @brief   finds the sharp feature edges of a quad mesh and chains them into feature curves
 *
 * DESIGN §8. Input: a valid quad mesh (see vtkQuadMeshValidator); an invalid one is an error
 * naming its problems. An empty input gives an empty output. A feature edge is an interior edge
 * whose two faces' normals differ by more than FeatureAngle, or one given by the user: the line
 * cells of the input whose cell array `FeatureEdge` is nonzero (each segment of such a line or
 * polyline must be an edge of the mesh; one that is not is an error naming the cell; segments
 * on the mesh boundary are skipped). Without a `FeatureEdge` array, line cells are ignored.
 *
 * Output: the input's points (same ids), with
 * - one vertex cell per feature corner (a dangling curve end, a junction of three or more
 *   curves, a curve end on the boundary, or a vertex where the curve turns: the faces on one
 *   side are not exactly two, or the curve bends by more than CornerAngle);
 * - one polyline per feature curve (closed ones repeat their first point at the end);
 * - cell arrays `FeatureCurveId` (vtkIntArray; -1 on the corner cells), `IsClosed`
 *   (vtkUnsignedCharArray) and `Length` (vtkIntArray, edges; 0 on the corner cells);
 * - point array `IsFeatureCorner` (vtkUnsignedCharArray, 0/1);
 * - field data (vtkIntArray) `NumberOfFeatureEdges`, `NumberOfFeatureCurves`,
 *   `NumberOfFeatureCorners`, `NumberOfSkippedFeatureEdges` (user segments on the boundary),
 *   and `FeatureAngle` (vtkDoubleArray).
 *
 * @sa vtkQuadMeshValidator vtkSingularityExtractor
 */
#ifndef vtkFeatureCurveExtractor_h
#define vtkFeatureCurveExtractor_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

class QUADLAYOUTFILTERS_EXPORT vtkFeatureCurveExtractor : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureCurveExtractor* New();
  vtkTypeMacro(vtkFeatureCurveExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Dihedral angle (degrees) above which an interior edge is a feature edge. 0 turns the test
   * off (then only the user's `FeatureEdge` lines count). Default 35, range [0, 180].
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Turn angle (degrees) between consecutive curve edges above which a curve vertex is a
   * corner. 0: only combinatorial corners. Default 35, range [0, 180].
   */
  vtkSetClampMacro(CornerAngle, double, 0.0, 180.0);
  vtkGetMacro(CornerAngle, double);
  ///@}

protected:
  vtkFeatureCurveExtractor();
  ~vtkFeatureCurveExtractor() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FeatureAngle = 35.0;
  double CornerAngle = 35.0;

private:
  vtkFeatureCurveExtractor(const vtkFeatureCurveExtractor&) = delete;
  void operator=(const vtkFeatureCurveExtractor&) = delete;
};

#endif
