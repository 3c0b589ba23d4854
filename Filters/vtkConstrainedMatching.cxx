#include "vtkConstrainedMatching.h"

#include "vtkPortGraphPolyData.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include "Layout/OptimalLayout.h"
#include "Pairs/PairRemovalLayout.h"
#include "PortGraph/PortGraphAssembly.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <vtkCellArray.h>
#include <vtkPoints.h>

#include <algorithm>
#include <exception>

vtkStandardNewMacro(vtkConstrainedMatching);

namespace
{
namespace arrays = vtkQuadLayoutArrays;

ql::SolverStrategy toStrategy(int strategy)
{
  switch (strategy)
  {
    case vtkConstrainedMatching::CbcLazyCliques:
      return ql::SolverStrategy::CbcLazyCliques;
    case vtkConstrainedMatching::CbcAllPairs:
      return ql::SolverStrategy::CbcAllPairs;
    default:
      return ql::SolverStrategy::LemonBranchAndBound;
  }
}

/// The matching's figures as field data of the selection (the documented output arrays).
void addResultFields(const ql::OptimalLayoutResult& result,
  double alpha,
  double epsilon,
  ql::SolverStrategy strategy,
  vtkFieldData* fields)
{
  const ql::MatchingResult& m = result.matching;
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::Objective, m.objective);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::BaseComplexObjective, m.baseComplexObjective);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::LowerBound, m.lowerBound);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::Gap, m.gap);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::SolveSeconds, m.solveSeconds);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::Alpha, alpha);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::Epsilon, epsilon);
  vtkQuadLayoutFieldData::AddString(fields,
    arrays::Status,
    result.nothingToOptimise ? std::string("NothingToOptimise") : ql::toString(m.status));
  vtkQuadLayoutFieldData::AddString(fields, arrays::Strategy, ql::toString(strategy));
  vtkQuadLayoutFieldData::AddInt(fields, arrays::ConflictRowsUsed, m.conflictRowsUsed);
  vtkQuadLayoutFieldData::AddInt(fields, arrays::Iterations, m.iterations);
  vtkQuadLayoutFieldData::AddInt(fields, arrays::NoGoodRounds, result.noGoodRounds);
  vtkQuadLayoutFieldData::AddInt(fields,
    arrays::NumberOfLayoutPatches,
    result.layout.polygons.empty() ? result.layoutPatches
                                   : static_cast<int>(result.layout.patches.size()));
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::NumberOfBaseComplexPatches, result.baseComplexPatches);
}
/// The removal's figures on the selection and the candidate pairs as lines (DESIGN §9).
void addPairs(const ql::PolygonMesh& geometry,
  const ql::QuadMesh& mesh,
  const ql::PairRemovalLayoutResult& removal,
  vtkFieldData* fields,
  vtkPolyData* pairsOutput)
{
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::RemovablePairs, static_cast<int>(removal.candidates.size()));
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::RemovedSingularityPairs, static_cast<int>(removal.removed.size()));
  vtkNew<vtkIntArray> removedVertices;
  removedVertices->SetName(arrays::RemovedSingularities);
  for (const auto& [v3, v5] : removal.removedPairs())
  {
    removedVertices->InsertNextValue(v3);
    removedVertices->InsertNextValue(v5);
  }
  fields->AddArray(removedVertices);
  // The layout patch whose region holds each removed pair (its grid is mapped across the pair),
  // so that a remesh's inverted elements can be traced back to the pairs (PatchId of the remesh).
  vtkNew<vtkIntArray> removedPatches;
  removedPatches->SetName(arrays::RemovedPairPatches);
  for (const auto& [v3, v5] : removal.removedPairs())
    removedPatches->InsertNextValue(
      removal.optimal.layout.patchOfFace[ql::QuadMesh::faceOf(mesh.outgoing(v3).front())]);
  fields->AddArray(removedPatches);
  vtkNew<vtkIntArray> attempts;
  attempts->SetName(arrays::PairAttempts);
  for (const int value : { removal.attempts,
         removal.refusedUnmatched,
         removal.refusedInvalid,
         removal.refusedTooDear,
         static_cast<int>(removal.attemptNodes),
         removal.crossingEdges,
         removal.crossingEdgesSelected,
         static_cast<int>(removal.nodeBudget) })
    attempts->InsertNextValue(value);
  fields->AddArray(attempts);

  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> size, removed, base, offset;
  size->SetName(arrays::PairSize);
  removed->SetName(arrays::PairRemoved);
  base->SetName(arrays::BaseLength);
  offset->SetName(arrays::OffsetLength);
  for (size_t p = 0; p < removal.candidates.size(); ++p)
  {
    const ql::SingularityPair& pair = removal.candidates[p];
    const ql::Vec3& a = geometry.points[pair.valence3];
    const ql::Vec3& b = geometry.points[pair.valence5];
    const vtkIdType ids[2] = { points->InsertNextPoint(a.x(), a.y(), a.z()),
      points->InsertNextPoint(b.x(), b.y(), b.z()) };
    lines->InsertNextCell(2, ids);
    size->InsertNextValue(pair.size());
    removed->InsertNextValue(
      std::binary_search(removal.removed.begin(), removal.removed.end(), static_cast<int>(p)));
    base->InsertNextValue(pair.base);
    offset->InsertNextValue(pair.offset);
  }
  pairsOutput->SetPoints(points);
  pairsOutput->SetLines(lines);
  for (vtkIntArray* array : { size.Get(), removed.Get(), base.Get(), offset.Get() })
    pairsOutput->GetCellData()->AddArray(array);
}
} // namespace

//------------------------------------------------------------------------------
vtkConstrainedMatching::vtkConstrainedMatching()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
int vtkConstrainedMatching::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1) // optional for the executive, so that RequestData says what is missing
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkConstrainedMatching::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
  os << indent << "Strategy: " << this->Strategy << "\n";
  os << indent << "Threads: " << this->Threads << "\n";
  os << indent << "RelativeGap: " << this->RelativeGap << "\n";
  os << indent << "RemoveSingularityPairs: " << this->RemoveSingularityPairs << "\n";
  os << indent << "MaximumPairSize: " << this->MaximumPairSize << "\n";
  os << indent << "PairWeight: " << this->PairWeight << "\n";
  os << indent << "RefusedPairs: " << this->RefusedPairs.size();
  for (const auto& [valence3, valence5] : this->RefusedPairs) // (listed, so that two matchers
    os << " " << valence3 << "-" << valence5;                 // that differ print otherwise)
  os << "\n";
}

//------------------------------------------------------------------------------
void vtkConstrainedMatching::AddRefusedPair(vtkIdType valence3, vtkIdType valence5)
{
  this->RefusedPairs.emplace_back(valence3, valence5);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkConstrainedMatching::RemoveAllRefusedPairs()
{
  if (this->RefusedPairs.empty())
    return;
  this->RefusedPairs.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
ql::OptimalLayoutOptions vtkConstrainedMatching::MakeLayoutOptions()
{
  ql::OptimalLayoutOptions options;
  options.alpha = this->Alpha;
  options.matching.timeLimitSeconds = this->TimeLimit;
  options.matching.strategy = toStrategy(this->Strategy);
  options.matching.threads = this->Threads;
  options.matching.relativeGap = this->RelativeGap;
  // Progress over the solve's share [0.1, 0.8]; AbortExecute (set by an observer of the
  // ProgressEvent, e.g. ParaView's or the CLI's Ctrl-C) stops it with the best layout so far.
  // The incumbent and bound go to the observers as ProgressIncumbent/ProgressBound.
  options.matching.progress = [this](const ql::MatchingProgress& report)
  {
    this->ProgressIncumbent = report.incumbent;
    this->ProgressBound = report.bound;
    this->UpdateProgress(0.1 + 0.7 * report.timeUsed);
    return !this->GetAbortExecute();
  };
  // The layout's build and check after the solve: [0.8, 0.9], not stopped by an abort (the
  // best layout found is the output then).
  options.layoutProgress = [this](double done)
  {
    this->ProgressIncumbent = this->ProgressBound = vtkMath::Nan();
    this->UpdateProgress(0.8 + 0.1 * done);
  };
  return options;
}

//------------------------------------------------------------------------------
ql::PairRemovalLayoutResult vtkConstrainedMatching::Optimise(const ql::QuadMesh& mesh,
  const ql::PortGraph& graph,
  ql::OptimalLayoutOptions options)
{
  ql::PairRemovalLayoutResult removal;
  if (!this->RemoveSingularityPairs)
  {
    // The per-face layout is the remesher's to build (from the selection): the safety net
    // checks on B's patch grids, so this stage does not grow with subdivision (DESIGN §10).
    options.perFaceLayout = false;
    removal.optimal = ql::optimiseLayout(mesh, graph, options);
    return removal;
  }
  ql::PairRemovalOptions pairOptions;
  pairOptions.pairs.maximumSize = this->MaximumPairSize;
  pairOptions.pairWeight = this->PairWeight;
  for (const auto& [v3, v5] : this->RefusedPairs)
    pairOptions.refused.emplace_back(static_cast<ql::Vertex>(v3), static_cast<ql::Vertex>(v5));
  removal = ql::optimiseLayoutRemovingPairs(mesh, graph, options, pairOptions);
  if (removal.safetyCapStruck)
    vtkWarningMacro(<< "The pair choice reached its wall-clock safety cap of "
                    << pairOptions.safetyCapSeconds << " s after " << removal.attempts
                    << " attempts: the pairs removed depend on this machine's speed.");
  return removal;
}

//------------------------------------------------------------------------------
bool vtkConstrainedMatching::ReportStatus(const ql::OptimalLayoutResult& result)
{
  const ql::MatchingResult& m = result.matching;
  if (m.status == ql::SolveStatus::Failed || m.status == ql::SolveStatus::Infeasible)
  {
    vtkErrorMacro(<< "The matching failed: " << m.message);
    return false;
  }
  if (m.status == ql::SolveStatus::TimeLimit)
    vtkWarningMacro(<< "Time limit of " << this->TimeLimit << " s reached: returning the best "
                    << "layout found (objective " << m.objective << ", gap " << m.gap << ").");
  if (m.status == ql::SolveStatus::Aborted)
    vtkWarningMacro(<< "Aborted: returning the best layout found so far (objective " << m.objective
                    << ", gap " << m.gap << ").");
  if (result.fellBackToBaseComplex)
    vtkWarningMacro(<< result.message);
  return true;
}

//------------------------------------------------------------------------------
int vtkConstrainedMatching::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* graphInput = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfCells() == 0)
    return 1; // empty in, empty out
  if (!graphInput)
  {
    vtkErrorMacro(<< "No port graph on input port 1: connect the Port Graph output (port 1) of "
                     "the Port Graph Builder (SetGraphConnection).");
    return 0;
  }

  const std::shared_ptr<const vtkQuadMeshCore> core =
    vtkQuadMeshConversion::SharedCoreOrError(this, input);
  if (!core)
    return 0;
  const ql::PolygonMesh& geometry = core->geometry;
  const ql::QuadMesh& mesh = core->mesh;
  std::vector<ql::PortGraphEdgeRecord> records;
  std::vector<int> edgeIds;
  std::string why;
  if (!vtkPortGraphPolyData::Read(graphInput, records, edgeIds, why))
  {
    vtkErrorMacro(<< "Cannot read the port graph: " << why << ".");
    return 0;
  }
  vtkDataArray* epsilonArray = graphInput->GetFieldData()->GetArray(arrays::Epsilon);
  const double epsilon = epsilonArray ? epsilonArray->GetTuple1(0) : 0.0;
  try
  {
    const ql::TraceSet& traces = core->Traces();
    const ql::PortGraph graph = ql::assemblePortGraph(mesh, traces, records, epsilon);
    this->UpdateProgress(0.1);

    const ql::OptimalLayoutOptions options = this->MakeLayoutOptions();
    ql::PairRemovalLayoutResult removal = this->Optimise(mesh, graph, options);
    ql::OptimalLayoutResult& result = removal.optimal;
    this->ProgressIncumbent = this->ProgressBound = vtkMath::Nan();
    this->UpdateProgress(0.9);
    if (!this->ReportStatus(result))
      return 0;

    // With pair removal the selection may hold crossing edges, which only removal.graph has.
    const ql::MatchingResult& m = result.matching;
    const ql::PortGraph& selectedFrom = this->RemoveSingularityPairs ? removal.graph : graph;
    vtkNew<vtkPolyData> selected;
    vtkPortGraphPolyData::Write(mesh, geometry, selectedFrom, m.selectedEdges, selected);
    vtkNew<vtkDoubleArray> weight;
    weight->SetName(arrays::Weight);
    for (const int e : m.selectedEdges)
      weight->InsertNextValue(selectedFrom.edges[e].weight(this->Alpha));
    selected->GetCellData()->AddArray(weight);

    addResultFields(
      result, this->Alpha, epsilon, options.matching.strategy, selected->GetFieldData());
    if (this->RemoveSingularityPairs)
      addPairs(
        geometry, mesh, removal, selected->GetFieldData(), vtkPolyData::GetData(outputVector, 1));
    output->ShallowCopy(selected);
    // The remesher needs this very layout: hand it over instead of having it rebuilt (when it
    // was built here: not when checked on B's patch grids).
    if (!result.layout.polygons.empty())
      vtkQuadMeshConversion::AttachLayout(
        output, core, std::make_shared<const ql::Layout>(std::move(result.layout)));
  }
  catch (const ql::PortGraphRecordError& e)
  {
    vtkErrorMacro(<< "The port graph does not fit the mesh: " << e.what()
                  << ". Was it built on this mesh?");
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Constrained matching failed: " << e.what());
    return 0;
  }
  return 1;
}
