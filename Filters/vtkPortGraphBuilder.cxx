#include "vtkPortGraphBuilder.h"

#include "vtkPortGraphPolyData.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include "BaseComplex/BaseComplex.h"
#include "PortGraph/Conflicts.h"
#include "PortGraph/PortGraph.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <chrono>
#include <exception>
#include <numeric>

vtkStandardNewMacro(vtkPortGraphBuilder);

namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct GraphFigures
{
  double epsilon = 0.0;
  double graphSeconds = 0.0;
  double conflictSeconds = 0.0;
  bool conflictsCounted = false;
};

// The counts ParaView's Information panel and `quadlayout stats` show, as field data.
void addGraphFields(const ql::QuadMesh& mesh,
  const ql::PortGraph& graph,
  const ql::ConflictSets& conflicts,
  const GraphFigures& figures,
  vtkFieldData* fields)
{
  namespace arrays = vtkQuadLayoutArrays;
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::NumberOfSingularities, ql::countSingularities(mesh).total);
  vtkQuadLayoutFieldData::AddInt(fields, arrays::NumberOfGraphNodes, graph.numberOfNodes());
  vtkQuadLayoutFieldData::AddInt(
    fields, arrays::NumberOfGraphEdges, static_cast<long long>(graph.edges.size()));
  vtkQuadLayoutFieldData::AddInt(fields, arrays::NumberOfBaseComplexEdges, graph.numberOfBaseEdges);
  if (figures.conflictsCounted)
  {
    vtkQuadLayoutFieldData::AddInt(
      fields, arrays::NumberOfDisjointConflicts, static_cast<long long>(conflicts.disjoint.size()));
    vtkQuadLayoutFieldData::AddInt(
      fields, arrays::NumberOfDiagonalConflicts, static_cast<long long>(conflicts.diagonal.size()));
    vtkQuadLayoutFieldData::AddInt(
      fields, arrays::NumberOfFlatConflicts, static_cast<long long>(conflicts.flat.size()));
  }
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::Epsilon, figures.epsilon);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::GraphSeconds, figures.graphSeconds);
  vtkQuadLayoutFieldData::AddDouble(fields, arrays::ConflictSeconds, figures.conflictSeconds);
}

// Every conflicting pair of edge ids as a 2-component array (OutputConflictPairs).
void addConflictPairs(const ql::ConflictSets& conflicts, vtkFieldData* fields)
{
  vtkNew<vtkIdTypeArray> pairs;
  pairs->SetName(vtkQuadLayoutArrays::ConflictPairs);
  pairs->SetNumberOfComponents(2);
  for (const auto& [e, f] : conflicts.all())
  {
    const vtkIdType tuple[2] = { e, f };
    pairs->InsertNextTypedTuple(tuple);
  }
  fields->AddArray(pairs);
}
} // namespace

//------------------------------------------------------------------------------
vtkPortGraphBuilder::vtkPortGraphBuilder()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkPortGraphBuilder::GetGraphOutput()
{
  return this->GetOutput(1);
}

//------------------------------------------------------------------------------
void vtkPortGraphBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "OutputConflictPairs: " << this->OutputConflictPairs << "\n";
  os << indent << "ComputeConflictCounts: " << this->ComputeConflictCounts << "\n";
  os << indent << "MaximumMemory: " << this->MaximumMemory << " MiB\n";
}

//------------------------------------------------------------------------------
int vtkPortGraphBuilder::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graphOutput = vtkPolyData::GetData(outputVector, 1);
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
    // Phase 1: G itself (DESIGN §3).
    const auto graphStart = std::chrono::steady_clock::now();
    ql::PortGraphOptions options;
    options.epsilon = this->Epsilon;
    options.memory.bytes = static_cast<std::size_t>(this->MaximumMemory * 1048576.0);
    const ql::TraceSet& traces = core->Traces();
    this->UpdateProgress(0.1);
    if (this->GetAbortExecute())
      return 1;
    // G takes [0.1, 0.5]; AbortExecute (ParaView's or the CLI's) stops it, empty outputs.
    options.progress = [this](double done)
    {
      this->UpdateProgress(0.1 + 0.4 * done);
      return !this->GetAbortExecute();
    };
    const ql::PortGraph graph = ql::buildPortGraph(mesh, traces, options);
    const double graphSeconds = secondsSince(graphStart);
    this->UpdateProgress(0.5);
    if (this->GetAbortExecute())
      return 1;

    // Phase 2: conflict counts (DESIGN §4), by full enumeration; the solver queries lazily.
    const auto conflictStart = std::chrono::steady_clock::now();
    ql::ConflictSets conflicts;
    if (this->ComputeConflictCounts || this->OutputConflictPairs)
      conflicts = ql::enumerateConflicts(mesh,
        graph,
        options.memory,
        [this](double done)
        {
          this->UpdateProgress(0.5 + 0.3 * done);
          return !this->GetAbortExecute();
        });
    const double conflictSeconds = secondsSince(conflictStart);
    this->UpdateProgress(0.8);
    if (this->GetAbortExecute())
      return 1;

    vtkNew<vtkPolyData> passed, lines;
    passed->ShallowCopy(input);
    const bool counted = this->ComputeConflictCounts || this->OutputConflictPairs;
    addGraphFields(mesh,
      graph,
      conflicts,
      { this->Epsilon, graphSeconds, conflictSeconds, counted },
      passed->GetFieldData());
    if (this->OutputConflictPairs)
      addConflictPairs(conflicts, passed->GetFieldData());

    std::vector<int> all(graph.edges.size());
    std::iota(all.begin(), all.end(), 0);
    vtkPortGraphPolyData::Write(mesh, geometry, graph, all, lines);
    this->UpdateProgress(0.95);
    vtkQuadLayoutFieldData::AddDouble(
      lines->GetFieldData(), vtkQuadLayoutArrays::Epsilon, this->Epsilon);
    output->ShallowCopy(passed);
    graphOutput->ShallowCopy(lines);
  }
  catch (const ql::OperationAborted&)
  {
    return 1; // AbortExecute: empty outputs
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Port graph construction failed: " << e.what());
    return 0;
  }
  return 1;
}
