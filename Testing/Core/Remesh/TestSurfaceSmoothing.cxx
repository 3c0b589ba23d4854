// The whole-mesh smoothing on the input surface (DESIGN §7): the same result on one thread as
// on two (the moves of one colour are independent), a still mesh stops after one sweep, the
// aspect-ratio and area guards hold back moves that a free smoothing makes, and sweeps that
// stall hand over to the global steps (to a spread no wider) or go on to their count where those
// take none, SmoothingOptions::globalTolerance reaches the global steps' solves, and
// SmoothingOptions::projectionTolerance the projections of the moves.
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "Remesh/SurfaceSmoothing.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

namespace
{
/// The subdivided cube as the output mesh on itself: every point at a corner of one of its
/// faces, or, with `jitter` > 0, moved into that face by up to `jitter` in its local
/// coordinates (a fixed pseudo-random sequence), so that the smoothing has work to do.
struct SmoothingCase
{
  ql::PolygonMesh input, mesh;
  ql::QuadMesh quads;
  std::vector<ql::SurfacePoint> where;
  std::vector<char> movable;
};

SmoothingCase makeCase(int k, double jitter)
{
  SmoothingCase s;
  s.input = ql::makeSubdividedCube(k);
  s.quads = ql::toQuadMesh(s.input);
  s.mesh = s.input;
  s.where.assign(s.input.points.size(), ql::SurfacePoint{});
  s.movable.assign(s.input.points.size(), 1);
  static const double x[4] = { 0, 1, 1, 0 }, y[4] = { 0, 0, 1, 1 };
  std::uint32_t state = 12345;
  const auto random = [&state]() // in [0, 1)
  {
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24);
  };
  std::vector<char> placed(s.input.points.size(), 0);
  for (ql::Face f = 0; f < s.quads.numberOfFaces(); ++f)
    for (int c = 0; c < 4; ++c)
    {
      const int v = s.quads.face(f)[c];
      if (placed[v])
        continue;
      placed[v] = 1;
      // Into the face: from corner (x, y) towards the centre.
      const Eigen::Vector2d corner(x[c], y[c]);
      const Eigen::Vector2d inward = Eigen::Vector2d(0.5, 0.5) - corner;
      const Eigen::Vector2d uv =
        corner + jitter * Eigen::Vector2d(random() * inward.x(), random() * inward.y()) * 2.0;
      s.where[v] = { f, uv };
      s.mesh.points[v] = ql::evaluateSurface(s.quads, s.input.points, s.where[v]);
    }
  return s;
}

ql::SmoothingResult smooth(SmoothingCase& s, const ql::SmoothingOptions& options)
{
  return ql::smoothOnSurface(s.quads, s.input.points, s.mesh, s.where, s.movable, options);
}

/// A quad's area (by its diagonals) and aspect ratio (longest edge × perimeter / (4 × area)),
/// as the smoothing measures them (SurfaceSmoothing.cxx).
struct QuadFigures
{
  double area = 0, aspectRatio = 0;
};

QuadFigures figuresOf(const ql::PolygonMesh& m, const std::vector<int>& q)
{
  const auto& p = m.points;
  double longest = 0, sum = 0;
  for (int k = 0; k < 4; ++k)
  {
    const double e = (p[q[(k + 1) % 4]] - p[q[k]]).norm();
    longest = std::max(longest, e);
    sum += e;
  }
  const double area = 0.5 * (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]).norm();
  return { area, longest * sum / (4 * area) };
}

/// The smoothing's spread: area p99 / p1 and aspect-ratio p99.
struct Spread
{
  double area = 0, aspectRatio = 0;
};

Spread spreadOf(const ql::PolygonMesh& m)
{
  std::vector<double> areas, aspects;
  for (const auto& q : m.polygons)
  {
    const QuadFigures f = figuresOf(m, q);
    areas.push_back(f.area);
    aspects.push_back(f.aspectRatio);
  }
  const auto at = [](std::vector<double> values, double q)
  {
    const size_t k = static_cast<size_t>(q * double(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
  };
  return { at(areas, 0.99) / at(areas, 0.01), at(aspects, 0.99) };
}

/// The jittered cube smoothed with `options` twice: with sweeps that stop when they stall
/// (stallSweeps 1) and with the count alone (stallSweeps 0).
struct StallRuns
{
  SmoothingCase stalling = makeCase(8, 0.3), counting = makeCase(8, 0.3);
  ql::SmoothingResult stalled, counted;
};

StallRuns smoothStallingAndCounting(ql::SmoothingOptions options)
{
  StallRuns runs;
  options.stallSweeps = 1;
  runs.stalled = smooth(runs.stalling, options);
  options.stallSweeps = 0;
  runs.counted = smooth(runs.counting, options);
  return runs;
}

/// The jittered cube (8, 0.3) smoothed with `options`, the one of them at `member` set to `value`.
SmoothingCase smoothedWith(ql::SmoothingOptions options,
  double ql::SmoothingOptions::*member,
  double value)
{
  SmoothingCase smoothed = makeCase(8, 0.3);
  options.*member = value;
  smooth(smoothed, options);
  return smoothed;
}

/// Whether two smoothings of the same case end at different points anywhere.
bool pointsDiffer(const SmoothingCase& a, const SmoothingCase& b)
{
  for (size_t v = 0; v < a.mesh.points.size(); ++v)
    if (a.mesh.points[v] != b.mesh.points[v])
      return true;
  return false;
}

} // namespace

TEST(SurfaceSmoothing, TwoThreadsGiveTheResultOfOne)
{
  // 6 × 64² faces: the colours hold more points than one thread takes, so two threads run.
  SmoothingCase one = makeCase(64, 0.2), two = makeCase(64, 0.2);
  ql::SmoothingOptions options;
  options.threads = 1;
  const ql::SmoothingResult a = smooth(one, options);
  options.threads = 2;
  const ql::SmoothingResult b = smooth(two, options);
  EXPECT_GT(a.moves, 0);
  EXPECT_EQ(a.moves, b.moves);
  EXPECT_EQ(a.rejectedMoves, b.rejectedMoves);
  EXPECT_EQ(a.sweeps, b.sweeps);
  ASSERT_EQ(one.mesh.points.size(), two.mesh.points.size());
  for (size_t v = 0; v < one.mesh.points.size(); ++v)
  {
    ASSERT_EQ(one.mesh.points[v], two.mesh.points[v]) << "point " << v;
    ASSERT_EQ(one.where[v].face, two.where[v].face) << "point " << v;
  }
}

TEST(SurfaceSmoothing, StillMeshStopsAfterOneSweep)
{
  SmoothingCase s = makeCase(6, 0);
  const std::vector<ql::Vec3> before = s.mesh.points;
  ql::SmoothingOptions options;
  const ql::SmoothingResult result = smooth(s, options);
  EXPECT_EQ(result.sweeps, 1) << "no point moved farther than the convergence tolerance";
  for (size_t v = 0; v < before.size(); ++v)
    EXPECT_LT((s.mesh.points[v] - before[v]).norm(), 1e-9) << "point " << v;
}

TEST(SurfaceSmoothing, AspectAndAreaGuardsHoldMovesBack)
{
  // The cube's quads are good (scaled Jacobian above the accepted 0.5 after a mild jitter), so
  // no move is a repair and the aspect and area guards apply to every move.
  const auto largest = [](const ql::PolygonMesh& m, bool aspect, double meanArea)
  {
    double worst = 0;
    for (const auto& q : m.polygons)
    {
      const QuadFigures f = figuresOf(m, q);
      worst =
        std::max(worst, aspect ? f.aspectRatio : std::max(f.area / meanArea, meanArea / f.area));
    }
    return worst;
  };
  const auto meanArea = [](const ql::PolygonMesh& m)
  {
    double sum = 0;
    for (const auto& q : m.polygons)
      sum += 0.5 * (m.points[q[2]] - m.points[q[0]]).cross(m.points[q[3]] - m.points[q[1]]).norm();
    return sum / double(m.polygons.size());
  };
  SmoothingCase tight = makeCase(8, 0.15), unguarded = makeCase(8, 0.15);
  const double area = meanArea(tight.mesh);
  const double aspectBefore = largest(tight.mesh, true, area);
  const double deviationBefore = largest(tight.mesh, false, area);
  ql::SmoothingOptions options;
  options.acceptedAspectRatio = 1.0; // no move may raise the worst aspect ratio around a point
  options.acceptedAreaDeviation = 1.0;
  const ql::SmoothingResult held = smooth(tight, options);
  EXPECT_GE(held.worstQualityBefore, options.acceptedQuality) << "the setup makes no repairs";
  EXPECT_LE(largest(tight.mesh, true, area), aspectBefore + 1e-12);
  EXPECT_LE(largest(tight.mesh, false, area), deviationBefore + 1e-12);
  options.acceptedAspectRatio = 1e9;
  options.acceptedAreaDeviation = 1e9;
  const ql::SmoothingResult unheld = smooth(unguarded, options);
  EXPECT_GT(held.rejectedMoves, unheld.rejectedMoves) << "the guards refused moves";
}

TEST(SurfaceSmoothing, StalledSweepsGoOnWhereNoGlobalStepIsTaken)
{
  // Where every global step is refused (none may leave an element below a scaled Jacobian of
  // 1.01 worse than it was), nothing takes over from sweeps that stall: they go on to their
  // count (the tolerance 0 keeps every moving point's star active, so only the count stops
  // them).
  ql::SmoothingOptions options;
  options.sweeps = 40;
  options.convergence = 0;
  options.globalAcceptedQuality = 1.01;
  const StallRuns runs = smoothStallingAndCounting(options);
  EXPECT_EQ(runs.counted.sweeps, options.sweeps);
  EXPECT_EQ(runs.stalled.sweeps, options.sweeps);
  // Every point active either way: the stalled sweeps and the rest are the sweeps of the count.
  EXPECT_EQ(runs.stalled.moves, runs.counted.moves);
  for (size_t v = 0; v < runs.stalling.mesh.points.size(); ++v)
    ASSERT_EQ(runs.stalling.mesh.points[v], runs.counting.mesh.points[v]) << "point " << v;
}

TEST(SurfaceSmoothing, StalledSweepsHandOverToTheGlobalSteps)
{
  // The jittered cube's sweeps stall long before 60 (a few per cent a sweep); with the global
  // steps taking over, fewer sweeps are done than without the stall test, to a spread no
  // wider than the count's.
  ql::SmoothingOptions options;
  options.sweeps = 60;
  const StallRuns runs = smoothStallingAndCounting(options);
  EXPECT_LT(runs.stalled.sweeps, runs.counted.sweeps);
  const Spread stalled = spreadOf(runs.stalling.mesh), counted = spreadOf(runs.counting.mesh);
  EXPECT_LE(stalled.area, counted.area);
  EXPECT_LE(stalled.aspectRatio, counted.aspectRatio);
}

TEST(SurfaceSmoothing, GlobalToleranceReachesTheGlobalSteps)
{
  // The global steps' solves stop at SmoothingOptions::globalTolerance: a loose one (1e-1)
  // gives other points than a tight one (1e-8), both with steps taken (the count's sweeps
  // alone would give the same points).
  const auto tolerance = &ql::SmoothingOptions::globalTolerance;
  const SmoothingCase loose = smoothedWith({}, tolerance, 1e-1),
                      tight = smoothedWith({}, tolerance, 1e-8);
  ql::SmoothingOptions withoutSteps;
  withoutSteps.globalSteps = 0;
  const SmoothingCase sweepsOnly = smoothedWith(withoutSteps, tolerance, 1e-8);
  EXPECT_TRUE(pointsDiffer(tight, sweepsOnly)) << "the global steps moved points";
  EXPECT_TRUE(pointsDiffer(loose, tight)) << "the tolerance reached their solves";
}

TEST(SurfaceSmoothing, GlobalStepsStartAtTheLastFractionTaken)
{
  // On the jittered cube with stalling sweeps a global step is taken at 1/2 after one at 1,
  // and the larger fraction fails again after it: starting there gives the points of starting
  // every step at 1, with fewer trial placements.
  SmoothingCase last = makeCase(8, 0.3), full = makeCase(8, 0.3);
  ql::SmoothingOptions options;
  options.stallSweeps = 1;
  const ql::SmoothingResult a = smooth(last, options);
  options.globalStartAtLastFraction = false;
  const ql::SmoothingResult b = smooth(full, options);
  EXPECT_LT(a.globalRounds, b.globalRounds);
  EXPECT_EQ(a.moves, b.moves);
  for (size_t v = 0; v < last.mesh.points.size(); ++v)
    ASSERT_EQ(last.mesh.points[v], full.mesh.points[v]) << "point " << v;
}

TEST(SurfaceSmoothing, ProjectionToleranceStopsTheWalkEarlier)
{
  // One bilinear quad that is not planar (a saddle) and a target off it: Gauss-Newton converges
  // only linearly there, so a loose tolerance stops at another (face, uv) than a tight one, near
  // it; the tight one is the closest point (the residual is normal to the surface).
  ql::PolygonMesh saddle;
  saddle.points = { ql::Vec3(0, 0, 0), ql::Vec3(1, 0, 0), ql::Vec3(1, 1, 1), ql::Vec3(0, 1, 0) };
  saddle.polygons = { { 0, 1, 2, 3 } };
  const ql::QuadMesh quads = ql::toQuadMesh(saddle);
  const ql::SurfacePoint start{ 0, Eigen::Vector2d(0.1, 0.1) };
  const ql::Vec3 target(0.7, 0.4, 0.9);
  const ql::SurfacePoint tight =
    ql::projectOntoSurface(quads, saddle.points, start, target, 64, nullptr, 1e-12);
  const ql::SurfacePoint loose =
    ql::projectOntoSurface(quads, saddle.points, start, target, 64, nullptr, 1e-2);
  ASSERT_EQ(tight.face, 0);
  ASSERT_EQ(loose.face, 0);
  EXPECT_NE(tight.uv, loose.uv) << "the loose walk stopped earlier";
  EXPECT_LT((tight.uv - loose.uv).lpNorm<Eigen::Infinity>(), 0.05);
  const double u = tight.uv.x(), v = tight.uv.y();
  const auto& p = saddle.points;
  const ql::Vec3 du = (1 - v) * (p[1] - p[0]) + v * (p[2] - p[3]);
  const ql::Vec3 dv = (1 - u) * (p[3] - p[0]) + u * (p[2] - p[1]);
  const ql::Vec3 r = ql::evaluateSurface(quads, saddle.points, tight) - target;
  EXPECT_LT(std::abs(r.dot(du)), 1e-9);
  EXPECT_LT(std::abs(r.dot(dv)), 1e-9);
}

TEST(SurfaceSmoothing, ProjectionToleranceReachesTheMoves)
{
  // The smoothing's projections stop at SmoothingOptions::projectionTolerance: a loose one
  // (1e-2) gives other points than a tight one (1e-12), and either way every point is the
  // surface point it records (on the surface whatever the tolerance).
  const auto tolerance = &ql::SmoothingOptions::projectionTolerance;
  const SmoothingCase loose = smoothedWith({}, tolerance, 1e-2),
                      tight = smoothedWith({}, tolerance, 1e-12);
  for (const SmoothingCase* s : { &loose, &tight })
    for (size_t v = 0; v < s->mesh.points.size(); ++v)
      ASSERT_LT(
        (s->mesh.points[v] - ql::evaluateSurface(s->quads, s->input.points, s->where[v])).norm(),
        1e-12)
        << "point " << v;
  EXPECT_TRUE(pointsDiffer(loose, tight)) << "the tolerance reached the projections";
}
