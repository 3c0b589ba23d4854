// sharpenCreases (CreaseSharpening.h) on a ridge whose two sides flatten away from their 40°
// crease, as in TestSharpEdgeGuard.cxx: an output mesh whose crease points sit at the crease's
// input vertices but whose quads beside it are wide averages the flatter sides into their normals
// (the crease edges below 35°, though they lie exactly on the crease). The pass moves the free
// points of those quads until every crease edge is at 36° or more, the crease points stay and
// every point stays on the surface; an output whose crease is sharp already is left as it is.
#include "Remesh/CreaseSharpening.h"
#include "Remesh/SharpEdgeGuard.h"

#include "RidgeMesh.h"

#include <gtest/gtest.h>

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
Remesh remesh(const Ridge& r, double w, bool split = false)
{
  const double xs[outColumns + 1] = { -3, -1.5, -w, 0, w, 1.5, 3 };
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
