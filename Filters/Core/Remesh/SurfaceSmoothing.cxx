#include "Remesh/SurfaceSmoothing.h"

#include "Common/Assert.h"
#include "Common/OrderStatistic.h"
#include "Remesh/SharpEdgeGuard.h"
#include "Remesh/SlidingLines.h"
#include "Remesh/TangentRelaxation.h"
#include "Remesh/WorkerPool.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ql
{
namespace
{
/// Corners of the output mesh around each point, in CSR form: (face, corner index).
struct PointStars
{
  std::vector<int> first;                   ///< per point: start in `corners`, plus one end
  std::vector<std::pair<int, int>> corners; ///< (face, corner)
};

PointStars buildStars(const PolygonMesh& mesh)
{
  PointStars stars;
  const size_t n = mesh.points.size();
  stars.first.assign(n + 1, 0);
  for (const auto& q : mesh.polygons)
    for (const int v : q)
      ++stars.first[v + 1];
  for (size_t v = 0; v < n; ++v)
    stars.first[v + 1] += stars.first[v];
  stars.corners.resize(stars.first[n]);
  std::vector<int> fill(stars.first.begin(), stars.first.end() - 1);
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
    for (int k = 0; k < 4; ++k)
      stars.corners[fill[mesh.polygons[f][k]]++] = { f, k };
  return stars;
}

enum class PointKind : unsigned char
{
  Fixed,
  Interior,
  Boundary
};

/// What one point needs during the sweeps. Boundary: the point slides along its line (a
/// boundary loop or a feature curve) towards the midpoint of its two neighbours on that line;
/// on a feature curve they are -1 when it has not exactly two, and it slides towards its
/// interior target instead.
struct PointRole
{
  PointKind kind = PointKind::Fixed;
  int boundaryNeighbour[2] = { -1, -1 };
};

// -- Feature curves (DESIGN §8): which points lie on them, and their neighbours along them.

constexpr int offFeatures = -1, atFeatureCorner = -2;

/// Per point: its feature curve, atFeatureCorner or offFeatures; `onCurve` gets its curve point.
std::vector<int> featureCurveOfPoints(const QuadMesh& input,
  const SlidingLines& lines,
  const std::vector<SurfacePoint>& where,
  std::vector<BoundaryPoint>& onCurve)
{
  std::vector<int> curve(where.size(), offFeatures);
  onCurve.assign(where.size(), BoundaryPoint{});
  if (!lines.hasFeatures)
    return curve;
  for (size_t v = 0; v < where.size(); ++v)
  {
    const Vertex at = featureVertexAt(input, lines, where[v]);
    if (at != invalidIndex && lines.isCorner[at])
      curve[v] = atFeatureCorner;
    else if ((onCurve[v] = featurePointOf(input, lines, where[v])).halfedge != invalidIndex)
      curve[v] = lines.curveOfHalfedge[onCurve[v].halfedge];
  }
  return curve;
}

/// The role of an interior output point v lying on feature curve `curve[v]` (>= 0): it slides
/// along the curve; its neighbours on it are the edge neighbours on the same curve or at a
/// corner, when there are exactly two.
PointRole featureRole(int v, const std::vector<int>& edgeNeighbours, const std::vector<int>& curve)
{
  PointRole role;
  role.kind = PointKind::Boundary;
  std::vector<int> along;
  for (const int w : edgeNeighbours)
    if (curve[w] == curve[v] || curve[w] == atFeatureCorner)
      along.push_back(w);
  if (along.size() == 2)
  {
    role.boundaryNeighbour[0] = along[0];
    role.boundaryNeighbour[1] = along[1];
  }
  return role;
}

/// Classifies every point: an edge v→w is on the output's boundary when no face has w→v.
std::vector<PointRole> classifyPoints(const QuadMesh& input,
  const PolygonMesh& mesh,
  const PointStars& stars,
  const std::vector<SurfacePoint>& where,
  const std::vector<char>& movable,
  const SlidingLines& lines,
  std::vector<BoundaryPoint>& onBoundary)
{
  const int n = static_cast<int>(mesh.points.size());
  std::vector<PointRole> roles(n);
  std::vector<BoundaryPoint> onCurve;
  const std::vector<int> curve = featureCurveOfPoints(input, lines, where, onCurve);
  onBoundary.assign(n, BoundaryPoint{});
  std::vector<int> after, before, ends;
  for (int v = 0; v < n; ++v)
  {
    if (!movable[v] || stars.first[v] == stars.first[v + 1])
      continue;
    after.clear();
    before.clear();
    for (int i = stars.first[v]; i < stars.first[v + 1]; ++i)
    {
      const auto& q = mesh.polygons[stars.corners[i].first];
      const int k = stars.corners[i].second;
      after.push_back(q[(k + 1) % 4]);
      before.push_back(q[(k + 3) % 4]);
    }
    ends.clear();
    for (const int w : after)
      if (std::find(before.begin(), before.end(), w) == before.end())
        ends.push_back(w);
    for (const int w : before)
      if (std::find(after.begin(), after.end(), w) == after.end())
        ends.push_back(w);
    if (curve[v] == atFeatureCorner)
      continue; // feature corners stay
    if (ends.empty() && curve[v] >= 0)
    {
      roles[v] = featureRole(v, after, curve);
      onBoundary[v] = onCurve[v];
      continue;
    }
    if (ends.empty())
    {
      roles[v].kind = PointKind::Interior;
      continue;
    }
    const int valence = stars.first[v + 1] - stars.first[v];
    onBoundary[v] = boundaryPointOf(input, where[v]);
    if (valence != 2 || ends.size() != 2 || onBoundary[v].halfedge == invalidIndex)
      continue; // a corner of the surface, or not on an input boundary side: keep it
    roles[v].kind = PointKind::Boundary;
    roles[v].boundaryNeighbour[0] = ends[0];
    roles[v].boundaryNeighbour[1] = ends[1];
  }
  return roles;
}

/// The smoothing engine: Gauss-Seidel sweeps with the quality guard.
class Smoother
{
public:
  Smoother(const QuadMesh& input,
    const std::vector<Vec3>& positions,
    PolygonMesh& mesh,
    std::vector<SurfacePoint>& where,
    const std::vector<char>& movable,
    const SmoothingOptions& options,
    const FeatureCurves* features)
    : pool_(std::max(1, std::min(options.threads, 8)))
    , relaxer_(pool_)
    , input_(input)
    , positions_(positions)
    , mesh_(mesh)
    , where_(where)
    , options_(options)
    , stars_(buildStars(mesh))
    , lines_(buildSlidingLines(input, features))
  {
    quads_.reserve(mesh.polygons.size()); // flat: one cache line per quad, not a heap vector
    for (const auto& q : mesh.polygons)
      quads_.push_back({ q[0], q[1], q[2], q[3] });
    walk_ = lines_.walk();
    roles_ = classifyPoints(input, mesh, stars_, where, movable, lines_, onBoundary_);
    sharp_ = SharpEdgeGuard(quads_, mesh.points, movable, options.sharpEdgeAngle);
    double area = 0;
    for (size_t f = 0; f < mesh.polygons.size(); ++f)
      area += quadArea(static_cast<int>(f));
    meanArea_ = area / double(mesh.polygons.size());
    cached_.resize(mesh.polygons.size());
    for (size_t f = 0; f < mesh.polygons.size(); ++f)
      cached_[f] = figures(static_cast<int>(f));
  }

  SmoothingResult run()
  {
    SmoothingResult result;
    result.worstQualityBefore = result.worstQualityAfter = worstQuality();
    h_ = meanEdgeLength();
    stillMove_ = 0.1 * options_.convergence * h_;
    colourPoints();
    const int stalledAt = sweep(options_.sweeps, result, true);
    bool resumed = false;
    // The global steps come after the local sweeps and are taken only where they make the
    // spread of the smoothed mesh smaller, so they never make it worse than the local sweeps
    // alone; a refused step would be refused again (same positions, same solve), so a cycle
    // ends there, and only polish sweeps that were kept give the next cycle a new start.
    for (int cycle = 0; cycle < options_.globalCycles; ++cycle)
    {
      int taken = 0;
      while (taken < options_.globalSteps && relaxGlobally(result))
        ++taken;
      if (taken == 0 && stalledAt > 0 && !resumed)
      {
        // The global steps stopped with the stalled sweeps' count unused: the sweeps go on, to
        // their count, and the cycles start again after them (stopping there instead took
        // torus_f30000_s0's glued remesh from area p99 / p1 11.6 to 15.6).
        sweep(options_.sweeps - stalledAt, result);
        resumed = true;
        cycle = -1;
        continue;
      }
      if (taken == 0 || options_.polishSweeps <= 0)
        break;
      // Local sweeps repair what the global steps left below acceptedQuality, kept only if
      // they do not widen the spread again (they may trade size for shape within bounds).
      const std::vector<Vec3> points = mesh_.points;
      const std::vector<SurfacePoint> where = where_;
      const std::vector<BoundaryPoint> onBoundary = onBoundary_;
      const std::vector<Figures> figures = cached_;
      const SpreadFigures before = spread(cached_);
      sweep(options_.polishSweeps, result);
      const SpreadFigures after = spread(cached_);
      if (after.area > before.area || after.aspectRatio > before.aspectRatio)
      {
        mesh_.points = points;
        where_ = where;
        onBoundary_ = onBoundary;
        cached_ = figures;
        break;
      }
    }
    result.worstQualityAfter = worstQuality();
    return result;
  }

private:
  /// `target` projected onto the input surface from `from`, never across a kept feature edge
  /// (the barrier of SlidingLines): where every interior point of the smoothing lands.
  SurfacePoint projectInterior(const SurfacePoint& from, const Vec3& target, int iterations) const
  {
    return projectOntoSurface(input_,
      positions_,
      from,
      target,
      iterations,
      lines_.hasFeatures ? &lines_.isFeatureHalfedge : nullptr,
      options_.projectionTolerance);
  }

  /// The figures the guard watches, per face: scaled Jacobian, aspect ratio and the area's
  /// deviation from the mean element area (max(A / Ā, Ā / A)).
  struct Figures
  {
    double quality = 0, aspectRatio = 0, areaDeviation = 0;
    double area = 0; ///< for the spread a global step is judged by
  };

  /// A figure may get worse around a point only while it stays within its bound.
  struct Bounds
  {
    double quality = 0, aspectRatio = 0, areaDeviation = 0;
  };

  /// Up to `count` Gauss-Seidel sweeps over the moving points. Only points whose star changed
  /// since their last try are tried again: after the first sweeps most of a Coons-filled patch
  /// is still, and the work goes where points still move. With `untilStalled` they also stop
  /// when they stall (SmoothingOptions::stallSweeps): then the number of sweeps done, else 0.
  int sweep(int count, SmoothingResult& result, bool untilStalled = false)
  {
    const double tolerance = options_.convergence * h_;
    std::vector<char> active(roles_.size(), 1), next(roles_.size(), 0);
    std::vector<int> batch;
    const int stallSweeps = untilStalled ? options_.stallSweeps : 0;
    Progress reference = stallSweeps > 0 ? progress() : Progress{};
    int stalled = 0;
    for (int pass = 0; pass < count; ++pass)
    {
      const Bounds bounds = currentBounds();
      long long tried = 0;
      std::fill(next.begin(), next.end(), 0);
      for (const std::vector<int>& colour : colours_)
      {
        batch.clear();
        for (const int v : colour)
          if (active[v])
            batch.push_back(v);
        tried += static_cast<long long>(batch.size());
        moveAll(batch, bounds, tolerance, result, next);
      }
      ++result.sweeps;
      active.swap(next);
      if (tried == 0 || std::find(active.begin(), active.end(), 1) == active.end())
        break;
      if (stallSweeps > 0)
      {
        const Progress now = progress();
        if (now.improves(reference, options_.stallImprovement))
        {
          reference = now;
          stalled = 0;
        }
        else if (++stalled >= stallSweeps)
          return pass + 1;
      }
    }
    return 0;
  }

  Bounds currentBounds() const
  {
    Bounds bounds;
    bounds.quality = std::max(options_.acceptedQuality, worstQuality());
    bounds.aspectRatio = options_.acceptedAspectRatio;
    bounds.areaDeviation = options_.acceptedAreaDeviation;
    return bounds;
  }

  /// The unit normal of the input surface at v's surface point.
  Vec3 surfaceNormal(int v) const
  {
    const auto& q = input_.face(where_[v].face);
    const Vec3 &a = positions_[q[0]], &b = positions_[q[1]], &c = positions_[q[2]],
               &d = positions_[q[3]];
    const double u = where_[v].uv.x(), w = where_[v].uv.y();
    const Vec3 du = (1 - w) * (b - a) + w * (c - d);
    const Vec3 dv = (1 - u) * (d - a) + u * (c - b);
    const Vec3 normal = du.cross(dv);
    return normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::Zero();
  }

  /// What a global step is judged by: the element area's p99 / p1 and the aspect ratio's p99
  /// (the figures of issue 10's acceptance).
  struct SpreadFigures
  {
    double area = 0, aspectRatio = 0;
  };

  static SpreadFigures spread(const std::vector<Figures>& figures)
  {
    SpreadFigures result;
    if (figures.empty())
      return result;
    std::vector<double> areas(figures.size()), aspects(figures.size());
    for (size_t f = 0; f < figures.size(); ++f)
    {
      areas[f] = figures[f].area;
      aspects[f] = figures[f].aspectRatio;
    }
    const double low = orderStatistic(areas, 0.01), high = orderStatistic(areas, 0.99);
    result.area = low > 0 ? high / low : std::numeric_limits<double>::max();
    result.aspectRatio = orderStatistic(aspects, 0.99);
    return result;
  }

  /// What the sweeps are judged by when they stop early: the spread, the worst element and how
  /// many elements are below acceptedQuality.
  struct Progress
  {
    SpreadFigures spread;
    double worst = 0;
    long long poor = 0;
    bool improves(const Progress& reference, double tolerance) const
    {
      return spread.area < (1 - tolerance) * reference.spread.area ||
        spread.aspectRatio < (1 - tolerance) * reference.spread.aspectRatio ||
        worst > reference.worst || poor < reference.poor;
    }
  };

  Progress progress() const
  {
    Progress now;
    now.spread = spread(cached_);
    now.worst = worstQuality();
    for (const Figures& f : cached_)
      now.poor += f.quality < options_.acceptedQuality ? 1 : 0;
    return now;
  }

  /// Where v may move in a global step: in its tangent plane (interior), along its line's
  /// halfedge (boundary loop or feature curve), or not at all.
  TangentFrame frameOf(int v) const
  {
    TangentFrame frame;
    if (roles_[v].kind == PointKind::Interior)
    {
      const Vec3 normal = surfaceNormal(v);
      if (normal.squaredNorm() == 0)
        return frame;
      const Vec3 any = std::abs(normal.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
      frame.first = normal.cross(any).normalized();
      frame.second = normal.cross(frame.first);
      frame.directions = 2;
    }
    else if (roles_[v].kind == PointKind::Boundary)
    {
      const Halfedge h = onBoundary_[v].halfedge;
      const Vec3 along = positions_[input_.tip(h)] - positions_[input_.tail(h)];
      if (along.squaredNorm() == 0)
        return frame;
      frame.first = along.normalized();
      frame.directions = 1;
    }
    return frame;
  }

  /// One global step (SmoothingOptions::globalSteps): every movable point moves at once
  /// towards its relaxed position (relaxInTangentPlanes), projected onto the surface or slid
  /// along its line. Its moves are coherent over many elements, so putting single points back
  /// while their neighbours stay moved would shear the elements between them. So where elements
  /// fail the guard (below max(globalAcceptedQuality, the mesh's worst) without getting better),
  /// their corners are held where they were and the move fades in over `ramp` rings of points
  /// around them; the held set grows until no element fails (a few rounds), at the fractions
  /// 1, 1/2 and 1/4 of the way, starting at the fraction of the last step taken: where the
  /// larger ones failed once they mostly fail again (cylinder_f1500_s0's uncut remesh: all eight
  /// steps taken at 1/4, each after eight rounds that failed at 1 and 1/2, and three refused
  /// after twelve; starting at the last fraction, the same output, its remesh's CPU time per
  /// 100 k quads 2.12 -> 1.99 s). The start only goes down (SmoothingOptions::
  /// globalStartAtLastFraction says why it is not raised again). The step is then taken unless
  /// it makes the area p99 / p1 or the aspect-ratio p99 of the mesh worse. Returns whether a
  /// step was taken.
  bool relaxGlobally(SmoothingResult& result)
  {
    constexpr int rounds = 4;
    GlobalTrial trial = startGlobalStep();
    const double quality = std::max(options_.globalAcceptedQuality, worstQuality());
    const SpreadFigures before = spread(cached_);
    for (double fraction = startFraction_; fraction >= 0.25; fraction /= 2)
    {
      trial.held.clear();
      for (int round = 0; round < rounds; ++round)
      {
        const long long moving = placeTrial(trial, fraction, round == 0);
        ++result.globalRounds;
        measureTrial(trial);
        const bool failed = holdFailingFaces(trial, quality); // also when nothing moves
        const bool passes = moving > 0 && !failed;
        const SpreadFigures after = passes ? spread(trial.figures) : SpreadFigures{};
        if (passes && after.area <= before.area && after.aspectRatio <= before.aspectRatio)
        {
          cached_.swap(trial.figures);
          result.moves += moving;
          if (options_.globalStartAtLastFraction)
            startFraction_ = fraction;
          return true;
        }
        if (passes || moving == 0)
          break; // the spread got worse: holding more points back would not help
      }
    }
    for (int v = 0; v < static_cast<int>(roles_.size()); ++v)
      if (trial.atLanding[v])
        putBack(trial, v);
    return false;
  }

  /// The rings over which a global step's move fades in around its held points.
  static constexpr int ramp = 4;

  /// The trial placements of one global step. The rounds do not put every point back and place
  /// it again, only those whose place changes, and only their faces are measured and checked
  /// again (putting all back, evaluating all again and comparing all with the last round:
  /// torus_f30000 uncut, 15 steps of ~11 rounds, took ~7 % more CPU; visiting every point and
  /// checking every face in every round: see the commit).
  struct GlobalTrial
  {
    std::vector<char> fixed; ///< per point: no direction to move in (TangentFrame)
    std::vector<Vec3> goal, old;
    std::vector<SurfacePoint> oldWhere;
    std::vector<BoundaryPoint> oldOnBoundary;
    std::vector<Figures> figures; ///< per face, at the trial's positions once `measured`
    bool measured = false;
    std::vector<int> held;               ///< corners of the faces that failed (with repeats)
    std::vector<int> rings, ringsBefore; ///< ringDistances of `held`, now and last round
    std::vector<char> movingPoint;       ///< whether the point's target is not its old place
    long long moving = 0;                ///< how many are
    /// Per point its last target and where it landed: a round changes the targets only near
    /// the newly held points, and a projection from the same start to the same target lands at
    /// the same place, so the others are not projected again.
    std::vector<Vec3> lastTarget;
    std::vector<SurfacePoint> lastWhere;
    std::vector<BoundaryPoint> lastOnBoundary;
    std::vector<char> atLanding;     ///< at its last landing, else where it was before the step
    std::vector<int> changed;        ///< the points the last placement moved or put back
    std::vector<int> dirty, checked; ///< faces measured again, faces checked again
    std::vector<char> faceMark;      ///< scratch, all 0 between uses
    std::vector<int> failing;        ///< the faces that failed the guard in the last check
  };

  /// The relaxed goal of every point and the state before the step.
  GlobalTrial startGlobalStep()
  {
    const int n = static_cast<int>(roles_.size());
    if (neighbours_.first.empty())
      buildNeighbours();
    GlobalTrial trial;
    {
      // The frames (56 bytes a point) only for the solve: the trial's arrays come after it.
      std::vector<TangentFrame> frames(n);
      for (int v = 0; v < n; ++v)
        frames[v] = frameOf(v);
      trial.goal = relaxer_.relax(
        mesh_.points, edges_, frames, options_.globalDamping, options_.globalTolerance);
      trial.fixed.resize(n);
      for (int v = 0; v < n; ++v)
        trial.fixed[v] = frames[v].directions == 0 ? 1 : 0;
    }
    trial.old = mesh_.points;
    trial.oldWhere = where_;
    trial.oldOnBoundary = onBoundary_;
    trial.figures.resize(cached_.size());
    trial.faceMark.assign(cached_.size(), 0);
    trial.rings.assign(n, 0);
    trial.ringsBefore.assign(n, 0);
    trial.movingPoint.assign(n, 0);
    trial.lastTarget.assign(n, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
    trial.lastWhere.resize(n);
    trial.lastOnBoundary.resize(n);
    trial.atLanding.assign(n, 0);
    return trial;
  }

  void putBack(GlobalTrial& trial, int v)
  {
    mesh_.points[v] = trial.old[v];
    where_[v] = trial.oldWhere[v];
    onBoundary_[v] = trial.oldOnBoundary[v];
    trial.atLanding[v] = 0;
  }

  /// Lets every point move `fraction` of the way to its goal, faded in over `ramp` rings around
  /// the held points. `everyPoint` (a new fraction): all points are placed; else only those
  /// whose ring distance changed since the last round (the others' targets are the same).
  /// Returns how many points move.
  long long placeTrial(GlobalTrial& trial, double fraction, bool everyPoint)
  {
    const int n = static_cast<int>(roles_.size());
    trial.rings.swap(trial.ringsBefore);
    ringDistances(trial.held, ramp, trial.rings);
    std::vector<int> visit;
    if (!everyPoint)
      for (int v = 0; v < n; ++v)
        if (trial.rings[v] != trial.ringsBefore[v])
          visit.push_back(v);
    const int count = everyPoint ? n : static_cast<int>(visit.size());
    // Every point lands independently of the others: on up to SmoothingOptions::threads threads
    // over contiguous ranges, with the same result.
    const int threads = count >= 4096 ? pool_.threads() : 1; // below, not worth it
    std::vector<long long> movingIn(threads, 0);
    std::vector<std::vector<int>> changedIn(threads);
    pool_.run(threads,
      [&](int t)
      {
        for (int i = int(long(count) * t / threads); i < int(long(count) * (t + 1) / threads); ++i)
        {
          const int v = everyPoint ? i : visit[i];
          const bool wasMoving = trial.movingPoint[v];
          const bool placed = placePoint(trial, v, fraction);
          movingIn[t] += int(trial.movingPoint[v]) - (everyPoint ? 0 : int(wasMoving));
          if (placed)
            changedIn[t].push_back(v);
        }
      });
    trial.moving = everyPoint ? 0 : trial.moving;
    trial.changed.clear();
    for (int t = 0; t < threads; ++t)
    {
      trial.moving += movingIn[t];
      trial.changed.insert(trial.changed.end(), changedIn[t].begin(), changedIn[t].end());
    }
    return trial.moving;
  }

  /// Places v at `fraction` × rings / ramp of the way to its goal, or back where it was when
  /// that is as good as still; sets trial.movingPoint[v]. Returns whether its position changed.
  bool placePoint(GlobalTrial& trial, int v, double fraction)
  {
    const Vec3& old = trial.old[v];
    const Vec3 target = old + (fraction * trial.rings[v] / ramp) * (trial.goal[v] - old);
    trial.movingPoint[v] =
      !(trial.fixed[v] || (target - old).squaredNorm() <= stillMove_ * stillMove_);
    if (!trial.movingPoint[v])
    {
      if (!trial.atLanding[v])
        return false;
      putBack(trial, v);
      return true;
    }
    if (target != trial.lastTarget[v])
    {
      trial.lastTarget[v] = target;
      if (roles_[v].kind == PointKind::Interior)
        trial.lastWhere[v] = projectInterior(trial.oldWhere[v], target, 256);
      else
      {
        trial.lastOnBoundary[v] =
          slideAlongLine(input_, positions_, walk_, trial.oldOnBoundary[v], target, 256);
        trial.lastWhere[v] = surfacePointOf(trial.lastOnBoundary[v]);
      }
      trial.atLanding[v] = 0; // a new landing
    }
    if (trial.atLanding[v])
      return false; // already there
    where_[v] = trial.lastWhere[v];
    if (roles_[v].kind != PointKind::Interior)
      onBoundary_[v] = trial.lastOnBoundary[v];
    mesh_.points[v] = evaluateSurface(input_, positions_, where_[v]);
    trial.atLanding[v] = 1;
    return true;
  }

  /// Measures the faces of the points the last placement changed (all faces the first time):
  /// every face independently, on the threads of placeTrial, over ranges of trial.dirty.
  void measureTrial(GlobalTrial& trial)
  {
    trial.dirty.clear();
    if (!trial.measured)
      for (int f = 0; f < static_cast<int>(quads_.size()); ++f)
        trial.dirty.push_back(f);
    else
      for (const int v : trial.changed)
        for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
          markFace(trial, trial.dirty, stars_.corners[i].first);
    if (trial.measured)
      for (const int f : trial.dirty)
        trial.faceMark[f] = 0;
    trial.measured = true;
    const int count = static_cast<int>(trial.dirty.size());
    const int threads = count >= 4096 ? pool_.threads() : 1;
    pool_.run(threads,
      [&](int t)
      {
        for (int i = int(long(count) * t / threads); i < int(long(count) * (t + 1) / threads); ++i)
          trial.figures[trial.dirty[i]] = figures(trial.dirty[i]);
      });
  }

  /// Appends f to `faces` unless trial.faceMark says it is there already.
  static void markFace(GlobalTrial& trial, std::vector<int>& faces, int f)
  {
    if (!trial.faceMark[f])
    {
      trial.faceMark[f] = 1;
      faces.push_back(f);
    }
  }

  /// Holds the corners of every face that fails the guard (worse than it was and below
  /// `quality`, or a sharp edge of it dropped). Only the faces measured again, the faces across
  /// their sharp edges and the faces that failed last time are checked: the others' figures and
  /// points, and their partners' points, are those of the last check, which they passed.
  /// Returns whether some face failed.
  bool holdFailingFaces(GlobalTrial& trial, double quality)
  {
    std::vector<int>& checked = trial.checked;
    checked.clear();
    for (const int f : trial.dirty)
    {
      markFace(trial, checked, f);
      for (const int* g = sharp_.partners(f); g != sharp_.partnersEnd(f); ++g)
        markFace(trial, checked, *g);
    }
    for (const int f : trial.failing)
      markFace(trial, checked, f);
    trial.failing.clear();
    for (const int f : checked)
    {
      trial.faceMark[f] = 0;
      if (!(trial.figures[f].quality >= cached_[f].quality ||
            trial.figures[f].quality >= quality) ||
        !sharp_.holds(f, quads_, mesh_.points))
        trial.failing.push_back(f);
    }
    for (const int f : trial.failing)
      for (const int w : quads_[f])
        trial.held.push_back(w);
    return !trial.failing.empty();
  }

  /// The mesh's edges (for the relaxation) and point neighbours (for the rings), once. The
  /// edges in (lower id, higher id) order, each once, as a sort would give them: point by point
  /// from the stars (a sort of every quad's four edges cost ~20 ms on a 68 k-quad mesh).
  void buildNeighbours()
  {
    const int n = static_cast<int>(roles_.size());
    std::vector<int> higher;
    for (int v = 0; v < n; ++v)
    {
      higher.clear();
      for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
      {
        const auto& q = quads_[stars_.corners[i].first];
        const int k = stars_.corners[i].second;
        for (const int w : { q[(k + 1) % 4], q[(k + 3) % 4] })
          if (w > v)
            higher.push_back(w);
      }
      std::sort(higher.begin(), higher.end());
      higher.erase(std::unique(higher.begin(), higher.end()), higher.end());
      for (const int w : higher)
        edges_.emplace_back(v, w);
    }
    neighbours_.first.assign(n + 1, 0);
    for (const auto& [v, w] : edges_)
    {
      ++neighbours_.first[v + 1];
      ++neighbours_.first[w + 1];
    }
    for (int v = 0; v < n; ++v)
      neighbours_.first[v + 1] += neighbours_.first[v];
    neighbours_.points.resize(neighbours_.first[n]);
    std::vector<int> fill(neighbours_.first.begin(), neighbours_.first.end() - 1);
    for (const auto& [v, w] : edges_)
    {
      neighbours_.points[fill[v]++] = w;
      neighbours_.points[fill[w]++] = v;
    }
  }

  /// Per point its distance in edges to the nearest point of `sources`, capped at `cap`.
  void ringDistances(const std::vector<int>& sources, int cap, std::vector<int>& rings) const
  {
    std::fill(rings.begin(), rings.end(), cap);
    std::vector<int> front, next;
    for (const int v : sources)
      if (rings[v] > 0)
      {
        rings[v] = 0;
        front.push_back(v);
      }
    for (int d = 1; d < cap && !front.empty(); ++d)
    {
      next.clear();
      for (const int v : front)
        for (int i = neighbours_.first[v]; i < neighbours_.first[v + 1]; ++i)
        {
          const int w = neighbours_.points[i];
          if (rings[w] > d)
          {
            rings[w] = d;
            next.push_back(w);
          }
        }
      front.swap(next);
    }
  }

  /// Blocks of consecutive points (the remesher numbers them patch by patch, so a block is
  /// mostly one region of the surface): a block's points are moved one after the other, in
  /// order, by one thread.
  static constexpr int blockSize = 256;

  /// Greedy colouring, in block order, of the blocks: no two blocks of one colour have points on
  /// a common face, so the moves in one block do not depend on those in another block of its
  /// colour (a point's target and guard only read the points of its faces), and the blocks of a
  /// colour can be moved in any order or in parallel with the same result. colours_[c] lists the
  /// moving points of the blocks of colour c in point order.
  void colourPoints()
  {
    const int n = static_cast<int>(roles_.size());
    const int blocks = (n + blockSize - 1) / blockSize;
    std::vector<int> colour(blocks, -1);
    std::vector<char> taken;
    colours_.clear();
    for (int b = 0; b < blocks; ++b)
    {
      taken.assign(colours_.size() + 1, 0);
      const auto take = [&](int f)
      {
        for (const int w : quads_[f])
          if (colour[w / blockSize] >= 0 && w / blockSize != b)
            taken[colour[w / blockSize]] = 1;
      };
      for (int v = b * blockSize; v < std::min(n, (b + 1) * blockSize); ++v)
        for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
        {
          const int f = stars_.corners[i].first;
          take(f);
          // The guard of a sharp edge reads the points of the face across it too.
          for (const int* g = sharp_.partners(f); g != sharp_.partnersEnd(f); ++g)
            take(*g);
        }
      colour[b] = static_cast<int>(std::find(taken.begin(), taken.end(), 0) - taken.begin());
      if (colour[b] == static_cast<int>(colours_.size()))
        colours_.emplace_back();
      for (int v = b * blockSize; v < std::min(n, (b + 1) * blockSize); ++v)
        if (roles_[v].kind != PointKind::Fixed)
          colours_[colour[b]].push_back(v);
    }
  }

  /// Tries to move every point of `batch` (of one colour, in point order), on up to
  /// SmoothingOptions::threads threads over contiguous chunks of whole blocks; marks in `next`
  /// the points of the faces of every point that moved farther than `tolerance`, and the points
  /// whose repair was refused.
  void moveAll(const std::vector<int>& batch,
    const Bounds& bounds,
    double tolerance,
    SmoothingResult& result,
    std::vector<char>& next)
  {
    // Below that a thread costs more than it saves (2048 when every colour started its threads;
    // then most colours of later sweeps, ~3 k points on garg66k, ran on one thread).
    constexpr size_t pointsPerThread = 512;
    const size_t threads = std::max<size_t>(
      1, std::min<size_t>(static_cast<size_t>(pool_.threads()), batch.size() / pointsPerThread));
    struct Chunk
    {
      std::vector<Figures> scratch;
      std::vector<int> far, retry;
      long long moves = 0, rejected = 0;
    };
    std::vector<Chunk> chunks(threads);
    const auto work = [&](size_t t)
    {
      Chunk& chunk = chunks[t];
      // Chunks start at block starts: a block is moved by one thread, in order.
      const auto blockStart = [&](size_t i)
      {
        while (i > 0 && i < batch.size() && batch[i] / blockSize == batch[i - 1] / blockSize)
          ++i;
        return std::min(i, batch.size());
      };
      const size_t from = blockStart(batch.size() * t / threads),
                   to = blockStart(batch.size() * (t + 1) / threads);
      for (size_t i = from; i < to; ++i)
      {
        const double moved = tryMove(batch[i], bounds, chunk.scratch);
        if (moved < 0)
        {
          ++chunk.rejected;
          // A refused repair is tried again: its neighbours may have made room meanwhile.
          if (worstAround(batch[i], nullptr).quality < bounds.quality)
            chunk.retry.push_back(batch[i]);
        }
        else
        {
          ++chunk.moves;
          if (moved > tolerance)
            chunk.far.push_back(batch[i]);
        }
      }
    };
    pool_.run(static_cast<int>(threads), [&](int t) { work(static_cast<size_t>(t)); });
    for (const Chunk& chunk : chunks)
    {
      result.moves += chunk.moves;
      result.rejectedMoves += chunk.rejected;
      for (const int v : chunk.far)
        markStar(v, next);
      for (const int v : chunk.retry)
        next[v] = 1;
    }
  }

  /// The points of every face around v (v included) are tried in the next sweep.
  void markStar(int v, std::vector<char>& next) const
  {
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
      for (const int w : quads_[stars_.corners[i].first])
        next[w] = 1;
  }

  double quadArea(int f) const
  {
    const auto& q = quads_[f];
    const auto& p = mesh_.points;
    return 0.5 * (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]).norm();
  }

  /// The scaled Jacobian as quadScaledJacobian (sharing its edges and lengths), Verdict's aspect
  /// ratio (longest edge × perimeter / (4 × area), 1 for a square) and the area deviation.
  Figures figures(int f) const
  {
    const auto& q = quads_[f];
    const auto& p = mesh_.points;
    const Vec3 e[4] = {
      p[q[1]] - p[q[0]], p[q[2]] - p[q[1]], p[q[3]] - p[q[2]], p[q[0]] - p[q[3]]
    };
    const double length[4] = { e[0].norm(), e[1].norm(), e[2].norm(), e[3].norm() };
    const double area = 0.5 * (e[0] + e[1]).cross(e[1] + e[2]).norm();
    Figures figures;
    constexpr double huge = std::numeric_limits<double>::max();
    const double shortest = *std::min_element(length, length + 4);
    if (shortest < std::numeric_limits<double>::min())
      return { 0.0, huge, huge, 0.0 }; // as quadScaledJacobian
    Vec3 normal = (e[0] - e[2]).cross(e[1] - e[3]);
    const double norm = normal.norm();
    if (norm > 0)
      normal /= norm;
    figures.quality = huge;
    for (int k = 0; k < 4; ++k)
      figures.quality = std::min(figures.quality,
        normal.dot(e[(k + 3) % 4].cross(e[k])) / (length[k] * length[(k + 3) % 4]));
    const double longest = *std::max_element(length, length + 4);
    figures.aspectRatio =
      area > 0 ? longest * (length[0] + length[1] + length[2] + length[3]) / (4 * area) : huge;
    figures.areaDeviation = area > 0 ? std::max(area / meanArea_, meanArea_ / area) : huge;
    figures.area = area;
    return figures;
  }

  /// The worst figures around v from the cache (the current positions), or recomputed into
  /// `fresh` (one entry per face of the star) when it is given.
  Figures worstAround(int v, std::vector<Figures>* fresh) const
  {
    Figures worst{ std::numeric_limits<double>::max(), 0, 0 };
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
    {
      const int f = stars_.corners[i].first;
      const Figures& x = fresh ? ((*fresh)[i - stars_.first[v]] = figures(f)) : cached_[f];
      worst.quality = std::min(worst.quality, x.quality);
      worst.aspectRatio = std::max(worst.aspectRatio, x.aspectRatio);
      worst.areaDeviation = std::max(worst.areaDeviation, x.areaDeviation);
    }
    return worst;
  }

  /// The scaled Jacobian first: a move may not lower it below its bound (unless it raises the
  /// star's worst). Around an element below that bound a move is a repair and only its scaled
  /// Jacobian counts; elsewhere neither the aspect ratio nor the area deviation may get worse
  /// past its bound.
  static bool acceptable(const Figures& before, const Figures& after, const Bounds& bounds)
  {
    if (!(after.quality >= before.quality || after.quality >= bounds.quality))
      return false;
    if (before.quality < bounds.quality)
      return true;
    return (after.aspectRatio <= before.aspectRatio || after.aspectRatio <= bounds.aspectRatio) &&
      (after.areaDeviation <= before.areaDeviation || after.areaDeviation <= bounds.areaDeviation);
  }

  /// Whether the sharp edges of v's faces are all kept (SmoothingOptions::sharpEdgeAngle).
  bool sharpEdgesHold(int v) const
  {
    if (sharp_.empty())
      return true;
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
      if (!sharp_.holds(stars_.corners[i].first, quads_, mesh_.points))
        return false;
    return true;
  }

  double worstQuality() const
  {
    double worst = std::numeric_limits<double>::max();
    for (const Figures& f : cached_)
      worst = std::min(worst, f.quality);
    return cached_.empty() ? 0 : worst;
  }

  double meanEdgeLength() const
  {
    double sum = 0;
    long long count = 0;
    for (const auto& q : quads_)
      for (int k = 0; k < 4; ++k)
      {
        sum += (mesh_.points[q[k]] - mesh_.points[q[(k + 1) % 4]]).norm();
        ++count;
      }
    return count ? sum / count : 0;
  }

  /// Interior: the mean of the edge neighbours' centroid (Laplacian) and of the positions that
  /// would make each incident quad a parallelogram (a + c − b), which keeps corners square on
  /// a regular grid and gives 360°/valence at a singular vertex.
  Vec3 interiorTarget(int v) const
  {
    Vec3 laplacian = Vec3::Zero(), parallelogram = Vec3::Zero();
    const int count = stars_.first[v + 1] - stars_.first[v];
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
    {
      const auto& q = quads_[stars_.corners[i].first];
      const int k = stars_.corners[i].second;
      const Vec3& a = mesh_.points[q[(k + 1) % 4]];
      const Vec3& b = mesh_.points[q[(k + 2) % 4]];
      const Vec3& c = mesh_.points[q[(k + 3) % 4]];
      laplacian += a; // every edge neighbour is "next" in exactly one incident quad
      parallelogram += a + c - b;
    }
    return 0.5 * (laplacian + parallelogram) / count;
  }

  /// Moves v if the guard allows; returns the distance moved, or -1 when rejected.
  double tryMove(int v, const Bounds& bounds, std::vector<Figures>& scratch)
  {
    const Vec3 old = mesh_.points[v];
    const bool interior = roles_[v].kind == PointKind::Interior;
    // A line point without two neighbours on its line (a curve end inside a patch row) aims
    // where an interior point would, but still slides along its line.
    const Vec3 goal = interior || roles_[v].boundaryNeighbour[0] < 0
      ? interiorTarget(v)
      : Vec3(0.5 *
          (mesh_.points[roles_[v].boundaryNeighbour[0]] +
            mesh_.points[roles_[v].boundaryNeighbour[1]]));
    const Vec3 target = old + options_.relaxation * (goal - old);
    if ((target - old).squaredNorm() <= stillMove_ * stillMove_)
      return 0; // as good as still: not worth a projection and the guard
    const Figures before = worstAround(v, nullptr);
    SurfacePoint landing;
    BoundaryPoint slid;
    if (interior)
      landing = projectInterior(where_[v], target, 64);
    else
    {
      slid = slideAlongLine(input_, positions_, walk_, onBoundary_[v], target);
      landing = surfacePointOf(slid);
    }
    const Vec3 moved = evaluateSurface(input_, positions_, landing);
    mesh_.points[v] = moved;
    scratch.resize(stars_.first[v + 1] - stars_.first[v]);
    const Figures after = worstAround(v, &scratch);
    if (!acceptable(before, after, bounds) || !sharpEdgesHold(v))
    {
      mesh_.points[v] = old;
      return options_.untangle && interior && before.quality <= untangleQuality
        ? repairMove(v, before, bounds, scratch)
        : -1;
    }
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
      cached_[stars_.corners[i].first] = scratch[i - stars_.first[v]];
    where_[v] = landing;
    if (roles_[v].kind == PointKind::Boundary)
      onBoundary_[v] = slid;
    return (moved - old).norm();
  }

  /// With SmoothingOptions::untangle, a refused move next to an element of at most this scaled
  /// Jacobian (inverted) tries the repair moves.
  static constexpr double untangleQuality = 0.0;

  /// A refused move of an interior point next to a (nearly) inverted element: the
  /// smoothing goal is no untangler (around a sheared fold, as the grid of a patch mapped across
  /// a removed singularity pair makes, it inverts a neighbour instead), so the goals of the
  /// single incident quads (their parallelogram corner a + c − b), at the relaxation and at half
  /// of it, are tried and the one with the best star quality that the guard accepts is taken;
  /// unlike other repairs, it may not make the star's aspect ratio worse past its bound
  /// (unguarded, fandisk_like_f2000's aspect p99 went from 3.8 to 5.9). Returns the distance
  /// moved, or -1 when none is acceptable.
  double repairMove(int v,
    const Figures& before,
    const Bounds& bounds,
    std::vector<Figures>& scratch)
  {
    const Vec3 old = mesh_.points[v];
    std::vector<Figures> trial(scratch.size());
    double bestQuality = before.quality;
    SurfacePoint bestLanding;
    Vec3 bestPoint = old;
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
    {
      const auto& q = quads_[stars_.corners[i].first];
      const int k = stars_.corners[i].second;
      const Vec3 goal =
        mesh_.points[q[(k + 1) % 4]] + mesh_.points[q[(k + 3) % 4]] - mesh_.points[q[(k + 2) % 4]];
      for (const double fraction : { options_.relaxation, 0.5 * options_.relaxation })
      {
        const SurfacePoint landing = projectInterior(where_[v], old + fraction * (goal - old), 64);
        mesh_.points[v] = evaluateSurface(input_, positions_, landing);
        const Figures after = worstAround(v, &trial);
        if (after.quality > bestQuality && acceptable(before, after, bounds) && sharpEdgesHold(v) &&
          (after.aspectRatio <= before.aspectRatio || after.aspectRatio <= bounds.aspectRatio))
        {
          bestQuality = after.quality;
          bestLanding = landing;
          bestPoint = mesh_.points[v];
          scratch = trial;
        }
      }
    }
    mesh_.points[v] = bestPoint;
    if (bestQuality <= before.quality)
      return -1;
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
      cached_[stars_.corners[i].first] = scratch[i - stars_.first[v]];
    where_[v] = bestLanding;
    return (bestPoint - old).norm();
  }

  WorkerPool pool_;        ///< the threads of SmoothingOptions::threads (the calling one included)
  TangentRelaxer relaxer_; ///< the global steps' solves on pool_, its arrays kept step to step
  const QuadMesh& input_;
  const std::vector<Vec3>& positions_;
  PolygonMesh& mesh_;
  std::vector<SurfacePoint>& where_;
  const SmoothingOptions& options_;
  PointStars stars_;
  std::vector<std::array<int, 4>> quads_; ///< mesh_.polygons, flat
  SlidingLines lines_;                    ///< boundary loops and feature curves
  LineWalk walk_;                         ///< along lines_
  std::vector<PointRole> roles_;
  std::vector<BoundaryPoint> onBoundary_;
  SharpEdgeGuard sharp_;        ///< the edges kept sharp (SmoothingOptions::sharpEdgeAngle)
  std::vector<Figures> cached_; ///< per face: its figures at the current positions
  std::vector<std::vector<int>> colours_;  ///< moving points by block colour, see colourPoints
  std::vector<std::pair<int, int>> edges_; ///< the mesh's edges (lower id first), for global steps
  struct
  {
    std::vector<int> first, points; ///< CSR: the edge neighbours of every point
  } neighbours_;
  double meanArea_ = 0;      ///< Ā: the mean element area, the size every element aims at
  double h_ = 0;             ///< the mean edge length
  double stillMove_ = 0;     ///< moves shorter than this are not made: a tenth of the tolerance
  double startFraction_ = 1; ///< where a global step starts: where the last one was taken
};
} // namespace

//------------------------------------------------------------------------------
double quadScaledJacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 e[4] = { b - a, c - b, d - c, a - d };
  const double length[4] = { e[0].norm(), e[1].norm(), e[2].norm(), e[3].norm() };
  if (*std::min_element(length, length + 4) < std::numeric_limits<double>::min())
    return 0;
  Vec3 normal = (e[0] - e[2]).cross(e[1] - e[3]);
  const double norm = normal.norm();
  if (norm > 0)
    normal /= norm;
  double worst = std::numeric_limits<double>::max();
  for (int k = 0; k < 4; ++k)
  {
    const int before = (k + 3) % 4;
    const double area = normal.dot(e[before].cross(e[k]));
    worst = std::min(worst, area / (length[k] * length[before]));
  }
  return worst;
}

//------------------------------------------------------------------------------
SmoothingResult smoothOnSurface(const QuadMesh& input,
  const std::vector<Vec3>& positions,
  PolygonMesh& mesh,
  std::vector<SurfacePoint>& where,
  const std::vector<char>& movable,
  const SmoothingOptions& options,
  const FeatureCurves* features)
{
  QL_ASSERT(where.size() == mesh.points.size() && movable.size() == mesh.points.size(),
    "one surface point and one movable flag per point expected");
  for (const auto& q : mesh.polygons)
    QL_ASSERT(q.size() == 4, "smoothOnSurface needs a pure quad mesh");
  if (options.sweeps <= 0 || mesh.polygons.empty())
    return SmoothingResult{};
  return Smoother(input, positions, mesh, where, movable, options, features).run();
}

} // namespace ql
