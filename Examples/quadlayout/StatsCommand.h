#ifndef QL_CLI_STATS_COMMAND_H
#define QL_CLI_STATS_COMMAND_H

#include <string>

namespace qlcli
{

class Arguments;
class StagePipeline;
}

class vtkConstrainedMatching;
class vtkPortGraphBuilder;
class vtkQuadLayoutRemesher;

namespace qlcli
{

/// The optional MESH argument of a subcommand; empty means the bundled default input.
std::string meshArgument(const Arguments& arguments);

/// `quadlayout stats [MESH] [--json]`: validation and base complex figures. Returns the exit
/// code (0 success, 1 invalid input, 2 usage error is thrown as UsageError).
int runStats(int argc, char** argv, int first);

/// `quadlayout bench [MESH] [--repeat N] [--until base-complex|graph|match|run] [--epsilon E]
/// [matching and grid options] [--json]`: times every stage up to `until` (default graph) N
/// times; minimum, median, maximum per stage.
int runBench(int argc, char** argv, int first);

/// `quadlayout graph [MESH] [--epsilon E] [--json]`: the port graph's figures (paper Table 1:
/// |S|, |E_G|, |C_disj|, |C_diag|) with the time per stage.
int runGraph(int argc, char** argv, int first);

/// `quadlayout match [MESH] [--alpha A] [--epsilon E] [--time-limit S] [--strategy lemon|cbc|
/// cbc-all-pairs] [--threads N] [--json]`: the optimal selection of separatrices (P1).
int runMatch(int argc, char** argv, int first);

/// `quadlayout run [MESH] -o DIR [--alpha A] [--epsilon E] [--grid K | --target-edge-length H |
/// --target-faces N] [--time-limit S]
/// [--strategy ...] [--no-picture]`: the whole chain; writes layout.vtp, remeshed.vtp,
/// remeshed.obj, stats.json and layout.png into DIR.
int runRun(int argc, char** argv, int first);

/// `quadlayout batch LIST|DIR -o DIR [run options] [--force]`: `run` on many meshes (over MPI
/// ranks under mpirun), then summary.csv and summary.json.
int runBatch(int argc, char** argv, int first);

/// Sets α, time limit, threads and strategy of `matcher` from the command line.
int configureMatcher(const Arguments& arguments, vtkConstrainedMatching* matcher);

/// Sets the remesher's sizing from --grid K (the K×K grid), --target-edge-length H or
/// --target-faces N (chord sizing); none of them: chord sizing with h = the input's mean edge
/// length. Two of them are a usage error.
void configureRemesher(const Arguments& arguments, vtkQuadLayoutRemesher* remesher);
/// Sets feature detection from --feature-angle DEG (default 35, 0 = off) and, where
/// `cutAllowed`, cutting the mesh along the feature curves from --cut-features (DESIGN §8).
void configureFeatures(const Arguments& arguments, StagePipeline& pipeline, bool cutAllowed);
/// Sets the port graph's memory budget from --max-memory MB (default: half the physical memory).
void configureMemory(const Arguments& arguments, vtkPortGraphBuilder* graphBuilder);

} // namespace qlcli

#endif
