#include "PipelineFigures.h"

#include "StagePipeline.h"
#include "vtkQuadLayoutArrays.h"

#include <iomanip>
#include <iostream>
#include <string>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

namespace qlcli
{

namespace arrays = vtkQuadLayoutArrays;

//------------------------------------------------------------------------------
long long field(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? static_cast<long long>(array->GetTuple1(0)) : 0;
}

//------------------------------------------------------------------------------
double realField(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : 0.0;
}

//------------------------------------------------------------------------------
JsonObject baseComplexFigures(StagePipeline& pipeline)
{
  vtkPolyData* mesh = pipeline.extractor()->GetOutput();
  vtkPolyData* validated = pipeline.validator()->GetOutput();
  JsonObject json;
  json.add("input", pipeline.inputName());
  // With the features cut, the base complex below is the cut mesh's; the mesh figures are the
  // input's (vtkFeatureCut keeps them with the Input prefix).
  vtkPolyData* cut = pipeline.cutsFeatures() ? pipeline.featureCut()->GetOutput() : nullptr;
  const std::string inputLoops = std::string(arrays::InputPrefix) + arrays::NumberOfBoundaryLoops;
  const std::string inputEuler = std::string(arrays::InputPrefix) + arrays::EulerCharacteristic;
  json.add("vertices", static_cast<long long>((cut ? validated : mesh)->GetNumberOfPoints()));
  json.add("faces", static_cast<long long>(mesh->GetNumberOfPolys()));
  json.add("boundary_loops",
    cut ? field(cut, inputLoops.c_str()) : field(mesh, arrays::NumberOfBoundaryLoops));
  json.add("euler_characteristic",
    cut ? field(cut, inputEuler.c_str()) : field(mesh, arrays::EulerCharacteristic));
  json.add("connected_components", field(validated, arrays::ConnectedComponents));
  json.add("unused_points", field(validated, "NumberOfUnusedPoints"));
  // The input's singular vertices; on the cut path the base complex (separatrices, traces,
  // patches below) is the cut mesh's, whose own singularities come apart as cut_mesh_singularities.
  vtkPolyData* counted = cut ? cut : mesh;
  const std::string prefix = cut ? arrays::InputPrefix : "";
  const auto counts = [&](const char* name) { return field(counted, (prefix + name).c_str()); };
  json.add("singularities", counts(arrays::NumberOfSingularities));
  json.add("interior_singularities", counts(arrays::NumberOfInteriorSingularities));
  json.add("boundary_singularities", counts(arrays::NumberOfBoundarySingularities));
  JsonObject byValence;
  const std::string histogramName = prefix + arrays::SingularitiesByValence;
  if (vtkDataArray* histogram = counted->GetFieldData()->GetArray(histogramName.c_str()))
    for (vtkIdType i = 0; i < histogram->GetNumberOfTuples(); ++i)
      byValence.add(std::to_string(static_cast<int>(histogram->GetComponent(i, 0))),
        static_cast<long long>(histogram->GetComponent(i, 1)));
  json.add("singularities_by_valence", byValence);
  if (cut)
    json.add("cut_mesh_singularities", field(mesh, arrays::NumberOfSingularities));
  json.add("separatrices", field(mesh, arrays::NumberOfSeparatrices));
  json.add("traces", field(mesh, arrays::NumberOfTraces));
  json.add("longest_separatrix", field(mesh, arrays::LongestSeparatrix));
  json.add("total_trace_length", field(mesh, arrays::TotalTraceLength));
  json.add("base_complex_patches", field(mesh, arrays::NumberOfBaseComplexPatches));
  vtkPolyData* features = pipeline.featureCurves()->GetOutput();
  json.add("feature_angle", pipeline.featureCurves()->GetFeatureAngle());
  json.add("feature_edges", field(features, arrays::NumberOfFeatureEdges));
  json.add("feature_curves", field(features, arrays::NumberOfFeatureCurves));
  json.add("feature_corners", field(features, arrays::NumberOfFeatureCorners));
  json.add("features_cut", pipeline.cutsFeatures());
  return json;
}

//------------------------------------------------------------------------------
JsonObject portGraphFigures(StagePipeline& pipeline)
{
  vtkPolyData* graph = pipeline.graphBuilder()->GetOutput(0);
  JsonObject json;
  json.add("epsilon", pipeline.graphBuilder()->GetEpsilon());
  json.add("graph_nodes", field(graph, arrays::NumberOfGraphNodes));
  json.add("graph_edges", field(graph, arrays::NumberOfGraphEdges));
  json.add("graph_edges_in_base_complex", field(graph, arrays::NumberOfBaseComplexEdges));
  json.add("conflicts_disjunctive", field(graph, arrays::NumberOfDisjointConflicts));
  json.add("conflicts_diagonal", field(graph, arrays::NumberOfDiagonalConflicts));
  json.add("conflicts_flat", field(graph, arrays::NumberOfFlatConflicts));
  json.add("graph_seconds", realField(graph, arrays::GraphSeconds));
  json.add("conflict_seconds", realField(graph, arrays::ConflictSeconds));
  return json;
}

//------------------------------------------------------------------------------
JsonObject matchingFigures(StagePipeline& pipeline)
{
  vtkPolyData* selected = pipeline.matcher()->GetOutput();
  vtkStringArray* status =
    vtkStringArray::SafeDownCast(selected->GetFieldData()->GetAbstractArray(arrays::Status));
  vtkStringArray* strategy =
    vtkStringArray::SafeDownCast(selected->GetFieldData()->GetAbstractArray(arrays::Strategy));
  JsonObject json;
  json.add("alpha", pipeline.matcher()->GetAlpha());
  json.add("status", status && status->GetNumberOfValues() ? status->GetValue(0) : "Unknown");
  json.add("strategy", strategy && strategy->GetNumberOfValues() ? strategy->GetValue(0) : "");
  json.add("threads", static_cast<long long>(pipeline.matcher()->GetThreads()));
  json.add("time_limit_seconds", pipeline.matcher()->GetTimeLimit());
  json.add("objective", realField(selected, arrays::Objective));
  json.add("base_complex_objective", realField(selected, arrays::BaseComplexObjective));
  json.add("lower_bound", realField(selected, arrays::LowerBound));
  json.add("gap", realField(selected, arrays::Gap));
  json.add("selected_edges", static_cast<long long>(selected->GetNumberOfCells()));
  json.add("conflict_rows_used", field(selected, arrays::ConflictRowsUsed));
  json.add("iterations", field(selected, arrays::Iterations));
  json.add("no_good_rounds", field(selected, arrays::NoGoodRounds));
  json.add("layout_patches", field(selected, arrays::NumberOfLayoutPatches));
  json.add("solve_seconds", realField(selected, arrays::SolveSeconds));
  return json;
}

//------------------------------------------------------------------------------
JsonObject stageTimes(const StagePipeline& pipeline)
{
  JsonObject times;
  for (const StageTime& t : pipeline.times())
    times.add(t.stage, t.seconds);
  return times;
}

//------------------------------------------------------------------------------
void printFigures(const StagePipeline& pipeline,
  bool asJson,
  const JsonObject& json,
  const std::vector<JsonObject>& table,
  double epsilon)
{
  if (asJson)
  {
    json.write(std::cout);
    std::cout << "\n";
    return;
  }
  std::cout << pipeline.inputName() << " (epsilon " << epsilon << ")\n";
  for (const JsonObject& part : table)
    part.writeTable(std::cout);
  for (const StageTime& t : pipeline.times())
    std::cout << "  " << std::left << std::setw(28) << (t.stage + " (s)") << std::fixed
              << std::setprecision(4) << t.seconds << "\n";
}

} // namespace qlcli
