// sharpenCreases (CreaseSharpening.h) on a ridge whose two sides flatten away from their 40°
// crease, as in TestSharpEdgeGuard.cxx: an output mesh whose crease points sit at the crease's
// input vertices but whose quads beside it are wide averages the flatter sides into their normals
// (the crease edges below 35°, though they lie exactly on the crease). The pass moves the free
// points of those quads until every crease edge is at 36° or more, the crease points stay and
// every point stays on the surface; an output whose crease is sharp already is left as it is.
#include "Remesh/CreaseSharpening.h"
#include "Remesh/SharpEdgeGuard.h"
#include "Remesh/SurfaceSmoothing.h"

#include "RidgeMesh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
using namespace ql::test::ridge;

constexpr int outColumns = 6, outRows = 4, creaseColumn = 3;

struct Remesh
{
  ql::PolygonMesh mesh;
  std::vector<ql::SurfacePoint> where;
  std::vector<char> movable;
  int rows = outRows;
};

/// Columns at x = -3, -1.5, -w, 0, w, 1.5, 3 (the crease at 0), rows at the input's y = 0, 0.25 ..
/// 1, so that the crease edges are input edges (`split`: 8 rows at 0, 0.125 .. 1, so that each
/// is half of one, as where the glue splits a curve edge); the crease points stay.
Remesh remesh(const Ridge& r, double w, bool split = false, double outer = 1.5)
{
  const double xs[outColumns + 1] = { -3, -outer, -w, 0, w, outer, 3 };
  Remesh m;
  m.rows = split ? 2 * outRows : outRows;
  const double step = split ? strip / 2 : strip;
  for (int j = 0; j <= m.rows; ++j)
    for (int i = 0; i <= outColumns; ++i)
    {
      m.where.push_back(at(xs[i], step * j));
      m.mesh.points.push_back(ql::evaluateSurface(r.mesh, r.positions, m.where.back()));
      m.movable.push_back(i != creaseColumn);
    }
  const auto id = [](int i, int j) { return j * (outColumns + 1) + i; };
  for (int j = 0; j < m.rows; ++j)
    for (int i = 0; i < outColumns; ++i)
      m.mesh.polygons.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  return m;
}

double smallestCreaseAngle(const Remesh& m)
{
  double smallest = 180;
  for (int j = 0; j < m.rows; ++j)
  {
    const auto& f = m.mesh.polygons[j * outColumns + creaseColumn - 1];
    const auto& g = m.mesh.polygons[j * outColumns + creaseColumn];
    smallest = std::min(smallest,
      ql::SharpEdgeGuard::dihedralDegrees(
        { f[0], f[1], f[2], f[3] }, { g[0], g[1], g[2], g[3] }, m.mesh.points));
  }
  return smallest;
}
} // namespace

TEST(CreaseSharpening, QuadsBesideABluntCreaseEdgeNarrowUntilItIsSharp)
{
  const Ridge r = ridge();
  const ql::FeatureCurves features = ql::findFeatureCurves(r.mesh, r.positions);
  ASSERT_EQ(features.numberOfFeatureEdges, rows); // the crease at x = 0 alone
  Remesh m = remesh(r, 0.75);
  ASSERT_LT(smallestCreaseAngle(m), 35.0) << "wide quads beside the crease should blunt it";
  const std::vector<ql::Vec3> before = m.mesh.points;
  const ql::CreaseSharpening result =
    ql::sharpenCreases(r.mesh, r.positions, features, { m.mesh, m.where, m.movable }, 35);
  EXPECT_EQ(result.creaseEdges, outRows);
  EXPECT_EQ(result.blunt, outRows);
  EXPECT_EQ(result.sharpened, outRows);
  EXPECT_GT(result.moves, 0);
  EXPECT_GE(smallestCreaseAngle(m), 36.0);
  for (size_t v = 0; v < m.where.size(); ++v)
  {
    EXPECT_LT(
      (m.mesh.points[v] - ql::evaluateSurface(r.mesh, r.positions, m.where[v])).norm(), 1e-12);
    if (!m.movable[v])
      EXPECT_EQ(m.mesh.points[v], before[v]); // the crease points stayed
  }
}

TEST(CreaseSharpening, HalvesOfASplitCreaseEdgeAreSharpenedToo)
{
  // Every other crease point inside an input crease edge: the output edges on it are halves of
  // it, on the crease all the same (they were left blunt when only whole input edges counted).
  const Ridge r = ridge();
  const ql::FeatureCurves features = ql::findFeatureCurves(r.mesh, r.positions);
  Remesh m = remesh(r, 0.75, true);
  ASSERT_LT(smallestCreaseAngle(m), 35.0);
  const ql::CreaseSharpening result =
    ql::sharpenCreases(r.mesh, r.positions, features, { m.mesh, m.where, m.movable }, 35);
  EXPECT_EQ(result.creaseEdges, 2 * outRows);
  EXPECT_EQ(result.blunt, 2 * outRows);
  EXPECT_EQ(result.sharpened, 2 * outRows);
  EXPECT_GE(smallestCreaseAngle(m), 36.0);
  // An edge across the crease, from one of its points to a point beside it, lies on no input
  // edge: not a crease edge (the non-crease columns are never counted).
  Remesh wide = remesh(r, 0.75, true);
  for (char& movable : wide.movable)
    movable = 0;
  EXPECT_EQ(
    ql::sharpenCreases(r.mesh, r.positions, features, { wide.mesh, wide.where, wide.movable }, 35)
      .creaseEdges,
    2 * outRows);
}

TEST(CreaseSharpening, ASharpCreaseIsLeftAsItIs)
{
  const Ridge r = ridge();
  const ql::FeatureCurves features = ql::findFeatureCurves(r.mesh, r.positions);
  Remesh m = remesh(r, 0.25); // the quads beside the crease are the input's columns
  ASSERT_GT(smallestCreaseAngle(m), 39.5);
  const std::vector<ql::Vec3> before = m.mesh.points;
  const ql::CreaseSharpening result =
    ql::sharpenCreases(r.mesh, r.positions, features, { m.mesh, m.where, m.movable }, 35);
  EXPECT_EQ(result.creaseEdges, outRows);
  EXPECT_EQ(result.blunt, 0);
  EXPECT_EQ(result.moves, 0);
  EXPECT_EQ(m.mesh.points, before);
}

TEST(CreaseSharpening, BeyondItsAllowancesTheSpreadOfTheMeshHolds)
{
  // Allowances that hold every quad's area exactly as it is: the first rounds cannot move
  // anything. The later rounds, held to the spread of the mesh instead, still sharpen the crease
  // by narrowing its quads (columns 2, 0.25, 0.75, 0.75, 0.25, 2 wide: the crease's quads may
  // narrow down to the smallest, their neighbours widen up to the largest), and the area's p1
  // and p99 and the aspect ratio's p99 stay.
  const Ridge r = ridge();
  const ql::FeatureCurves features = ql::findFeatureCurves(r.mesh, r.positions);
  Remesh m = remesh(r, 0.75, false, 1.0);
  ASSERT_LT(smallestCreaseAngle(m), 35.0);
  const auto spread = [&]
  {
    std::vector<double> areas, aspects;
    for (const std::vector<int>& q : m.mesh.polygons)
    {
      const auto& p = m.mesh.points;
      const double area = 0.5 * (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]).norm();
      double longest = 0, perimeter = 0;
      for (int c = 0; c < 4; ++c)
      {
        const double length = (p[q[(c + 1) & 3]] - p[q[c]]).norm();
        longest = std::max(longest, length);
        perimeter += length;
      }
      areas.push_back(area);
      aspects.push_back(longest * perimeter / (4 * area));
    }
    std::sort(areas.begin(), areas.end());
    std::sort(aspects.begin(), aspects.end());
    const size_t n = areas.size();
    return std::array<double, 2>{ areas[n * 99 / 100] / areas[n / 100], aspects[n * 99 / 100] };
  };
  const std::array<double, 2> before = spread();
  const ql::CreaseSharpening held = ql::sharpenCreases(
    r.mesh, r.positions, features, { m.mesh, m.where, m.movable }, 35, 1.0, 1.0, 1.0, 1.0, 1.0);
  EXPECT_EQ(held.blunt, outRows);
  EXPECT_EQ(held.sharpened, outRows);
  EXPECT_GE(smallestCreaseAngle(m), 36.0);
  const std::array<double, 2> after = spread();
  EXPECT_LE(after[0], before[0] * (1 + 1e-12));
  EXPECT_LE(after[1], before[1] * (1 + 1e-12));
  for (const std::vector<int>& q : m.mesh.polygons)
    EXPECT_GE(ql::quadScaledJacobian(
                m.mesh.points[q[0]], m.mesh.points[q[1]], m.mesh.points[q[2]], m.mesh.points[q[3]]),
      0.2);
}
