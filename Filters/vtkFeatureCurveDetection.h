#ifndef vtkFeatureCurveDetection_h
#define vtkFeatureCurveDetection_h

#include "vtkQuadLayoutFiltersModule.h" // for the export macro

#include "Mesh/FeatureCurves.h"

#include <vtkType.h> // for vtkIdType

#include <memory> // for std::shared_ptr

class vtkAlgorithm;
class vtkFieldData;
class vtkPolyData;
struct vtkQuadMeshCore;

/**
 * @class vtkFeatureCurveDetection
 * @brief private: ql::findFeatureCurves on a filter's input, shared by vtkFeatureCurveExtractor
 * and vtkFeatureCut (the same feature edges, corners and curves in both).
 */
class QUADLAYOUTFILTERS_EXPORT vtkFeatureCurveDetection
{
public:
  /// Feature edges by dihedral angle plus the input's line cells marked by a nonzero
  /// `FeatureEdge` cell array. A marked segment that is no mesh edge is reported through `self`
  /// (naming the line cell and its points) and gives false. `excluded` edges (point pairs) are
  /// no feature edges (FeatureOptions::excludedEdges).
  static bool Find(vtkAlgorithm* self,
    vtkPolyData* input,
    const ql::QuadMesh& mesh,
    const ql::PolygonMesh& geometry,
    double featureAngle,
    double cornerAngle,
    ql::FeatureCurves& features,
    const std::vector<std::array<ql::Vertex, 2>>& excluded = {});
  /// The filters' first step: the input's shared core mesh (vtkQuadMeshConversion::
  /// SharedCoreOrError: converted and validated once per input, not again here) and its feature
  /// curves as Find gives them; null, reported through `self`, when either fails.
  static std::shared_ptr<const vtkQuadMeshCore> ConvertAndFind(vtkAlgorithm* self,
    vtkPolyData* input,
    double featureAngle,
    double cornerAngle,
    ql::FeatureCurves& features,
    const std::vector<std::array<ql::Vertex, 2>>& excluded = {});
  /// The segments of the input's line cells marked by a nonzero `FeatureEdge` cell array (the
  /// user's feature edges, e.g. OBJ `l` lines), with the cell id of each in `cells`.
  static void CollectUserEdges(vtkPolyData* input,
    std::vector<std::array<ql::Vertex, 2>>& edges,
    std::vector<vtkIdType>& cells);
  /// The field arrays NumberOfFeatureEdges, NumberOfFeatureCurves, NumberOfFeatureCorners,
  /// NumberOfSkippedFeatureEdges and FeatureAngle.
  static void AddCounts(const ql::FeatureCurves& features,
    double featureAngle,
    vtkFieldData* fields);
};

#endif
