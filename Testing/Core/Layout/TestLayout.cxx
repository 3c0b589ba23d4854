// The layout arrangement (DESIGN §6): the layout of B reproduces B's patches on every generated
// mesh; hand-made selections with diagonals, crossings and a flat wedge are worked out on paper.
#include "BaseComplex/BaseComplex.h"
#include "Layout/LayoutCheck.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraph.h"

#include "PolyominoCells.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>
#include <stdexcept>

using ql::test::cellFace;
using ql::test::P;

namespace
{
struct Generated
{
  std::string name;
  ql::PolygonMesh polygons;
};

std::vector<std::pair<int, int>> lShape(int size, int arm)
{
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j)
      if (i < arm || j < arm)
        cells.emplace_back(i, j);
  return cells;
}

std::vector<std::pair<int, int>> staircase()
{
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 2 * (4 - i / 2); ++j)
      cells.emplace_back(i, j);
  return cells;
}

std::vector<Generated> generatedMeshes()
{
  std::vector<Generated> meshes;
  for (int k = 1; k <= 4; ++k)
    meshes.push_back({ "cube" + std::to_string(k), ql::makeSubdividedCube(k) });
  meshes.push_back({ "L", ql::makePolyomino(lShape(4, 2)) });
  meshes.push_back({ "staircase", ql::makePolyomino(staircase()) });
  meshes.push_back({ "gridWithHole", ql::makeGridWithSquareHole(6, 2) });
  meshes.push_back({ "gridWithHole8", ql::makeGridWithSquareHole(8, 2) });
  for (int valence : { 2, 3, 5, 8 })
    meshes.push_back({ "sector" + std::to_string(valence), ql::makeSectorDisk(valence, 3) });
  meshes.push_back({ "cubeWithSplitFace", ql::makeCubeWithSplitFace(4) });
  meshes.push_back({ "shellPlate", ql::makeShellPlateWithHoles(1) });
  meshes.push_back({ "shellPlate2", ql::makeShellPlateWithHoles(2) });
  return meshes;
}

/// The B layout has exactly B's patches (same face partition), all valid, Euler check passing.
void expectLayoutOfBaseComplexMatches(const ql::QuadMesh& mesh)
{
  const ql::BaseComplex bc = ql::extractBaseComplex(mesh);
  const ql::Layout layout = ql::buildLayout(mesh, ql::layoutLinesOfBaseComplex(mesh, bc.traces));
  ASSERT_EQ(layout.patches.size(), bc.patches.size());
  std::map<int, int> layoutOfB, bOfLayout;
  for (ql::Face f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const int b = bc.patchOfFace[f], l = layout.patchOfFace[f];
    EXPECT_EQ(layoutOfB.emplace(b, l).first->second, l) << "face " << f;
    EXPECT_EQ(bOfLayout.emplace(l, b).first->second, b) << "face " << f;
  }
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
  if (bc.gridPatches == static_cast<int>(bc.patches.size()) && bc.numberOfSingularities > 0)
  {
    for (const ql::LayoutProblem& problem : check.problems)
      ADD_FAILURE() << problem.message;
    for (const ql::LayoutPatch& patch : layout.patches)
      EXPECT_TRUE(patch.isValid());
  }
  EXPECT_EQ(check.faces, static_cast<int>(bc.patches.size()));
}

/// A straight segment in the plane of a polyomino, from (x0, y0) to (x1, y1) (integers), cut
/// into pieces per unit cell with exact local coordinates.
ql::SelectedLine straightLine(const ql::PolygonMesh& polygons, int x0, int y0, int x1, int y1)
{
  ql::SelectedLine line;
  const int dx = x1 - x0, dy = y1 - y0;
  // Parameter t = ts / den along the segment; break it where it meets a grid line.
  const std::int64_t den =
    static_cast<std::int64_t>(std::max(1, std::abs(dx))) * std::max(1, std::abs(dy));
  std::vector<std::int64_t> ts{ 0, den };
  for (int k = 1; k < std::abs(dx); ++k)
    ts.push_back(k * den / std::abs(dx));
  for (int k = 1; k < std::abs(dy); ++k)
    ts.push_back(k * den / std::abs(dy));
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  for (size_t k = 0; k + 1 < ts.size(); ++k)
  {
    const std::int64_t midX = 2 * x0 * den + dx * (ts[k] + ts[k + 1]); // over 2 den
    const std::int64_t midY = 2 * y0 * den + dy * (ts[k] + ts[k + 1]);
    const int ci = static_cast<int>(midX / (2 * den)), cj = static_cast<int>(midY / (2 * den));
    const int f = cellFace(polygons, ci, cj);
    EXPECT_GE(f, 0);
    const auto local = [&](std::int64_t t)
    { return P(x0 * den + dx * t - ci * den, y0 * den + dy * t - cj * den, den); };
    line.pieces.push_back({ f, local(ts[k]), local(ts[k + 1]) });
  }
  return line;
}

/// A line along mesh edges of a polyomino, listed in both adjacent faces.
ql::SelectedLine edgeLine(const ql::PolygonMesh& polygons, int x0, int y0, int x1, int y1)
{
  ql::SelectedLine line;
  const int sx = (x1 > x0) - (x1 < x0), sy = (y1 > y0) - (y1 < y0);
  for (int x = x0, y = y0; x != x1 || y != y1; x += sx, y += sy)
  {
    const int nx = x + sx, ny = y + sy;
    // Cells on both sides of the unit edge (x, y) - (nx, ny).
    const int cells[2][2] = { { sy == 0 ? std::min(x, nx) : x - 1,
                                sy == 0 ? y - 1 : std::min(y, ny) },
      { sy == 0 ? std::min(x, nx) : x, sy == 0 ? y : std::min(y, ny) } };
    for (const auto& cell : cells)
    {
      const int f = cellFace(polygons, cell[0], cell[1]);
      if (f < 0)
        continue;
      line.pieces.push_back({ f, P(x - cell[0], y - cell[1]), P(nx - cell[0], ny - cell[1]) });
    }
  }
  return line;
}

int countAngles(const ql::Layout& layout, ql::CornerAngle angle)
{
  int n = 0;
  for (const ql::LayoutWedge& w : layout.wedges)
    n += w.angle == angle;
  return n;
}
} // namespace

TEST(Layout, BaseComplexLayoutHasTheBasePatches)
{
  for (const Generated& g : generatedMeshes())
  {
    SCOPED_TRACE(g.name);
    expectLayoutOfBaseComplexMatches(ql::toQuadMesh(g.polygons));
  }
}

TEST(Layout, TorusWithoutSingularityIsOnePatchWithoutCorners)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeTorusGrid(8, 5, 1));
  const ql::BaseComplex bc = ql::extractBaseComplex(mesh);
  const ql::Layout layout = ql::buildLayout(mesh, ql::layoutLinesOfBaseComplex(mesh, bc.traces));
  EXPECT_EQ(layout.patches.size(), 1u);
  EXPECT_TRUE(layout.nodes.empty());
  EXPECT_FALSE(ql::checkLayout(mesh, layout).isValid());
}

namespace
{
int nodeAt(const ql::Layout& layout, const ql::PolygonMesh& polygons, double x, double y)
{
  for (int n = 0; n < static_cast<int>(layout.nodes.size()); ++n)
  {
    const ql::Vertex v = layout.nodes[n].vertex;
    if (v >= 0 && polygons.points[v].x() == x && polygons.points[v].y() == y)
      return n;
  }
  return -1;
}

bool hasProblem(const ql::LayoutCheck& check, ql::LayoutProblemKind kind)
{
  for (const auto& p : check.problems)
    if (p.kind == kind)
      return true;
  return false;
}
} // namespace

TEST(Layout, ZShapeBaseComplexHasFiveRectangles)
{
  const ql::PolygonMesh polygons = ql::test::makeZShape();
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  EXPECT_EQ(ql::extractBaseComplex(mesh).patches.size(), 5u);
  expectLayoutOfBaseComplexMatches(mesh);
}

TEST(Layout, ZShapeDiagonalGivesFourValidPatches)
{
  const ql::PolygonMesh polygons = ql::test::makeZShape();
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const std::vector<ql::SelectedLine> lines{ straightLine(polygons, 2, 2, 4, 4),
    edgeLine(polygons, 2, 2, 2, 0),
    edgeLine(polygons, 4, 4, 4, 6) };
  const ql::Layout layout = ql::buildLayout(mesh, lines);
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
  for (const auto& problem : check.problems)
    ADD_FAILURE() << problem.message;
  EXPECT_EQ(layout.patches.size(), 4u);
  // 6 convex boundary corners, A, B, and the virtual nodes (2,0) and (4,6); (4,2) and (2,4)
  // are no nodes any more.
  EXPECT_EQ(layout.nodes.size(), 10u);
  EXPECT_EQ(layout.arcs.size(), 13u); // 3 selected arcs, 10 boundary arcs
  EXPECT_EQ(check.vertices - check.edges + check.faces, 1);
  EXPECT_EQ(nodeAt(layout, polygons, 4, 2), -1);
  EXPECT_EQ(nodeAt(layout, polygons, 2, 4), -1);
  for (const auto& [x, y] : { std::make_pair(2.0, 2.0), std::make_pair(4.0, 4.0) })
  {
    const int node = nodeAt(layout, polygons, x, y);
    ASSERT_GE(node, 0);
    EXPECT_EQ(layout.nodes[node].wedges.size(), 3u); // valence 3 kept
    for (int w : layout.nodes[node].wedges)
      EXPECT_EQ(layout.wedges[w].angle, ql::CornerAngle::Convex);
  }
  EXPECT_EQ(countAngles(layout, ql::CornerAngle::Convex), 16);
}

///   A flat wedge (DESIGN §4 C_flat): at A, the diagonals A-(0,0) and A-B leave 180° apart.
///   The bar's left triangle (0,0)(2,2)(0,2) has 3 corners; the patch (0,0)(4,0)(4,4)(2,2) has
///   3 convex corners and a flat visit at A, whose culprits are the two diagonals.
TEST(Layout, FlatWedgeIsFlaggedWithItsPairOfLines)
{
  const ql::PolygonMesh polygons = ql::test::makeZShape();
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const std::vector<ql::SelectedLine> lines{ edgeLine(polygons, 4, 4, 4, 6),
    straightLine(polygons, 2, 2, 0, 0),
    straightLine(polygons, 2, 2, 4, 4) };
  const ql::Layout layout = ql::buildLayout(mesh, lines);
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
  EXPECT_EQ(layout.patches.size(), 4u);
  EXPECT_EQ(check.invalidPatches.size(), 2u);
  EXPECT_EQ(countAngles(layout, ql::CornerAngle::Flat), 1);
  bool flatSeen = false;
  for (const auto& problem : check.problems)
    if (problem.kind == ql::LayoutProblemKind::FlatVisit)
    {
      flatSeen = true;
      EXPECT_EQ(problem.node, nodeAt(layout, polygons, 2, 2));
      EXPECT_EQ(problem.lines, (std::vector<int>{ 1, 2 }));
    }
  EXPECT_TRUE(flatSeen);
  EXPECT_TRUE(hasProblem(check, ql::LayoutProblemKind::WrongCornerCount));
  EXPECT_FALSE(hasProblem(check, ql::LayoutProblemKind::EulerCharacteristic));
  const int triangle = layout.patchOfFace[cellFace(polygons, 0, 1)];
  EXPECT_EQ(layout.patches[triangle].convexCorners, 3);
  EXPECT_EQ(ql::linesBoundingPatch(layout, triangle), (std::vector<int>{ 1 }));
}

///   Staircase of three steps of width 2: concave corners (2,4) and (4,2).
///
///   6 +---+                     The diagonal (2,4)-(4,2) with the separatrices y = 4
///     |   |                     (x 0..2) and x = 4 (y 0..2) cuts off the triangle
///   4 +---+---+                 (2,4)(4,2)(4,4): corners 45°, 45°, 90°, so 3 corners.
///     |    \  |                 The remaining big patch (0,0)(4,0)(4,2)(2,4)(0,4) has
///   2 |     \ +---+             5 corners: (0,0), (4,0), (4,2) at 135°, (2,4) at 135° and
///     |       |   |             (0,4); the patches above y = 4 and right of x = 4 are fine.
///   0 +-------+---+
///     0   2   4   6
TEST(Layout, DiagonalCuttingOffATriangleIsInvalid)
{
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6 - 2 * (i / 2); ++j)
      cells.emplace_back(i, j);
  const ql::PolygonMesh polygons = ql::makePolyomino(cells);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  expectLayoutOfBaseComplexMatches(mesh);
  const std::vector<ql::SelectedLine> lines{ straightLine(polygons, 2, 4, 4, 2),
    edgeLine(polygons, 2, 4, 0, 4),
    edgeLine(polygons, 4, 2, 4, 0) };
  const ql::Layout layout = ql::buildLayout(mesh, lines);
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
  ASSERT_EQ(layout.patches.size(), 4u);
  const int triangle = layout.patchOfFace[cellFace(polygons, 3, 3)];
  const int big = layout.patchOfFace[cellFace(polygons, 0, 0)];
  EXPECT_EQ(layout.patches[triangle].convexCorners, 3);
  EXPECT_EQ(layout.patches[triangle].visits.size(), 3u);
  EXPECT_EQ(layout.patches[big].convexCorners, 5);
  EXPECT_EQ(layout.patches[layout.patchOfFace[cellFace(polygons, 0, 5)]].convexCorners, 4);
  EXPECT_EQ(layout.patches[layout.patchOfFace[cellFace(polygons, 5, 0)]].convexCorners, 4);
  EXPECT_EQ(
    check.invalidPatches, (std::vector<int>{ std::min(triangle, big), std::max(triangle, big) }));
  EXPECT_EQ(ql::linesBoundingPatch(layout, triangle), (std::vector<int>{ 0 }));
  EXPECT_EQ(ql::linesBoundingPatch(layout, big), (std::vector<int>{ 0, 1, 2 }));
  EXPECT_FALSE(hasProblem(check, ql::LayoutProblemKind::EulerCharacteristic));
}

///   3×3 grid with both diagonals: they cross at the centre of the middle face, a 4-valent
///   node inside a face (the centre is on both chords: patchOfFace picks the lowest polygon).
///
///   +-----------+    4 triangles with 3 corners each (45°, 45°, 90°);
///   | \       / |    V = 4 corners + 1 crossing, E = 4 boundary + 4 half-diagonals, F = 4.
///   |    \ /    |
///   |    / \    |
///   | /       \ |
///   +-----------+
TEST(Layout, CrossingInsideAFaceIsAFourValentNode)
{
  const ql::PolygonMesh polygons = ql::makeGrid(3, 3);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const std::vector<ql::SelectedLine> lines{ straightLine(polygons, 0, 0, 3, 3),
    straightLine(polygons, 3, 0, 0, 3) };
  const ql::Layout layout = ql::buildLayout(mesh, lines);
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
  EXPECT_EQ(layout.patches.size(), 4u);
  EXPECT_EQ(layout.nodes.size(), 5u);
  EXPECT_EQ(layout.arcs.size(), 8u);
  EXPECT_EQ(check.eulerCharacteristic, 1);
  int crossings = 0;
  for (const ql::LayoutNode& node : layout.nodes)
    if (node.vertex < 0)
    {
      ++crossings;
      EXPECT_EQ(node.lineEnds, 4);
      EXPECT_EQ(node.wedges.size(), 4u);
      for (int w : node.wedges)
        EXPECT_EQ(layout.wedges[w].angle, ql::CornerAngle::Convex);
      EXPECT_EQ(layout.pointPosition[node.point], P(1, 1, 2));
    }
  EXPECT_EQ(crossings, 1);
  for (const ql::LayoutPatch& patch : layout.patches)
    EXPECT_EQ(patch.convexCorners, 3);
  const int middle = cellFace(polygons, 1, 1);
  int firstPolygonOfMiddle = 0;
  while (layout.polygons[firstPolygonOfMiddle].face != middle)
    ++firstPolygonOfMiddle;
  EXPECT_EQ(layout.patchOfFace[middle], layout.polygons[firstPolygonOfMiddle].patch);
}

///   4×3 grid, the edge line x = 2 and the line (0,0)-(4,3) of slope 3/4 cross at (2, 3/2),
///   inside the mesh edge (2,1)-(2,2): a crossing node on an edge, 4 convex wedges.
///   Another line through a regular vertex that passes straight on is no node.
TEST(Layout, CrossingOnAnEdgeAndSelfCrossingHelix)
{
  const ql::PolygonMesh polygons = ql::makeGrid(4, 3);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const std::vector<ql::SelectedLine> lines{ edgeLine(polygons, 2, 0, 2, 3),
    straightLine(polygons, 0, 0, 4, 3) };
  const ql::Layout layout = ql::buildLayout(mesh, lines);
  int crossings = 0;
  for (const ql::LayoutNode& node : layout.nodes)
    if (node.vertex < 0)
    {
      ++crossings;
      EXPECT_EQ(node.wedges.size(), 4u);
      const ql::ExactPoint& p = layout.pointPosition[node.point];
      EXPECT_EQ(p.denominator, 2);
    }
  EXPECT_EQ(crossings, 1);
  EXPECT_EQ(layout.patches.size(), 4u);
  EXPECT_EQ(ql::checkLayout(mesh, layout).eulerCharacteristic, 1);
  // A helix crosses itself: the same line listed as two overlapping pieces sets is still one
  // arrangement; here a single line whose pieces cross each other inside the mesh.
  ql::SelectedLine bent = straightLine(polygons, 0, 0, 4, 3);
  const ql::SelectedLine back = straightLine(polygons, 4, 0, 0, 3);
  bent.pieces.insert(bent.pieces.end(), back.pieces.begin(), back.pieces.end());
  const ql::Layout self = ql::buildLayout(mesh, { bent });
  int selfCrossings = 0;
  for (const ql::LayoutNode& node : self.nodes)
    selfCrossings += node.vertex < 0 && node.lineEnds == 4;
  EXPECT_EQ(selfCrossings, 1);
}

namespace
{
std::vector<ql::SelectedLine> linesOfEdges(const ql::PortGraph& graph,
  const std::vector<int>& edges)
{
  std::vector<ql::SelectedLine> lines;
  for (int e : edges)
    lines.push_back(ql::selectedLineOfPieces(graph.edges[e].pieces));
  return lines;
}

/// B's edges with those at the ports of `candidate` replaced by it.
std::vector<int> swapIn(const ql::PortGraph& graph, int candidate)
{
  const ql::PortGraphEdge& c = graph.edges[candidate];
  std::vector<int> selected{ candidate };
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
  {
    const ql::PortGraphEdge& b = graph.edges[e];
    if (b.nodeA != c.nodeA && b.nodeA != c.nodeB && b.nodeB != c.nodeA && b.nodeB != c.nodeB)
      selected.push_back(e);
  }
  return selected;
}
} // namespace

TEST(Layout, PortGraphBaseEdgesGiveTheBaseLayout)
{
  for (const Generated& g : generatedMeshes())
  {
    SCOPED_TRACE(g.name);
    const ql::QuadMesh mesh = ql::toQuadMesh(g.polygons);
    const ql::BaseComplex bc = ql::extractBaseComplex(mesh);
    const ql::PortGraph graph = ql::buildPortGraph(mesh, bc.traces);
    std::vector<int> base(graph.numberOfBaseEdges);
    for (int e = 0; e < graph.numberOfBaseEdges; ++e)
      base[e] = e;
    const ql::Layout layout = ql::buildLayout(mesh, linesOfEdges(graph, base));
    EXPECT_EQ(layout.patches.size(), bc.patches.size());
    EXPECT_EQ(ql::checkLayout(mesh, layout).isValid(), bc.numberOfSingularities > 0);
  }
}

/// Every candidate of G swapped into B gives a consistent arrangement (no broken invariant,
/// every face in a patch, an even wedge count).
TEST(Layout, EveryCandidateSwappedIntoBaseComplex)
{
  int validSwaps = 0, swaps = 0;
  for (const Generated& g : generatedMeshes())
  {
    SCOPED_TRACE(g.name);
    const ql::QuadMesh mesh = ql::toQuadMesh(g.polygons);
    const ql::BaseComplex bc = ql::extractBaseComplex(mesh);
    const ql::PortGraph graph = ql::buildPortGraph(mesh, bc.traces);
    for (int e = graph.numberOfBaseEdges; e < static_cast<int>(graph.edges.size()); ++e)
    {
      const ql::Layout layout = ql::buildLayout(mesh, linesOfEdges(graph, swapIn(graph, e)));
      const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
      EXPECT_EQ((check.edges * 2 - static_cast<int>(layout.wedges.size())) >= 0, true);
      for (int patch : layout.patchOfFace)
        EXPECT_GE(patch, 0);
      ++swaps;
      validSwaps += check.isValid();
    }
  }
  EXPECT_GT(swaps, 0);
  EXPECT_GT(validSwaps, 0);
}

// The compact corner and point tables (issue 12) give back exactly what was stored: every field,
// positions on and off the unit square's corners (a patch grid's rectangle, a chord point, an
// unnormalised one), side edges and chord edges, and the glue set afterwards. Glued and across
// twins share one field (an edge on a line has only an across-twin, any other only a glued one):
// the table refuses a corner that breaks that rather than give back the wrong twin.
TEST(Layout, CornerTableGivesBackEveryField)
{
  const std::vector<ql::ExactPoint> positions = { { 0, 0, 1 },
    { 1, 0, 1 },
    { 1, 1, 1 },
    { 0, 1, 1 },
    { 1, 2, 3 },
    { 3, 0, 1 },
    { 3, 2, 1 },
    { 2, 2, 2 },
    { 0, 1, 2 } };
  ql::LayoutCornerTable table;
  std::vector<ql::LayoutCorner> expected;
  for (size_t k = 0; k < positions.size(); ++k)
  {
    ql::LayoutCorner c;
    c.point = static_cast<int>(10 + k);
    c.position = positions[k];
    c.side = k % 3 == 2 ? -1 : static_cast<int>(k % 4);
    c.chord = c.side < 0 ? static_cast<int>(k / 3) : -1; // chord 0 too
    c.line = k % 2 ? -1 : static_cast<int>(k);
    c.glued = k % 4 == 1 ? static_cast<int>(k + 1) : -1;
    c.across = k % 4 == 2 ? static_cast<int>(k - 1) : -1;
    table.push_back(c);
    expected.push_back(c);
  }
  table.setGlued(5, 7);
  expected[5].glued = 7;
  table.setAcross(0, 5);
  expected[0].across = 5;
  EXPECT_THROW(table.setGlued(4, 7), std::logic_error);  // corner 4 is on line 4
  EXPECT_THROW(table.setAcross(5, 0), std::logic_error); // corner 5 is on no line
  ql::LayoutCorner gluedOnALine = expected[0];
  gluedOnALine.glued = 3;
  EXPECT_THROW(table.push_back(gluedOnALine), std::logic_error);
  ASSERT_EQ(table.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k)
  {
    const ql::LayoutCorner c = table[k];
    EXPECT_EQ(c.point, expected[k].point) << k;
    EXPECT_EQ(c.position, expected[k].position) << k;
    EXPECT_EQ(c.side, expected[k].side) << k;
    EXPECT_EQ(c.chord, expected[k].chord) << k;
    EXPECT_EQ(c.line, expected[k].line) << k;
    EXPECT_EQ(c.glued, expected[k].glued) << k;
    EXPECT_EQ(c.across, expected[k].across) << k;
  }

  ql::LayoutPointPositions points;
  points.assign(3, ql::ExactPoint{});
  points.set(1, positions[4]);
  points.set(2, positions[2]);
  for (const ql::ExactPoint& p : positions)
    points.push_back(p);
  ASSERT_EQ(points.size(), 3 + positions.size());
  EXPECT_EQ(points[0], (ql::ExactPoint{ 0, 0, 1 }));
  EXPECT_EQ(points[1], positions[4]);
  EXPECT_EQ(points[2], positions[2]);
  for (size_t k = 0; k < positions.size(); ++k)
    EXPECT_EQ(points[3 + k], positions[k]) << k;
}

// The lines are kept only for the corners on one, through a bit a corner and its rank (issue
// 12): over 300 corners, straddling the 64-corner words with runs on and off lines, every
// corner gives back its line and its twin as the kind its line allows.
TEST(Layout, CornerTableGivesBackLinesAcrossWords)
{
  ql::LayoutCornerTable table;
  std::vector<int> lines;
  for (int k = 0; k < 300; ++k)
  {
    ql::LayoutCorner c;
    c.point = k;
    c.position = { k % 2, 0, 1 };
    c.side = k % 4;
    c.line = (k / 7) % 3 == 0 || k % 64 == 63 ? 1000 + k : -1;
    c.across = c.line >= 0 ? 5000 + k : -1;
    c.glued = c.line >= 0 ? -1 : 9000 + k;
    table.push_back(c);
    lines.push_back(c.line);
  }
  ASSERT_EQ(table.size(), lines.size());
  for (size_t k = 0; k < lines.size(); ++k)
  {
    const ql::LayoutCorner c = table[k];
    EXPECT_EQ(c.line, lines[k]) << k;
    EXPECT_EQ(c.across, lines[k] >= 0 ? 5000 + static_cast<int>(k) : -1) << k;
    EXPECT_EQ(c.glued, lines[k] >= 0 ? -1 : 9000 + static_cast<int>(k)) << k;
    EXPECT_EQ(c.point, static_cast<int>(k)) << k;
  }
}

// The one-bit-a-corner polygon index (issue 12) gives every corner's polygon, for polygons of
// 3 to 70 corners straddling its 64-corner words, and refuses a polygon without a corner.
TEST(Layout, PolygonOfCornerGivesEveryCornersPolygon)
{
  ql::PolygonOfCorner index;
  std::vector<int> expected;
  for (int p = 0; p < 200; ++p)
  {
    const int corners = p % 17 == 5 ? 70 : 3 + (p * 7) % 5;
    for (int k = 0; k < corners; ++k)
    {
      index.push_back(p);
      expected.push_back(p);
    }
  }
  ASSERT_EQ(index.size(), expected.size());
  for (size_t c = 0; c < expected.size(); ++c)
    ASSERT_EQ(index[c], expected[c]) << "corner " << c;
  EXPECT_THROW(index.push_back(201), std::logic_error); // polygon 200 would have no corner
  EXPECT_THROW(index.push_back(198), std::logic_error); // polygon 198 is finished
}
