#include "Layout/OptimalLayout.h"

#include "Layout/PatchCount.h"
#include "Layout/PatchGridLayout.h"
#include "PortGraph/PortGraphProblem.h"

#include <algorithm>
#include <memory>
#include <set>

namespace ql
{

namespace
{
/// The edges of B: the first numberOfBaseEdges edges of G.
std::vector<int> baseEdges(const PortGraph& graph)
{
  std::vector<int> edges(graph.numberOfBaseEdges);
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
    edges[e] = e;
  return edges;
}

/// Culprit edge sets of the invalid patches that candidates take part in; B-only culprits are
/// left alone (B has them too, and B must stay feasible).
std::vector<std::vector<int>> noGoodRows(const PortGraph& graph,
  const LayoutCheck& check,
  const std::vector<int>& selectedEdges)
{
  std::set<std::vector<int>> rows;
  for (const LayoutProblem& problem : check.problems)
  {
    if (problem.kind == LayoutProblemKind::EulerCharacteristic)
      continue; // global: the patch problems carry the culprits
    std::vector<int> edges;
    for (const int line : problem.lines)
      edges.push_back(selectedEdges[line]);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const bool hasCandidate =
      std::any_of(edges.begin(), edges.end(), [&](int e) { return !graph.edges[e].inBaseComplex; });
    if (hasCandidate)
      rows.insert(edges);
  }
  return { rows.begin(), rows.end() };
}

/// Whether every problem of `check` involves B lines only (so B has the same defect).
bool onlyBaseComplexProblems(const PortGraph& graph,
  const LayoutCheck& check,
  const std::vector<int>& selectedEdges)
{
  return noGoodRows(graph, check, selectedEdges).empty();
}

/// Builds and checks the layout of a selection into an OptimalLayoutResult (lines, layout,
/// check, layoutPatches, checkedOnPatchGrids). On B's patch grids when the caller does not need
/// the per-face layout: its patches, wedges and angles are the per-face ones (the grids are an
/// exact, isometric reparametrisation of B's patches, whose count does not grow with
/// subdivision); per face where the grids do not apply.
class SelectionLayout
{
public:
  SelectionLayout(const QuadMesh& mesh, const PortGraph& graph, const OptimalLayoutOptions& options)
    : mesh_(mesh)
    , graph_(graph)
    , options_(options)
  {
    // The build reports as [0.1, 0.8] of the layout's progress, the check takes the rest.
    if (options.layoutProgress)
      buildProgress_ = [&options](double done)
      {
        options.layoutProgress(0.1 + 0.7 * done);
        return true;
      };
  }

  void build(const std::vector<int>& edges, OptimalLayoutResult& result)
  {
    if (options_.layoutProgress)
      options_.layoutProgress(0.0);
    result.layout = Layout(); // per face: never two at once
    result.lines = linesOfEdges(graph_, edges);
    result.checkedOnPatchGrids =
      !options_.perFaceLayout && graph_.numberOfPorts() > 0 && checkOnPatchGrids(edges, result);
    if (!result.checkedOnPatchGrids)
    {
      result.layout = buildLayout(mesh_, result.lines, buildProgress_);
      result.check = checkLayout(mesh_, result.layout);
      result.layoutPatches = static_cast<int>(result.layout.patches.size());
    }
    if (options_.layoutProgress)
      options_.layoutProgress(1.0);
  }

private:
  /// False, with `result` untouched, where B is no layout of grids or a line does not fit them.
  bool checkOnPatchGrids(const std::vector<int>& edges, OptimalLayoutResult& result)
  {
    if (!grids_)
      grids_ = std::make_unique<PatchGrids>(makePatchGrids(mesh_, graph_));
    if (!grids_->available || !patchGridLines(*grids_, graph_, edges, gridLines_))
      return false;
    const Layout coarse = buildLayout(grids_->mesh, gridLines_, grids_->faceSize, buildProgress_);
    result.check = checkLayout(grids_->mesh, coarse);
    result.layoutPatches = static_cast<int>(coarse.patches.size());
    return true;
  }

  const QuadMesh& mesh_;
  const PortGraph& graph_;
  const OptimalLayoutOptions& options_;
  ProgressCallback buildProgress_;
  std::unique_ptr<PatchGrids> grids_; ///< built on first use
  std::vector<SelectedLine> gridLines_;
};

/// One no-good round: the culprit rows of the invalid patches join `problem`, whose conflict
/// index (freed while the layout was built) is made again.
void addNoGoodRows(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options,
  OptimalLayoutResult& result,
  MatchingProblem& problem)
{
  const MatchingProblem rebuilt =
    makeMatchingProblem(mesh, graph, options.alpha, PieceStorage::ReferenceGraph);
  problem.conflictsAmong = rebuilt.conflictsAmong;
  problem.allConflicts = rebuilt.allConflicts;
  const auto rows = noGoodRows(graph, result.check, result.matching.selectedEdges);
  problem.noGoods.insert(problem.noGoods.end(), rows.begin(), rows.end());
  result.noGoodRows += static_cast<int>(rows.size());
  ++result.noGoodRounds;
}
} // namespace

//------------------------------------------------------------------------------
std::vector<SelectedLine> linesOfEdges(const PortGraph& graph, const std::vector<int>& edges)
{
  std::vector<SelectedLine> lines;
  lines.reserve(edges.size());
  for (const int e : edges)
    lines.push_back(selectedLineOfPieces(graph.edges[e].pieces));
  return lines;
}

//------------------------------------------------------------------------------
OptimalLayoutResult optimiseLayout(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options)
{
  OptimalLayoutResult result;
  const std::vector<int> base = baseEdges(graph);
  SelectionLayout layouts(mesh, graph, options);
  // B's layout itself is only returned when nothing is optimised or the safety net falls
  // back; otherwise its patch count is all that is needed, and that is cheap for B's lines.
  result.baseComplexPatches =
    graph.numberOfPorts() == 0 ? -1 : countPatchesOfSideLines(mesh, linesOfEdges(graph, base));
  if (result.baseComplexPatches < 0)
  {
    layouts.build(base, result);
    result.baseComplexPatches = result.layoutPatches;
  }
  if (graph.numberOfPorts() == 0)
  {
    result.nothingToOptimise = true;
    result.matching.status = SolveStatus::Optimal;
    result.message = "no singular vertex with a port: there is no layout to optimise, the mesh "
                     "is passed through unchanged";
    return result;
  }

  // B's patch count and the conflict index take ~0.4 s each at 1 M quads before the solve's
  // first report: one report between them (no figures yet; an abort stops the solve at once).
  if (options.matching.progress)
    options.matching.progress(MatchingProgress());
  // The problem lives only in this call, within the graph's lifetime: its conflict index reads
  // the graph's pieces instead of copying them (~70 MB at 1 M quads, issue 12).
  MatchingProblem problem =
    makeMatchingProblem(mesh, graph, options.alpha, PieceStorage::ReferenceGraph);
  for (int round = 0;; ++round)
  {
    result.matching = solveConstrainedMatching(problem, options.matching);
    if (result.matching.status == SolveStatus::Failed ||
      result.matching.status == SolveStatus::Infeasible)
    {
      result.message = "the matching failed (" + result.matching.message + "); returning B";
      result.fellBackToBaseComplex = true;
      layouts.build(base, result);
      return result;
    }
    // The conflict index (every piece's exemptions, passages, partners) is not needed while the
    // per-face layout is built and checked, the stage's memory peak: free it first, rebuild it
    // only for a no-good round (rare; the same index, so the same solves).
    problem.conflictsAmong = nullptr;
    problem.allConflicts = nullptr;
    layouts.build(result.matching.selectedEdges, result);
    if (result.check.isValid() ||
      onlyBaseComplexProblems(graph, result.check, result.matching.selectedEdges))
      return result;
    if (round == options.maximumNoGoodRounds)
      break;
    addNoGoodRows(mesh, graph, options, result, problem);
  }
  result.message = "the layout still had invalid patches after " +
    std::to_string(result.noGoodRounds) + " no-good rounds; returning B";
  result.fellBackToBaseComplex = true;
  result.matching.selectedEdges = base;
  result.matching.objective = result.matching.baseComplexObjective;
  layouts.build(base, result);
  return result;
}

} // namespace ql
