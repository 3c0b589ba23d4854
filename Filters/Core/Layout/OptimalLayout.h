#ifndef QL_OPTIMAL_LAYOUT_H
#define QL_OPTIMAL_LAYOUT_H

#include "Layout/LayoutCheck.h"
#include "Matching/ConstrainedMatching.h"
#include "PortGraph/PortGraph.h"

#include <functional>
#include <string>
#include <vector>

namespace ql
{

/// Options of the whole optimisation: P1 and its layout safety net (DESIGN §5–6).
struct OptimalLayoutOptions
{
  double alpha = 10.0;      ///< offset weight α in w(e) = |base| + α·|offset|
  MatchingOptions matching; ///< engine, time limit, gap, threads
  /// At most this many re-solves with no-good rows; past it, the layout of B is returned.
  int maximumNoGoodRounds = 20;
  /// Progress of the layout's build and check after each solve (the solve reports through
  /// matching.progress). Only reports: the best layout must be built even after an abort.
  std::function<void(double)> layoutProgress;
  /// Whether the result carries the per-face layout of its selection. Off, the layout is
  /// built and checked on B's patch grids wherever B allows it (PatchGridLayout.h, DESIGN
  /// §10), whose cost does not grow with subdivision, and `layout` stays empty then
  /// (`layoutPatches` counts its patches): for a caller that builds it later, where needed.
  bool perFaceLayout = true;
};

/// The optimised layout and how it was found.
struct OptimalLayoutResult
{
  MatchingResult matching;          ///< the last solve (edges index PortGraph::edges)
  std::vector<SelectedLine> lines;  ///< the selected edges' lines, in matching.selectedEdges order
  Layout layout;                    ///< their arrangement (empty, see perFaceLayout)
  int layoutPatches = 0;            ///< patches of that arrangement
  bool checkedOnPatchGrids = false; ///< the last check ran on B's patch grids
  LayoutCheck check;                ///< its check (valid unless `fellBackToBaseComplex` says why)
  int baseComplexPatches = 0;       ///< patches of the layout of B
  int noGoodRounds = 0;             ///< re-solves forced by invalid patches (DESIGN §6)
  int noGoodRows = 0;               ///< rows added in all
  bool nothingToOptimise = false;   ///< no port: the mesh is passed through (torus, cylinder)
  bool fellBackToBaseComplex = false; ///< the safety net gave up: the result is B
  std::string message;                ///< what happened beyond the matching's own message
};

/// The lines of the given graph edges, for buildLayout.
std::vector<SelectedLine> linesOfEdges(const PortGraph& graph, const std::vector<int>& edges);

/// Solves P1 on `graph` with α, builds the layout of the solution and checks it; while a patch
/// is invalid, forbids the culprit edges of each invalid patch that a candidate helps bound
/// (the pair at a flat wedge, else the patch's bounding edges: Σ x <= k - 1) and re-solves
/// (DESIGN §6). Never returns an invalid layout that B does not already have, never worse than
/// B. A mesh without ports has nothing to optimise. Deterministic.
OptimalLayoutResult optimiseLayout(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options);

} // namespace ql

#endif
