#ifndef QL_PAIR_REMOVAL_PROBLEM_H
#define QL_PAIR_REMOVAL_PROBLEM_H

#include "Matching/MatchingProblem.h"
#include "Pairs/SingularityPairs.h"

#include <vector>

namespace ql
{

/// P1 with optional removal of singularity pairs (DESIGN §9, the paper's Proposition 1), as a
/// plain MatchingProblem so that every engine and certificate applies unchanged.
///
/// A removed pair's 8 ports leave the perfect-matching rows and every edge at them or separating
/// the pair is fixed to 0. Both are expressed with the existing rows: per candidate pair, 4
/// *removal edges* match its 8 port nodes among themselves, each of weight -W/4 (W = the pair
/// weight, the reward for a removal) and each conflicting with every real edge at those ports,
/// every separating edge and every removal edge of a pair sharing a singularity. Selecting one
/// removal edge therefore forces all 4 (the other ports can be covered by nothing else): the 4
/// act as the pair's selection variable y_P. With y_P fixed to 1 the problem is exactly
/// Proposition 1's; left free, the solver trades objective against removed pairs (the joint
/// choice). B stays a feasible start (it selects no removal edge).
struct PairRemovalProblem
{
  MatchingProblem problem;       ///< edges: the original ones, then the removal edges
  int numberOfOriginalEdges = 0; ///< edges [0, this) are the original problem's
  std::vector<int> pairOfEdge;   ///< per removal edge (id - numberOfOriginalEdges): its pair
  std::vector<SingularityPair> pairs;
};

/// Wraps `original` (the P1 of the graph the pairs were found on) with the removal edges of
/// `pairs` and reward `pairWeight` >= 0 per removed pair. The conflict callbacks answer the
/// original conflicts plus the removal ones.
PairRemovalProblem makePairRemovalProblem(const MatchingProblem& original,
  std::vector<SingularityPair> pairs,
  double pairWeight);

/// The pairs whose removal edges `selectedEdges` (sorted ids of the wrapped problem) contains,
/// sorted.
std::vector<int> removedPairs(const PairRemovalProblem& removal,
  const std::vector<int>& selectedEdges);

/// The original edges among `selectedEdges`.
std::vector<int> originalEdges(const PairRemovalProblem& removal,
  const std::vector<int>& selectedEdges);

/// The removal edges of pair `pair` (ids of the wrapped problem).
std::vector<int> removalEdgesOfPair(const PairRemovalProblem& removal, int pair);

/// P1 with a fixed set of removed pairs, literally Proposition 1 (DESIGN §9): the ports of the
/// removed singularities leave the perfect-matching rows (they become virtual nodes without
/// edges), every edge at them or separating a removed pair is deleted (x_e = 0). What is left is
/// an ordinary P1 on the rest of G, with its full LEMON bound, except that B may no longer be
/// feasible: every node whose B edge was deleted gets a *penalty edge* to a node of its own
/// (virtual, so it may stay unmatched), marked as B, of a weight above any solution without
/// penalty edges. B' = the rest of B plus the penalty edges is the feasible start; a solution
/// with a penalty edge means the removal is infeasible (or no layout exists without it).
struct FixedRemovalProblem
{
  MatchingProblem problem;
  std::vector<int> originalOfEdge; ///< per edge: its id in the original problem, -1 for a penalty
  std::vector<int> edgeOfOriginal; ///< per original edge: its id here, -1 if deleted
  double penaltyWeight = 0.0;
};

/// Builds the problem of `original` (the P1 of the graph the pairs were found on) with the pairs
/// `removed` (disjoint) taken out. The original no-good rows are kept where none of their edges
/// was deleted (a row with a deleted edge holds trivially). The conflict callbacks answer the
/// original conflicts of the kept edges. `crossing` (empty, or one flag per original edge) marks
/// the crossing edges of every candidate (addPairCrossings): they are deleted too, except those
/// of the removed pairs (SingularityPair::crossingEdges).
FixedRemovalProblem makeFixedRemovalProblem(const MatchingProblem& original,
  const std::vector<SingularityPair>& removed,
  const std::vector<char>& crossing = {});

/// The original edge ids of `selected` (ids of `fixed`), sorted; penalty edges are left out.
std::vector<int> originalEdges(const FixedRemovalProblem& fixed, const std::vector<int>& selected);

/// Whether `selected` holds a penalty edge.
bool usesPenaltyEdge(const FixedRemovalProblem& fixed, const std::vector<int>& selected);

} // namespace ql

#endif
