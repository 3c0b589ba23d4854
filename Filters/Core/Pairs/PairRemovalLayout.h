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
  /// pairs come first, so the cut drops the least promising. The whole choice also stops
  /// trying once options.matching.timeLimitSeconds have passed (machine-dependent, like any
  /// time limit; `stoppedEarly` says so).
  int maximumAttempts = 200;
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
  std::vector<SingularityPair> candidates; ///< every candidate pair, closest first
  std::vector<int> removed;                ///< indices into candidates, sorted, disjoint
  /// The program of the result (with its no-good rows) and its solve, in its own edge ids, for
  /// the certificates (checkMatchingResult(program, programMatching)).
  MatchingProblem program;
  MatchingResult programMatching;
  int solves = 0;            ///< P1 solves (greedy: one per candidate tried, plus the first)
  bool stoppedEarly = false; ///< greedy: maximumAttempts or the time limit cut the attempts
  /// The removed pairs as (valence-3, valence-5) vertices, for checkLayout and the remesh.
  std::vector<std::pair<Vertex, Vertex>> removedPairs() const;
};

/// optimiseLayout (DESIGN §5–6) with pairs removed (DESIGN §9), chosen as options.choice says:
/// greedily on the Proposition 1 programs (FixedRemovalProblem) or jointly on the program with
/// selection variables (PairRemovalProblem). The layout of a solution is checked with its removed
/// pairs inside; an invalid patch forbids its culprit edges (joint: with the removal edges of the
/// pairs inside it) and re-solves. With no candidate, the result is optimiseLayout's. Never an
/// invalid layout that B does not have; the objective Σ w_e - W·removed is never above B's.
/// Deterministic unless a time limit strikes (each solve has options.matching's limit).
PairRemovalLayoutResult optimiseLayoutRemovingPairs(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options,
  const PairRemovalOptions& removal);

} // namespace ql

#endif
