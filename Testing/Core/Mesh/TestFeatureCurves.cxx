#include "Mesh/FeatureCurves.h"
#include "Mesh/FeatureCut.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace
{

/// The point at (i, j, 0) of a planar generated grid.
int gridPoint(const ql::PolygonMesh& grid, int i, int j)
{
  for (size_t p = 0; p < grid.points.size(); ++p)
    if (grid.points[p] == ql::Vec3(i, j, 0))
      return static_cast<int>(p);
  throw std::logic_error("no grid point at (" + std::to_string(i) + ", " + std::to_string(j) + ")");
}

/// The invariants of any FeatureCurves: every feature edge in exactly one curve, curves are
/// chains of consecutive halfedges, open curves run from corner to corner through non-corners,
/// closed curves hold no corner, and the counts agree with the flags.
void expectConsistentCurves(const ql::QuadMesh& mesh, const ql::FeatureCurves& features)
{
  int flaggedHalfedges = 0;
  for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (features.isFeatureHalfedge[h])
    {
      ++flaggedHalfedges;
      ASSERT_FALSE(mesh.isBoundaryHalfedge(h)) << "halfedge " << h;
      EXPECT_TRUE(features.isFeatureHalfedge[mesh.opposite(h)]);
      EXPECT_GE(features.curveOfHalfedge[h], 0) << "halfedge " << h << " is in no curve";
    }
    else
      EXPECT_EQ(features.curveOfHalfedge[h], -1);
  EXPECT_EQ(flaggedHalfedges, 2 * features.numberOfFeatureEdges);
  int corners = 0;
  for (char c : features.isCorner)
    corners += c;
  EXPECT_EQ(corners, features.numberOfCorners);

  int edgesInCurves = 0;
  for (size_t c = 0; c < features.curves.size(); ++c)
  {
    const ql::FeatureCurve& curve = features.curves[c];
    const size_t n = curve.halfedges.size();
    ASSERT_GT(n, 0u);
    ASSERT_EQ(curve.vertices.size(), curve.closed ? n : n + 1);
    edgesInCurves += static_cast<int>(n);
    for (size_t i = 0; i < n; ++i)
    {
      const ql::Halfedge h = curve.halfedges[i];
      EXPECT_EQ(features.curveOfHalfedge[h], static_cast<int>(c));
      EXPECT_EQ(mesh.tail(h), curve.vertices[i]);
      EXPECT_EQ(mesh.tip(h), curve.vertices[(i + 1) % curve.vertices.size()]);
      const bool isEnd = !curve.closed && i == 0;
      EXPECT_EQ(bool(features.isCorner[curve.vertices[i]]), isEnd)
        << "curve " << c << " point " << i;
    }
    if (!curve.closed)
      EXPECT_TRUE(features.isCorner[curve.vertices.back()]);
  }
  EXPECT_EQ(edgesInCurves, features.numberOfFeatureEdges);
}

/// The invariants of a cut: a valid quad mesh with the same faces, every feature edge a boundary
/// edge on both sides, every other edge as before, copies mapped to their input vertex.
void expectConsistentCut(const ql::QuadMesh& mesh,
  const ql::FeatureCurves& features,
  const ql::FeatureCut& cut)
{
  const ql::QuadMesh cutMesh = cut.mesh(); // throws on a non-manifold result
  ASSERT_EQ(cutMesh.numberOfFaces(), mesh.numberOfFaces());
  EXPECT_EQ(cut.numberOfUncutFeatureEdges, 0); // no isolated feature edge in these tests
  EXPECT_EQ(cutMesh.numberOfVertices(), mesh.numberOfVertices() + cut.numberOfAddedVertices);
  for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
  {
    EXPECT_EQ(cut.inputVertex[cutMesh.tail(h)], mesh.tail(h));
    const bool shouldBeBoundary = mesh.isBoundaryHalfedge(h) || features.isFeatureHalfedge[h];
    EXPECT_EQ(cutMesh.isBoundaryHalfedge(h), shouldBeBoundary) << "halfedge " << h;
    if (!shouldBeBoundary)
      EXPECT_EQ(cutMesh.opposite(h), mesh.opposite(h));
  }
}

ql::FeatureCurves findAndCheck(const ql::PolygonMesh& input, const ql::FeatureOptions& options)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(input);
  ql::FeatureCurves features = ql::findFeatureCurves(mesh, input.points, options);
  expectConsistentCurves(mesh, features);
  expectConsistentCut(mesh, features, ql::cutAlongFeatureCurves(mesh, features));
  return features;
}

} // namespace

TEST(FeatureCurves, CubeHasTwelveCreasesAndEightCorners)
{
  const int k = 4;
  const ql::PolygonMesh cube = ql::makeSubdividedCube(k);
  const ql::FeatureCurves features = findAndCheck(cube, {});
  EXPECT_EQ(features.numberOfFeatureEdges, 12 * k);
  EXPECT_EQ(features.curves.size(), 12u);
  EXPECT_EQ(features.numberOfCorners, 8);
  for (const ql::FeatureCurve& curve : features.curves)
  {
    EXPECT_FALSE(curve.closed);
    EXPECT_EQ(curve.halfedges.size(), static_cast<size_t>(k));
  }
  // Cut along all 12 creases, the cube falls apart into its 6 faces: 6 discs.
  const ql::QuadMesh mesh = ql::toQuadMesh(cube);
  const ql::QuadMesh cut = ql::cutAlongFeatureCurves(mesh, features).mesh();
  EXPECT_EQ(cut.numberOfVertices(), 6 * (k + 1) * (k + 1));
  EXPECT_EQ(cut.eulerCharacteristic(), 6);
  EXPECT_EQ(cut.boundaryLoops().size(), 6u);
}

TEST(FeatureCurves, FeatureAngleZeroTurnsDetectionOff)
{
  ql::FeatureOptions off;
  off.featureAngleDegrees = 0;
  const ql::FeatureCurves features = findAndCheck(ql::makeSubdividedCube(3), off);
  EXPECT_EQ(features.numberOfFeatureEdges, 0);
  EXPECT_TRUE(features.curves.empty());
  EXPECT_EQ(features.numberOfCorners, 0);
}

TEST(FeatureCurves, FoldedPlateHasOneCreaseAcrossTheThreshold)
{
  const int nx = 8, ny = 5, fold = 3;
  // The threshold is strict: a 40° fold is a feature at 35°, not at 45°.
  const ql::PolygonMesh plate = ql::makeFoldedPlate(nx, ny, fold, 40.0);
  const ql::FeatureCurves features = findAndCheck(plate, {});
  ASSERT_EQ(features.curves.size(), 1u);
  EXPECT_EQ(features.numberOfFeatureEdges, ny);
  EXPECT_EQ(features.numberOfCorners, 2); // both ends on the plate's boundary
  for (ql::Vertex v : features.curves[0].vertices)
    EXPECT_EQ(plate.points[v], ql::Vec3(fold, plate.points[v].y(), 0)); // on the line x = fold
  ql::FeatureOptions coarse;
  coarse.featureAngleDegrees = 45;
  EXPECT_EQ(findAndCheck(plate, coarse).numberOfFeatureEdges, 0);

  // The cut separates the two flanges: two grids, every point of the crease doubled.
  const ql::QuadMesh mesh = ql::toQuadMesh(plate);
  const ql::FeatureCut cut = ql::cutAlongFeatureCurves(mesh, features);
  EXPECT_EQ(cut.numberOfAddedVertices, ny + 1);
  const ql::QuadMesh cutMesh = cut.mesh();
  EXPECT_EQ(cutMesh.eulerCharacteristic(), 2);
  EXPECT_EQ(cutMesh.boundaryLoops().size(), 2u);
  // The crease's inner points stay regular on both sides; its ends become convex corners of
  // both flanges (corners of the curve, so layout nodes, DESIGN §8).
  for (ql::Vertex v = 0; v < cutMesh.numberOfVertices(); ++v)
    EXPECT_EQ(cutMesh.isSingular(v),
      mesh.isSingular(cut.inputVertex[v]) || features.isCorner[cut.inputVertex[v]])
      << "cut vertex " << v;
}

TEST(FeatureCurves, SmoothSurfacesHaveNoFeatures)
{
  // The bent shell plate (radius 40) and a torus whose grid turns by 30° per step.
  EXPECT_EQ(findAndCheck(ql::makeShellPlateWithHoles(2), {}).numberOfFeatureEdges, 0);
  EXPECT_EQ(findAndCheck(ql::makeTorusGrid(24, 12), {}).numberOfFeatureEdges, 0);
}

TEST(FeatureCurves, UserSlitHasTwoDanglingEnds)
{
  const int n = 6;
  const ql::PolygonMesh grid = ql::makeGrid(n, n);
  ql::FeatureOptions options;
  options.featureAngleDegrees = 0;
  for (int i = 1; i < 4; ++i)
    options.userEdges.push_back({ gridPoint(grid, i, 3), gridPoint(grid, i + 1, 3) });
  const ql::FeatureCurves features = findAndCheck(grid, options);
  ASSERT_EQ(features.curves.size(), 1u);
  EXPECT_EQ(features.numberOfFeatureEdges, 3);
  EXPECT_EQ(features.numberOfCorners, 2);
  // A slit: its two inner points are doubled, its dangling ends are not.
  const ql::FeatureCut cut = ql::cutAlongFeatureCurves(ql::toQuadMesh(grid), features);
  EXPECT_EQ(cut.numberOfAddedVertices, 2);
  const ql::QuadMesh cutMesh = cut.mesh();
  EXPECT_EQ(cutMesh.eulerCharacteristic(), 0);
  EXPECT_EQ(cutMesh.boundaryLoops().size(), 2u);
}

TEST(FeatureCurves, IsolatedEdgeCannotBeOpened)
{
  // One feature edge with two dangling ends: no vertex to split, the cut leaves it closed and
  // says so.
  const ql::PolygonMesh grid = ql::makeGrid(4, 4);
  const ql::QuadMesh mesh = ql::toQuadMesh(grid);
  ql::FeatureOptions options;
  options.featureAngleDegrees = 0;
  options.userEdges = { { gridPoint(grid, 2, 1), gridPoint(grid, 2, 2) } };
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, grid.points, options);
  EXPECT_EQ(features.curves.size(), 1u);
  EXPECT_EQ(features.numberOfCorners, 2);
  const ql::FeatureCut cut = ql::cutAlongFeatureCurves(mesh, features);
  EXPECT_EQ(cut.numberOfAddedVertices, 0);
  EXPECT_EQ(cut.numberOfUncutFeatureEdges, 1);
  // Two edges in a row are a slit: its middle point splits and both edges open.
  options.userEdges.push_back({ gridPoint(grid, 2, 2), gridPoint(grid, 2, 3) });
  const ql::FeatureCut slit =
    ql::cutAlongFeatureCurves(mesh, ql::findFeatureCurves(mesh, grid.points, options));
  EXPECT_EQ(slit.numberOfAddedVertices, 1);
  EXPECT_EQ(slit.numberOfUncutFeatureEdges, 0);
}

TEST(FeatureCurves, TurnsAndJunctionsAreCorners)
{
  const int n = 8;
  const ql::PolygonMesh grid = ql::makeGrid(n, n);
  ql::FeatureOptions turn;
  turn.featureAngleDegrees = 0;
  // An L: (1,1) → (3,1) → (3,3); at (3,1) one side has 1 face, the other 3.
  turn.userEdges = { { gridPoint(grid, 1, 1), gridPoint(grid, 2, 1) },
    { gridPoint(grid, 2, 1), gridPoint(grid, 3, 1) },
    { gridPoint(grid, 3, 1), gridPoint(grid, 3, 2) },
    { gridPoint(grid, 3, 2), gridPoint(grid, 3, 3) } };
  const ql::FeatureCurves l = findAndCheck(grid, turn);
  EXPECT_EQ(l.curves.size(), 2u);
  EXPECT_EQ(l.numberOfCorners, 3);
  EXPECT_TRUE(l.isCorner[gridPoint(grid, 3, 1)]);

  // A plus around (4,4): four arms of two edges, one junction and four dangling ends.
  ql::FeatureOptions plus;
  plus.featureAngleDegrees = 0;
  const int c = 4;
  for (int d = 0; d < 2; ++d)
  {
    plus.userEdges.push_back({ gridPoint(grid, c + d, c), gridPoint(grid, c + d + 1, c) });
    plus.userEdges.push_back({ gridPoint(grid, c - d, c), gridPoint(grid, c - d - 1, c) });
    plus.userEdges.push_back({ gridPoint(grid, c, c + d), gridPoint(grid, c, c + d + 1) });
    plus.userEdges.push_back({ gridPoint(grid, c, c - d), gridPoint(grid, c, c - d - 1) });
  }
  const ql::FeatureCurves p = findAndCheck(grid, plus);
  EXPECT_EQ(p.numberOfFeatureEdges, 8);
  EXPECT_EQ(p.curves.size(), 4u);
  EXPECT_EQ(p.numberOfCorners, 5);
  // The junction splits into four copies (one per quadrant), the arms' inner points in two.
  const ql::FeatureCut cut = ql::cutAlongFeatureCurves(ql::toQuadMesh(grid), p);
  EXPECT_EQ(cut.numberOfAddedVertices, 3 + 4);
}

TEST(FeatureCurves, ClosedLoopWithoutCorner)
{
  // A meridian of the torus grid given by the user: a closed curve, straight in the grid and
  // turning 30° per step in space (below the corner angle), so without corner.
  const int nu = 24, nv = 12;
  const ql::PolygonMesh torus = ql::makeTorusGrid(nu, nv);
  const ql::QuadMesh mesh = ql::toQuadMesh(torus);
  // Walk a grid line from vertex 0 by straight steps until it closes.
  ql::FeatureOptions options;
  options.featureAngleDegrees = 0;
  const ql::Halfedge start = mesh.outgoing(0)[0];
  ql::Halfedge h = start;
  do
  {
    options.userEdges.push_back({ mesh.tail(h), mesh.tip(h) });
    h = mesh.straightStep(h);
  } while (h != start);
  const ql::FeatureCurves features = findAndCheck(torus, options);
  ASSERT_EQ(features.curves.size(), 1u);
  EXPECT_TRUE(features.curves[0].closed);
  EXPECT_EQ(features.numberOfCorners, 0);
  const ql::QuadMesh cut = ql::cutAlongFeatureCurves(mesh, features).mesh();
  EXPECT_EQ(cut.eulerCharacteristic(), 0); // a cylinder
  EXPECT_EQ(cut.boundaryLoops().size(), 2u);
}

TEST(FeatureCurves, UserEdgeThatIsNoEdgeIsAnError)
{
  const ql::PolygonMesh grid = ql::makeGrid(3, 3);
  const ql::QuadMesh mesh = ql::toQuadMesh(grid);
  ql::FeatureOptions options;
  const int a = gridPoint(grid, 1, 1), b = gridPoint(grid, 2, 1), c = gridPoint(grid, 2, 2);
  options.userEdges = { { a, b }, { a, c } }; // a–c is a diagonal
  try
  {
    ql::findFeatureCurves(mesh, grid.points, options);
    FAIL() << "expected InvalidFeatureEdgeError";
  }
  catch (const ql::InvalidFeatureEdgeError& error)
  {
    EXPECT_NE(
      std::string(error.what())
        .find("feature edge 1 (points " + std::to_string(a) + " and " + std::to_string(c) + ")"),
      std::string::npos)
      << error.what();
  }
  // A boundary pair is skipped, not an error.
  options.userEdges = { { gridPoint(grid, 0, 0), gridPoint(grid, 1, 0) } };
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, grid.points, options);
  EXPECT_EQ(features.numberOfSkippedUserEdges, 1);
  EXPECT_EQ(features.numberOfFeatureEdges, 0);
}

namespace
{
/// The feature edges of `features` as sorted point pairs.
std::set<std::pair<int, int>> featureEdgeSet(const ql::QuadMesh& mesh,
  const ql::FeatureCurves& features)
{
  std::set<std::pair<int, int>> edges;
  for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (features.isFeatureHalfedge[h])
      edges.insert({ std::min(mesh.tail(h), mesh.tip(h)), std::max(mesh.tail(h), mesh.tip(h)) });
  return edges;
}
} // namespace

TEST(FeatureCut, DanglingEndsAreContinuedStraightToTheBoundary)
{
  // A user crease on x = 4 from the bottom boundary to (4, 3), dangling there: continued
  // straight up to the top boundary, so that the cut splits the plate in two without a 360°
  // slit end (a boundary vertex of valence 4 in the cut mesh).
  const ql::PolygonMesh grid = ql::makeGrid(8, 6);
  const ql::QuadMesh mesh = ql::toQuadMesh(grid);
  ql::FeatureOptions options;
  options.featureAngleDegrees = 0;
  for (int j = 0; j < 3; ++j)
    options.userEdges.push_back({ gridPoint(grid, 4, j), gridPoint(grid, 4, j + 1) });
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, grid.points, options);
  std::set<std::pair<int, int>> expected;
  for (int j = 3; j < 6; ++j)
  {
    const int a = gridPoint(grid, 4, j), b = gridPoint(grid, 4, j + 1);
    expected.insert({ std::min(a, b), std::max(a, b) });
  }
  std::set<std::pair<int, int>> extensions;
  for (const auto& e : ql::danglingEndExtensions(mesh, features))
    extensions.insert({ std::min(e[0], e[1]), std::max(e[0], e[1]) });
  EXPECT_EQ(extensions, expected);

  const ql::FeatureCurves extended = ql::withDanglingEndsExtended(mesh, grid.points, features);
  expectConsistentCurves(mesh, extended);
  EXPECT_EQ(extended.numberOfFeatureEdges, 6);
  const ql::QuadMesh cut = ql::cutAlongFeatureCurves(mesh, extended).mesh();
  EXPECT_EQ(cut.boundaryLoops().size(), 2u); // two plates
  for (ql::Vertex v = 0; v < cut.numberOfVertices(); ++v)
    if (cut.isBoundaryVertex(v))
      EXPECT_LE(cut.valence(v), 3) << "cut vertex " << v << " is a slit end";
  // Without the continuation the dangling end is a slit end of valence 4.
  const ql::QuadMesh slit = ql::cutAlongFeatureCurves(mesh, features).mesh();
  EXPECT_EQ(slit.boundaryLoops().size(), 1u);
  EXPECT_EQ(slit.valence(gridPoint(grid, 4, 3)), 4);
}

TEST(FeatureCut, IsolatedFeatureEdgeIsContinuedBothWaysAndCut)
{
  const ql::PolygonMesh grid = ql::makeGrid(6, 6);
  const ql::QuadMesh mesh = ql::toQuadMesh(grid);
  ql::FeatureOptions options;
  options.featureAngleDegrees = 0;
  options.userEdges.push_back({ gridPoint(grid, 3, 2), gridPoint(grid, 3, 3) });
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, grid.points, options);
  EXPECT_EQ(ql::cutAlongFeatureCurves(mesh, features).numberOfUncutFeatureEdges, 1);
  const ql::FeatureCurves extended = ql::withDanglingEndsExtended(mesh, grid.points, features);
  EXPECT_EQ(extended.numberOfFeatureEdges, 6); // the whole line x = 3
  const ql::FeatureCut cut = ql::cutAlongFeatureCurves(mesh, extended);
  EXPECT_EQ(cut.numberOfUncutFeatureEdges, 0);
  EXPECT_EQ(cut.mesh().boundaryLoops().size(), 2u);
  // Nothing dangles: nothing to continue, the curves come back unchanged.
  EXPECT_TRUE(ql::danglingEndExtensions(mesh, extended).empty());
  EXPECT_EQ(featureEdgeSet(mesh, ql::withDanglingEndsExtended(mesh, grid.points, extended)),
    featureEdgeSet(mesh, extended));
}

TEST(FeatureCurves, ExcludedEdgesAreNoFeatureEdges)
{
  // The crease of a 40° fold minus its first two edges (given in either order): one shorter
  // curve, its new end a dangling end (a corner); excluding edges that are no feature changes
  // nothing.
  const int nx = 8, ny = 5, fold = 3;
  const ql::PolygonMesh plate = ql::makeFoldedPlate(nx, ny, fold, 40.0);
  const ql::FeatureCurves all = findAndCheck(plate, {});
  ASSERT_EQ(all.curves.size(), 1u);
  const std::vector<ql::Vertex>& crease = all.curves[0].vertices;
  ql::FeatureOptions options;
  options.excludedEdges = { { crease[0], crease[1] }, { crease[2], crease[1] }, { 0, 1 } };
  const ql::FeatureCurves rest = findAndCheck(plate, options);
  ASSERT_EQ(rest.curves.size(), 1u);
  EXPECT_EQ(rest.numberOfFeatureEdges, ny - 2);
  EXPECT_FALSE(rest.isCorner[crease[0]]);
  EXPECT_TRUE(rest.isCorner[crease[2]]);
  // Excluded user edges are excluded too.
  options.featureAngleDegrees = 0;
  options.userEdges = { { crease[0], crease[1] }, { crease[3], crease[4] } };
  // (one isolated edge left, which the cut could not open: not findAndCheck)
  EXPECT_EQ(
    ql::findFeatureCurves(ql::toQuadMesh(plate), plate.points, options).numberOfFeatureEdges, 1);
}
