#include "BaseComplex/TraceSeparatrices.h"
#include "PortGraph/PortGraph.h"
#include "PortGraphTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace
{
using ql::Halfedge;
using ql::QuadMesh;
using ql::Vertex;

/// (smaller port, larger port, n, m, side) of a candidate.
using CandidateKey = std::tuple<Halfedge, Halfedge, int, int, int>;

std::set<CandidateKey> candidatesOf(const ql::PortGraph& graph)
{
  std::set<CandidateKey> result;
  for (const ql::PortGraphEdge& e : graph.edges)
    if (!e.inBaseComplex)
      result.emplace(
        std::min(e.portA, e.portB), std::max(e.portA, e.portB), e.base, e.offset, e.side);
  return result;
}

/// Explicit development of the right triangle (0,0), (n,0), (n, side·m) in the chart of `port`
/// (tail at the origin, port along +x, side +1 = its CCW side), written independently of the
/// ratio test: every square covering the triangle is developed column by column and checked
/// for consistency, every lattice point of the closed triangle but the two ends must be a
/// regular interior vertex, the far corner a singular vertex. Returns the far port (the edge
/// from s' towards (n-1, side·m), read off the developed square, not from σ), or -2 when the
/// triangle is not clean, -3 when that edge is not a port, -4 when the segment visits a face
/// twice.
int developTriangle(const QuadMesh& mesh, Halfedge port, int side, int n, int m)
{
  constexpr int notClean = -2, notAPort = -3, faceTwice = -4;
  // Squares in reflected coordinates (i, j), j >= 0 away from the base; each known by its
  // bottom halfedge in the actual chart (running +x).
  const auto right = [&](Halfedge b)
  {
    const Halfedge o = mesh.opposite(QuadMesh::next(b));
    return o < 0 ? -1 : QuadMesh::next(o);
  };
  const auto away = [&](Halfedge b)
  {
    if (side > 0)
      return mesh.opposite(QuadMesh::next(QuadMesh::next(b)));
    const Halfedge o = mesh.opposite(b);
    return o < 0 ? -1 : QuadMesh::next(QuadMesh::next(o));
  };
  std::vector<std::vector<Halfedge>> squares(n);
  for (int i = 0; i < n; ++i)
  {
    const int height = (m * (i + 1) + n - 1) / n; // ceil
    // Square (0, 0) is the face beside the port on `side`: for side -1 the square below it.
    Halfedge b = i == 0 ? (side > 0 ? port : away(port)) : right(squares[i - 1][0]);
    for (int j = 0; j < height; ++j)
    {
      if (b < 0)
        return notClean;
      squares[i].push_back(b);
      if (j + 1 < height)
        b = away(b);
    }
    if (i > 0)
      for (size_t j = 0; j < std::min(squares[i - 1].size(), squares[i].size()); ++j)
        if (right(squares[i - 1][j]) != squares[i][j])
          return notClean;
  }
  // Corner (i+1, j) and (i+1, j+1) of square (i, j), in reflected coordinates.
  const auto lowerRight = [&](Halfedge b)
  { return side > 0 ? mesh.tip(b) : mesh.tip(QuadMesh::next(b)); };
  const auto upperRight = [&](Halfedge b)
  { return side > 0 ? mesh.tip(QuadMesh::next(b)) : mesh.tip(b); };
  const auto vertexAt = [&](int x, int y)
  {
    const auto& column = squares[x - 1];
    return y < static_cast<int>(column.size()) ? lowerRight(column[y]) : upperRight(column[y - 1]);
  };
  for (int x = 1; x <= n; ++x)
    for (int y = 0; y * n <= m * x; ++y)
      if (!(x == n && y == m) && !mesh.isRegularInterior(vertexAt(x, y)))
        return notClean;
  const Vertex far = vertexAt(n, m);
  if (!mesh.isSingular(far))
    return notClean;
  // The edge from s' to (n-1, m) is a side of square (n-1, m-1).
  const Halfedge last = squares[n - 1][m - 1];
  const Vertex towards = side > 0 ? mesh.tail(QuadMesh::prev(last)) : mesh.tail(last);
  Halfedge farPort = -1;
  for (int k = 0; k < 4; ++k)
  {
    const Halfedge h = QuadMesh::halfedge(QuadMesh::faceOf(last), k);
    if (mesh.tail(h) == far && mesh.tip(h) == towards)
      farPort = h;
    else if (mesh.tail(h) == towards && mesh.tip(h) == far)
      farPort = mesh.opposite(h);
  }
  if (farPort < 0 || !mesh.isPort(farPort))
    return notAPort;
  // Squares whose interior the open segment crosses.
  std::set<ql::Face> faces;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < static_cast<int>(squares[i].size()); ++j)
      if (j * n < m * (i + 1) && (j + 1) * n > m * i &&
        !faces.insert(QuadMesh::faceOf(squares[i][j])).second)
        return faceTwice;
  return farPort;
}

/// Every candidate by explicit development: all ports, both sides, all 1 <= m <= n while the
/// straight line from the port stays on regular interior vertices; then union of both ends,
/// no self-loops, and per port pair the shortest base (then offset, then left side).
std::set<CandidateKey> bruteForceCandidates(const QuadMesh& mesh)
{
  std::set<CandidateKey> discovered;
  for (Halfedge p = 0; p < mesh.numberOfHalfedges(); ++p)
  {
    if (!mesh.isPort(p))
      continue;
    // Longest n: the base leg's vertices (1..n, 0) are regular interior.
    int longest = 0;
    for (Halfedge h = p; mesh.isRegularInterior(mesh.tip(h)) && longest < 4 * mesh.numberOfFaces();
         h = mesh.straightStep(h))
      ++longest;
    for (const int side : { 1, -1 })
      for (int n = 1; n <= longest; ++n)
        for (int m = 1; m <= n; ++m)
        {
          const int far = developTriangle(mesh, p, side, n, m);
          if (far >= 0 && far != p)
            discovered.emplace(std::min(p, far), std::max(p, far), n, m, side);
        }
  }
  std::set<CandidateKey> result;
  std::set<std::pair<Halfedge, Halfedge>> pairs;
  for (const CandidateKey& k : discovered) // ordered by pair, n, m, then side (-1 first)
  {
    const auto pair = std::make_pair(std::get<0>(k), std::get<1>(k));
    if (pairs.count(pair))
      continue;
    // Prefer the left segment over a right one with the same (n, m).
    CandidateKey chosen = k;
    const CandidateKey left{ pair.first, pair.second, std::get<2>(k), std::get<3>(k), 1 };
    if (discovered.count(left))
      chosen = left;
    pairs.insert(pair);
    result.insert(chosen);
  }
  return result;
}

ql::PortGraph build(const ql::PolygonMesh& polygons, double epsilon = 0.0)
{
  const QuadMesh mesh = ql::toQuadMesh(polygons);
  ql::PortGraphOptions options;
  options.epsilon = epsilon;
  return ql::buildPortGraph(mesh, options);
}
} // namespace

//------------------------------------------------------------------------------
// The σ / σ⁻¹ convention, worked out on paper. Points (x, y) of a 10×10 grid with the holes
// H1 = [1,3]² and H2 = [6,8]×[5,7]:
//
//   y=7  . . . . . . o-----o . .     s' = (6,5): bottom-left corner of H2, ports -x and -y
//                    | H2  |         t  = (8,5): bottom-right corner of H2, ports +x and -y
//   y=5  . . . . . . s'----t . .
//                   /:     :
//   y=3  . o---s--+-v------w . .     s  = (3,3): top-right corner of H1, ports +x and +y
//          | H1|                     v  = (6,3), w = (8,3) on the trace s -> +x
//   y=1  . o---o . . . . . . . .
//        0 1 2 3 4 5 6 7 8 9
//
// Walking the trace of port s->(4,3) (along +x), its left side is +y. At n = 3 (v) the trace of
// s'->(6,4) arrives from the left at step m = 2: ratio 2/3, first hit, accepted. The
// hypotenuse leaves s' towards s, within 45° of -x, i.e. σ⁻¹(s'->(6,4)) = s'->(5,5): a port.
// At n = 5 (w) the trace of t->(8,4) arrives at step 2: ratio 2/5 < 2/3, accepted; it needs
// σ⁻¹(t->(8,4)) = t->(7,5), which runs along H2's bottom side: a boundary edge, so the
// candidate is dropped. With σ and σ⁻¹ swapped, the first would be dropped and a wrong
// candidate to t->(9,5) kept.
TEST(PortGraph, SigmaConventionOnTwoHoles)
{
  const ql::PolygonMesh polygons = ql::test::twoHoles();
  const QuadMesh mesh = ql::toQuadMesh(polygons);
  const auto point = [&](int x, int y)
  {
    for (int v = 0; v < static_cast<int>(polygons.points.size()); ++v)
      if (polygons.points[v].x() == x && polygons.points[v].y() == y)
        return v;
    return -1;
  };
  const auto halfedge = [&](int x0, int y0, int x1, int y1)
  {
    for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
      if (mesh.tail(h) == point(x0, y0) && mesh.tip(h) == point(x1, y1))
        return h;
    return -1;
  };
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::checkPortGraph(mesh, graph);
  const Halfedge fromS = halfedge(3, 3, 4, 3);
  const Halfedge toSPrime = halfedge(6, 5, 5, 5);
  bool foundExpected = false;
  for (const ql::PortGraphEdge& e : graph.edges)
  {
    if (e.inBaseComplex)
      continue;
    const bool sToSPrime = std::minmax(e.portA, e.portB) == std::minmax(fromS, toSPrime);
    if (sToSPrime)
    {
      foundExpected = true;
      EXPECT_EQ(e.base, 3);
      EXPECT_EQ(e.offset, 2);
      EXPECT_EQ(e.side, 1);
      EXPECT_FALSE(e.isDiagonal);
    }
    // Nothing joins s's +x port to t.
    if (e.portA == fromS || e.portB == fromS)
      EXPECT_TRUE(e.vertexA != point(8, 5) && e.vertexB != point(8, 5));
  }
  EXPECT_TRUE(foundExpected);
  EXPECT_GE(graph.statistics.droppedNotAPort, 1);
  EXPECT_EQ(bruteForceCandidates(mesh), candidatesOf(graph));
}

//------------------------------------------------------------------------------
TEST(PortGraph, CandidatesEqualExplicitDevelopment)
{
  for (const auto& [name, polygons] : ql::test::portGraphTestMeshes())
  {
    SCOPED_TRACE(name);
    const QuadMesh mesh = ql::toQuadMesh(polygons);
    const ql::PortGraph graph = ql::buildPortGraph(mesh);
    ASSERT_NO_THROW(ql::checkPortGraph(mesh, graph));
    EXPECT_EQ(bruteForceCandidates(mesh), candidatesOf(graph));
    EXPECT_EQ(graph.statistics.droppedOther, 0);
  }
}

//------------------------------------------------------------------------------
TEST(PortGraph, BaseComplexIsAPerfectMatchingInsideG)
{
  for (const auto& [name, polygons] : ql::test::portGraphTestMeshes())
  {
    SCOPED_TRACE(name);
    const QuadMesh mesh = ql::toQuadMesh(polygons);
    const ql::TraceSet traces = ql::traceSeparatrices(mesh);
    const ql::PortGraph graph = ql::buildPortGraph(mesh, traces);
    EXPECT_EQ(graph.numberOfBaseEdges, static_cast<int>(traces.uniqueSeparatrices().size()));
    std::vector<int> covered(graph.numberOfNodes(), 0);
    for (int id = 0; id < graph.numberOfBaseEdges; ++id)
    {
      const ql::PortGraphEdge& e = graph.edges[id];
      EXPECT_TRUE(e.inBaseComplex);
      EXPECT_EQ(e.base, traces.traces[e.trace].length());
      EXPECT_EQ(e.weight(10.0), e.base);
      ++covered[e.nodeA];
      ++covered[e.nodeB];
    }
    EXPECT_EQ(std::count(covered.begin(), covered.end(), 1), graph.numberOfNodes());
  }
}

//------------------------------------------------------------------------------
TEST(PortGraph, CubeHasOnlyB) // straight traces along the 12 cube edges, nothing crosses them
{
  const ql::PortGraph graph = build(ql::makeSubdividedCube(3));
  EXPECT_EQ(graph.numberOfPorts(), 24);
  EXPECT_EQ(graph.numberOfBaseEdges, 12);
  EXPECT_EQ(graph.edges.size(), 12u);
  EXPECT_EQ(graph.numberOfVirtualNodes(), 0);
}

//------------------------------------------------------------------------------
TEST(PortGraph, TorusWithoutSingularityIsEmpty)
{
  const ql::PortGraph graph = build(ql::makeTorusGrid(6, 5, 2));
  EXPECT_EQ(graph.numberOfNodes(), 0);
  EXPECT_TRUE(graph.edges.empty());
}

//------------------------------------------------------------------------------
TEST(PortGraph, HelicesAndFaceTwiceOnTwistedTorus)
{
  const QuadMesh mesh = ql::toQuadMesh(ql::test::twistedTorusWithSingularities(9, 7, 2));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::checkPortGraph(mesh, graph);
  EXPECT_EQ(graph.numberOfPorts(), 16); // two valence-3 and two valence-5 vertices
  EXPECT_EQ(graph.numberOfVirtualNodes(), 0);
  EXPECT_GT(graph.edges.size(), static_cast<size_t>(graph.numberOfBaseEdges));
  const ql::PortGraphStatistics& s = graph.statistics;
  EXPECT_GT(s.hits, 0);
  EXPECT_GT(s.ratioRejects, 0);
  EXPECT_GT(s.droppedFaceTwice + s.helixDrops, 0) << "no helix effect: pick another twist";
  EXPECT_EQ(s.droppedOther, 0);
}

//------------------------------------------------------------------------------
TEST(PortGraph, EpsilonReductionKeepsBAndShrinksG)
{
  for (const auto& [name, polygons] : ql::test::portGraphTestMeshes())
  {
    SCOPED_TRACE(name);
    const QuadMesh mesh = ql::toQuadMesh(polygons);
    const ql::PortGraph full = ql::buildPortGraph(mesh);
    ql::PortGraphOptions options;
    options.epsilon = 1e-9; // below any ratio difference of these small meshes
    EXPECT_EQ(candidatesOf(ql::buildPortGraph(mesh, options)), candidatesOf(full));
    options.epsilon = 0.2;
    const ql::PortGraph reduced = ql::buildPortGraph(mesh, options);
    ql::checkPortGraph(mesh, reduced);
    EXPECT_EQ(reduced.numberOfBaseEdges, full.numberOfBaseEdges);
    const std::set<CandidateKey> all = candidatesOf(full), kept = candidatesOf(reduced);
    EXPECT_TRUE(std::includes(all.begin(), all.end(), kept.begin(), kept.end()));
    EXPECT_EQ(all.size() - kept.size(), static_cast<size_t>(reduced.statistics.epsilonDrops));
    // The shortest candidate of every (port, side) group survives.
    std::map<std::pair<int, int>, std::pair<int, int>> shortest;
    for (const ql::PortGraphEdge& e : full.edges)
      if (!e.inBaseComplex)
        for (const int node : { e.nodeA, e.nodeB })
        {
          auto [it, inserted] =
            shortest.emplace(std::make_pair(node, e.side), std::make_pair(e.base, e.offset));
          if (!inserted)
            it->second = std::min(it->second, std::make_pair(e.base, e.offset));
        }
    for (const auto& [group, nm] : shortest)
    {
      bool survives = false;
      for (const ql::PortGraphEdge& e : reduced.edges)
        survives = survives ||
          (!e.inBaseComplex && e.side == group.second &&
            (e.nodeA == group.first || e.nodeB == group.first) &&
            std::make_pair(e.base, e.offset) == nm);
      EXPECT_TRUE(survives) << "node " << group.first << " side " << group.second;
    }
  }
  // Near-equal ratios exist on the twisted torus: something is dropped there.
  int drops = 0;
  for (const auto& [name, polygons] : ql::test::portGraphTestMeshes())
    drops += build(polygons, 0.2).statistics.epsilonDrops;
  EXPECT_GT(drops, 0);
}

//------------------------------------------------------------------------------
TEST(PortGraph, DeterministicAndWeights)
{
  const ql::PortGraph a = build(ql::test::manyHoles()), b = build(ql::test::manyHoles());
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (size_t k = 0; k < a.edges.size(); ++k)
  {
    EXPECT_EQ(a.edges[k].portA, b.edges[k].portA);
    EXPECT_EQ(a.edges[k].portB, b.edges[k].portB);
    EXPECT_EQ(a.edges[k].pieces.size(), b.edges[k].pieces.size());
    EXPECT_DOUBLE_EQ(a.edges[k].weight(2.5), a.edges[k].base + 2.5 * a.edges[k].offset);
  }
  EXPECT_GT(a.statistics.diagonals, 0);
  EXPECT_GT(a.edges.size(), static_cast<size_t>(a.numberOfBaseEdges));
}

//------------------------------------------------------------------------------
TEST(PortGraph, CheckerCatchesBrokenGraphs)
{
  const QuadMesh mesh = ql::toQuadMesh(ql::test::manyHoles());
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ASSERT_NO_THROW(ql::checkPortGraph(mesh, graph));
  ql::PortGraph broken = graph;
  broken.edges.back().pieces.pop_back(); // no longer reaches vertexB
  EXPECT_THROW(ql::checkPortGraph(mesh, broken), std::logic_error);
  broken = graph;
  broken.edges.erase(broken.edges.begin()); // a port without B edge
  broken.numberOfBaseEdges -= 1;
  EXPECT_THROW(ql::checkPortGraph(mesh, broken), std::logic_error);
  broken = graph;
  std::swap(broken.edges.back().pieces.front(), broken.edges.back().pieces.back());
  EXPECT_THROW(ql::checkPortGraph(mesh, broken), std::logic_error);
}
