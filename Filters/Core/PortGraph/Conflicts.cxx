#include "PortGraph/Conflicts.h"

#include "Common/Assert.h"
#include "PortGraph/ExactGeometry.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

namespace ql
{

namespace
{
WidePoint scaled(const FacePoint& p, std::int64_t factor)
{
  return { Int128(p.x) * factor, Int128(p.y) * factor };
}

bool equal(const WidePoint& a, const WidePoint& b)
{
  return a.x == b.x && a.y == b.y;
}

/// Closed intervals [a0, a1] and [b0, b1] (in any order) share a point.
bool overlap(Int128 a0, Int128 a1, Int128 b0, Int128 b1)
{
  return std::max(std::min(a0, a1), std::min(b0, b1)) <=
    std::min(std::max(a0, a1), std::max(b0, b1));
}

/// A piece end point in lowest terms, so that equal points of different denominators compare
/// equal.
std::tuple<std::int64_t, std::int64_t, std::int64_t> reduced(const FacePoint& p, std::int64_t d)
{
  const std::int64_t g = std::gcd(std::gcd(p.x, p.y), d);
  return { p.x / g, p.y / g, d / g };
}

void sortUnique(ConflictPairs& pairs)
{
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

std::pair<int, int> ordered(int e, int f)
{
  return { std::min(e, f), std::max(e, f) };
}
} // namespace

//------------------------------------------------------------------------------
PieceExemptions pieceExemptions(const QuadMesh& mesh, const PortGraph& graph, int edge, int piece)
{
  const PortGraphEdge& e = graph.edges[edge];
  const SeparatrixPiece& p = e.pieces[piece];
  const auto exempt = [&](const FacePoint& q)
  {
    const int corner = cornerAt(q, p.denominator);
    if (corner < 0)
      return invalidIndex;
    const Vertex v = mesh.face(p.face)[corner];
    return mesh.isSingular(v) && (v == e.vertexA || v == e.vertexB) ? v : invalidIndex;
  };
  return { exempt(p.from), exempt(p.to) };
}

//------------------------------------------------------------------------------
bool piecesConflict(const SeparatrixPiece& a,
  const PieceExemptions& exemptA,
  const SeparatrixPiece& b,
  const PieceExemptions& exemptB)
{
  if (a.face != b.face || a.family != b.family)
    return false;
  // Common denominator a.denominator · b.denominator.
  const WidePoint pa[2] = { scaled(a.from, b.denominator), scaled(a.to, b.denominator) };
  const WidePoint pb[2] = { scaled(b.from, a.denominator), scaled(b.to, a.denominator) };
  const int o1 = orientation(pa[0], pa[1], pb[0]), o2 = orientation(pa[0], pa[1], pb[1]);
  const int o3 = orientation(pb[0], pb[1], pa[0]), o4 = orientation(pb[0], pb[1], pa[1]);
  const bool collinear = o1 == 0 && o2 == 0;
  const bool meet = collinear
    ? overlap(pa[0].x, pa[1].x, pb[0].x, pb[1].x) && overlap(pa[0].y, pa[1].y, pb[0].y, pb[1].y)
    : o1 * o2 <= 0 && o3 * o4 <= 0;
  if (!meet)
    return false;
  // Exempt: the only common point is a corner at a singular endpoint of both edges.
  const Vertex va[2] = { exemptA.from, exemptA.to }, vb[2] = { exemptB.from, exemptB.to };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
    {
      if (va[i] == invalidIndex || va[i] != vb[j] || !equal(pa[i], pb[j]))
        continue;
      if (!collinear)
        return false; // two segments that are not collinear meet in one point at most
      const WidePoint &p = pa[i], &u = pa[1 - i], &w = pb[1 - j];
      if ((u.x - p.x) * (w.x - p.x) + (u.y - p.y) * (w.y - p.y) <= 0)
        return false; // collinear, leaving the shared corner in opposite directions
    }
  return true;
}

//------------------------------------------------------------------------------
std::vector<VertexPassage> vertexPassages(const QuadMesh& mesh, const PortGraph& graph, int edge)
{
  std::vector<VertexPassage> result;
  if (edge < graph.numberOfBaseEdges)
    return result; // B runs along edges: its crossings with candidates share a face
  for (const SeparatrixPiece& p : graph.edges[edge].pieces)
    for (const FacePoint& q : { p.from, p.to })
    {
      const int corner = cornerAt(q, p.denominator);
      const Vertex v = corner < 0 ? invalidIndex : mesh.face(p.face)[corner];
      if (v == invalidIndex || !mesh.isRegularInterior(v))
        continue;
      // The face side along the piece's family at this corner, as an outgoing halfedge of v:
      // side `corner` leaves v, side `corner - 1` arrives (its twin leaves v, one step CCW).
      const Halfedge side = QuadMesh::halfedge(p.face, corner);
      Halfedge h = p.family == corner % 2 ? side : mesh.nextOutgoingCcw(side);
      // Its parity around v, counted from v's smallest outgoing halfedge (valence 4).
      Halfedge smallest = h;
      for (Halfedge g = mesh.nextOutgoingCcw(h); g != h; g = mesh.nextOutgoingCcw(g))
        smallest = std::min(smallest, g);
      int steps = 0;
      for (; h != smallest; h = mesh.nextOutgoingCcw(h))
        ++steps;
      result.push_back({ v, steps % 2 });
    }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

namespace
{
/// Pairs of different edges with the same passage (vertex and axis) among `items` (passage,
/// edge), which it sorts.
void addVertexCrossings(std::vector<std::pair<VertexPassage, int>>& items, ConflictPairs& result)
{
  std::sort(items.begin(), items.end());
  for (size_t begin = 0, end = 0; begin < items.size(); begin = end)
  {
    while (end < items.size() && items[end].first == items[begin].first)
      ++end;
    for (size_t i = begin; i < end; ++i)
      for (size_t j = i + 1; j < end; ++j)
        if (items[i].second != items[j].second)
          result.push_back(ordered(items[i].second, items[j].second));
  }
}
} // namespace

//------------------------------------------------------------------------------
ConflictPairs ConflictSets::all() const
{
  ConflictPairs result = disjoint;
  result.insert(result.end(), diagonal.begin(), diagonal.end());
  result.insert(result.end(), flat.begin(), flat.end());
  sortUnique(result);
  return result;
}

//------------------------------------------------------------------------------
ConflictPairs diagonalConflicts(const PortGraph& graph)
{
  using Segment = std::tuple<Face,
    std::tuple<std::int64_t, std::int64_t, std::int64_t>,
    std::tuple<std::int64_t, std::int64_t, std::int64_t>>;
  std::map<std::vector<Segment>, std::vector<int>> groups;
  for (int id = graph.numberOfBaseEdges; id < static_cast<int>(graph.edges.size()); ++id)
  {
    const PortGraphEdge& e = graph.edges[id];
    if (!e.isDiagonal)
      continue;
    std::vector<Segment> key;
    for (const SeparatrixPiece& p : e.pieces)
    {
      auto a = reduced(p.from, p.denominator), b = reduced(p.to, p.denominator);
      if (b < a)
        std::swap(a, b);
      key.emplace_back(p.face, a, b);
    }
    std::sort(key.begin(), key.end());
    groups[key].push_back(id);
  }
  ConflictPairs result;
  for (const auto& [key, ids] : groups)
    for (size_t i = 0; i < ids.size(); ++i)
      for (size_t j = i + 1; j < ids.size(); ++j)
        result.push_back(ordered(ids[i], ids[j]));
  sortUnique(result);
  return result;
}

//------------------------------------------------------------------------------
ConflictPairs flatConflicts(const QuadMesh& mesh, const PortGraph& graph)
{
  // Per port node: diagonals attached on its left (σ) side and on its right (σ⁻¹) side.
  std::vector<std::vector<int>> left(graph.numberOfPorts()), right(graph.numberOfPorts());
  for (int id = graph.numberOfBaseEdges; id < static_cast<int>(graph.edges.size()); ++id)
  {
    const PortGraphEdge& e = graph.edges[id];
    if (!e.isDiagonal)
      continue;
    for (const int node : { e.nodeA, e.nodeB })
      (e.side > 0 ? left : right)[node].push_back(id);
  }
  ConflictPairs result;
  for (int node = 0; node < graph.numberOfPorts(); ++node)
  {
    const Halfedge ccw = mesh.nextOutgoingCcw(graph.portOfNode[node]);
    if (!mesh.isPort(ccw))
      continue;
    for (const int e : right[node])
      for (const int f : left[graph.nodeOfHalfedge[ccw]])
        if (e != f)
          result.push_back(ordered(e, f));
  }
  sortUnique(result);
  return result;
}

//------------------------------------------------------------------------------
ConflictSets enumerateConflicts(const QuadMesh& mesh,
  const PortGraph& graph,
  const MemoryBudget& memory,
  const ProgressCallback& progress)
{
  ConflictSets sets;
  // The pieces (edge, piece) of each face, in (edge, piece) order, by a counting sort into one
  // array: a vector per face cost 24 bytes per face and a malloc per face with pieces (issue 12).
  const int numberOfFaces = mesh.numberOfFaces();
  std::vector<int> first(static_cast<size_t>(numberOfFaces) + 1, 0);
  for (const PortGraphEdge& edge : graph.edges)
    for (const SeparatrixPiece& piece : edge.pieces)
      ++first[piece.face + 1];
  for (int f = 0; f < numberOfFaces; ++f)
    first[f + 1] += first[f];
  std::vector<std::pair<int, int>> byFace(first[numberOfFaces]);
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (int id = 0; id < static_cast<int>(graph.edges.size()); ++id)
      for (int k = 0; k < static_cast<int>(graph.edges[id].pieces.size()); ++k)
        byFace[next[graph.edges[id].pieces[k].face]++] = { id, k };
  }
  const ProgressTicker ticker(progress, numberOfFaces, 0.0, 0.8);
  for (int face = 0; face < numberOfFaces; ++face)
  {
    ticker.tick(face);
    const int begin = first[face], end = first[face + 1];
    for (int i = begin; i < end; ++i)
      for (int j = i + 1; j < end; ++j)
      {
        const auto [e, p] = byFace[i];
        const auto [f, q] = byFace[j];
        if (e != f &&
          piecesConflict(graph.edges[e].pieces[p],
            pieceExemptions(mesh, graph, e, p),
            graph.edges[f].pieces[q],
            pieceExemptions(mesh, graph, f, q)))
        {
          sets.disjoint.push_back(ordered(e, f));
          if (sets.disjoint.size() % 65536 == 0)
            memory.charge(sets.disjoint.size() * sizeof(sets.disjoint[0]),
              "the conflict set (" + std::to_string(sets.disjoint.size()) + " pairs so far)");
        }
      }
  }
  std::vector<std::pair<int, int>>().swap(byFace);
  std::vector<int>().swap(first);
  reportProgress(progress, 0.8);
  std::vector<std::pair<VertexPassage, int>> passages;
  for (int id = graph.numberOfBaseEdges; id < static_cast<int>(graph.edges.size()); ++id)
    for (const VertexPassage& passage : vertexPassages(mesh, graph, id))
      passages.emplace_back(passage, id);
  addVertexCrossings(passages, sets.disjoint);
  sortUnique(sets.disjoint);
  sets.diagonal = diagonalConflicts(graph);
  ConflictPairs disjointOnly;
  std::set_difference(sets.disjoint.begin(),
    sets.disjoint.end(),
    sets.diagonal.begin(),
    sets.diagonal.end(),
    std::back_inserter(disjointOnly));
  sets.disjoint = std::move(disjointOnly);
  reportProgress(progress, 0.9);
  sets.flat = flatConflicts(mesh, graph);
  return sets;
}

//------------------------------------------------------------------------------
ConflictIndex::ConflictIndex(const QuadMesh& mesh, const PortGraph& graph, PieceStorage storage)
{
  const int numberOfEdges = static_cast<int>(graph.edges.size());
  firstPiece_.reserve(numberOfEdges + 1);
  size_t numberOfPieces = 0;
  for (const PortGraphEdge& edge : graph.edges)
    numberOfPieces += edge.pieces.size();
  // Every piece of G once (~1.4 M at 1 M quads): reserved, so that growing the copies does not
  // move them again (memmove and page faults in the matching stage's profile, issue 12).
  if (storage == PieceStorage::Copy)
    ownedPieces_.reserve(numberOfPieces);
  exemptions_.reserve(numberOfPieces);
  for (int id = 0; id < numberOfEdges; ++id)
  {
    firstPiece_.push_back(static_cast<int>(exemptions_.size()));
    const std::vector<SeparatrixPiece>& pieces = graph.edges[id].pieces;
    if (storage == PieceStorage::Copy)
      ownedPieces_.insert(ownedPieces_.end(), pieces.begin(), pieces.end());
    for (int k = 0; k < static_cast<int>(pieces.size()); ++k)
      exemptions_.push_back(pieceExemptions(mesh, graph, id, k));
  }
  firstPiece_.push_back(static_cast<int>(exemptions_.size()));
  piecesOfEdge_.resize(numberOfEdges);
  for (int id = 0; id < numberOfEdges; ++id)
    piecesOfEdge_[id] = storage == PieceStorage::Copy ? ownedPieces_.data() + firstPiece_[id]
                                                      : graph.edges[id].pieces.data();
  passages_.resize(numberOfEdges);
  for (int id = 0; id < numberOfEdges; ++id)
    passages_[id] = vertexPassages(mesh, graph, id);
  diagonalAndFlatPartners_.resize(numberOfEdges);
  for (const ConflictPairs& pairs : { diagonalConflicts(graph), flatConflicts(mesh, graph) })
    for (const auto& [e, f] : pairs)
    {
      diagonalAndFlatPartners_[e].push_back(f);
      diagonalAndFlatPartners_[f].push_back(e);
    }
  for (std::vector<int>& partners : diagonalAndFlatPartners_)
  {
    std::sort(partners.begin(), partners.end());
    partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
  }
}

//------------------------------------------------------------------------------
ConflictPairs ConflictIndex::conflictsAmong(const std::vector<int>& sortedSelectedEdges) const
{
  const std::vector<int>& selected = sortedSelectedEdges;
  QL_ASSERT(std::is_sorted(selected.begin(), selected.end()) &&
      std::adjacent_find(selected.begin(), selected.end()) == selected.end(),
    "conflictsAmong needs sorted, distinct edge ids");
  // Bucket the selected pieces by (face, family): only pieces in one bucket can meet.
  struct Item
  {
    int face, family, piece, edge; ///< piece: its number (firstPiece_) among all pieces
  };
  const auto segment = [this](const Item& item) -> const SeparatrixPiece&
  { return piecesOfEdge_[item.edge][item.piece - firstPiece_[item.edge]]; };
  std::vector<Item> items;
  size_t numberOfItems = 0;
  for (const int e : selected)
    if (e >= 0 && e < numberOfEdges())
      numberOfItems += static_cast<size_t>(firstPiece_[e + 1] - firstPiece_[e]);
  items.reserve(numberOfItems);
  for (const int e : selected)
  {
    QL_ASSERT(e >= 0 && e < numberOfEdges(), "edge id " << e << " out of range");
    for (int k = firstPiece_[e]; k < firstPiece_[e + 1]; ++k)
    {
      const SeparatrixPiece& piece = piecesOfEdge_[e][k - firstPiece_[e]];
      items.push_back({ piece.face, piece.family, k, e });
    }
  }
  std::sort(items.begin(),
    items.end(),
    [](const Item& a, const Item& b)
    { return std::tie(a.face, a.family, a.piece) < std::tie(b.face, b.family, b.piece); });
  ConflictPairs result;
  for (size_t begin = 0; begin < items.size();)
  {
    size_t end = begin + 1;
    while (end < items.size() && items[end].face == items[begin].face &&
      items[end].family == items[begin].family)
      ++end;
    for (size_t i = begin; i < end; ++i)
      for (size_t j = i + 1; j < end; ++j)
      {
        const Item& p = items[i];
        const Item& q = items[j];
        if (p.edge != q.edge &&
          piecesConflict(segment(p), exemptions_[p.piece], segment(q), exemptions_[q.piece]))
          result.push_back(ordered(p.edge, q.edge));
      }
    begin = end;
  }
  std::vector<std::pair<VertexPassage, int>> passages; // crossings at regular vertices
  for (const int e : selected)
    for (const VertexPassage& passage : passages_[e])
      passages.emplace_back(passage, e);
  addVertexCrossings(passages, result);
  for (const int e : selected)
    for (const int f : diagonalAndFlatPartners_[e])
      if (f > e && std::binary_search(selected.begin(), selected.end(), f))
        result.emplace_back(e, f);
  sortUnique(result);
  return result;
}

//------------------------------------------------------------------------------
ConflictPairs ConflictIndex::allConflicts() const
{
  std::vector<int> all(numberOfEdges());
  std::iota(all.begin(), all.end(), 0);
  return conflictsAmong(all);
}

} // namespace ql
