#include "vtkFeatureCut.h"

#include "vtkFeatureCurveDetection.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h" // vtkQuadMeshCore

#include "BaseComplex/BaseComplex.h"
#include "Mesh/FeatureCut.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <string>

vtkStandardNewMacro(vtkFeatureCut);

namespace
{
namespace arrays = vtkQuadLayoutArrays;

/// The cut mesh as polydata: copied points and point data, the polygons with their cell data.
void buildCutMesh(vtkPolyData* input, const ql::FeatureCut& cut, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(cut.inputVertex.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(n);
  vtkPointData* inPoints = input->GetPointData();
  vtkPointData* outPoints = output->GetPointData();
  outPoints->CopyAllocate(inPoints, n);
  for (vtkIdType p = 0; p < n; ++p)
  {
    points->SetPoint(p, input->GetPoint(cut.inputVertex[p]));
    outPoints->CopyData(inPoints, cut.inputVertex[p], p);
  }
  output->SetPoints(points);

  vtkNew<vtkCellArray> polys;
  // Exactly sized: grown cell by cell, the arrays kept up to twice their size (33 MB at 1 M).
  polys->AllocateExact(
    static_cast<vtkIdType>(cut.faces.size()), 4 * static_cast<vtkIdType>(cut.faces.size()));
  for (const std::array<ql::Vertex, 4>& face : cut.faces)
  {
    const vtkIdType ids[4] = { face[0], face[1], face[2], face[3] };
    polys->InsertNextCell(4, ids);
  }
  output->SetPolys(polys);
  // Polygons follow verts and lines in the input's cell numbering.
  const vtkIdType firstPolygon = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkCellData* outCells = output->GetCellData();
  outCells->CopyAllocate(input->GetCellData(), polys->GetNumberOfCells());
  for (vtkIdType f = 0; f < polys->GetNumberOfCells(); ++f)
    outCells->CopyData(input->GetCellData(), firstPolygon + f, f);
}

} // namespace

//------------------------------------------------------------------------------
vtkFeatureCut::vtkFeatureCut() = default;

//------------------------------------------------------------------------------
void vtkFeatureCut::AddExcludedEdge(vtkIdType a, vtkIdType b)
{
  this->ExcludedEdges.push_back({ a, b });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFeatureCut::RemoveAllExcludedEdges()
{
  if (this->ExcludedEdges.empty())
    return;
  this->ExcludedEdges.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
vtkIdType vtkFeatureCut::GetNumberOfExcludedEdges() const
{
  return static_cast<vtkIdType>(this->ExcludedEdges.size());
}

//------------------------------------------------------------------------------
vtkIdType vtkFeatureCut::GetExcludedEdgePoint(vtkIdType i, int end) const
{
  return this->ExcludedEdges.at(static_cast<size_t>(i))[end ? 1 : 0];
}

//------------------------------------------------------------------------------
void vtkFeatureCut::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
  os << indent << "ExtendDanglingEnds: " << this->ExtendDanglingEnds << "\n";
  os << indent << "ExcludedEdges: " << this->ExcludedEdges.size() << "\n";
}

//------------------------------------------------------------------------------
int vtkFeatureCut::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfCells() == 0)
    return 1; // empty in, empty out

  ql::FeatureCurves features;
  std::vector<std::array<ql::Vertex, 2>> excluded;
  for (const auto& e : this->ExcludedEdges)
    excluded.push_back({ static_cast<ql::Vertex>(e[0]), static_cast<ql::Vertex>(e[1]) });
  const std::shared_ptr<const vtkQuadMeshCore> core = vtkFeatureCurveDetection::ConvertAndFind(
    this, input, this->FeatureAngle, this->CornerAngle, features, excluded);
  if (!core)
    return 0;
  // The counts in field data are the detected curves'; the cut follows their continuations too.
  ql::FeatureCurves cutCurves = this->ExtendDanglingEnds
    ? ql::withDanglingEndsExtended(core->mesh, core->geometry.points, features, this->CornerAngle)
    : features;
  if (!excluded.empty() && cutCurves.numberOfFeatureEdges > features.numberOfFeatureEdges)
  {
    // An excluded continuation (its glue failed) is not cut either: the curve it continued ends
    // inside the surface then, a slit end (as without ExtendDanglingEnds).
    ql::FeatureOptions options;
    options.featureAngleDegrees = 0;
    options.cornerAngleDegrees = this->CornerAngle;
    options.excludedEdges = excluded;
    for (ql::Halfedge h = 0; h < core->mesh.numberOfHalfedges(); ++h)
      if (cutCurves.isFeatureHalfedge[h] && h < core->mesh.opposite(h))
        options.userEdges.push_back({ core->mesh.tail(h), core->mesh.tip(h) });
    cutCurves = ql::findFeatureCurves(core->mesh, core->geometry.points, options);
  }
  this->UpdateProgress(0.5);
  const ql::FeatureCut cut = ql::cutAlongFeatureCurves(core->mesh, cutCurves);
  vtkNew<vtkPolyData> result;
  const bool uncut = cut.numberOfAddedVertices == 0 && features.numberOfFeatureEdges == 0;
  if (uncut)
    result->ShallowCopy(input); // nothing to cut: exactly the input, so exactly today's layout
  else
    buildCutMesh(input, cut, result);
  vtkNew<vtkIdTypeArray> inputPoint;
  inputPoint->SetName(arrays::InputPointId);
  inputPoint->SetNumberOfValues(static_cast<vtkIdType>(cut.inputVertex.size()));
  for (size_t p = 0; p < cut.inputVertex.size(); ++p)
    inputPoint->SetValue(static_cast<vtkIdType>(p), cut.inputVertex[p]);
  result->GetPointData()->AddArray(inputPoint);
  vtkFeatureCurveDetection::AddCounts(features, this->FeatureAngle, result->GetFieldData());
  vtkQuadLayoutFieldData::AddInt(
    result->GetFieldData(), arrays::NumberOfCutPoints, cut.numberOfAddedVertices);
  // The uncut mesh's figures, for reports about the input of a layout made on the cut mesh.
  vtkQuadLayoutFieldData::AddInt(result->GetFieldData(),
    (std::string(arrays::InputPrefix) + arrays::NumberOfBoundaryLoops).c_str(),
    static_cast<int>(core->mesh.boundaryLoops().size()));
  vtkQuadLayoutFieldData::AddInt(result->GetFieldData(),
    (std::string(arrays::InputPrefix) + arrays::EulerCharacteristic).c_str(),
    core->mesh.eulerCharacteristic());
  // Cutting makes the cut's ends and corners boundary vertices, so the cut mesh's singular
  // vertices are not the input's; reports of the input's singularities read these.
  vtkQuadLayoutFieldData::AddSingularityCounts(
    result->GetFieldData(), ql::countSingularities(core->mesh), arrays::InputPrefix);
  vtkQuadLayoutFieldData::AddInt(
    result->GetFieldData(), arrays::NumberOfUncutFeatureEdges, cut.numberOfUncutFeatureEdges);
  output->ShallowCopy(result);
  // The cut of a valid mesh is valid: its core is handed on, as the validator does, instead of
  // each next stage converting and validating the cut mesh again. (Uncut, the output shares the
  // input's points and polygons, hence its core.)
  if (!uncut)
    try
    {
      vtkQuadMeshConversion::AttachBuiltCore(output, cut.carry(core->geometry.points), cut.mesh());
    }
    catch (const ql::InvalidMeshError&)
    {
      // Not attached: the next stage converts the cut mesh and reports its problem.
    }
  return 1;
}
