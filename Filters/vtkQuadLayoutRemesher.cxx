#include "vtkQuadLayoutRemesher.h"

#include "vtkFeatureCurveDetection.h"
#include "vtkPortGraphPolyData.h"
#include "vtkQuadElementQuality.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include "BaseComplex/TraceSeparatrices.h"
#include "Layout/Layout.h"
#include "PortGraph/PortGraphAssembly.h"
#include "Remesh/ChordTaper.h"
#include "Remesh/FeatureGlue.h"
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
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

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
/// The layout of the selected separatrices (DESIGN §6); `nothingToOptimise` when the mesh has
/// no separatrix at all.
ql::Layout layoutOfSelection(const vtkQuadMeshCore& core,
  const std::vector<ql::PortGraphEdgeRecord>& records,
  bool& nothingToOptimise,
  const ql::ProgressCallback& progress)
{
  const ql::QuadMesh& mesh = core.mesh;
  const ql::TraceSet& traces = core.Traces();
  std::vector<ql::SelectedLine> lines;
  for (const auto& pieces : ql::realiseRecords(mesh, traces, records))
    lines.push_back(ql::selectedLineOfPieces(pieces));
  nothingToOptimise = traces.traces.empty();
  return ql::buildLayout(mesh, lines, progress);
}

const char* sizingName(int mode)
{
  switch (mode)
  {
    case vtkQuadLayoutRemesher::SizingUniformGrid:
      return "UniformGrid";
    case vtkQuadLayoutRemesher::SizingTargetFaces:
      return "TargetFaces";
    default:
      return "TargetEdgeLength";
  }
}

/// The core's options from the filter's parameters.
ql::RemeshOptions remeshOptions(vtkQuadLayoutRemesher* filter)
{
  ql::RemeshOptions options;
  const int mode = filter->GetSizingMode();
  options.sizing = mode == vtkQuadLayoutRemesher::SizingUniformGrid ? ql::RemeshSizing::UniformGrid
    : mode == vtkQuadLayoutRemesher::SizingTargetFaces ? ql::RemeshSizing::TargetFaceCount
                                                       : ql::RemeshSizing::TargetEdgeLength;
  options.resolution = filter->GetGridResolution();
  options.targetEdgeLength = filter->GetTargetEdgeLength();
  options.targetFaces = filter->GetTargetFaces();
  options.smoothing.sweeps = filter->GetSmoothingSweeps();
  options.featureAngleDegrees = filter->GetFeatureAngle();
  options.keepCurvedCreaseVertices = filter->GetKeepCurvedCreaseVertices();
  options.pinSmoothCurvePoints = filter->GetPinSmoothCurvePoints();
  options.keepCreaseQuadsWhole = filter->GetKeepCreaseQuadsWhole();
  return options;
}

/// The selection's RemovedSingularities (sorted), checked against the mesh; false with `why`.
bool readRemovedSingularities(vtkPolyData* selection,
  const ql::QuadMesh& mesh,
  std::vector<ql::Vertex>& removed,
  std::string& why)
{
  vtkDataArray* array = selection->GetFieldData()->GetArray(arrays::RemovedSingularities);
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    const long long v = static_cast<long long>(array->GetTuple1(i));
    if (v < 0 || v >= mesh.numberOfVertices())
    {
      why = "RemovedSingularities names point " + std::to_string(v) + ", not a mesh point.";
      return false;
    }
    removed.push_back(static_cast<ql::Vertex>(v));
  }
  std::sort(removed.begin(), removed.end());
  return true;
}

/// vtkFeatureCut's InputPointId per point of a mesh it cut, left empty when there is none or
/// the mesh is not cut (every point its own); false with `why` for an id out of range.
bool readInputVertices(vtkPolyData* input,
  const ql::QuadMesh& mesh,
  std::vector<ql::Vertex>& inputVertex,
  std::string& why)
{
  vtkDataArray* inputPoint = input->GetPointData()->GetArray(arrays::InputPointId);
  if (!inputPoint)
    return true;
  inputVertex.resize(static_cast<size_t>(mesh.numberOfVertices()));
  bool cut = false;
  for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
  {
    const double id = inputPoint->GetTuple1(v);
    if (id < 0 || id >= mesh.numberOfVertices())
    {
      std::ostringstream text; // as vtkErrorMacro would print the value
      text << "InputPointId names point " << id << ", not a point of the cut mesh.";
      why = text.str();
      return false;
    }
    inputVertex[v] = static_cast<ql::Vertex>(id);
    cut = cut || inputVertex[v] != v;
  }
  if (!cut)
    inputVertex.clear();
  return true;
}

/// Output 0 without field data: the remeshed quads with `PatchId` and `PatchUV`.
void writeRemeshed(const ql::RemeshResult& remeshed, vtkPolyData* result)
{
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
}

/// The shape of every patch on the surface (PatchQuality.h): per patch and summarised.
void addPatchShapes(vtkFieldData* fields, const ql::RemeshResult& remeshed, int patches)
{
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
}

/// The figures of the layout and of its sizing.
void addLayoutFigures(vtkFieldData* fields,
  const ql::Layout& layout,
  const ql::RemeshResult& remeshed,
  bool nothingToOptimise,
  vtkPolyData* selection)
{
  const int patches = static_cast<int>(layout.patches.size());
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::NumberOfLayoutPatches, nothingToOptimise ? 0 : patches);
  // B's patch count travels with the selection (vtkConstrainedMatching counted it).
  if (vtkAbstractArray* b =
        selection->GetFieldData()->GetAbstractArray(arrays::NumberOfBaseComplexPatches))
    fields->AddArray(b);
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::NumberOfLayoutNodes, static_cast<int>(layout.nodes.size()));
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::NumberOfLayoutArcs, static_cast<int>(layout.arcs.size()));
  vtkQuadLayoutFieldData::AddInt(fields, arrays::NumberOfChords, remeshed.numberOfChords);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::TargetEdgeLength, remeshed.edgeLength);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::TargetFaces, remeshed.targetFaces);
  vtkQuadLayoutFieldData::AddInt(fields, arrays::SmoothingSweeps, remeshed.smoothing.sweeps);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::RemeshSeconds, remeshed.remeshSeconds);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::SmoothingSeconds, remeshed.smoothingSeconds);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::RemeshCpuSeconds, remeshed.remeshCpuSeconds);
  auto grid = vtkQuadLayoutFieldData::Named<vtkIntArray>(
    arrays::PatchGrid, 2, static_cast<vtkIdType>(remeshed.patchGrid.size()));
  for (size_t p = 0; p < remeshed.patchGrid.size(); ++p)
    grid->SetTypedTuple(static_cast<vtkIdType>(p),
      std::array<int, 2>{ remeshed.patchGrid[p].first, remeshed.patchGrid[p].second }.data());
  fields->AddArray(grid);
  const std::vector<ql::PatchChords> chords = ql::measureChordTapers(layout, remeshed);
  vtkNew<vtkDoubleArray> taper, shortest;
  taper->SetName(arrays::PatchChordTaper);
  shortest->SetName(arrays::PatchShortestChord);
  for (const ql::PatchChords& c : chords)
  {
    taper->InsertNextValue(c.taper);
    shortest->InsertNextValue(c.shortestChord);
  }
  fields->AddArray(taper);
  fields->AddArray(shortest);
}

/// Output 2: the input labelled by layout patch.
void writeLabelledInput(vtkPolyData* input,
  const ql::QuadMesh& mesh,
  const ql::Layout& layout,
  vtkPolyData* labelled)
{
  labelled->ShallowCopy(input);
  vtkNew<vtkIntArray> layoutPatch;
  layoutPatch->SetName(arrays::LayoutPatchId);
  layoutPatch->SetNumberOfValues(input->GetNumberOfCells());
  layoutPatch->Fill(-1);
  const vtkIdType firstPolygon = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (int f = 0; f < mesh.numberOfFaces(); ++f)
    layoutPatch->SetValue(firstPolygon + f, layout.patchOfFace[f]);
  // A copy of the cell data, so that the arrays added here do not reach the upstream mesh.
  vtkNew<vtkCellData> cells;
  cells->ShallowCopy(input->GetCellData());
  labelled->GetCellData()->ShallowCopy(cells);
  labelled->GetCellData()->AddArray(layoutPatch);
}

/// The layout to remesh: the one the matching attached to the selection, else the per-face
/// layout of the selected separatrices, built here; `nothingToOptimise` when the mesh has no
/// separatrix at all.
std::shared_ptr<const ql::Layout> layoutToRemesh(vtkQuadLayoutRemesher* filter,
  const vtkQuadMeshCore& core,
  vtkPolyData* selection,
  const std::vector<ql::PortGraphEdgeRecord>& records,
  bool& nothingToOptimise)
{
  nothingToOptimise = false;
  std::shared_ptr<const ql::Layout> handed =
    vtkQuadMeshConversion::TakeAttachedLayout(selection, core);
  if (handed)
  {
    nothingToOptimise = core.Traces().traces.empty();
    return handed;
  }
  // The matching checked its layout on B's patch grids and left the per-face one to this
  // filter (issue 12): its build takes [0, 0.3] and stops on AbortExecute.
  const ql::ProgressCallback progress = [filter](double done)
  {
    filter->UpdateProgress(0.3 * done);
    return !filter->GetAbortExecute();
  };
  return std::make_shared<const ql::Layout>(
    layoutOfSelection(core, records, nothingToOptimise, progress));
}

/// The remesh options: the filter's parameters and what its inputs carry (the singularity pairs
/// the matching removed, the glue of a mesh cut along its feature curves into `glue`, else the
/// user's feature edges), the progress in [0.3, 0.7]. False, with the error reported, when an
/// input's arrays do not fit the mesh.
bool remeshOptionsOfInputs(vtkQuadLayoutRemesher* filter,
  vtkPolyData* input,
  vtkPolyData* selection,
  const vtkQuadMeshCore& core,
  ql::RemeshOptions& options,
  std::unique_ptr<ql::FeatureGlue>& glue)
{
  const ql::QuadMesh& mesh = core.mesh;
  // remeshLayout refuses a layout with an invalid patch (naming it) and passes through
  // components without singular vertex.
  options = remeshOptions(filter);
  std::string why;
  // Singularity pairs the matching removed (DESIGN §9) lie inside patches: remeshed by a map.
  if (!readRemovedSingularities(selection, mesh, options.removedSingularities, why))
  {
    vtkErrorWithObjectMacro(filter, << why);
    return false;
  }
  // A mesh cut along its feature curves (vtkFeatureCut's InputPointId) is glued back: the
  // output is a remesh of the uncut surface (DESIGN §8).
  std::vector<ql::Vertex> inputVertex;
  if (!readInputVertices(input, mesh, inputVertex, why))
  {
    vtkErrorWithObjectMacro(filter, << why);
    return false;
  }
  if (!inputVertex.empty() && options.sizing == ql::RemeshSizing::UniformGrid)
  {
    // One K for every arc cannot match both sides of a curve: the cut mesh as it is.
    vtkWarningWithObjectMacro(filter,
      << "The uniform grid cannot glue a mesh cut along its feature curves: "
         "the output is a remesh of the cut mesh, its curves left open (use a "
         "sized mode to glue).");
    inputVertex.clear();
  }
  if (!inputVertex.empty())
  {
    glue =
      std::make_unique<ql::FeatureGlue>(ql::glueOfCut(mesh, core.geometry.points, inputVertex));
    options.glue = glue.get();
  }
  if (!glue) // the user's feature edges (FeatureEdge line cells) are kept like creases
  {
    std::vector<vtkIdType> cellOfEdge;
    vtkFeatureCurveDetection::CollectUserEdges(input, options.userFeatureEdges, cellOfEdge);
  }
  // The remesh takes [0.3, 0.7]; AbortExecute (ParaView's or the CLI's) stops it.
  options.progress = [filter](double done)
  {
    filter->UpdateProgress(0.3 + 0.4 * done);
    return !filter->GetAbortExecute();
  };
  return true;
}

/// The three outputs of a remesh, in progress [0.7, 0.9]: 0 the remeshed mesh with the layout's
/// and the elements' figures (both meshes') in its field data, 1 the layout's arcs, 2 the input
/// labelled by layout patch. The layout is freed once the arcs are written.
void writeOutputs(vtkQuadLayoutRemesher* filter,
  vtkPolyData* input,
  vtkPolyData* selection,
  const vtkQuadMeshCore& core,
  std::shared_ptr<const ql::Layout> handed,
  const ql::RemeshResult& remeshed,
  bool nothingToOptimise,
  vtkInformationVector* outputVector)
{
  const ql::Layout& layout = *handed;
  vtkNew<vtkPolyData> result, arcs, labelled;
  writeRemeshed(remeshed, result);
  filter->UpdateProgress(0.75);
  vtkFieldData* fields = result->GetFieldData();
  addLayoutFigures(fields, layout, remeshed, nothingToOptimise, selection);
  vtkQuadLayoutFieldData::AddString(
    fields, arrays::SizingMode, sizingName(filter->GetSizingMode()));
  vtkQuadLayoutFieldData::AddInt(fields, arrays::GridResolution, filter->GetGridResolution());
  addPatchShapes(fields, remeshed, static_cast<int>(layout.patches.size()));
  writeLabelledInput(input, core.mesh, layout, labelled);
  writeArcs(core.mesh, core.geometry, layout, arcs);
  // The per-face layout (~160 MB at 1 M quads) is not needed by the quality measures, which
  // add theirs on the input's size: freed first, so that the two do not add up (issue 12).
  handed.reset();
  filter->UpdateProgress(0.8);
  // Element quality of both, side by side (Verdict through vtkMeshQuality).
  vtkQuadElementQuality::AddToFieldData(fields, vtkQuadElementQuality::Measure(result), "");
  filter->UpdateProgress(0.85);
  vtkQuadElementQuality::AddToFieldData(
    fields, vtkQuadElementQuality::Measure(labelled), arrays::InputPrefix);
  filter->UpdateProgress(0.9);
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(result);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(arcs);
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(labelled);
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
  os << indent << "SizingMode: " << sizingName(this->SizingMode) << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TargetFaces: " << this->TargetFaces << "\n";
  os << indent << "GridResolution: " << this->GridResolution << "\n";
  os << indent << "SmoothingSweeps: " << this->SmoothingSweeps << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "KeepCurvedCreaseVertices: " << this->KeepCurvedCreaseVertices << "\n";
  os << indent << "PinSmoothCurvePoints: " << this->PinSmoothCurvePoints << "\n";
  os << indent << "KeepCreaseQuadsWhole: " << this->KeepCreaseQuadsWhole << "\n";
}

//------------------------------------------------------------------------------
int vtkQuadLayoutRemesher::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->UngluedFeatureEdges.clear();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* selection = vtkPolyData::GetData(inputVector[1]);
  if (!input || input->GetNumberOfCells() == 0)
    return 1; // empty in, empty out
  if (!selection)
  {
    vtkErrorMacro(<< "No selection on input port 1: connect the output of vtkConstrainedMatching.");
    return 0;
  }
  const std::shared_ptr<const vtkQuadMeshCore> core =
    vtkQuadMeshConversion::SharedCoreOrError(this, input);
  if (!core)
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
    bool nothingToOptimise = false;
    std::shared_ptr<const ql::Layout> kept =
      layoutToRemesh(this, *core, selection, records, nothingToOptimise);
    const ql::Layout& layout = *kept;
    this->UpdateProgress(0.3);
    if (this->GetAbortExecute())
      return 1; // empty outputs
    ql::RemeshOptions options;
    std::unique_ptr<ql::FeatureGlue> glue; // options.glue's, alive through the remesh
    if (!remeshOptionsOfInputs(this, input, selection, *core, options, glue))
      return 0;
    const ql::RemeshResult remeshed =
      ql::remeshLayout(core->mesh, core->geometry.points, layout, options);
    if (remeshed.status == ql::RemeshStatus::InvalidLayout)
    {
      for (const auto& e : remeshed.ungluedFeatureEdges)
        this->UngluedFeatureEdges.push_back({ e[0], e[1] });
      vtkErrorMacro(<< "Remeshing failed: " << remeshed.message);
      return 0;
    }
    if (remeshed.status == ql::RemeshStatus::PassedThrough)
      vtkWarningMacro(<< remeshed.message);
    this->UpdateProgress(0.7);
    // The layout is handed over: writeOutputs frees it as soon as the arcs are written.
    writeOutputs(
      this, input, selection, *core, std::move(kept), remeshed, nothingToOptimise, outputVector);
  }
  catch (const ql::PortGraphRecordError& e)
  {
    vtkErrorMacro(<< "The selection does not fit the mesh: " << e.what()
                  << ". Was it computed on this mesh?");
    return 0;
  }
  catch (const ql::OperationAborted&)
  {
    return 1; // AbortExecute: empty outputs
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Layout or remesh failed: " << e.what());
    return 0;
  }
  return 1;
}
