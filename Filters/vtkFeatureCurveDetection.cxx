#include "vtkFeatureCurveDetection.h"

#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <vector>

namespace
{
namespace arrays = vtkQuadLayoutArrays;
using Field = vtkQuadLayoutFieldData;

} // namespace

//------------------------------------------------------------------------------
void vtkFeatureCurveDetection::CollectUserEdges(vtkPolyData* input,
  std::vector<std::array<ql::Vertex, 2>>& edges,
  std::vector<vtkIdType>& cells)
{
  vtkDataArray* marks = input->GetCellData()->GetArray(arrays::FeatureEdge);
  if (!marks || input->GetNumberOfLines() == 0)
    return;
  vtkCellArray* lines = input->GetLines();
  const vtkIdType firstLine = input->GetNumberOfVerts(); // lines follow verts in cell ids
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkIdType cell = firstLine;
  for (lines->InitTraversal(); lines->GetNextCell(npts, pts); ++cell)
  {
    if (marks->GetComponent(cell, 0) == 0)
      continue;
    for (vtkIdType i = 0; i + 1 < npts; ++i)
    {
      edges.push_back({ static_cast<ql::Vertex>(pts[i]), static_cast<ql::Vertex>(pts[i + 1]) });
      cells.push_back(cell);
    }
  }
}

//------------------------------------------------------------------------------
std::shared_ptr<const vtkQuadMeshCore> vtkFeatureCurveDetection::ConvertAndFind(vtkAlgorithm* self,
  vtkPolyData* input,
  double featureAngle,
  double cornerAngle,
  ql::FeatureCurves& features,
  const std::vector<std::array<ql::Vertex, 2>>& excluded)
{
  std::shared_ptr<const vtkQuadMeshCore> core =
    vtkQuadMeshConversion::SharedCoreOrError(self, input);
  if (!core ||
    !Find(self, input, core->mesh, core->geometry, featureAngle, cornerAngle, features, excluded))
    return nullptr;
  return core;
}

//------------------------------------------------------------------------------
bool vtkFeatureCurveDetection::Find(vtkAlgorithm* self,
  vtkPolyData* input,
  const ql::QuadMesh& mesh,
  const ql::PolygonMesh& geometry,
  double featureAngle,
  double cornerAngle,
  ql::FeatureCurves& features,
  const std::vector<std::array<ql::Vertex, 2>>& excluded)
{
  ql::FeatureOptions options;
  options.featureAngleDegrees = featureAngle;
  options.cornerAngleDegrees = cornerAngle;
  options.excludedEdges = excluded;
  std::vector<vtkIdType> cellOfUserEdge;
  CollectUserEdges(input, options.userEdges, cellOfUserEdge);
  try
  {
    features = ql::findFeatureCurves(mesh, geometry.points, options);
  }
  catch (const ql::InvalidFeatureEdgeError& e)
  {
    const std::array<ql::Vertex, 2>& edge = options.userEdges[e.edgeIndex()];
    vtkErrorWithObjectMacro(self,
      << "Line cell " << cellOfUserEdge[e.edgeIndex()] << " of the input is marked as "
      << arrays::FeatureEdge << " but its segment from point " << edge[0] << " to point " << edge[1]
      << " is not an edge of the quad mesh.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFeatureCurveDetection::AddCounts(const ql::FeatureCurves& features,
  double featureAngle,
  vtkFieldData* fields)
{
  Field::AddInt(fields, arrays::NumberOfFeatureEdges, features.numberOfFeatureEdges);
  Field::AddInt(
    fields, arrays::NumberOfFeatureCurves, static_cast<long long>(features.curves.size()));
  Field::AddInt(fields, arrays::NumberOfFeatureCorners, features.numberOfCorners);
  Field::AddInt(fields, arrays::NumberOfSkippedFeatureEdges, features.numberOfSkippedUserEdges);
  Field::AddDouble(fields, arrays::FeatureAngle, featureAngle);
}
