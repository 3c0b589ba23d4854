#include "vtkSingularityExtractor.h"

#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include "BaseComplex/BaseComplex.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <exception>

vtkStandardNewMacro(vtkSingularityExtractor);

namespace
{
/// Output 0: the mesh with per-point and per-face annotations and the counts.
void annotateMesh(vtkPolyData* input,
  const ql::QuadMesh& mesh,
  const ql::BaseComplex& bc,
  vtkPolyData* output)
{
  output->ShallowCopy(input);
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  auto valence =
    vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::Valence, 1, numberOfPoints);
  auto boundary = vtkQuadLayoutFieldData::Named<vtkUnsignedCharArray>(
    vtkQuadLayoutArrays::IsBoundary, 1, numberOfPoints);
  auto singular = vtkQuadLayoutFieldData::Named<vtkUnsignedCharArray>(
    vtkQuadLayoutArrays::IsSingular, 1, numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    valence->SetValue(v, mesh.valence(static_cast<int>(v)));
    boundary->SetValue(v, mesh.isBoundaryVertex(static_cast<int>(v)) ? 1 : 0);
    singular->SetValue(v, mesh.isSingular(static_cast<int>(v)) ? 1 : 0);
  }
  output->GetPointData()->AddArray(valence);
  output->GetPointData()->AddArray(boundary);
  output->GetPointData()->AddArray(singular);

  auto patchId = vtkQuadLayoutFieldData::Named<vtkIntArray>(
    vtkQuadLayoutArrays::BaseComplexPatchId, 1, input->GetNumberOfCells());
  patchId->Fill(-1);
  const vtkIdType firstPolygon = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (int f = 0; f < mesh.numberOfFaces(); ++f)
    patchId->SetValue(firstPolygon + f, bc.patchOfFace[f]);
  output->GetCellData()->AddArray(patchId);

  vtkFieldData* fields = output->GetFieldData();
  vtkQuadLayoutFieldData::AddSingularityCounts(fields,
    { bc.interiorSingularitiesByValence,
      bc.boundarySingularitiesByValence,
      bc.numberOfSingularities });
  vtkQuadLayoutFieldData::AddInt(
    fields, vtkQuadLayoutArrays::NumberOfSeparatrices, static_cast<int>(bc.separatrices.size()));
  vtkQuadLayoutFieldData::AddInt(
    fields, vtkQuadLayoutArrays::NumberOfTraces, static_cast<int>(bc.traces.traces.size()));
  vtkQuadLayoutFieldData::AddInt(
    fields, vtkQuadLayoutArrays::NumberOfBaseComplexPatches, static_cast<int>(bc.patches.size()));
  vtkQuadLayoutFieldData::AddInt(
    fields, vtkQuadLayoutArrays::LongestSeparatrix, bc.longestSeparatrix);
  int totalTraceLength = 0;
  for (const ql::Trace& trace : bc.traces.traces)
    totalTraceLength += trace.length();
  vtkQuadLayoutFieldData::AddInt(fields, vtkQuadLayoutArrays::TotalTraceLength, totalTraceLength);
  vtkQuadLayoutFieldData::AddInt(fields,
    vtkQuadLayoutArrays::NumberOfBoundaryLoops,
    static_cast<int>(mesh.boundaryLoops().size()));
  vtkQuadLayoutFieldData::AddInt(
    fields, vtkQuadLayoutArrays::EulerCharacteristic, mesh.eulerCharacteristic());
}

/// Output 1: one vertex cell per singular vertex.
void extractSingularities(vtkPolyData* input, const ql::QuadMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  auto pointId = vtkQuadLayoutFieldData::Named<vtkIdTypeArray>(vtkQuadLayoutArrays::PointId);
  auto valence = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::Valence);
  auto boundary =
    vtkQuadLayoutFieldData::Named<vtkUnsignedCharArray>(vtkQuadLayoutArrays::IsBoundary);
  for (int v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (!mesh.isSingular(v))
      continue;
    const vtkIdType id = points->InsertNextPoint(input->GetPoint(v));
    verts->InsertNextCell(1, &id);
    pointId->InsertNextValue(v);
    valence->InsertNextValue(mesh.valence(v));
    boundary->InsertNextValue(mesh.isBoundaryVertex(v) ? 1 : 0);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(pointId);
  output->GetPointData()->AddArray(valence);
  output->GetPointData()->AddArray(boundary);
}

/// Output 2: one polyline per separatrix of B, on the input's points.
void extractSeparatrices(vtkPolyData* input,
  const ql::QuadMesh& mesh,
  const ql::BaseComplex& bc,
  vtkPolyData* output)
{
  vtkNew<vtkCellArray> lines;
  auto id = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::SeparatrixId);
  auto from = vtkQuadLayoutFieldData::Named<vtkIdTypeArray>(vtkQuadLayoutArrays::PortFrom);
  auto to = vtkQuadLayoutFieldData::Named<vtkIdTypeArray>(vtkQuadLayoutArrays::PortTo);
  auto endKind = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::EndKind);
  auto length = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::Length);
  std::vector<vtkIdType> ids;
  for (size_t s = 0; s < bc.separatrices.size(); ++s)
  {
    const ql::Trace& trace = bc.traces.traces[bc.separatrices[s]];
    ids.assign(1, trace.startVertex);
    for (ql::Halfedge h : trace.halfedges)
      ids.push_back(mesh.tip(h));
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    id->InsertNextValue(static_cast<int>(s));
    from->InsertNextValue(mesh.tail(trace.port));
    to->InsertNextValue(mesh.tip(trace.port));
    endKind->InsertNextValue(trace.end == ql::SeparatrixEnd::Singular ? 0 : 1);
    length->InsertNextValue(trace.length());
  }
  output->SetPoints(input->GetPoints());
  output->SetLines(lines);
  for (vtkIntArray* array : { id.Get(), endKind.Get(), length.Get() })
    output->GetCellData()->AddArray(array);
  output->GetCellData()->AddArray(from);
  output->GetCellData()->AddArray(to);
}
} // namespace

//------------------------------------------------------------------------------
vtkSingularityExtractor::vtkSingularityExtractor()
{
  this->SetNumberOfOutputPorts(3);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkSingularityExtractor::GetSingularitiesOutput()
{
  return this->GetOutput(1);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkSingularityExtractor::GetSeparatricesOutput()
{
  return this->GetOutput(2);
}

//------------------------------------------------------------------------------
void vtkSingularityExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
int vtkSingularityExtractor::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* singularities = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* separatrices = vtkPolyData::GetData(outputVector, 2);
  if (!input || input->GetNumberOfCells() == 0)
    return 1; // empty in, empty out

  const std::shared_ptr<const vtkQuadMeshCore> core =
    vtkQuadMeshConversion::SharedCoreOrError(this, input);
  if (!core)
    return 0;
  const ql::PolygonMesh& geometry = core->geometry;
  const ql::QuadMesh& mesh = core->mesh;
  try
  {
    ql::BaseComplex bc = ql::extractBaseComplex(mesh);
    this->UpdateProgress(0.7);
    vtkNew<vtkPolyData> annotated, vertices, lines;
    annotateMesh(input, mesh, bc, annotated);
    extractSingularities(input, mesh, vertices);
    extractSeparatrices(input, mesh, bc, lines);
    output->ShallowCopy(annotated);
    singularities->ShallowCopy(vertices);
    separatrices->ShallowCopy(lines);
    core->AdoptTraces(std::move(bc.traces)); // the later stages trace the same separatrices
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Base complex extraction failed: " << e.what());
    return 0;
  }
  return 1;
}
