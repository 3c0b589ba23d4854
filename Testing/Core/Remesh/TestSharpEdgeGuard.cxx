// The sharp-edge guard of the smoothing (SmoothingOptions::sharpEdgeAngle, SharpEdgeGuard.h) on a
// ridge whose two sides flatten away from their crease (the crease 40°, a quad one strip wide
// beside it as placed): its crease points stay (as the glue's do), the quads beside the crease are
// squeezed to a quarter of the others' width, and the smoothing widens them, which averages the
// flatter surface into their normals. Unguarded, the crease falls below 35°; guarded, its edges
// stay at 36° or more, while the squeezed quads still widen. A mesh without staying points is
// smoothed as without the guard.
#include "Remesh/SharpEdgeGuard.h"
#include "Remesh/SurfaceSmoothing.h"

#include "RidgeMesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace ql::test::ridge;

/// The mesh to smooth: columns at x = -3, -2, -0.25, 0, 0.25, 2, 3 (the crease at 0, its quads
/// squeezed), rows at y = 0 .. 4; `movable` keeps the crease points (x = 0) where they are, and
/// the skewed point.
struct Remesh
{
  ql::PolygonMesh mesh;
  std::vector<ql::SurfacePoint> where;
  std::vector<char> movable;
  std::vector<std::array<int, 2>> creaseEdges; ///< faces beside each crease edge
};

constexpr int outColumns = 6, outRows = 4, creaseColumn = 3;

Remesh squeezed(const Ridge& r)
{
  static const double xs[outColumns + 1] = { -3, -2, -0.25, 0, 0.25, 2, 3 };
  Remesh m;
  for (int j = 0; j <= outRows; ++j)
    for (int i = 0; i <= outColumns; ++i)
    {
      // One skewed point that stays, far from the crease: the smoothing lets no element fall
      // below the worst one, which is then this one's (on a grid of rectangles nothing would move).
      const bool skewed = i == 1 && j == 2;
      m.where.push_back(skewed ? at(-2.6, 2.5) : at(xs[i], j));
      m.mesh.points.push_back(ql::evaluateSurface(r.mesh, r.positions, m.where.back()));
      m.movable.push_back(i != creaseColumn && !skewed);
    }
  const auto id = [](int i, int j) { return j * (outColumns + 1) + i; };
  for (int j = 0; j < outRows; ++j)
    for (int i = 0; i < outColumns; ++i)
      m.mesh.polygons.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  for (int j = 0; j < outRows; ++j)
    m.creaseEdges.push_back({ j * outColumns + creaseColumn - 1, j * outColumns + creaseColumn });
  return m;
}

std::array<int, 4> quad(const ql::PolygonMesh& mesh, int f)
{
  const auto& q = mesh.polygons[f];
  return { q[0], q[1], q[2], q[3] };
}

double smallestCreaseAngle(const Remesh& m)
{
  double smallest = 180;
  for (const auto& [f, g] : m.creaseEdges)
    smallest = std::min(smallest,
      ql::SharpEdgeGuard::dihedralDegrees(quad(m.mesh, f), quad(m.mesh, g), m.mesh.points));
  return smallest;
}

/// The width of the widest quad beside the crease (x of the points next to it).
double creaseQuadWidth(const Remesh& m)
{
  double widest = 0;
  for (int j = 0; j <= outRows; ++j)
    widest = std::max(widest, m.mesh.points[j * (outColumns + 1) + creaseColumn + 1].x());
  return widest;
}
} // namespace

TEST(SharpEdgeGuard, SmoothingKeepsACurvedCreaseSharp)
{
  const Ridge r = ridge();
  Remesh unguarded = squeezed(r), guarded = squeezed(r);
  const double start = smallestCreaseAngle(guarded);
  ASSERT_GT(start, 39.5);
  ASSERT_LT(start, 40.5);
  ql::SmoothingOptions options;
  ql::smoothOnSurface(
    r.mesh, r.positions, unguarded.mesh, unguarded.where, unguarded.movable, options, nullptr);
  // What the guard is for: widened, the quads beside the crease average the flatter sides.
  EXPECT_GT(creaseQuadWidth(unguarded), 0.75);
  EXPECT_LT(smallestCreaseAngle(unguarded), 35);

  options.sharpEdgeAngle = 35;
  const ql::SharpEdgeGuard guard(
    [&]
    {
      std::vector<std::array<int, 4>> quads;
      for (int f = 0; f < static_cast<int>(guarded.mesh.polygons.size()); ++f)
        quads.push_back(quad(guarded.mesh, f));
      return quads;
    }(),
    guarded.mesh.points,
    guarded.movable,
    options.sharpEdgeAngle);
  EXPECT_EQ(guard.numberOfEdges(), outRows); // the crease edges, not the boundary ones
  const ql::SmoothingResult result = ql::smoothOnSurface(
    r.mesh, r.positions, guarded.mesh, guarded.where, guarded.movable, options, nullptr);
  EXPECT_GT(result.moves, 0);
  EXPECT_GE(smallestCreaseAngle(guarded), 36.0);
  EXPECT_GT(creaseQuadWidth(guarded), 0.3) << "the squeezed quads should still widen";
  for (int j = 0; j <= outRows; ++j) // the crease points stayed
    EXPECT_EQ(guarded.mesh.points[j * (outColumns + 1) + creaseColumn].x(), 0.0);
  for (size_t v = 0; v < guarded.where.size(); ++v)
    EXPECT_LT(
      (guarded.mesh.points[v] - ql::evaluateSurface(r.mesh, r.positions, guarded.where[v])).norm(),
      1e-12);
}

TEST(SharpEdgeGuard, WithoutStayingPointsTheGuardChangesNothing)
{
  const Ridge r = ridge();
  Remesh with = squeezed(r), without = squeezed(r);
  std::fill(with.movable.begin(), with.movable.end(), 1);
  std::fill(without.movable.begin(), without.movable.end(), 1);
  ql::SmoothingOptions options;
  ql::smoothOnSurface(
    r.mesh, r.positions, without.mesh, without.where, without.movable, options, nullptr);
  options.sharpEdgeAngle = 35;
  ql::smoothOnSurface(r.mesh, r.positions, with.mesh, with.where, with.movable, options, nullptr);
  EXPECT_EQ(with.mesh.points, without.mesh.points);
  // Not because nothing moved: the smoothing did change the squeezed remesh.
  EXPECT_NE(without.mesh.points, squeezed(r).mesh.points);
}
