// The patch remesher (DESIGN §6): on the B layout of every generated mesh, and on a layout with
// a diagonal, the output is a valid quad mesh with patches × K² faces, the input's χ, boundary
// loops and singular valences, lying on the input surface; two runs are identical.
#include "BaseComplex/BaseComplex.h"
#include "Layout/LayoutCheck.h"
#include "Mesh/FeatureCurves.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "Remesh/PatchRemesher.h"

#include "BaseComplexChecks.h"
#include "PolyominoCells.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <map>

using ql::test::cellFace;
using ql::test::P;

namespace
{
/// Distance from p to the triangle abc (closest point by region, Ericson §5.1.5).
double distanceToTriangle(const ql::Vec3& p,
  const ql::Vec3& a,
  const ql::Vec3& b,
  const ql::Vec3& c)
{
  const ql::Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return ap.norm();
  const ql::Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const ql::Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

/// Every invariant of DESIGN §6 on the remeshed output of `layout`. The input quads must be
/// planar for the distance check (true for every generated mesh).
void expectRemeshInvariants(const ql::PolygonMesh& input,
  const ql::QuadMesh& mesh,
  const ql::Layout& layout,
  int k,
  bool checkDistance = true)
{
  ql::RemeshOptions options;
  options.sizing = ql::RemeshSizing::UniformGrid;
  options.resolution = k;
  const ql::RemeshResult result = ql::remeshLayout(mesh, input.points, layout, options);
  ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed) << result.message;
  const ql::ValidationReport report = ql::validateQuadMesh(result.mesh);
  ASSERT_TRUE(report.isValid()) << report.summary();
  EXPECT_EQ(static_cast<int>(result.mesh.polygons.size()),
    result.remeshedPatches * k * k + result.passedThroughFaces);
  EXPECT_EQ(result.passedThroughFaces, 0);
  EXPECT_EQ(result.remeshedPatches, static_cast<int>(layout.patches.size()));
  EXPECT_EQ(result.patchOfFace.size(), result.mesh.polygons.size());
  EXPECT_EQ(result.patchUv.size(), result.mesh.points.size());
  const ql::QuadMesh output = ql::toQuadMesh(result.mesh);
  EXPECT_EQ(output.eulerCharacteristic(), mesh.eulerCharacteristic());
  EXPECT_EQ(output.boundaryLoops().size(), mesh.boundaryLoops().size());
  EXPECT_EQ(ql::test::singularValenceHistogram(output), ql::test::singularValenceHistogram(mesh));
  if (checkDistance)
  {
    Eigen::AlignedBox3d box;
    for (const ql::Vec3& p : input.points)
      box.extend(p);
    const double tolerance = 1e-9 * box.diagonal().norm();
    double worst = 0;
    for (const ql::Vec3& p : result.mesh.points)
    {
      double best = 1e300;
      for (const auto& q : input.polygons)
      {
        const ql::Vec3 &a = input.points[q[0]], &b = input.points[q[1]], &c = input.points[q[2]],
                       &d = input.points[q[3]];
        best = std::min({ best, distanceToTriangle(p, a, b, c), distanceToTriangle(p, a, c, d) });
      }
      worst = std::max(worst, best);
    }
    EXPECT_LE(worst, tolerance);
  }
  const ql::RemeshResult again = ql::remeshLayout(mesh, input.points, layout, options);
  EXPECT_EQ(again.mesh.polygons, result.mesh.polygons);
  ASSERT_EQ(again.mesh.points.size(), result.mesh.points.size());
  for (size_t i = 0; i < result.mesh.points.size(); ++i)
    EXPECT_EQ(again.mesh.points[i], result.mesh.points[i]) << "point " << i;
}

ql::Layout layoutOfBaseComplex(const ql::QuadMesh& mesh)
{
  const ql::BaseComplex bc = ql::extractBaseComplex(mesh);
  return ql::buildLayout(mesh, ql::layoutLinesOfBaseComplex(mesh, bc.traces));
}

std::vector<std::pair<std::string, ql::PolygonMesh>> generatedMeshes()
{
  std::vector<std::pair<std::string, ql::PolygonMesh>> meshes;
  for (int k = 1; k <= 4; ++k)
    meshes.emplace_back("cube" + std::to_string(k), ql::makeSubdividedCube(k));
  std::vector<std::pair<int, int>> l, stairs;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (i < 2 || j < 2)
        l.emplace_back(i, j);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 2 * (4 - i / 2); ++j)
      stairs.emplace_back(i, j);
  meshes.emplace_back("L", ql::makePolyomino(l));
  meshes.emplace_back("staircase", ql::makePolyomino(stairs));
  meshes.emplace_back("gridWithHole", ql::makeGridWithSquareHole(6, 2));
  for (int valence : { 2, 3, 5, 8 })
    meshes.emplace_back("sector" + std::to_string(valence), ql::makeSectorDisk(valence, 3));
  meshes.emplace_back("cubeWithSplitFace", ql::makeCubeWithSplitFace(4));
  meshes.emplace_back("shellPlate", ql::makeShellPlateWithHoles(1));
  return meshes;
}
} // namespace

TEST(PatchRemesher, BaseComplexLayoutsOfGeneratedMeshes)
{
  for (const auto& [name, polygons] : generatedMeshes())
    for (int k : { 1, 3, 9 })
    {
      SCOPED_TRACE(name + " K=" + std::to_string(k));
      const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
      const ql::Layout layout = layoutOfBaseComplex(mesh);
      ASSERT_TRUE(ql::checkLayout(mesh, layout).isValid());
      // Valence 2 sectors bend out of the plane: their quads are not planar.
      expectRemeshInvariants(polygons, mesh, layout, k, name != "sector2");
    }
}

TEST(PatchRemesher, CubeHasSixPatchesOfKSquared)
{
  const ql::PolygonMesh polygons = ql::makeSubdividedCube(3);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  ql::RemeshOptions options;
  options.sizing = ql::RemeshSizing::UniformGrid; // K = 9, the default K
  const ql::RemeshResult result =
    ql::remeshLayout(mesh, polygons.points, layoutOfBaseComplex(mesh), options);
  ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed);
  EXPECT_EQ(result.mesh.polygons.size(), 6u * 81u);
  EXPECT_EQ(result.mesh.points.size(), 6u * 81u + 2u); // F = 486, E = 972, V = E - F + 2
  // The grid is regular: neighbouring points 3/9 apart on a cube of side 3.
  for (const auto& q : result.mesh.polygons)
    EXPECT_NEAR((result.mesh.points[q[0]] - result.mesh.points[q[1]]).norm(), 1.0 / 3.0, 1e-12);
}

TEST(PatchRemesher, ChordSizingOfACubeReproducesItsGrid)
{
  // DESIGN §7's witness: at the input's own edge length, every chord of the cube's six 3×3
  // patches gets the chord's length in edges, so the sized remesh has the input's 54 faces,
  // and the smoothing keeps the regular grid (every quad a unit square, scaled Jacobian 1).
  const ql::PolygonMesh polygons = ql::makeSubdividedCube(3);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const ql::RemeshResult result =
    ql::remeshLayout(mesh, polygons.points, layoutOfBaseComplex(mesh));
  ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed);
  EXPECT_EQ(result.numberOfChords, 3);
  EXPECT_DOUBLE_EQ(result.edgeLength, 1.0);
  for (const auto& [n1, n2] : result.patchGrid)
  {
    EXPECT_EQ(n1, 3);
    EXPECT_EQ(n2, 3);
  }
  EXPECT_EQ(result.mesh.polygons.size(), 54u);
  EXPECT_GE(result.smoothing.worstQualityAfter, result.smoothing.worstQualityBefore);
  for (const auto& q : result.mesh.polygons)
    EXPECT_NEAR(ql::quadScaledJacobian(result.mesh.points[q[0]],
                  result.mesh.points[q[1]],
                  result.mesh.points[q[2]],
                  result.mesh.points[q[3]]),
      1.0,
      1e-6);
}

TEST(PatchRemesher, TargetFaceCountIsMet)
{
  const ql::PolygonMesh polygons = ql::makeSubdividedCube(4);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  ql::RemeshOptions options;
  options.sizing = ql::RemeshSizing::TargetFaceCount;
  options.targetFaces = 600; // 6 patches of 10×10
  const ql::RemeshResult result =
    ql::remeshLayout(mesh, polygons.points, layoutOfBaseComplex(mesh), options);
  ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed);
  EXPECT_EQ(result.mesh.polygons.size(), 600u);
  const ql::ValidationReport report = ql::validateQuadMesh(result.mesh);
  EXPECT_TRUE(report.isValid()) << report.summary();
}

TEST(PatchRemesher, TorusWithoutSingularityPassesThrough)
{
  const ql::PolygonMesh polygons = ql::makeTorusGrid(8, 5);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const ql::RemeshResult result =
    ql::remeshLayout(mesh, polygons.points, layoutOfBaseComplex(mesh));
  EXPECT_EQ(result.status, ql::RemeshStatus::PassedThrough);
  EXPECT_NE(result.message.find("no singular vertex"), std::string::npos);
  EXPECT_EQ(result.mesh.polygons.size(), polygons.polygons.size());
  EXPECT_EQ(result.mesh.points, polygons.points);
}

namespace
{
/// The Z shape (PolyominoCells.h) with the diagonal A(2,2)-B(4,4) and the separatrices x = 2
/// (y 0..2) and x = 4 (y 4..6): 4 valid patches, two of them with a diagonal side.
///
///   6       +-------+-------+
///           |       |       |
///   4       +-------B       +
///           |     / |
///   2 +-----A   /   |
///     |     | /     |
///   0 +-----+-------+
ql::PolygonMesh zShape(std::vector<ql::SelectedLine>& lines)
{
  ql::PolygonMesh polygons = ql::test::makeZShape();
  ql::SelectedLine diagonal, left, right;
  diagonal.pieces = { { cellFace(polygons, 2, 2), P(0, 0), P(1, 1) },
    { cellFace(polygons, 3, 3), P(0, 0), P(1, 1) } };
  for (int y = 0; y < 2; ++y)
  {
    left.pieces.push_back({ cellFace(polygons, 1, y), P(1, 0), P(1, 1) });
    left.pieces.push_back({ cellFace(polygons, 2, y), P(0, 0), P(0, 1) });
  }
  for (int y = 4; y < 6; ++y)
  {
    right.pieces.push_back({ cellFace(polygons, 3, y), P(1, 0), P(1, 1) });
    right.pieces.push_back({ cellFace(polygons, 4, y), P(0, 0), P(0, 1) });
  }
  lines = { diagonal, left, right };
  return polygons;
}
} // namespace

TEST(PatchRemesher, DiagonalLayoutIsRemeshedConforming)
{
  std::vector<ql::SelectedLine> lines;
  const ql::PolygonMesh polygons = zShape(lines);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const ql::Layout layout = ql::buildLayout(mesh, lines);
  ASSERT_TRUE(ql::checkLayout(mesh, layout).isValid());
  for (int k : { 2, 5, 9 })
  {
    SCOPED_TRACE(k);
    expectRemeshInvariants(polygons, mesh, layout, k);
  }
  // The diagonal's samples are shared: points on the line y = x between A and B occur once.
  ql::RemeshOptions options;
  options.sizing = ql::RemeshSizing::UniformGrid;
  options.resolution = 4;
  const ql::RemeshResult result = ql::remeshLayout(mesh, polygons.points, layout, options);
  int onDiagonal = 0;
  for (const ql::Vec3& p : result.mesh.points)
    onDiagonal += std::abs(p.x() - p.y()) < 1e-12 && p.x() > 2 - 1e-12 && p.x() < 4 + 1e-12;
  EXPECT_EQ(onDiagonal, 5); // A, B and K - 1 = 3 samples
}

TEST(PatchRemesher, InvalidLayoutIsRefused)
{
  std::vector<ql::SelectedLine> lines;
  const ql::PolygonMesh polygons = zShape(lines);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  lines.pop_back(); // without x = 4 (y 4..6) the top patch has 6 corners
  const ql::Layout layout = ql::buildLayout(mesh, lines);
  EXPECT_FALSE(ql::checkLayout(mesh, layout).isValid());
  const ql::RemeshResult result = ql::remeshLayout(mesh, polygons.points, layout);
  EXPECT_EQ(result.status, ql::RemeshStatus::InvalidLayout);
  EXPECT_NE(result.message.find("patch"), std::string::npos);
  EXPECT_TRUE(result.mesh.polygons.empty());
}

TEST(PatchRemesher, UserFeatureEdgesAreKeptByTheUncutSmoothing)
{
  // A line the user names on a flat face of the cube (a weld line, say: no dihedral angle) is
  // kept at feature angle 0: remesh points near it snap onto it and stay. 5 x 5 per 4 x 4 face
  // puts no grid column on x = 1 by itself (0.8 and 1.6), so the control has none there.
  const int k = 4;
  const ql::PolygonMesh polygons = ql::makeSubdividedCube(k);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  std::vector<std::pair<double, ql::Vertex>> line; // the top face's points on x = 1, by y
  for (size_t p = 0; p < polygons.points.size(); ++p)
    if (polygons.points[p].x() == 1 && polygons.points[p].z() == k)
      line.emplace_back(polygons.points[p].y(), static_cast<ql::Vertex>(p));
  std::sort(line.begin(), line.end());
  ASSERT_EQ(line.size(), static_cast<size_t>(k + 1));
  ql::RemeshOptions options;
  options.sizing = ql::RemeshSizing::TargetFaceCount;
  options.targetFaces = 6 * 25;
  options.featureAngleDegrees = 0;
  const auto pointsOnTheLine = [&](const ql::RemeshResult& result)
  {
    int count = 0;
    for (const ql::Vec3& p : result.mesh.points)
      count += std::abs(p.x() - 1) < 1e-9 && std::abs(p.z() - k) < 1e-9;
    return count;
  };
  const ql::Layout layout = layoutOfBaseComplex(mesh);
  const ql::RemeshResult without = ql::remeshLayout(mesh, polygons.points, layout, options);
  ASSERT_EQ(without.status, ql::RemeshStatus::Remeshed) << without.message;
  EXPECT_EQ(pointsOnTheLine(without), 0);
  for (size_t i = 0; i + 1 < line.size(); ++i)
    options.userFeatureEdges.push_back({ line[i].second, line[i + 1].second });
  const ql::RemeshResult with = ql::remeshLayout(mesh, polygons.points, layout, options);
  ASSERT_EQ(with.status, ql::RemeshStatus::Remeshed) << with.message;
  EXPECT_EQ(with.mesh.polygons.size(), without.mesh.polygons.size());
  EXPECT_GE(pointsOnTheLine(with), 6); // a whole grid column: 5 segments, 6 points
  EXPECT_TRUE(ql::validateQuadMesh(with.mesh).isValid());
  // A pair that is no edge of the mesh is refused, naming it.
  options.userFeatureEdges.push_back({ line[0].second, line[2].second });
  EXPECT_THROW(
    ql::remeshLayout(mesh, polygons.points, layout, options), ql::InvalidFeatureEdgeError);
}
