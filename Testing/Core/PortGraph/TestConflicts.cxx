#include "Layout/LayoutCheck.h"
#include "PortGraph/Conflicts.h"
#include "PortGraph/PortGraph.h"
#include "PortGraph/PortGraphProblem.h"
#include "PortGraphTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <memory>
#include <random>
#include <set>

namespace
{
using ql::ConflictPairs;
using ql::Halfedge;
using ql::QuadMesh;
using ql::Vertex;

struct Built
{
  ql::PolygonMesh polygons;
  QuadMesh mesh;
  ql::PortGraph graph;
};

Built build(const ql::PolygonMesh& polygons)
{
  Built b{ polygons, ql::toQuadMesh(polygons), {} };
  b.graph = ql::buildPortGraph(b.mesh);
  return b;
}

/// The cells of the rectangles `boxes` minus those of `holes`, each [x0, x1) × [y0, y1).
ql::PolygonMesh rectangles(const std::vector<std::array<int, 4>>& boxes,
  const std::vector<std::array<int, 4>>& holes)
{
  std::set<std::pair<int, int>> cells;
  for (const auto& [x0, y0, x1, y1] : boxes)
    for (int i = x0; i < x1; ++i)
      for (int j = y0; j < y1; ++j)
        cells.emplace(i, j);
  for (const auto& [x0, y0, x1, y1] : holes)
    for (int i = x0; i < x1; ++i)
      for (int j = y0; j < y1; ++j)
        cells.erase({ i, j });
  return ql::makePolyomino({ cells.begin(), cells.end() });
}

/// Hand-made C_flat cases (DESIGN §4): s = (0, 0) a concave corner (the quadrant x < 0 < y cut
/// away) whose ports S and E are consecutive (σ(S) = E); t = (-n, -n), u = (n, n) and
/// v = (n, -n) concave corners cut so that the diagonals s-t (right of S), s-u (left of E) and
/// s-v (right of E) are candidates. s-t with s-u leave s 180° apart (a C_flat pair); s-t with
/// s-v 90° apart.
std::vector<std::pair<std::string, ql::PolygonMesh>> flatWedgeMeshes()
{
  std::vector<std::pair<std::string, ql::PolygonMesh>> meshes;
  for (int n : { 2, 3 })
  {
    const int w = 2 * n;
    const std::array<int, 4> cutAtS{ -w, 0, 0, w }, belowLeft{ -w, -w, -n, -n },
      aboveRight{ n, n, w, w }, belowRight{ n, -w, w, -n };
    const std::string size = std::to_string(n);
    meshes.push_back(
      { "flatPair" + size, rectangles({ { -w, -w, w, w } }, { cutAtS, belowLeft, aboveRight }) });
    meshes.push_back(
      { "bentPair" + size, rectangles({ { -w, -w, w, w } }, { cutAtS, belowLeft, belowRight }) });
    meshes.push_back({ "threeDiagonals" + size,
      rectangles({ { -w, -w, w, w } }, { cutAtS, belowLeft, aboveRight, belowRight }) });
  }
  return meshes;
}

/// Two same-family candidates crossing exactly at the regular vertex (0, 0) through opposite
/// quadrants: a1 = (-4, -3) to a2 = (4, 3) (slope 3/4, found from a1's E port) and
/// b1 = (-8, 2) to b2 = (8, -2) (slope -1/4, from b1's E port), four concave corners of a
/// 20×20 square (each with the quadrant cut away that gives it the ports the candidates need).
ql::PolygonMesh crossingAtAVertex()
{
  return rectangles({ { -10, -10, 10, 10 } },
    { { -10, -10, -4, -3 }, { 4, 3, 10, 10 }, { -10, 2, -8, 10 }, { 8, -10, 10, -2 } });
}

/// Planar polyominoes: the plane is a common chart of every edge.
std::vector<std::pair<std::string, ql::PolygonMesh>> planarMeshes()
{
  std::vector<std::pair<std::string, ql::PolygonMesh>> meshes{ { "twoHoles", ql::test::twoHoles() },
    { "manyHoles", ql::test::manyHoles() },
    { "lShape", ql::test::lShape() },
    { "staircase", ql::test::staircase() },
    { "gridWithSquareHole", ql::makeGridWithSquareHole(8, 2) },
    { "crossingAtAVertex", crossingAtAVertex() } };
  for (auto& mesh : flatWedgeMeshes())
    meshes.push_back(std::move(mesh));
  return meshes;
}

struct P
{
  long long x, y;
};
long long cross(P o, P a, P b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
int sgn(long long v)
{
  return (v > 0) - (v < 0);
}

/// Closed segments ab and cd: number of common points (0, 1, or 2 for "more than one"), and the
/// common point when there is exactly one.
int commonPoints(P a, P b, P c, P d, P& where)
{
  const int o1 = sgn(cross(a, b, c)), o2 = sgn(cross(a, b, d)), o3 = sgn(cross(c, d, a)),
            o4 = sgn(cross(c, d, b));
  if (o1 == 0 && o2 == 0)
  { // collinear: project on the segment direction
    const auto t = [&](P p) { return (p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y); };
    const long long len = t(b), tc = t(c), td = t(d);
    const long long lo = std::max(0LL, std::min(tc, td)), hi = std::min(len, std::max(tc, td));
    if (lo > hi)
      return 0;
    if (lo < hi)
      return 2;
    where = lo == 0 ? a : (lo == len ? b : (tc == lo ? c : d));
    return 1;
  }
  if (o1 * o2 > 0 || o3 * o4 > 0)
    return 0;
  if (o1 == 0)
    where = c;
  else if (o2 == 0)
    where = d;
  else if (o3 == 0)
    where = a;
  else if (o4 == 0)
    where = b;
  else
    where = { -1000000, -1000000 }; // a proper crossing: never a lattice point we care about
  return 1;
}

/// C_disj, C_diag, C_flat of a planar polyomino, from the straight segments between the edges'
/// end points in the plane (the common chart) and world directions only.
struct BruteForce
{
  ConflictPairs disjoint, diagonal, flat;
  ConflictPairs vertexCrossings; ///< disjoint pairs whose only common point is a regular vertex
};

BruteForce bruteForceConflicts(const Built& b)
{
  const auto pos = [&](Vertex v) {
    return P{ std::llround(b.polygons.points[v].x()), std::llround(b.polygons.points[v].y()) };
  };
  const auto direction = [&](Halfedge h)
  {
    const P t = pos(b.mesh.tail(h)), s = pos(b.mesh.tip(h));
    return P{ s.x - t.x, s.y - t.y };
  };
  const auto& edges = b.graph.edges;
  BruteForce result;
  for (int e = 0; e < static_cast<int>(edges.size()); ++e)
    for (int f = e + 1; f < static_cast<int>(edges.size()); ++f)
    {
      const ql::PortGraphEdge &x = edges[e], &y = edges[f];
      const P a = pos(x.vertexA), bb = pos(x.vertexB), c = pos(y.vertexA), d = pos(y.vertexB);
      const bool sameSegment = (a.x == c.x && a.y == c.y && bb.x == d.x && bb.y == d.y) ||
        (a.x == d.x && a.y == d.y && bb.x == c.x && bb.y == c.y);
      if (x.isDiagonal && y.isDiagonal && sameSegment)
      {
        result.diagonal.emplace_back(e, f);
        continue;
      }
      const int familyX = direction(x.portA).y == 0 ? 0 : 1;
      const int familyY = direction(y.portA).y == 0 ? 0 : 1;
      if (familyX != familyY)
        continue;
      P where{};
      const int common = commonPoints(a, bb, c, d, where);
      if (common == 0)
        continue;
      if (common == 1)
      {
        Vertex at = -1;
        for (const Vertex v : { x.vertexA, x.vertexB })
          if (pos(v).x == where.x && pos(v).y == where.y)
            at = v;
        if (at >= 0 && (at == y.vertexA || at == y.vertexB) && b.mesh.isSingular(at))
          continue;
        // A regular vertex strictly inside both segments.
        bool interiorVertex = false;
        for (Vertex v = 0; v < b.mesh.numberOfVertices(); ++v)
          interiorVertex = interiorVertex ||
            (pos(v).x == where.x && pos(v).y == where.y && v != x.vertexA && v != x.vertexB &&
              v != y.vertexA && v != y.vertexB);
        if (interiorVertex)
          result.vertexCrossings.emplace_back(e, f);
      }
      result.disjoint.emplace_back(e, f);
    }
  // C_flat: at a singular s, diagonal d1 leaving s 45° clockwise of a port p, d2 leaving s 45°
  // counter-clockwise of the port p' at +90° from p that bounds p's left face with it.
  for (int e = 0; e < static_cast<int>(edges.size()); ++e)
    for (int f = 0; f < static_cast<int>(edges.size()); ++f)
    {
      const ql::PortGraphEdge &x = edges[e], &y = edges[f];
      if (e == f || !x.isDiagonal || !y.isDiagonal)
        continue;
      bool isFlat = false;
      for (const auto& [px, vx, ox] : { std::make_tuple(x.portA, x.vertexA, x.vertexB),
             std::make_tuple(x.portB, x.vertexB, x.vertexA) })
        for (const auto& [py, vy, oy] : { std::make_tuple(y.portA, y.vertexA, y.vertexB),
               std::make_tuple(y.portB, y.vertexB, y.vertexA) })
        {
          if (vx != vy)
            continue;
          const P dp = direction(px), dq = direction(py);
          const P ux{ pos(ox).x - pos(vx).x, pos(ox).y - pos(vx).y };
          const P uy{ pos(oy).x - pos(vy).x, pos(oy).y - pos(vy).y };
          const bool consecutive = dq.x == -dp.y && dq.y == dp.x; // dq = dp turned +90°
          // Copies of the bindings: C++17 lambdas cannot capture structured bindings (clang).
          const bool sharedFace = [&, px = px, py = py]
          {
            for (const Vertex v : b.mesh.face(QuadMesh::faceOf(px)))
              if (v == b.mesh.tip(py))
                return true;
            return false;
          }();
          const long long crossX = dp.x * ux.y - dp.y * ux.x, crossY = dq.x * uy.y - dq.y * uy.x;
          isFlat = isFlat || (consecutive && sharedFace && crossX < 0 && crossY > 0);
        }
      if (isFlat)
        result.flat.emplace_back(std::min(e, f), std::max(e, f));
    }
  for (ConflictPairs* s :
    { &result.disjoint, &result.diagonal, &result.flat, &result.vertexCrossings })
  {
    std::sort(s->begin(), s->end());
    s->erase(std::unique(s->begin(), s->end()), s->end());
  }
  return result;
}
} // namespace

//------------------------------------------------------------------------------
TEST(Conflicts, AgreeWithSegmentIntersectionInThePlane)
{
  int total = 0, diagonals = 0, flats = 0;
  for (const auto& [name, polygons] : planarMeshes())
  {
    SCOPED_TRACE(name);
    const Built b = build(polygons);
    const ql::ConflictSets sets = ql::enumerateConflicts(b.mesh, b.graph);
    const BruteForce brute = bruteForceConflicts(b);
    // Same-family segments that meet conflict, also when they cross exactly at a regular vertex
    // through opposite quadrants (no common face: the rule of vertexPassages).
    EXPECT_EQ(sets.disjoint, brute.disjoint);
    EXPECT_EQ(sets.diagonal, brute.diagonal);
    EXPECT_EQ(sets.flat, brute.flat);
    total += static_cast<int>(sets.disjoint.size());
    diagonals += static_cast<int>(sets.diagonal.size());
    flats += static_cast<int>(sets.flat.size());
  }
  EXPECT_GT(total, 30); // the meshes do exercise the test
  EXPECT_GT(diagonals, 0);
  EXPECT_GE(flats, 4); // flatWedgeMeshes
}

//------------------------------------------------------------------------------
TEST(Conflicts, PieceTestIsExact) // touching, overlapping and exempt corners, in one face
{
  const auto piece = [](std::int64_t d,
                       std::int64_t x0,
                       std::int64_t y0,
                       std::int64_t x1,
                       std::int64_t y1,
                       int family = 0) {
    return ql::SeparatrixPiece{ 0, family, d, { x0, y0 }, { x1, y1 } };
  };
  const ql::PieceExemptions none, exemptFrom{ 7, -1 };
  // (0,0)-(1,1/3) and (1/2,0)-(1/2,1) cross; touching at (1, 1/3) = (6/6, 2/6) too.
  EXPECT_TRUE(ql::piecesConflict(piece(3, 0, 0, 3, 1), none, piece(2, 1, 0, 1, 2), none));
  EXPECT_TRUE(ql::piecesConflict(piece(3, 0, 0, 3, 1), none, piece(6, 6, 2, 0, 6), none));
  // Just misses: (0,0)-(1,1/3) and (1, 1/3 + 1/15)-(0, 1).
  EXPECT_FALSE(ql::piecesConflict(piece(3, 0, 0, 3, 1), none, piece(15, 15, 6, 0, 15), none));
  // Different families or faces never conflict.
  EXPECT_FALSE(ql::piecesConflict(piece(3, 0, 0, 3, 1), none, piece(2, 1, 0, 1, 2, 1), none));
  // Sharing an exempt corner only: no conflict; the same corner not exempt at both: conflict.
  EXPECT_FALSE(
    ql::piecesConflict(piece(3, 0, 0, 3, 1), exemptFrom, piece(2, 0, 0, 1, 2), exemptFrom));
  EXPECT_TRUE(ql::piecesConflict(piece(3, 0, 0, 3, 1), exemptFrom, piece(2, 0, 0, 1, 2), none));
  // Collinear from the shared exempt corner in one direction: they overlap, so conflict.
  EXPECT_TRUE(
    ql::piecesConflict(piece(4, 0, 0, 4, 1), exemptFrom, piece(8, 0, 0, 4, 1), exemptFrom));
  // Collinear overlap and collinear disjoint.
  EXPECT_TRUE(ql::piecesConflict(piece(1, 0, 0, 1, 0), none, piece(4, 1, 0, 3, 0), none));
  EXPECT_FALSE(ql::piecesConflict(piece(4, 0, 0, 1, 0), none, piece(4, 2, 0, 4, 0), none));
}

//------------------------------------------------------------------------------
TEST(Conflicts, BaseComplexIsConflictFree)
{
  for (const auto& [name, polygons] : ql::test::portGraphTestMeshes())
  {
    SCOPED_TRACE(name);
    const Built b = build(polygons);
    const ql::ConflictIndex index(b.mesh, b.graph);
    std::vector<int> base(b.graph.numberOfBaseEdges);
    std::iota(base.begin(), base.end(), 0);
    EXPECT_TRUE(index.conflictsAmong(base).empty());
    for (const auto& [e, f] : ql::enumerateConflicts(b.mesh, b.graph).all())
      EXPECT_FALSE(e < b.graph.numberOfBaseEdges && f < b.graph.numberOfBaseEdges);
  }
}

//------------------------------------------------------------------------------
TEST(Conflicts, LazyQueryAgreesWithFullEnumeration)
{
  std::mt19937 random(20240531);
  auto meshes = ql::test::portGraphTestMeshes();
  meshes.emplace_back("crossingAtAVertex", crossingAtAVertex());
  for (const auto& [name, polygons] : meshes)
  {
    SCOPED_TRACE(name);
    const Built b = build(polygons);
    const ConflictPairs all = ql::enumerateConflicts(b.mesh, b.graph).all();
    // Both storages answer alike: the copy from a graph destroyed before the queries, the
    // reference from the graph itself.
    auto copied = std::make_unique<Built>(build(polygons));
    const ql::ConflictIndex copy(copied->mesh, copied->graph, ql::PieceStorage::Copy);
    copied.reset();
    const ql::ConflictIndex reference(b.mesh, b.graph, ql::PieceStorage::ReferenceGraph);
    EXPECT_EQ(copy.allConflicts(), all);
    EXPECT_EQ(reference.allConflicts(), all);
    const int numberOfEdges = static_cast<int>(b.graph.edges.size());
    for (int round = 0; round < 30; ++round)
    {
      const unsigned seed = random();
      std::mt19937 pick(seed);
      const double keep = std::uniform_real_distribution<double>(0.05, 0.9)(pick);
      std::vector<int> selected;
      for (int e = 0; e < numberOfEdges; ++e)
        if (std::bernoulli_distribution(keep)(pick))
          selected.push_back(e);
      const std::set<int> chosen(selected.begin(), selected.end());
      ConflictPairs expected;
      for (const auto& pair : all)
        if (chosen.count(pair.first) && chosen.count(pair.second))
          expected.push_back(pair);
      EXPECT_EQ(copy.conflictsAmong(selected), expected) << "seed " << seed;
      EXPECT_EQ(reference.conflictsAmong(selected), expected) << "seed " << seed;
    }
  }
}

//------------------------------------------------------------------------------
TEST(Conflicts, MatchingProblemWiring)
{
  const Built b = build(ql::test::manyHoles());
  const ql::MatchingProblem problem = ql::makeMatchingProblem(b.mesh, b.graph, 10.0);
  ASSERT_EQ(problem.edges.size(), b.graph.edges.size());
  EXPECT_EQ(problem.numberOfNodes, b.graph.numberOfNodes());
  for (int node = 0; node < problem.numberOfNodes; ++node)
    EXPECT_EQ(bool(problem.isVirtualNode[node]), b.graph.isVirtualNode(node));
  for (size_t e = 0; e < problem.edges.size(); ++e)
  {
    EXPECT_EQ(problem.edges[e].u, b.graph.edges[e].nodeA);
    EXPECT_EQ(problem.edges[e].v, b.graph.edges[e].nodeB);
    EXPECT_DOUBLE_EQ(problem.edges[e].weight, b.graph.edges[e].weight(10.0));
    EXPECT_EQ(problem.edges[e].inBaseComplex, b.graph.edges[e].inBaseComplex);
  }
  const ConflictPairs all = ql::enumerateConflicts(b.mesh, b.graph).all();
  EXPECT_FALSE(all.empty());
  EXPECT_EQ(problem.allConflicts(), all);
  std::vector<int> every(b.graph.edges.size());
  std::iota(every.begin(), every.end(), 0);
  EXPECT_EQ(problem.conflictsAmong(every), all);
}

//------------------------------------------------------------------------------
namespace
{
/// The layout check as the oracle of a pair of candidates (DESIGN §6): e and f selected with the
/// B separatrices at every other port; the kinds of problem the check reports, and whether one is
/// a flat visit (or an overlap) whose culprits are exactly e and f.
struct PairVerdict
{
  bool flatVisitOfThePair = false;
  bool overlapOfThePair = false;
  bool valid = false;
};

PairVerdict layoutOfPair(const Built& b, int e, int f, ql::Layout* out = nullptr)
{
  const ql::PortGraphEdge &x = b.graph.edges[e], &y = b.graph.edges[f];
  std::vector<ql::SelectedLine> lines{ ql::selectedLineOfPieces(x.pieces),
    ql::selectedLineOfPieces(y.pieces) };
  for (int k = 0; k < b.graph.numberOfBaseEdges; ++k)
  {
    const ql::PortGraphEdge& base = b.graph.edges[k];
    bool touches = false;
    for (const int node : { base.nodeA, base.nodeB })
      touches = touches || node == x.nodeA || node == x.nodeB || node == y.nodeA || node == y.nodeB;
    if (!touches)
      lines.push_back(ql::selectedLineOfPieces(base.pieces));
  }
  const ql::Layout layout = ql::buildLayout(b.mesh, lines);
  const ql::LayoutCheck check = ql::checkLayout(b.mesh, layout);
  PairVerdict verdict;
  verdict.valid = check.isValid();
  for (const ql::LayoutProblem& problem : check.problems)
    if (problem.kind == ql::LayoutProblemKind::FlatVisit &&
      problem.lines == std::vector<int>{ 0, 1 })
      verdict.flatVisitOfThePair = true;
  for (const auto& [l, m] : layout.overlappingLines)
    verdict.overlapOfThePair =
      verdict.overlapOfThePair || (std::min(l, m) == 0 && std::max(l, m) == 1);
  if (out)
    *out = layout;
  return verdict;
}

/// B's edges with those at the ports of `candidate` replaced by it.
std::vector<int> swapIn(const ql::PortGraph& graph, int candidate)
{
  const ql::PortGraphEdge& c = graph.edges[candidate];
  std::vector<int> selected{ candidate };
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
  {
    const ql::PortGraphEdge& base = graph.edges[e];
    if (base.nodeA != c.nodeA && base.nodeA != c.nodeB && base.nodeB != c.nodeA &&
      base.nodeB != c.nodeB)
      selected.push_back(e);
  }
  return selected;
}

/// Two candidates that can be selected together: four distinct nodes.
bool formAMatching(const ql::PortGraphEdge& x, const ql::PortGraphEdge& y)
{
  return x.nodeA != y.nodeA && x.nodeA != y.nodeB && x.nodeB != y.nodeA && x.nodeB != y.nodeB;
}
} // namespace

TEST(Conflicts, FlatPairsAreExactlyThePairsWithAFlatVisit)
{
  std::vector<std::pair<std::string, ql::PolygonMesh>> meshes = ql::test::portGraphTestMeshes();
  for (auto& mesh : flatWedgeMeshes())
    meshes.push_back(std::move(mesh));
  int flats = 0, pairsChecked = 0;
  for (const auto& [name, polygons] : meshes)
  {
    SCOPED_TRACE(name);
    const Built b = build(polygons);
    const ConflictPairs flat = ql::flatConflicts(b.mesh, b.graph);
    const auto& edges = b.graph.edges;
    int here = 0;
    for (int e = b.graph.numberOfBaseEdges; e < static_cast<int>(edges.size()); ++e)
      for (int f = e + 1; f < static_cast<int>(edges.size()); ++f)
      {
        const ql::PortGraphEdge &x = edges[e], &y = edges[f];
        const bool shareVertex = x.vertexA == y.vertexA || x.vertexA == y.vertexB ||
          x.vertexB == y.vertexA || x.vertexB == y.vertexB;
        if (!shareVertex || !formAMatching(x, y))
          continue;
        const bool inFlat = std::binary_search(flat.begin(), flat.end(), std::make_pair(e, f));
        const PairVerdict verdict = layoutOfPair(b, e, f);
        ++pairsChecked;
        here += inFlat;
        EXPECT_EQ(verdict.flatVisitOfThePair, inFlat) << "candidates " << e << " and " << f;
      }
    EXPECT_EQ(here, static_cast<int>(flat.size())) << "a C_flat pair is no matching";
    flats += here;
  }
  EXPECT_GE(flats, 4); // flatPair and threeDiagonals, both sizes
  EXPECT_GT(pairsChecked - flats, 4);
}

//------------------------------------------------------------------------------
/// The rule for two candidates crossing exactly at a regular vertex through opposite quadrants
/// (DESIGN §4), settled with the layout check as the oracle: selected together (B at every other
/// port), the arrangement has at the vertex exactly the node of a same-family crossing inside a
/// face (4-valent, 4 convex wedges) and invalid patches (3 and 5 corners), so the vertex is no
/// reason to treat them differently: they conflict (C_disj), although they share no face.
TEST(Conflicts, SameFamilyCrossingAtARegularVertexConflicts)
{
  const ql::PolygonMesh polygons = crossingAtAVertex();
  const Built b = build(polygons);
  const auto at = [&](ql::Vertex v, int x, int y)
  { return b.polygons.points[v].x() == x && b.polygons.points[v].y() == y; };
  int a = -1, c = -1;
  for (int e = b.graph.numberOfBaseEdges; e < static_cast<int>(b.graph.edges.size()); ++e)
  {
    const ql::PortGraphEdge& x = b.graph.edges[e];
    if ((at(x.vertexA, -4, -3) && at(x.vertexB, 4, 3)) ||
      (at(x.vertexA, 4, 3) && at(x.vertexB, -4, -3)))
      a = e;
    if ((at(x.vertexA, -8, 2) && at(x.vertexB, 8, -2)) ||
      (at(x.vertexA, 8, -2) && at(x.vertexB, -8, 2)))
      c = e;
  }
  ASSERT_GE(a, 0) << "the candidate a1-a2 is missing";
  ASSERT_GE(c, 0) << "the candidate b1-b2 is missing";
  ASSERT_TRUE(formAMatching(b.graph.edges[a], b.graph.edges[c]));
  // No common face: the per-face test alone does not see them.
  for (const auto& p : b.graph.edges[a].pieces)
    for (const auto& q : b.graph.edges[c].pieces)
      ASSERT_NE(p.face, q.face);
  const std::pair<int, int> pair{ std::min(a, c), std::max(a, c) };

  // The oracle: the layout of the pair has the node a crossing inside a face has (4-valent, 4
  // convex wedges, cf. Layout.CrossingInsideAFaceIsAFourValentNode), and it is invalid.
  ql::Layout layout;
  const PairVerdict together = layoutOfPair(b, a, c, &layout);
  EXPECT_FALSE(together.valid);
  int crossingNodes = 0;
  for (const ql::LayoutNode& node : layout.nodes)
    if (node.vertex >= 0 && at(node.vertex, 0, 0))
    {
      ++crossingNodes;
      EXPECT_EQ(node.wedges.size(), 4u);
      for (int w : node.wedges)
        EXPECT_EQ(layout.wedges[w].angle, ql::CornerAngle::Convex);
    }
  EXPECT_EQ(crossingNodes, 1) << "the crossing at (0, 0) is a 4-valent node";
  // The rule: a conflict in the full enumeration and in the lazy query.
  const ql::ConflictSets sets = ql::enumerateConflicts(b.mesh, b.graph);
  EXPECT_TRUE(std::binary_search(sets.disjoint.begin(), sets.disjoint.end(), pair));
  const ql::ConflictIndex index(b.mesh, b.graph);
  EXPECT_EQ(index.conflictsAmong({ pair.first, pair.second }), ConflictPairs{ pair });
  const auto passagesA = ql::vertexPassages(b.mesh, b.graph, a);
  const auto passagesC = ql::vertexPassages(b.mesh, b.graph, c);
  ASSERT_EQ(passagesA.size(), 1u); // (0, 0) is the only lattice point inside a1-a2
  EXPECT_TRUE(at(passagesA[0].vertex, 0, 0));
  EXPECT_EQ(passagesC.size(), 3u); // (-4, 1), (0, 0), (4, -1)
  EXPECT_TRUE(std::binary_search(passagesC.begin(), passagesC.end(), passagesA[0]));
  EXPECT_TRUE(ql::vertexPassages(b.mesh, b.graph, 0).empty()) << "B has no passages";
  const ConflictPairs solverPairs = ql::makeMatchingProblem(b.mesh, b.graph, 10.0).allConflicts();
  EXPECT_TRUE(std::binary_search(solverPairs.begin(), solverPairs.end(), pair));
}
