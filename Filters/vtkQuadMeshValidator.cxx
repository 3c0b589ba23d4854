#include "vtkQuadMeshValidator.h"

#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include "Mesh/ValidateQuadMesh.h"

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
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedIntArray.h>

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkQuadMeshValidator);

namespace
{
/// "non-quad face" -> "NumberOfNonQuadFaces"-style field names, one per problem kind.
const char* countArrayName(ql::ProblemKind kind)
{
  switch (kind)
  {
    case ql::ProblemKind::EmptyMesh:
      return "NumberOfEmptyMeshProblems";
    case ql::ProblemKind::NonQuadFace:
      return "NumberOfNonQuadFaces";
    case ql::ProblemKind::PointIdOutOfRange:
      return "NumberOfPointIdsOutOfRange";
    case ql::ProblemKind::RepeatedVertex:
      return "NumberOfRepeatedVertexFaces";
    case ql::ProblemKind::DegenerateFace:
      return "NumberOfDegenerateFaces";
    case ql::ProblemKind::NonManifoldEdge:
      return "NumberOfNonManifoldEdges";
    case ql::ProblemKind::NonManifoldVertex:
      return "NumberOfNonManifoldVertices";
    case ql::ProblemKind::InconsistentOrientation:
      return "NumberOfInconsistentlyOrientedEdges";
    case ql::ProblemKind::NonOrientable:
      return "NumberOfNonOrientableComponents";
    case ql::ProblemKind::UnusedPoint:
      return "NumberOfUnusedPoints";
    case ql::ProblemKind::NonFiniteCoordinate:
      return "NumberOfNonFinitePoints";
  }
  return "NumberOfUnknownProblems";
}

/// The vertex or line cells of `cells` renumbered to the repaired points (`inputToRepaired`,
/// -1 for a dropped point). A cell that uses a dropped point is left out: its input id goes
/// to `dropped`, the kept ones' to `keptCells` (offset by `firstCellId` in VTK's numbering).
vtkSmartPointer<vtkCellArray> renumberCells(vtkCellArray* cells,
  const std::vector<vtkIdType>& inputToRepaired,
  vtkIdType firstCellId,
  std::vector<vtkIdType>& keptCells,
  std::vector<vtkIdType>& dropped)
{
  auto renumbered = vtkSmartPointer<vtkCellArray>::New();
  vtkIdType cellId = firstCellId;
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  std::vector<vtkIdType> mapped;
  for (cells->InitTraversal(); cells->GetNextCell(size, ids); ++cellId)
  {
    mapped.clear();
    for (vtkIdType k = 0; k < size; ++k)
      mapped.push_back(inputToRepaired[ids[k]]);
    if (std::find(mapped.begin(), mapped.end(), -1) != mapped.end())
    {
      dropped.push_back(cellId);
      continue;
    }
    renumbered->InsertNextCell(size, mapped.data());
    keptCells.push_back(cellId);
  }
  return renumbered;
}

/// Renumbers the input's vertex and line cells (a user's feature edges, say) to the repaired
/// points, keeping the cell data of the cells that stay aligned: cells on a dropped point (no
/// polygon uses it) go, with a warning naming them.
void renumberVertsAndLines(vtkAlgorithm* self,
  vtkPolyData* input,
  const ql::ValidationReport& report,
  vtkPolyData* result)
{
  std::vector<vtkIdType> inputToRepaired(input->GetNumberOfPoints(), -1);
  for (size_t i = 0; i < report.repairedToInputPoint.size(); ++i)
    inputToRepaired[report.repairedToInputPoint[i]] = static_cast<vtkIdType>(i);
  std::vector<vtkIdType> keptCells;
  std::vector<vtkIdType> dropped;
  result->SetVerts(renumberCells(input->GetVerts(), inputToRepaired, 0, keptCells, dropped));
  result->SetLines(renumberCells(
    input->GetLines(), inputToRepaired, input->GetNumberOfVerts(), keptCells, dropped));
  const vtkIdType firstPolygon = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (vtkIdType c = 0; c < input->GetNumberOfPolys(); ++c)
    keptCells.push_back(firstPolygon + c);
  if (!dropped.empty())
    vtkWarningWithObjectMacro(self,
      << "DropUnusedPoints removes " << dropped.size()
      << " vertex or line cells on points no polygon uses (first: "
         "cell "
      << dropped.front() << ").");
  vtkNew<vtkCellData> cellData;
  cellData->CopyAllocate(input->GetCellData(), static_cast<vtkIdType>(keptCells.size()));
  for (size_t c = 0; c < keptCells.size(); ++c)
    cellData->CopyData(input->GetCellData(), keptCells[c], static_cast<vtkIdType>(c));
  result->GetCellData()->ShallowCopy(cellData);
}

/// Applies the report's flips and dropped points to `result` (a copy of `input`).
void applyRepairs(vtkAlgorithm* self,
  vtkPolyData* input,
  const ql::ValidationReport& report,
  vtkPolyData* result)
{
  // Rebuild points and polygons; cell order is kept so that cell data stays aligned.
  vtkNew<vtkPolyData> repaired;
  vtkQuadMeshConversion::ToPolyData(report.repaired, repaired);
  result->SetPolys(repaired->GetPolys());
  if (report.droppedPoints == 0)
    return;
  result->SetPoints(repaired->GetPoints());
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() > 0)
    renumberVertsAndLines(self, input, report, result);
  vtkNew<vtkPointData> pointData;
  pointData->CopyAllocate(input->GetPointData(), repaired->GetNumberOfPoints());
  vtkNew<vtkIdTypeArray> original;
  original->SetName(vtkQuadLayoutArrays::OriginalPointId);
  for (size_t i = 0; i < report.repairedToInputPoint.size(); ++i)
  {
    pointData->CopyData(
      input->GetPointData(), report.repairedToInputPoint[i], static_cast<vtkIdType>(i));
    original->InsertNextValue(report.repairedToInputPoint[i]);
  }
  result->GetPointData()->ShallowCopy(pointData);
  result->GetPointData()->AddArray(original);
}

/// The cell array QuadValidity: the report's bits per polygon, 0 for vertex and line cells.
void addValidity(const ql::ValidationReport& report, vtkPolyData* result)
{
  vtkNew<vtkUnsignedIntArray> validity;
  validity->SetName(vtkQuadLayoutArrays::QuadValidity);
  validity->SetNumberOfValues(result->GetNumberOfCells());
  validity->Fill(0);
  // Polygons follow verts and lines in VTK's cell numbering.
  const vtkIdType firstPolygon = result->GetNumberOfVerts() + result->GetNumberOfLines();
  for (size_t f = 0; f < report.faceValidity.size(); ++f)
    validity->SetValue(firstPolygon + static_cast<vtkIdType>(f), report.faceValidity[f]);
  result->GetCellData()->AddArray(validity);
}

/// The field arrays: validity, a count per problem kind, the repairs and the messages.
void addReportFields(const ql::ValidationReport& report, bool isValid, vtkFieldData* fields)
{
  vtkQuadLayoutFieldData::AddInt(fields, vtkQuadLayoutArrays::IsValidQuadMesh, isValid ? 1 : 0);
  for (size_t k = 0; k < report.problemCounts.size(); ++k)
    vtkQuadLayoutFieldData::AddInt(
      fields, countArrayName(static_cast<ql::ProblemKind>(k)), report.problemCounts[k]);
  vtkQuadLayoutFieldData::AddInt(
    fields, vtkQuadLayoutArrays::ConnectedComponents, report.connectedComponents);
  vtkQuadLayoutFieldData::AddInt(fields, vtkQuadLayoutArrays::FlippedFaces, report.flippedFaces);
  vtkQuadLayoutFieldData::AddInt(fields, vtkQuadLayoutArrays::DroppedPoints, report.droppedPoints);
  vtkNew<vtkStringArray> messages;
  messages->SetName(vtkQuadLayoutArrays::ValidationMessages);
  for (const ql::ValidationProblem& problem : report.problems)
    messages->InsertNextValue(problem.message);
  fields->AddArray(messages);
}

} // namespace

//------------------------------------------------------------------------------
vtkQuadMeshValidator::vtkQuadMeshValidator() = default;

//------------------------------------------------------------------------------
void vtkQuadMeshValidator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RepairOrientation: " << this->RepairOrientation << "\n";
  os << indent << "DropUnusedPoints: " << this->DropUnusedPoints << "\n";
  os << indent << "RejectDegenerateFaces: " << this->RejectDegenerateFaces << "\n";
  os << indent << "MaximumMessagesPerKind: " << this->MaximumMessagesPerKind << "\n";
  os << indent << "IsValid: " << this->IsValid << "\n";
}

//------------------------------------------------------------------------------
int vtkQuadMeshValidator::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->IsValid = false;
  this->ProblemSummary.clear();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    output->Initialize();
    if (input)
      vtkQuadLayoutFieldData::AddInt(
        output->GetFieldData(), vtkQuadLayoutArrays::IsValidQuadMesh, 0);
    return 1; // empty in, empty out
  }

  ql::PolygonMesh mesh;
  std::string why;
  if (!vtkQuadMeshConversion::ToPolygonMesh(input, mesh, why))
  {
    vtkErrorMacro(<< "Cannot validate the input: " << why << ".");
    return 0;
  }
  this->UpdateProgress(0.15);
  if (this->GetAbortExecute())
    return 1; // an empty output
  ql::ValidationOptions options;
  options.repairOrientation = this->RepairOrientation;
  options.dropUnusedPoints = this->DropUnusedPoints;
  options.degenerateFacesAreErrors = this->RejectDegenerateFaces;
  options.maximumProblemsPerKind = this->MaximumMessagesPerKind;
  // The checks take [0.15, 0.7]; AbortExecute (ParaView's or the CLI's) stops them.
  options.progress = [this](double done)
  {
    this->UpdateProgress(0.15 + 0.55 * done);
    return !this->GetAbortExecute();
  };
  ql::ValidationReport report;
  try
  {
    report = ql::validateQuadMesh(mesh, options);
  }
  catch (const ql::OperationAborted&)
  {
    return 1; // an empty output
  }
  this->UpdateProgress(0.7);

  vtkNew<vtkPolyData> result;
  result->ShallowCopy(input);
  if (report.flippedFaces > 0 || report.droppedPoints > 0)
    applyRepairs(this, input, report, result);
  addValidity(report, result);
  this->IsValid = report.isValid();
  if (!this->IsValid)
    this->ProblemSummary = report.summary();
  if (this->IsValid && report.count(ql::ProblemKind::DegenerateFace) > 0)
    vtkWarningMacro(<< report.count(ql::ProblemKind::DegenerateFace)
                    << " faces have zero area (coincident points); they are kept, and the "
                       "remeshed surface interpolates them as they are.");
  addReportFields(report, this->IsValid, result->GetFieldData());
  output->ShallowCopy(result);
  this->UpdateProgress(0.85);
  // With the default checks and nothing repaired, this was ToCore's validation of these very
  // points and polygons: hand the mesh on as the core the next stages share (issue 12).
  if (this->IsValid && !this->RepairOrientation && !this->DropUnusedPoints &&
    !this->RejectDegenerateFaces && output->GetPoints() == input->GetPoints() &&
    output->GetPolys() == input->GetPolys())
    vtkQuadMeshConversion::AttachValidatedCore(output, std::move(mesh));
  return 1;
}
