#ifndef QL_PAIR_REMOVAL_LAYOUT_H
#define QL_PAIR_REMOVAL_LAYOUT_H

#include "Layout/OptimalLayout.h"
#include "Pairs/PairRemovalProblem.h"
#include "Pairs/SingularityPairs.h"

#include <utility>
#include <vector>

namespace ql
{

/// How the pairs to remove are chosen (DESIGN §9 leaves it open).
enum class PairChoice
{
  /// Groups of pairs, closest first: every disjoint candidate at once, less the pairs that leave
  /// a port without partner; then each remaining candidate with the pairs at the ports it leaves
  /// alone (PairNeighbourhood). A group is kept when P1 with it (and the groups kept before)
  /// removed stays feasible, its layout is valid and its objective grows by at most the pair
  /// weight per pair. One solve of P1 per group tried, each with the full LEMON bound; groups
  /// with a port left without any edge are refused without a solve.
  Greedy,
  /// One solve of P1 with selection variables for every candidate (PairRemovalProblem): the
  /// engines choose the pairs. Optimal in principle, but the matching bound ignores the
  /// all-or-nothing rows, so beyond a few pairs the search rarely finishes in time.
  Joint,
};

/// Options of the optimisation with singularity-pair removal (DESIGN §9).
struct PairRemovalOptions
{
  SingularityPairOptions pairs; ///< which pairs are candidates (size limit)
  PairChoice choice = PairChoice::Greedy;
  /// Greedy: work budget (branch-and-bound nodes, MatchingOptions::maxNodes) of each removal
  /// attempt; an attempt that runs out keeps its best solution found, a removal only if that
  /// solution is valid.
  long long attemptMaximumNodes = 200;
  /// Greedy: at most this many group attempts (the all-at-once ones included); the closest
  /// pairs come first, so the cut drops the least promising. Together with the per-attempt
  /// node budget this is the greedy's whole work budget, counted, so the same input gives the
  /// same pairs on every machine and at any load (a wall-clock limit did not: fandisk_like_f2000
  /// gave 12 and 9 pairs in two runs).
  int maximumAttempts = 200;
  /// Greedy: at most this many branch-and-bound nodes (LEMON matchings) over all attempts; the
  /// attempts' cost varies 10× between meshes (a node of suzanne_subdiv_f8000 is ~3 ms), so
  /// this bounds the greedy's time where maximumAttempts alone does not.
  long long maximumTotalNodes = 8000;
  /// Greedy: the same budget scaled to the instance, in branch-and-bound nodes × P1's nodes ×
  /// P1's edges: a node is one weighted matching (LEMON, O(V·E log V)), ~20 ms on
  /// quadriflow_gargoyle (712 nodes, 3 395 edges) against ~3 ms on suzanne_subdiv_f8000 (384,
  /// 1 716). The node budget is min(maximumTotalNodes, max(attemptMaximumNodes,
  /// maximumTotalWork / (V·E))): still counted work, so still the same pairs on every machine.
  /// 5e9 leaves every QuadriFlow mesh its 8 000 nodes or more than it used (suzanne_subdiv_f8000
  /// 7 587, it used up to 6 400) and gives gargoyle 2 068.
  long long maximumTotalWork = 5000000000LL;
  /// Greedy: a last-resort wall-clock cap on the whole choice (attempt solves included), far
  /// above what the work budget takes; when it strikes the result depends on the machine, and
  /// `safetyCapStruck` says so.
  double safetyCapSeconds = 1800.0;
  /// Candidates never removed, as (valence-3, valence-5) vertices: e.g. pairs whose remeshed
  /// region had inverted elements (refusedPairsOfInvertedElements).
  std::vector<std::pair<Vertex, Vertex>> refused;
  /// Greedy: add the crossing edges of the candidates to G (addPairCrossings): after a pair's
  /// removal, straight segments past its region join the ports whose separatrices ended at it.
  bool crossingEdges = true;
  /// Reward per removed pair, in objective units (w = base + α·offset): the solver removes a
  /// pair when that lowers Σ w_e - W·(removed pairs). 0 removes only pairs whose removal does
  /// not make the layout dearer.
  double pairWeight = 100.0;
};

/// The optimised layout with the removed pairs.
struct PairRemovalLayoutResult
{
  /// As optimiseLayout's: matching.selectedEdges are edges of G, matching.objective their
  /// Σ w_e, matching.baseComplexObjective B's (lower bound and gap are the program's, which
  /// counts -W per removed pair in the joint choice); lines/layout/check those of the selected
  /// edges, the check done with the removed pairs inside (checkLayout's second form).
  OptimalLayoutResult optimal;
  /// The graph whose edge ids optimal.matching.selectedEdges uses: G, then (greedy with
  /// crossingEdges) the crossing edges of the candidates.
  PortGraph graph;
  int crossingEdges = 0;                   ///< crossing edges added to G (greedy)
  int crossingEdgesSelected = 0;           ///< of them, in the result's layout
  std::vector<SingularityPair> candidates; ///< every candidate pair, closest first
  std::vector<int> removed;                ///< indices into candidates, sorted, disjoint
  /// The program of the result (with its no-good rows) and its solve, in its own edge ids, for
  /// the certificates (checkMatchingResult(program, programMatching)).
  MatchingProblem program;
  MatchingResult programMatching;
  int solves = 0;               ///< P1 solves (greedy: one per candidate tried, plus the first)
  bool stoppedEarly = false;    ///< greedy: maximumAttempts or the safety cap cut the attempts
  bool safetyCapStruck = false; ///< greedy: the wall-clock cap (or a solve's time limit) struck
  int attempts = 0;             ///< greedy: group attempts made
  long long attemptNodes = 0;   ///< greedy: branch-and-bound nodes of the attempts, summed
  long long nodeBudget = 0;     ///< greedy: the node budget of this instance (maximumTotalWork)
  /// Greedy: why attempts were refused: a port left without partner (before or by the solve),
  /// an invalid layout, or an objective dearer than the pair weight allows.
  int refusedUnmatched = 0, refusedInvalid = 0, refusedTooDear = 0;
  /// The removed pairs as (valence-3, valence-5) vertices, for checkLayout and the remesh.
  std::vector<std::pair<Vertex, Vertex>> removedPairs() const;
};

/// optimiseLayout (DESIGN §5–6) with pairs removed (DESIGN §9), chosen as options.choice says:
/// greedily on the Proposition 1 programs (FixedRemovalProblem) or jointly on the program with
/// selection variables (PairRemovalProblem). The layout of a solution is checked with its removed
/// pairs inside; an invalid patch forbids its culprit edges (joint: with the removal edges of the
/// pairs inside it) and re-solves. With no candidate, the result is optimiseLayout's. Never an
/// invalid layout that B does not have; the objective Σ w_e - W·removed is never above B's.
/// Deterministic unless a time limit strikes: the greedy's attempts are bounded by counted work
/// (maximumAttempts, maximumTotalNodes), the wall clock only by removal.safetyCapSeconds and
/// options.matching's limit per solve (`safetyCapStruck` reports either).
PairRemovalLayoutResult optimiseLayoutRemovingPairs(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options,
  const PairRemovalOptions& removal);

} // namespace ql

#endif
