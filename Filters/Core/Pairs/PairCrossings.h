#ifndef QL_PAIR_CROSSINGS_H
#define QL_PAIR_CROSSINGS_H

#include "Mesh/QuadMesh.h"
#include "Pairs/SingularityPairs.h"
#include "PortGraph/PortGraph.h"

#include <vector>

namespace ql
{

/// G with the edges that only exist once a pair is removed (DESIGN §9). Removing a pair deletes
/// the B separatrices of its ports; the ports at their far ends then often have no edge left
/// (80-90 % of the greedy's refusals before these edges): every candidate from them was stopped
/// by the pair (the ratio test finds the pair's singularities closest) or ends at it. With the
/// pair gone its region is regular, so a straight segment may run from such a port past the pair
/// to the next singularity: a *crossing edge*. It is an ordinary candidate (exact pieces, weight
/// base + α·offset, the same conflicts and layout check), except that it is only allowed while
/// its pair is removed.
struct PairCrossingGraph
{
  PortGraph graph;               ///< G's nodes and edges, then the crossing edges
  int numberOfOriginalEdges = 0; ///< edges [0, this) are G's, with G's ids
  /// Per edge of `graph`: the candidate pair it crosses (index into the candidates), -1 for G's.
  std::vector<int> pairOfEdge;
};

/// Adds the crossing edges of every candidate (in the candidates' order) and records them in
/// each candidate's `crossingEdges`; then recomputes every candidate's separatingEdges on the
/// augmented graph (a crossing edge of one pair may cut another apart).
///
/// Construction, per pair and per port q whose B separatrix (of length L <= 100) ends at the
/// pair: the ratio test of DESIGN §3 from q on both sides, as if the pair were gone, near the
/// pair: the segments (0,0) -> (n, ±m) of q's chart, L - a <= n <= L + 2a, 1 <= m <= min(n, a)
/// for a = size + 2, are rasterised (rasteriseCandidate) by increasing n; one that ends at a
/// singular vertex other than the pair's, below the smallest ratio m/n seen so far, sets the
/// bound and becomes an edge to that vertex's port on the candidate convention, unless G has
/// that (port pair, n, m) already (the pair did not block it) or it meets a piece of the pair's
/// joining edge (it would cut the pair apart). Segments through a pair vertex neither count nor
/// block: the pair is gone. Deterministic. Cost: O(Σ pairs × ports × a² × (L + 2a)) steps.
PairCrossingGraph addPairCrossings(const QuadMesh& mesh,
  const PortGraph& graph,
  std::vector<SingularityPair>& candidates);

} // namespace ql

#endif
