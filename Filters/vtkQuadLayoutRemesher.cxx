#include "vtkQuadLayoutRemesher.h"

#include "vtkPortGraphPolyData.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include "BaseComplex/BaseComplex.h"
#include "Layout/Layout.h"
#include "PortGraph/PortGraphAssembly.h"
#include "Remesh/PatchQuality.h"
#include "Remesh/PatchRemesher.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <exception>

vtkStandardNewMacro(vtkQuadLayoutRemesher);

namespace
{
namespace arrays = vtkQuadLayoutArrays;

vtkNew<vtkDoubleArray> perPatchArray(const char* name,
  const std::vector<ql::PatchQuality>& q,
  double (*get)(const ql::PatchQuality&))
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  for (const ql::PatchQuality& patch : q)
    array->InsertNextValue(patch.measured ? get(patch) : vtkMath::Nan());
  return array;
}

void addSummary(vtkFieldData* fields, const char* name, const ql::QualitySummary& summary)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetComponentName(0, "Minimum");
  array->SetComponentName(1, "Maximum");
  array->SetComponentName(2, "Mean");
  const double tuple[3] = { summary.minimum, summary.maximum, summary.mean };
  array->InsertNextTypedTuple(tuple);
  fields->AddArray(array);
}

/// Output 1: each arc as a polyline through its polygon edges' corners.
void writeArcs(const ql::QuadMesh& mesh,
  const ql::PolygonMesh& geometry,
  const ql::Layout& layout,
  vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> arcId, fromNode, toNode, lineId;
  vtkNew<vtkUnsignedCharArray> isBoundary;
  arcId->SetName(arrays::ArcId);
  fromNode->SetName(arrays::FromNode);
  toNode->SetName(arrays::ToNode);
  lineId->SetName(arrays::LineId);
  isBoundary->SetName(arrays::IsBoundary);
  const auto insertPoint = [&](int point)
  {
    const ql::ExactPoint& p = layout.pointPosition[point];
    return points->InsertNextPoint(vtkQuadMeshConversion::SurfacePoint(mesh,
      geometry,
      layout.pointFace[point],
      double(p.x) / double(p.denominator),
      double(p.y) / double(p.denominator))
                                     .data());
  };
  std::vector<vtkIdType> ids;
  for (size_t a = 0; a < layout.arcs.size(); ++a)
  {
    const ql::LayoutArc& arc = layout.arcs[a];
    if (arc.leftHalfArc < 0)
      continue;
    const ql::LayoutHalfArc& half = layout.halfArcs[arc.leftHalfArc];
    if (half.edges.empty())
      continue;
    ids.clear();
    for (const int corner : half.edges)
      ids.push_back(insertPoint(layout.corners[corner].point));
    ids.push_back(insertPoint(layout.corners[layout.nextCorner(half.edges.back())].point));
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    arcId->InsertNextValue(static_cast<int>(a));
    fromNode->InsertNextValue(arc.fromNode);
    toNode->InsertNextValue(arc.toNode);
    lineId->InsertNextValue(arc.line);
    isBoundary->InsertNextValue(arc.line < 0 ? 1 : 0);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  for (vtkIntArray* array : { arcId.Get(), fromNode.Get(), toNode.Get(), lineId.Get() })
    output->GetCellData()->AddArray(array);
  output->GetCellData()->AddArray(isBoundary);
}
} // namespace

//------------------------------------------------------------------------------
vtkQuadLayoutRemesher::vtkQuadLayoutRemesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
}

//------------------------------------------------------------------------------
int vtkQuadLayoutRemesher::FillInputPortInformation(int vtkNotUsed(port), vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkQuadLayoutRemesher::GetLayoutOutput()
{
  return this->GetOutput(1);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkQuadLayoutRemesher::GetLabelledInputOutput()
{
  return this->GetOutput(2);
}

//------------------------------------------------------------------------------
void vtkQuadLayoutRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridResolution: " << this->GridResolution << "\n";
}

//------------------------------------------------------------------------------
int vtkQuadLayoutRemesher::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* selection = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* arcsOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* labelledOutput = vtkPolyData::GetData(outputVector, 2);
  if (!input || input->GetNumberOfCells() == 0)
    return 1; // empty in, empty out
  if (!selection)
  {
    vtkErrorMacro(<< "No selection on input port 1: connect the output of vtkConstrainedMatching.");
    return 0;
  }

  ql::PolygonMesh geometry;
  ql::QuadMesh mesh;
  if (!vtkQuadMeshConversion::ToCoreOrError(this, input, geometry, mesh))
    return 0;
  std::vector<ql::PortGraphEdgeRecord> records;
  std::vector<int> edgeIds;
  std::string why;
  if (selection->GetNumberOfCells() > 0 &&
    !vtkPortGraphPolyData::Read(selection, records, edgeIds, why))
  {
    vtkErrorMacro(<< "Cannot read the selected separatrices: " << why << ".");
    return 0;
  }
  try
  {
    // Phase 1: the layout of the selection, checked (DESIGN §6).
    const ql::TraceSet traces = ql::traceSeparatrices(mesh);
    std::vector<ql::SelectedLine> lines;
    for (const auto& pieces : ql::realiseRecords(mesh, traces, records))
      lines.push_back(ql::selectedLineOfPieces(pieces));
    const ql::Layout layout = ql::buildLayout(mesh, lines);
    const bool nothingToOptimise = traces.traces.empty();
    this->UpdateProgress(0.4);

    // Phase 2: a K×K grid per patch; remeshLayout refuses a layout with an invalid patch
    // (naming it) and passes through components without singular vertex.
    ql::RemeshOptions options;
    options.resolution = this->GridResolution;
    const ql::RemeshResult remeshed = ql::remeshLayout(mesh, geometry.points, layout, options);
    if (remeshed.status == ql::RemeshStatus::InvalidLayout)
    {
      vtkErrorMacro(<< "Remeshing failed: " << remeshed.message);
      return 0;
    }
    if (remeshed.status == ql::RemeshStatus::PassedThrough)
      vtkWarningMacro(<< remeshed.message);
    this->UpdateProgress(0.8);

    vtkNew<vtkPolyData> result;
    vtkQuadMeshConversion::ToPolyData(remeshed.mesh, result);
    vtkNew<vtkIntArray> patchId;
    patchId->SetName(arrays::PatchId);
    for (const int p : remeshed.patchOfFace)
      patchId->InsertNextValue(p);
    result->GetCellData()->AddArray(patchId);
    vtkNew<vtkDoubleArray> uv;
    uv->SetName(arrays::PatchUV);
    uv->SetNumberOfComponents(2);
    for (const Eigen::Vector2d& t : remeshed.patchUv)
      uv->InsertNextTuple2(t.x(), t.y());
    result->GetPointData()->AddArray(uv);

    const int patches = static_cast<int>(layout.patches.size());
    vtkFieldData* fields = result->GetFieldData();
    vtkQuadLayoutFieldData::AddInt(
      fields, arrays::NumberOfLayoutPatches, nothingToOptimise ? 0 : patches);
    vtkQuadLayoutFieldData::AddInt(fields,
      arrays::NumberOfBaseComplexPatches,
      static_cast<int>(ql::extractBaseComplex(mesh).patches.size()));
    vtkQuadLayoutFieldData::AddInt(
      fields, arrays::NumberOfLayoutNodes, static_cast<int>(layout.nodes.size()));
    vtkQuadLayoutFieldData::AddInt(
      fields, arrays::NumberOfLayoutArcs, static_cast<int>(layout.arcs.size()));
    vtkQuadLayoutFieldData::AddInt(fields, arrays::GridResolution, this->GridResolution);
    const std::vector<ql::PatchQuality> quality =
      ql::measurePatches(remeshed.mesh, remeshed.patchOfFace, patches);
    fields->AddArray(perPatchArray(
      arrays::PatchAspectRatio, quality, [](const ql::PatchQuality& q) { return q.aspectRatio; }));
    fields->AddArray(perPatchArray(arrays::PatchMinimumCornerAngle,
      quality,
      [](const ql::PatchQuality& q) { return q.minimumCornerAngle; }));
    fields->AddArray(perPatchArray(arrays::PatchMaximumCornerAngle,
      quality,
      [](const ql::PatchQuality& q) { return q.maximumCornerAngle; }));
    fields->AddArray(perPatchArray(arrays::PatchMeanCornerAngle,
      quality,
      [](const ql::PatchQuality& q) { return q.meanCornerAngle; }));
    ql::QualitySummary aspect, angle;
    ql::summarisePatches(quality, aspect, angle);
    addSummary(fields, arrays::AspectRatioStatistics, aspect);
    addSummary(fields, arrays::CornerAngleStatistics, angle);

    vtkNew<vtkPolyData> arcs;
    writeArcs(mesh, geometry, layout, arcs);

    vtkNew<vtkPolyData> labelled;
    labelled->ShallowCopy(input);
    vtkNew<vtkIntArray> layoutPatch;
    layoutPatch->SetName(arrays::LayoutPatchId);
    layoutPatch->SetNumberOfValues(input->GetNumberOfCells());
    layoutPatch->Fill(-1);
    const vtkIdType firstPolygon = input->GetNumberOfVerts() + input->GetNumberOfLines();
    for (int f = 0; f < mesh.numberOfFaces(); ++f)
      layoutPatch->SetValue(firstPolygon + f, layout.patchOfFace[f]);
    labelled->GetCellData()->AddArray(layoutPatch);

    output->ShallowCopy(result);
    arcsOutput->ShallowCopy(arcs);
    labelledOutput->ShallowCopy(labelled);
  }
  catch (const ql::PortGraphRecordError& e)
  {
    vtkErrorMacro(<< "The selection does not fit the mesh: " << e.what()
                  << ". Was it computed on this mesh?");
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Layout or remesh failed: " << e.what());
    return 0;
  }
  return 1;
}
