#include "Pairs/PairCrossings.h"

#include "PortGraph/RasteriseSeparatrix.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <tuple>

namespace ql
{

namespace
{
/// Longest B separatrix (grid steps) from a far port to its pair that gets crossing edges.
constexpr std::int64_t maximumCrossingReach = 100;

/// A port of a pair whose B separatrix runs `length` steps to another singularity's port
/// `farNode`: once the pair is removed, `farNode` has lost its B partner.
struct FacingPort
{
  int farNode = -1;
  std::int64_t length = 0;
};

/// The facing ports of `pair` (see addPairCrossings).
std::vector<FacingPort> facingPorts(const QuadMesh& mesh,
  const PortGraph& graph,
  const SingularityPair& pair,
  const std::vector<int>& baseEdgeOfNode)
{
  const auto atPair = [&](int node)
  { return std::binary_search(pair.portNodes.begin(), pair.portNodes.end(), node); };
  std::vector<FacingPort> facing;
  const auto addAround = [&](Vertex v)
  {
    for (const Halfedge h : mesh.outgoing(v))
    {
      const int node = graph.nodeOfHalfedge[h];
      const int b = node < 0 ? -1 : baseEdgeOfNode[node];
      if (b < 0)
        continue;
      const PortGraphEdge& edge = graph.edges[b];
      const int far = edge.nodeA == node ? edge.nodeB : edge.nodeA;
      if (graph.isVirtualNode(far) || atPair(far))
        continue; // a boundary end or the joining separatrix: nothing to continue to
      facing.push_back({ far, edge.base });
    }
  };
  addAround(pair.valence3);
  addAround(pair.valence5);
  return facing;
}

/// Whether any piece of `pieces` meets a piece of `join` in the same face.
bool meetsJoin(const std::vector<SeparatrixPiece>& pieces, const PortGraphEdge& join)
{
  for (const SeparatrixPiece& piece : pieces)
    for (const SeparatrixPiece& other : join.pieces)
      if (piece.face == other.face && piecesMeet(piece, other))
        return true;
  return false;
}
/// The vertex at the end of a walk that reached a face corner, invalidIndex if it did not.
Vertex endVertex(const QuadMesh& mesh, const RasterResult& raster)
{
  if (raster.pieces.empty())
    return invalidIndex;
  const SeparatrixPiece& last = raster.pieces.back();
  const int corner = cornerAt(last.to, last.denominator);
  return corner < 0 ? invalidIndex : mesh.tail(QuadMesh::halfedge(last.face, corner));
}

/// The port of v by which a candidate on `side` arrives when its last face is `lastFace` (the
/// convention of PortGraph.cxx: that face lies between the port and the next one on the
/// candidate's side), invalidIndex if none.
Halfedge arrivalPort(const QuadMesh& mesh, Vertex v, int side, Face lastFace)
{
  Halfedge port = invalidIndex;
  for (const Halfedge h : mesh.outgoing(v))
  {
    const Halfedge q = side > 0 ? mesh.nextOutgoingCcw(h) : mesh.nextOutgoingCw(h);
    if (q != invalidIndex && mesh.isPort(h) &&
      lastFace == (side > 0 ? QuadMesh::faceOf(mesh.opposite(q)) : QuadMesh::faceOf(q)))
      port = h;
  }
  return port;
}

/// The candidate edge (DESIGN §3) from portA to portB with its realisation.
PortGraphEdge candidateEdge(const QuadMesh& mesh,
  const PortGraph& graph,
  Halfedge portA,
  Halfedge portB,
  int side,
  int base,
  int offset,
  std::vector<SeparatrixPiece> pieces)
{
  PortGraphEdge e;
  e.nodeA = graph.nodeOfHalfedge[portA];
  e.nodeB = graph.nodeOfHalfedge[portB];
  e.portA = portA;
  e.portB = portB;
  e.vertexA = mesh.tail(portA);
  e.vertexB = mesh.tail(portB);
  e.side = side;
  e.base = base;
  e.offset = offset;
  e.isDiagonal = base == offset;
  e.foundFromA = true;
  e.pieces = std::move(pieces);
  return e;
}
} // namespace

//------------------------------------------------------------------------------
PairCrossingGraph addPairCrossings(const QuadMesh& mesh,
  const PortGraph& graph,
  std::vector<SingularityPair>& candidates)
{
  PairCrossingGraph result;
  result.graph = graph;
  result.numberOfOriginalEdges = static_cast<int>(graph.edges.size());
  result.pairOfEdge.assign(graph.edges.size(), -1);
  std::vector<int> baseEdgeOfNode(graph.numberOfNodes(), -1);
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
    baseEdgeOfNode[graph.edges[e].nodeA] = baseEdgeOfNode[graph.edges[e].nodeB] = e;
  // G's own edges are not added twice (unordered port pair, n, m).
  std::set<std::tuple<int, int, int, int>> existing;
  for (const PortGraphEdge& e : graph.edges)
    existing.emplace(std::min(e.nodeA, e.nodeB), std::max(e.nodeA, e.nodeB), e.base, e.offset);
  RasterScratch scratch;
  for (int p = 0; p < static_cast<int>(candidates.size()); ++p)
  {
    SingularityPair& pair = candidates[p];
    const PortGraphEdge& join = graph.edges[pair.edge];
    const auto atPair = [&](Vertex v) { return v == pair.valence3 || v == pair.valence5; };
    std::set<std::tuple<int, int, int, int>> added;
    for (const FacingPort& facing : facingPorts(mesh, graph, pair, baseEdgeOfNode))
    {
      const int from = facing.farNode;
      const Halfedge port = graph.portOfNode[from];
      // The ratio test of DESIGN §3 from this port as if the pair were gone, near the pair:
      // segments to (n, side·m) in its chart with n from `length` - across to `length` +
      // 2·across (the pair lies `length` steps ahead; a segment past it is at most a pair's size
      // longer) and 1 <= m <= across (it passes beside the pair), by increasing n; one that ends
      // at a singular vertex other than the pair's below the smallest ratio m/n seen so far sets
      // the bound. Ports further than maximumCrossingReach from the pair get none: their
      // segment would run within a few steps of a long separatrix for hundreds of steps
      // (torus_f30000's are 11 389 long, which cost 25 s for nothing).
      const int across = pair.size() + 2;
      if (facing.length > maximumCrossingReach)
        continue;
      const int length = static_cast<int>(facing.length);
      const int nearest = std::max(1, length - across), reach = length + 2 * across;
      for (const int side : { 1, -1 })
      {
        std::int64_t boundOffset = 1, boundBase = 1;
        bool first = true;
        for (int n = nearest; n <= reach; ++n)
          for (int m = 1; m <= std::min(n, across); ++m)
          {
            const std::int64_t lhs = m * boundBase, rhs = boundOffset * n;
            if (first ? lhs > rhs : lhs >= rhs)
              break; // above the bound: so is every larger m
            RasterResult raster = rasteriseCandidate(mesh, port, side, n, m, invalidIndex, scratch);
            if (raster.outcome != RasterOutcome::WrongEnd || raster.pieces.empty())
              continue;
            const Vertex v = endVertex(mesh, raster);
            if (v == invalidIndex || !mesh.isSingular(v) || atPair(v))
              continue;
            // A singularity at (n, m): it blocks every segment of a larger ratio.
            boundOffset = m;
            boundBase = n;
            first = false;
            const Halfedge portB = arrivalPort(mesh, v, side, raster.lastFace);
            const int to = portB == invalidIndex ? -1 : graph.nodeOfHalfedge[portB];
            if (to < 0 || to == from)
              continue;
            const auto key = std::make_tuple(std::min(from, to), std::max(from, to), n, m);
            if (existing.count(key) || !added.insert(key).second)
              continue; // G has it: the pair did not block it
            if (meetsJoin(raster.pieces, join))
              continue; // it would cut the pair apart
            pair.crossingEdges.push_back(static_cast<int>(result.graph.edges.size()));
            result.graph.edges.push_back(
              candidateEdge(mesh, graph, port, portB, side, n, m, std::move(raster.pieces)));
            result.pairOfEdge.push_back(p);
          }
      }
    }
  }
  computeSeparatingEdges(mesh, result.graph, candidates);
  return result;
}

} // namespace ql
