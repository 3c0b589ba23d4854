#include "Pairs/SingularityPairs.h"

#include "PortGraph/ExactGeometry.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace ql
{

namespace
{
bool isInteriorOfValence(const QuadMesh& mesh, Vertex v, int valence)
{
  return v != invalidIndex && !mesh.isBoundaryVertex(v) && mesh.valence(v) == valence;
}

WidePoint widen(const FacePoint& p, std::int64_t scale)
{
  return { static_cast<Int128>(p.x) * scale, static_cast<Int128>(p.y) * scale };
}

/// Whether q lies in the bounding box of a and b (for collinear points).
bool withinBox(const WidePoint& a, const WidePoint& b, const WidePoint& q)
{
  return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
    q.y <= std::max(a.y, b.y);
}

} // namespace

//------------------------------------------------------------------------------
// The pieces' end points are brought to the product of their denominators.
bool piecesMeet(const SeparatrixPiece& s, const SeparatrixPiece& t)
{
  const WidePoint a = widen(s.from, t.denominator), b = widen(s.to, t.denominator);
  const WidePoint c = widen(t.from, s.denominator), d = widen(t.to, s.denominator);
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0)
    return true;
  return (o1 == 0 && withinBox(a, b, c)) || (o2 == 0 && withinBox(a, b, d)) ||
    (o3 == 0 && withinBox(c, d, a)) || (o4 == 0 && withinBox(c, d, b));
}

namespace
{
/// Per face, the (edge, piece) pairs of every edge of G that crosses it.
std::vector<std::vector<std::pair<int, int>>> piecesByFace(const QuadMesh& mesh,
  const PortGraph& graph)
{
  std::vector<std::vector<std::pair<int, int>>> byFace(mesh.numberOfFaces());
  for (int e = 0; e < static_cast<int>(graph.edges.size()); ++e)
  {
    const auto& pieces = graph.edges[e].pieces;
    for (int k = 0; k < static_cast<int>(pieces.size()); ++k)
      byFace[pieces[k].face].emplace_back(e, k);
  }
  return byFace;
}

std::vector<int> separatingEdges(const PortGraph& graph,
  const SingularityPair& pair,
  const std::vector<std::vector<std::pair<int, int>>>& byFace)
{
  const auto atPair = [&](int node)
  { return std::binary_search(pair.portNodes.begin(), pair.portNodes.end(), node); };
  std::vector<int> edges;
  for (const SeparatrixPiece& piece : graph.edges[pair.edge].pieces)
    for (const auto& [e, k] : byFace[piece.face])
    {
      const PortGraphEdge& other = graph.edges[e];
      if (atPair(other.nodeA) || atPair(other.nodeB))
        continue; // ends at the pair: excluded by the removal itself
      if (piecesMeet(piece, other.pieces[k]))
        edges.push_back(e);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}
} // namespace

//------------------------------------------------------------------------------
std::vector<SingularityPair> findSingularityPairs(const QuadMesh& mesh,
  const PortGraph& graph,
  const SingularityPairOptions& options)
{
  // The shortest joining edge per unordered vertex pair (valence 3, valence 5).
  std::map<std::pair<Vertex, Vertex>, int> edgeOfPair;
  for (int e = 0; e < static_cast<int>(graph.edges.size()); ++e)
  {
    const PortGraphEdge& edge = graph.edges[e];
    if (edge.portB == invalidIndex || std::max(edge.base, edge.offset) > options.maximumSize)
      continue; // a virtual node, or too far apart
    Vertex v3 = edge.vertexA, v5 = edge.vertexB;
    if (isInteriorOfValence(mesh, v5, 3))
      std::swap(v3, v5);
    if (!isInteriorOfValence(mesh, v3, 3) || !isInteriorOfValence(mesh, v5, 5))
      continue;
    const auto [it, inserted] = edgeOfPair.emplace(std::make_pair(v3, v5), e);
    const PortGraphEdge& kept = graph.edges[it->second];
    if (!inserted && edge.base + edge.offset < kept.base + kept.offset)
      it->second = e;
  }
  std::vector<SingularityPair> pairs;
  for (const auto& [vertices, e] : edgeOfPair)
  {
    SingularityPair pair;
    pair.valence3 = vertices.first;
    pair.valence5 = vertices.second;
    pair.edge = e;
    pair.base = graph.edges[e].base;
    pair.offset = graph.edges[e].offset;
    for (const Vertex v : { pair.valence3, pair.valence5 })
      for (const Halfedge h : mesh.outgoing(v))
        pair.portNodes.push_back(graph.nodeOfHalfedge[h]);
    std::sort(pair.portNodes.begin(), pair.portNodes.end());
    pairs.push_back(std::move(pair));
  }
  std::stable_sort(pairs.begin(),
    pairs.end(),
    [](const SingularityPair& a, const SingularityPair& b)
    {
      return std::make_tuple(a.size(), a.base + a.offset, a.valence3, a.valence5) <
        std::make_tuple(b.size(), b.base + b.offset, b.valence3, b.valence5);
    });
  computeSeparatingEdges(mesh, graph, pairs);
  return pairs;
}

//------------------------------------------------------------------------------
void computeSeparatingEdges(const QuadMesh& mesh,
  const PortGraph& graph,
  std::vector<SingularityPair>& pairs)
{
  if (pairs.empty())
    return;
  const auto byFace = piecesByFace(mesh, graph);
  for (SingularityPair& pair : pairs)
    pair.separatingEdges = separatingEdges(graph, pair, byFace);
}

} // namespace ql
