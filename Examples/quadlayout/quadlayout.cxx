// quadlayout: optimal coarse quad layouts of quad meshes (Razafindrazaka & Polthier), from the
// command line. Each subcommand runs the VTK pipeline of QuadLayout's stage filters.
#include "CommandLine.h"
#include "StagePipeline.h"
#include "StatsCommand.h"

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkStringOutputWindow.h>

#include <cstring>
#include <iostream>

namespace
{
const char* const usage = R"(usage: quadlayout <command> [MESH] [options]

MESH is a quad mesh file (.obj .off .ply .vtk .vtp); without it, the bundled default input
is used: a bent shell plate with six staggered rectangular holes (generated in code).

commands:
  run [MESH] -o DIR [--alpha A] [--epsilon E] [--grid K | --target-edge-length H |
      --target-faces N] [--time-limit S] [--strategy lemon|cbc|cbc-all-pairs] [--threads N]
      [--no-picture] [--export exo,inp,bdf,msh] [--shell-thickness T]
      The whole chain: validation, base complex, port graph, optimal matching, layout and the
      remesh. By default the remesh is a finite-element mesh: chords (classes of opposite
      arcs) get n = max(1, round(L/h)) segments, h about the input's mean edge length (or H,
      or the h that gives about N faces), arcs are sampled by arc length and the whole mesh is
      smoothed on the input surface; --grid K is the paper's K×K grid per patch instead.
      Writes into DIR: layout.vtp (the layout arcs), remeshed.vtp and remeshed.obj (the
      remeshed quad mesh with PatchId and Verdict quality cell arrays), stats.json (every
      stage's figures and times: the keys of match plus layout_patches, sizing, grid,
      target_faces, element_quality {output, input}, total_seconds) and layout.png (B, the
      optimised layout and the scaled Jacobian with a colour bar; needs an X display: run it
      under xvfb-run). Prints the element-quality table input -> output. A progress line per
      stage goes to stderr.
      --export writes remeshed.<format> for finite-element solvers: exo (Exodus II), inp
      (Abaqus), bdf (Nastran), msh (Gmsh 4.1): 4-node shells, element sets PATCH_<id> and
      ALL_ELEMENTS, node sets BOUNDARY_<l>; --shell-thickness T (input's length unit) adds the
      shell section with a placeholder material. An unknown format is an error (exit 1).
      --remove-singularity-pairs [--max-pair-size S] [--pair-weight W] removes close valence
      3-5 pairs (joined by a graph edge of at most S grid steps, default 8), closest first,
      while the layout stays valid and the objective grows by at most W (default 100) per
      pair; the pairs end up inside patches, remeshed through a map onto the unit square.
      stats.json adds removable_pairs, removed_singularity_pairs, output_singularities.
  stats [MESH] [--json]
      Validate the mesh and extract its base complex. Prints vertices, faces, boundary loops,
      Euler characteristic, validity problems, singular vertices by valence, separatrices and
      patches of the base complex B. --json prints one JSON object with (at least) the integer
      keys vertices, faces, boundary_loops, euler_characteristic, singularities, separatrices,
      base_complex_patches, and the wall time per stage under "seconds".
  graph [MESH] [--epsilon E] [--json]
      Build the port graph G of candidate separatrices and count its conflicts: the paper's
      Table 1 columns (singularities, graph_edges, conflicts_disjunctive, conflicts_diagonal)
      plus conflicts_flat and the time per stage. E is the reduction tolerance on the ratio
      offset/base (default 0 = no reduction; it changes the optimum, so it is reported).
      --json adds graph_edges, conflicts_disjunctive, conflicts_diagonal, graph_seconds to the
      keys of stats.
  match [MESH] [--alpha A] [--epsilon E] [--time-limit S] [--strategy lemon|cbc|cbc-all-pairs]
        [--threads N] [--json]
      Solve the constrained matching P1: the optimal set of separatrices for offset weight A
      (default 10), within S seconds (default 60; past it the best layout found is kept, with
      status TimeLimit and its gap). lemon (default) is LEMON's matching inside a
      branch-and-bound, joined by CBC on clique rows when the tree needs more than 1000
      matchings (--threads 2: CBC on two threads; same objective, the selection may be
      another optimum); cbc is COIN-OR CBC with lazily generated clique
      rows; cbc-all-pairs puts every conflict pair in the model up front (for comparison).
      --json adds status, objective, base_complex_objective, lower_bound, gap, threads,
      time_limit_seconds, solve_seconds, layout_patches to the keys of graph.
  bench [MESH] [--repeat N] [--until base-complex|graph|match|run] [--epsilon E] [--alpha A]
        [--grid K | --target-edge-length H | --target-faces N] [--time-limit S]
        [--strategy ...] [--feature-angle DEG] [--cut-features] [--smoothing-sweeps N] [--json]
      Run the stages up to --until (default graph; run = through layout and remesh as run
      does it, with --cut-features its re-cut rounds, fallback and guards too, no files;
      total then counts every round) N times (default 10) and report the minimum, median and maximum wall time per
      stage (JSON with --json), the peak memory (getrusage), peak bytes per input quad and
      the CPU seconds; with --until run also remesh + smoothing seconds per 100 000 output
      quads.
  batch LIST|DIR -o DIR [run options] [--force]
      run on every mesh of a folder (.obj .off .ply .vtk .vtp) or of a list file (one path a
      line, relative to the list), each into DIR/<mesh name>/, then DIR/summary.csv and
      DIR/summary.json: one row per mesh with status, layout_patches, objective, gap, patch
      aspect ratio, seconds, or the error (a mesh that fails leaves error.txt and never stops
      the batch; exit code 1 if any failed). Meshes whose stats.json exists are skipped unless
      --force. Under `mpirun -np N` (when built with MPI) the meshes are dealt over the ranks
      and rank 0 writes the summary.
  help, --help, -h
      This text.

graph, match, run and bench also take --max-memory MB: the memory budget of the port graph and
its conflict pairs (default half the physical memory); past it the command stops with exit
code 1 and says how much was needed, instead of being killed by the system.

stats, graph, match, run, bench and batch also take --feature-angle DEG (default 35, 0 = off):
interior edges whose faces' normals differ by more than DEG are sharp feature edges, and so are
the edges the input gives, at any DEG (an OBJ file's l lines, line cells with a nonzero
FeatureEdge cell array in a VTK file). They are chained
into feature curves with corners (DESIGN §8); --json reports feature_angle, feature_edges,
feature_curves, feature_corners and features_cut. graph, match and bench take --cut-features:
the mesh is cut open along the feature curves first (curves ending inside the surface continued
straight on), so that no layout arc crosses one and every curve is made of layout arcs. run
does so whenever features are on (but with --grid): the remesh glues the two sides back, both
sampling each curve at the same points (the input's curve vertices where the counts allow), so
the creases are rows of output edges; where the glue cannot count the cut, run cuts again
without the curve pieces it names (up to 4 rounds) and else falls back to the uncut layout with a
warning, whose smoothing keeps the curves as far as it can. Then stats.json's
base-complex figures are those of the cut mesh. run and bench take --smoothing-sweeps N
(default 30; 0: the unsmoothed placement).

exit codes: 0 success, 1 the input cannot be read or is not a valid quad mesh (the message
names the problem and where: file and line, face, edge or point id), 2 usage error.
)";
} // namespace

int main(int argc, char** argv)
{
  // Errors reach the user through the CLI's own messages (the stages' error observers), not
  // through VTK's output window.
  vtkNew<vtkStringOutputWindow> quietOutputWindow;
  vtkOutputWindow::SetInstance(quietOutputWindow);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // the executive's failure echo
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") ||
    !std::strcmp(argv[1], "-h"))
  {
    std::cout << usage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try
  {
    if (command == "stats")
      return qlcli::runStats(argc, argv, 2);
    if (command == "graph")
      return qlcli::runGraph(argc, argv, 2);
    if (command == "run")
      return qlcli::runRun(argc, argv, 2);
    if (command == "match")
      return qlcli::runMatch(argc, argv, 2);
    if (command == "batch")
      return qlcli::runBatch(argc, argv, 2);
    if (command == "bench")
      return qlcli::runBench(argc, argv, 2);
    throw qlcli::UsageError("unknown command '" + command + "'");
  }
  catch (const qlcli::UsageError& e)
  {
    std::cerr << "quadlayout: " << e.what() << "\n(run quadlayout --help for usage)\n";
    return 2;
  }
  catch (const qlcli::InputError& e)
  {
    std::cerr << "quadlayout: " << e.what() << "\n";
    return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "quadlayout: internal error: " << e.what() << "\n";
    return 3;
  }
}
