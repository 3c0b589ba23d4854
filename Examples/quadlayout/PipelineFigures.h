#ifndef QL_CLI_PIPELINE_FIGURES_H
#define QL_CLI_PIPELINE_FIGURES_H

#include "JsonWriter.h"

#include <vector>

class vtkPolyData;

namespace qlcli
{

class StagePipeline;

/// The single value of a numeric field-data array, or 0 when absent.
long long field(vtkPolyData* data, const char* name);
double realField(vtkPolyData* data, const char* name);

/// The figures of `stats` (validation and base complex), in the order they are printed; the
/// keys scripts depend on are vertices, faces, boundary_loops, euler_characteristic,
/// singularities, separatrices, base_complex_patches.
JsonObject baseComplexFigures(StagePipeline& pipeline);

/// The figures `graph` adds: graph_edges, conflicts_disjunctive, conflicts_diagonal,
/// graph_seconds and more (the paper's Table 1 columns).
JsonObject portGraphFigures(StagePipeline& pipeline);

/// The figures `match` adds: status, objective, base_complex_objective, lower_bound,
/// solve_seconds and more.
JsonObject matchingFigures(StagePipeline& pipeline);

/// Wall time per stage, in the order the stages ran.
JsonObject stageTimes(const StagePipeline& pipeline);

/// Prints `json` as one JSON object (with --json) or `table` as aligned lines preceded by the
/// input's name and followed by the time per stage: the output of graph and match.
void printFigures(const StagePipeline& pipeline,
  bool asJson,
  const JsonObject& json,
  const std::vector<JsonObject>& table,
  double epsilon);

} // namespace qlcli

#endif
