#ifndef QL_SINGULARITY_PAIRS_H
#define QL_SINGULARITY_PAIRS_H

#include "Mesh/QuadMesh.h"
#include "PortGraph/PortGraph.h"

#include <vector>

namespace ql
{

/// Options of the search for removable valence 3–5 pairs (DESIGN §9).
struct SingularityPairOptions
{
  /// Largest rectangle side, in grid steps, of a pair: max(base, offset) of the edge of G that
  /// joins them. Pairs further apart are rarely removable without a large rerouting. 8 rather
  /// than 4: grid steps grow with the resolution (QuadriFlow's f8000 meshes are the f2000 ones
  /// subdivided, their pairs twice as far apart): suzanne_subdiv_f8000 7 -> 11 pairs removed,
  /// fandisk_like_f2000 9 -> 13, the QuadriFlow meshes 96 -> 112 of 505 singularities.
  int maximumSize = 8;
};

/// A candidate for removal (DESIGN §9): an interior valence-3 and an interior valence-5
/// singularity joined by an edge of G, i.e. on the diagonal of a singularity-free rectangle
/// (a candidate, whose ratio test found the rectangle empty) or on one grid line (a separatrix
/// of B, a rectangle of height 0).
struct SingularityPair
{
  Vertex valence3 = invalidIndex;
  Vertex valence5 = invalidIndex;
  int edge = -1;  ///< the edge of G that joins them (the shortest one), index into graph.edges
  int base = 0;   ///< its base n
  int offset = 0; ///< its offset m (0 on a grid line)
  int size() const { return base > offset ? base : offset; }
  /// The 8 port nodes of G at the two singularities, sorted.
  std::vector<int> portNodes;
  /// Edges of G that do not end at the pair and meet the joining edge's segment (cross, touch or
  /// overlap it in some face): selecting one would cut the pair apart (Proposition 1's "edges
  /// separating s3 from s5"). Sorted.
  std::vector<int> separatingEdges;
  /// Edges that exist only while this pair is removed (addPairCrossings), sorted; empty on G.
  std::vector<int> crossingEdges;
};

/// Every candidate pair up to options.maximumSize, one per unordered pair of vertices (its
/// shortest joining edge: smallest base + offset, then smallest id), sorted closest first
/// (size, then base + offset, then vertex ids). Pairs may share a singularity; a removal must
/// choose disjoint ones. Deterministic. Cost: O(|E| + Σ pieces of the pairs' faces).
std::vector<SingularityPair> findSingularityPairs(const QuadMesh& mesh,
  const PortGraph& graph,
  const SingularityPairOptions& options = {});

/// Recomputes every pair's separatingEdges against the edges of `graph` (e.g. G with crossing
/// edges added). Cost: O(Σ pieces of the pairs' faces).
void computeSeparatingEdges(const QuadMesh& mesh,
  const PortGraph& graph,
  std::vector<SingularityPair>& pairs);

/// Whether two pieces of one face meet (closed segments, exact, any families).
bool piecesMeet(const SeparatrixPiece& s, const SeparatrixPiece& t);

} // namespace ql

#endif
