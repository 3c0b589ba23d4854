#include "SurfaceDistance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace ql
{
namespace test
{

namespace
{
/// Distance from p to the bilinear patch of corners q (in the order 00, 10, 11, 01).
double distanceToBilinear(const std::array<Vec3, 4>& q, const Vec3& p)
{
  double best = HUGE_VAL;
  const double starts[5][2] = {
    { 0.5, 0.5 }, { 0.1, 0.1 }, { 0.9, 0.1 }, { 0.9, 0.9 }, { 0.1, 0.9 }
  };
  for (const auto& start : starts)
  {
    double u = start[0], v = start[1];
    for (int iteration = 0; iteration < 30; ++iteration)
    {
      const Vec3 b =
        (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
      const Vec3 du = (1 - v) * (q[1] - q[0]) + v * (q[2] - q[3]);
      const Vec3 dv = (1 - u) * (q[3] - q[0]) + u * (q[2] - q[1]);
      const Vec3 r = b - p;
      // Gauss-Newton step on |B(u, v) - p|², clamped to the unit square.
      const double a11 = du.dot(du), a12 = du.dot(dv), a22 = dv.dot(dv);
      const double g1 = du.dot(r), g2 = dv.dot(r);
      const double det = a11 * a22 - a12 * a12;
      if (std::abs(det) < 1e-300)
        break;
      const double su = (a22 * g1 - a12 * g2) / det, sv = (a11 * g2 - a12 * g1) / det;
      u = std::clamp(u - su, 0.0, 1.0);
      v = std::clamp(v - sv, 0.0, 1.0);
      if (std::abs(su) + std::abs(sv) < 1e-15)
        break;
    }
    const Vec3 b =
      (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
    best = std::min(best, (b - p).norm());
  }
  return best;
}
} // namespace

//------------------------------------------------------------------------------
double maximumDistanceToBilinearSurface(const PolygonMesh& quads, const std::vector<Vec3>& points)
{
  Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
  for (const Vec3& p : quads.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  const double cell = diagonal / std::max(1.0, std::cbrt(double(quads.polygons.size())));
  const auto key = [&](const Vec3& p, int axis)
  { return static_cast<long long>(std::floor((p[axis] - lo[axis]) / cell)); };
  const auto hash = [](long long x, long long y, long long z)
  { return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL); };
  std::unordered_map<long long, std::vector<int>> grid;
  const double slack = 1e-9 * diagonal;
  for (int f = 0; f < static_cast<int>(quads.polygons.size()); ++f)
  {
    Vec3 a = Vec3::Constant(HUGE_VAL), b = Vec3::Constant(-HUGE_VAL);
    for (const int id : quads.polygons[f])
    {
      a = a.cwiseMin(quads.points[id]);
      b = b.cwiseMax(quads.points[id]);
    }
    a.array() -= slack;
    b.array() += slack;
    for (long long x = key(a, 0); x <= key(b, 0); ++x)
      for (long long y = key(a, 1); y <= key(b, 1); ++y)
        for (long long z = key(a, 2); z <= key(b, 2); ++z)
          grid[hash(x, y, z)].push_back(f);
  }
  double worst = 0;
  for (const Vec3& p : points)
  {
    double best = HUGE_VAL;
    const auto it = grid.find(hash(key(p, 0), key(p, 1), key(p, 2)));
    if (it != grid.end())
      for (const int f : it->second)
      {
        const auto& q = quads.polygons[f];
        best = std::min(best,
          distanceToBilinear(
            { quads.points[q[0]], quads.points[q[1]], quads.points[q[2]], quads.points[q[3]] }, p));
        if (best < 1e-13 * diagonal)
          break;
      }
    worst = std::max(worst, best);
  }
  return worst;
}

} // namespace test
} // namespace ql
