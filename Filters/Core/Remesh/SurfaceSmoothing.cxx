#include "Remesh/SurfaceSmoothing.h"

#include "Common/Assert.h"
#include "Remesh/SlidingLines.h"

#include <Eigen/Geometry>

#include <algorithm>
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
    : input_(input)
    , positions_(positions)
    , mesh_(mesh)
    , where_(where)
    , options_(options)
    , stars_(buildStars(mesh))
    , lines_(buildSlidingLines(input, features))
  {
    walk_ = lines_.walk();
    roles_ = classifyPoints(input, mesh, stars_, where, movable, lines_, onBoundary_);
    cached_.resize(mesh.polygons.size());
    for (size_t f = 0; f < mesh.polygons.size(); ++f)
      cached_[f] = quality(static_cast<int>(f));
  }

  SmoothingResult run()
  {
    SmoothingResult result;
    result.worstQualityBefore = result.worstQualityAfter = worstQuality();
    const double tolerance = options_.convergence * meanEdgeLength();
    for (int sweep = 0; sweep < options_.sweeps; ++sweep)
    {
      const double worst = worstQuality();
      const double bound = std::max(options_.acceptedQuality, worst);
      double largestMove = 0;
      for (int v = 0; v < static_cast<int>(roles_.size()); ++v)
      {
        if (roles_[v].kind == PointKind::Fixed)
          continue;
        const double moved = tryMove(v, bound);
        if (moved < 0)
          ++result.rejectedMoves;
        else
        {
          ++result.moves;
          largestMove = std::max(largestMove, moved);
        }
      }
      ++result.sweeps;
      if (largestMove <= tolerance)
        break;
    }
    result.worstQualityAfter = worstQuality();
    return result;
  }

private:
  double quality(int f) const
  {
    const auto& q = mesh_.polygons[f];
    const auto& p = mesh_.points;
    return quadScaledJacobian(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
  }

  /// The worst quality around v from the cache (the current positions) or recomputed.
  double worstAround(int v, bool recompute)
  {
    double worst = std::numeric_limits<double>::max();
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
    {
      const int f = stars_.corners[i].first;
      worst = std::min(worst, recompute ? (moved_[i - stars_.first[v]] = quality(f)) : cached_[f]);
    }
    return worst;
  }

  double worstQuality() const
  {
    return cached_.empty() ? 0 : *std::min_element(cached_.begin(), cached_.end());
  }

  double meanEdgeLength() const
  {
    double sum = 0;
    long long count = 0;
    for (const auto& q : mesh_.polygons)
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
      const auto& q = mesh_.polygons[stars_.corners[i].first];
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
  double tryMove(int v, double bound)
  {
    const Vec3 old = mesh_.points[v];
    const double before = worstAround(v, false);
    Vec3 target;
    SurfacePoint landing;
    BoundaryPoint slid;
    if (roles_[v].kind == PointKind::Interior)
    {
      target = old + options_.relaxation * (interiorTarget(v) - old);
      landing = projectOntoSurface(input_,
        positions_,
        where_[v],
        target,
        64,
        lines_.hasFeatures ? &lines_.isFeatureHalfedge : nullptr);
    }
    else
    {
      const Vec3 mid = roles_[v].boundaryNeighbour[0] < 0 ? interiorTarget(v)
                                                          : 0.5 *
          (mesh_.points[roles_[v].boundaryNeighbour[0]] +
            mesh_.points[roles_[v].boundaryNeighbour[1]]);
      target = old + options_.relaxation * (mid - old);
      slid = slideAlongLine(input_, positions_, walk_, onBoundary_[v], target);
      landing = surfacePointOf(slid);
    }
    const Vec3 moved = evaluateSurface(input_, positions_, landing);
    mesh_.points[v] = moved;
    moved_.resize(stars_.first[v + 1] - stars_.first[v]);
    const double after = worstAround(v, true);
    if (!(after >= before || after >= bound))
    {
      mesh_.points[v] = old;
      return -1;
    }
    for (int i = stars_.first[v]; i < stars_.first[v + 1]; ++i)
      cached_[stars_.corners[i].first] = moved_[i - stars_.first[v]];
    where_[v] = landing;
    if (roles_[v].kind == PointKind::Boundary)
      onBoundary_[v] = slid;
    return (moved - old).norm();
  }

  const QuadMesh& input_;
  const std::vector<Vec3>& positions_;
  PolygonMesh& mesh_;
  std::vector<SurfacePoint>& where_;
  const SmoothingOptions& options_;
  PointStars stars_;
  SlidingLines lines_; ///< boundary loops and feature curves
  LineWalk walk_;      ///< along lines_
  std::vector<PointRole> roles_;
  std::vector<BoundaryPoint> onBoundary_;
  std::vector<double> cached_; ///< per face: its quality at the current positions
  std::vector<double> moved_;  ///< the star's qualities at a tried position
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
