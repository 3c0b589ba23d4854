#ifndef QL_MIN_COST_MATCHING_H
#define QL_MIN_COST_MATCHING_H

#include "Matching/ConstrainedMatching.h"
#include "Matching/MatchingProblem.h"

#include <vector>

namespace ql
{

/// The conflict-free relaxation of P1 (DESIGN §5): a minimum-cost matching that covers every
/// ordinary node exactly once and every virtual node at most once, over the allowed edges only.
/// Solved by LEMON's MaxWeightedPerfectMatching on negated costs after a virtual-node gadget
/// (see VirtualNodeGadget): with Clique, the free virtual nodes pair up through zero-cost slack
/// edges (plus one slack node when the node count is odd, which keeps the parity right); with
/// Copy, the graph is doubled and each virtual node is joined to its twin. LEMON is only
/// included in the .cxx. Cost of a call: one O(n·m·log n) matching on the gadget graph.
class MinCostMatching
{
public:
  /// Keeps a reference to `problem`'s nodes and edges; `Automatic` picks Clique when its slack
  /// edges are no more than the problem's edges, else Copy.
  MinCostMatching(const MatchingProblem& problem, VirtualNodeGadget gadget);

  /// `cost` and `allowed` have one entry per edge (allowed[e] == 0: edge e may not be used).
  /// Returns false when no matching covers every ordinary node. Else `selected` holds the chosen
  /// edge ids, sorted, and `value` = Σ cost over them.
  /// `reducedCosts` (optional): per allowed edge, a lower bound on how much any matching of the
  /// allowed edges that uses it costs more than `value` (the slack of LEMON's dual solution, the
  /// LP dual of the perfect-matching polytope with its blossom rows); 0 for edges not allowed.
  /// Reduced-cost fixing: an edge whose value + reduced cost cannot beat a known solution is 0
  /// in every better one.
  bool solve(const std::vector<double>& cost,
    const std::vector<char>& allowed,
    std::vector<int>& selected,
    double& value,
    std::vector<double>* reducedCosts = nullptr) const;

  /// The gadget actually used.
  VirtualNodeGadget gadget() const { return gadget_; }

private:
  const MatchingProblem& problem_;
  VirtualNodeGadget gadget_;
  std::vector<int> virtualNodes_;
};

} // namespace ql

#endif
