#ifndef QL_PAIR_GROUPS_H
#define QL_PAIR_GROUPS_H

#include "Matching/MatchingProblem.h"
#include "Mesh/QuadMesh.h"
#include "Pairs/SingularityPairs.h"
#include "PortGraph/PortGraph.h"

#include <vector>

namespace ql
{

/// Which ports a set of removed pairs leaves without a partner, and which candidate pairs to add
/// or to drop so that they get one (DESIGN §9). A 3–5 pair removed alone often fails on parity:
/// the separatrix of a neighbouring singularity that ended at the pair loses its B edge, and
/// when every other edge of G at that port crosses the pair too, the port is left alone; the
/// removal then only works together with the pair of that neighbour (chains of pairs along a
/// chord). Edge and node ids are those of the original problem (= G's).
class PairNeighbourhood
{
public:
  /// `pairOfEdge` (empty, or per edge of `original`): the candidate whose removal a crossing
  /// edge needs (addPairCrossings), -1 for G's own edges.
  PairNeighbourhood(const QuadMesh& mesh,
    const PortGraph& graph,
    const MatchingProblem& original,
    const std::vector<SingularityPair>& candidates,
    std::vector<int> pairOfEdge = {});

  /// The port nodes, neither removed nor virtual, that have no edge left once `pairs`
  /// (candidate indices, disjoint) are removed as Proposition 1 says (edges at the removed
  /// ports and separating edges deleted; crossing edges of pairs outside `pairs` do not exist).
  /// Such a removal is infeasible without a solve. Sorted.
  /// Cost: O(Σ degree of the touched nodes).
  std::vector<int> orphanedPorts(const std::vector<int>& pairs) const;

  /// The pair of `pairs` whose removal deletes the B edge of `node` (its B partner is a port of
  /// that pair, or the B edge separates it), -1 if none.
  int pairTakingBaseEdge(int node, const std::vector<int>& pairs) const;

  /// The closest candidate that holds the singularity of port `node` and shares no singularity
  /// with `pairs`, -1 if none (the node is at a boundary or regular vertex, or every candidate
  /// there is taken).
  int pairAtPort(int node, const std::vector<int>& pairs) const;

private:
  const QuadMesh& mesh_;
  const PortGraph& graph_;
  const MatchingProblem& original_;
  const std::vector<SingularityPair>& candidates_;
  std::vector<std::vector<int>> edgesAtNode_;
  std::vector<int> baseEdgeAtNode_;
  std::vector<std::vector<int>> pairsAtVertex_; ///< closest first
  std::vector<int> pairOfEdge_;                 ///< empty, or per edge: its crossing pair or -1
};

} // namespace ql

#endif
