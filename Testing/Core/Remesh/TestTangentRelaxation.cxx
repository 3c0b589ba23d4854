// The global relaxation step of the smoothing (TangentRelaxation.h): on a flat grid with a
// fixed square rim its undamped solution is the regular grid, whatever the interior's start;
// a point with one direction moves along it only; fixed points stay.
#include "Remesh/TangentRelaxation.h"
#include "Remesh/WorkerPool.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace
{
struct Grid
{
  std::vector<ql::Vec3> points;
  std::vector<std::pair<int, int>> edges;
  std::vector<ql::TangentFrame> frames;
};

/// An n × n grid of the unit square (points row by row), interior points displaced by a fixed
/// pattern and free in the plane z = 0, rim points fixed.
Grid makeGrid(int n)
{
  Grid g;
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
    {
      const bool rim = i == 0 || j == 0 || i == n || j == n;
      const double dx = rim ? 0 : 0.3 * std::sin(1.7 * i + 2.3 * j) / n;
      const double dy = rim ? 0 : 0.3 * std::cos(0.9 * i - 1.3 * j) / n;
      g.points.emplace_back(double(i) / n + dx, double(j) / n + dy, 0.0);
      ql::TangentFrame frame;
      if (!rim)
      {
        frame.directions = 2;
        frame.first = ql::Vec3::UnitX();
        frame.second = ql::Vec3::UnitY();
      }
      g.frames.push_back(frame);
      if (i < n)
        g.edges.emplace_back(id(i, j), id(i + 1, j));
      if (j < n)
        g.edges.emplace_back(id(i, j), id(i, j + 1));
    }
  return g;
}
} // namespace

TEST(TangentRelaxation, FlatGridRelaxesToTheRegularGrid)
{
  const int n = 8;
  const Grid g = makeGrid(n);
  const std::vector<ql::Vec3> relaxed = ql::relaxInTangentPlanes(g.points, g.edges, g.frames, 1e-9);
  double worst = 0, before = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
    {
      const ql::Vec3 regular(double(i) / n, double(j) / n, 0.0);
      worst = std::max(worst, (relaxed[j * (n + 1) + i] - regular).norm());
      before = std::max(before, (g.points[j * (n + 1) + i] - regular).norm());
    }
  EXPECT_GT(before, 0.02) << "the start is not the regular grid";
  EXPECT_LT(worst, 1e-4) << "a thousandth of the grid spacing";
}

TEST(TangentRelaxation, DampingShortensTheStepAndFramesConstrainIt)
{
  const int n = 8;
  Grid g = makeGrid(n);
  const int centre = (n / 2) * (n + 1) + n / 2;
  g.frames[centre].directions = 1; // this one may only slide along x
  g.frames[centre].first = ql::Vec3::UnitX();
  g.frames[centre].second = ql::Vec3::Zero();
  const std::vector<ql::Vec3> free = ql::relaxInTangentPlanes(g.points, g.edges, g.frames, 1e-9);
  const std::vector<ql::Vec3> damped = ql::relaxInTangentPlanes(g.points, g.edges, g.frames, 10);
  EXPECT_DOUBLE_EQ(free[centre].y(), g.points[centre].y());
  EXPECT_NE(free[centre].x(), g.points[centre].x());
  double freeMove = 0, dampedMove = 0;
  for (size_t v = 0; v < g.points.size(); ++v)
  {
    EXPECT_EQ(free[v].z(), 0.0);
    if (g.frames[v].directions == 0)
      EXPECT_EQ(free[v], g.points[v]) << "fixed point " << v << " moved";
    freeMove += (free[v] - g.points[v]).norm();
    dampedMove += (damped[v] - g.points[v]).norm();
  }
  EXPECT_LT(dampedMove, 0.5 * freeMove);
}

TEST(TangentRelaxation, ThreadsGiveTheResultOfOneBitForBit)
{
  // 65² points: enough for the product to split over threads. Every k-th point slides along x
  // only, so the threads' ranges of unknowns fall at all kinds of offsets (a 2-direction point
  // whose two unknowns a range boundary split was updated by the wrong thread).
  for (int every = 3; every < 9; ++every)
  {
    Grid g = makeGrid(64);
    for (size_t v = 0; v < g.frames.size(); v += every)
      if (g.frames[v].directions == 2)
      {
        g.frames[v].directions = 1;
        g.frames[v].second = ql::Vec3::Zero();
      }
    const std::vector<ql::Vec3> one = ql::relaxInTangentPlanes(g.points, g.edges, g.frames, 0.1, 1);
    for (const int threads : { 2, 3 })
    {
      const std::vector<ql::Vec3> many =
        ql::relaxInTangentPlanes(g.points, g.edges, g.frames, 0.1, threads);
      ASSERT_EQ(one.size(), many.size());
      for (size_t v = 0; v < one.size(); ++v)
        ASSERT_EQ(one[v], many[v])
          << "point " << v << ", " << threads << " threads, every " << every;
      // The smoothing's relaxer borrows its pool of as many threads: the same bits.
      ql::WorkerPool pool(threads);
      const std::vector<ql::Vec3> borrowed =
        ql::TangentRelaxer(pool).relax(g.points, g.edges, g.frames, 0.1);
      ASSERT_EQ(one.size(), borrowed.size());
      for (size_t v = 0; v < one.size(); ++v)
        ASSERT_EQ(one[v], borrowed[v])
          << "point " << v << ", a borrowed pool of " << threads << ", every " << every;
    }
    double moved = 0;
    for (size_t v = 0; v < one.size(); ++v)
      moved += (one[v] - g.points[v]).norm();
    EXPECT_GT(moved, 0.1) << "the displaced interior relaxes";
  }
}

TEST(TangentRelaxation, ComputedBlocksAndKeptArraysGiveTheStoredResultBitForBit)
{
  // Tilted frames of every kind (two directions, one, none), so that the blocks T_iᵀ T_j are
  // not 0 or 1: TangentRelaxer computes them in each product from 100 000 points on and stores
  // them below; one relaxer solving twice reuses its arrays. All must give relaxInTangentPlanes'
  // bits.
  Grid g = makeGrid(48);
  for (size_t v = 0; v < g.frames.size(); ++v)
  {
    ql::TangentFrame& frame = g.frames[v];
    if (frame.directions == 0)
      continue;
    const double a = 0.37 * double(v), b = 0.11 * double(v % 7);
    const ql::Vec3 normal =
      ql::Vec3(std::sin(b) * std::cos(a), std::sin(b) * std::sin(a), std::cos(b)).normalized();
    frame.first = normal.cross(ql::Vec3::UnitY()).normalized();
    frame.second = normal.cross(frame.first);
    if (v % 5 == 0)
    {
      frame.directions = 1;
      frame.second = ql::Vec3::Zero();
    }
  }
  const std::vector<ql::Vec3> stored = ql::relaxInTangentPlanes(g.points, g.edges, g.frames, 0.1);
  double moved = 0;
  for (size_t v = 0; v < stored.size(); ++v)
    moved += (stored[v] - g.points[v]).norm();
  EXPECT_GT(moved, 0.1) << "the displaced interior relaxes";
  for (const int threads : { 1, 2 })
  {
    ql::TangentRelaxer computing(threads, 0);
    ql::TangentRelaxer storing(threads);
    const std::vector<ql::Vec3> other = g.points;
    for (int solve = 0; solve < 2; ++solve)
    {
      // A different system in between, so that the second solve reuses arrays it overwrote.
      const std::vector<ql::Vec3> computed = computing.relax(g.points, g.edges, g.frames, 0.1);
      const std::vector<ql::Vec3> again = storing.relax(g.points, g.edges, g.frames, 0.1);
      for (size_t v = 0; v < stored.size(); ++v)
      {
        ASSERT_EQ(stored[v], computed[v]) << "point " << v << ", solve " << solve;
        ASSERT_EQ(stored[v], again[v]) << "point " << v << ", solve " << solve;
      }
      computing.relax(stored, g.edges, g.frames, 0.5);
      storing.relax(stored, g.edges, g.frames, 0.5);
    }
  }
}

TEST(TangentRelaxation, ToleranceStopsTheSolveEarlierWithinIt)
{
  // The solve stops at a residual of `tolerance` × the right-hand side's: a loose one stops
  // earlier (other points than a tight one's), yet within a small fraction of the step; a
  // tolerance of 0 or below would never stop it (its square is compared), so it is refused.
  const int n = 24;
  const Grid g = makeGrid(n);
  ql::TangentRelaxer relaxer;
  const std::vector<ql::Vec3> tight = relaxer.relax(g.points, g.edges, g.frames, 0.1, 1e-10);
  const std::vector<ql::Vec3> loose = relaxer.relax(g.points, g.edges, g.frames, 0.1, 1e-2);
  double step = 0, difference = 0;
  for (size_t v = 0; v < g.points.size(); ++v)
  {
    step = std::max(step, (tight[v] - g.points[v]).norm());
    difference = std::max(difference, (loose[v] - tight[v]).norm());
  }
  EXPECT_GT(difference, 1e-9 * step) << "the loose solve stopped before the tight one";
  EXPECT_LT(difference, 0.1 * step) << "yet close to it";
  EXPECT_THROW(relaxer.relax(g.points, g.edges, g.frames, 0.1, 0), std::logic_error);
  EXPECT_THROW(relaxer.relax(g.points, g.edges, g.frames, 0.1, -1e-3), std::logic_error);
}
