#include "Remesh/SurfacePoint.h"

#include <algorithm>
#include <cmath>

namespace ql
{

namespace
{
using Vec2 = Eigen::Vector2d;

/// Local coordinates of corner c of a face's unit square.
Vec2 cornerUv(int c)
{
  static const double x[4] = { 0, 1, 1, 0 }, y[4] = { 0, 0, 1, 1 };
  return Vec2(x[c & 3], y[c & 3]);
}

/// Parameter along side s (from corner s to corner s + 1) of a point on that side.
double alongSide(int s, const Vec2& uv)
{
  switch (s & 3)
  {
    case 0:
      return uv.x();
    case 1:
      return uv.y();
    case 2:
      return 1 - uv.x();
    default:
      return 1 - uv.y();
  }
}

/// Distance of uv to the line of side s in local coordinates.
double offSide(int s, const Vec2& uv)
{
  switch (s & 3)
  {
    case 0:
      return std::abs(uv.y());
    case 1:
      return std::abs(1 - uv.x());
    case 2:
      return std::abs(1 - uv.y());
    default:
      return std::abs(uv.x());
  }
}

Vec2 clampToSquare(const Vec2& uv)
{
  return Vec2(std::clamp(uv.x(), 0.0, 1.0), std::clamp(uv.y(), 0.0, 1.0));
}

Halfedge nextBoundaryHalfedge(const QuadMesh& mesh, Halfedge h)
{
  Halfedge g = QuadMesh::next(h);
  while (!mesh.isBoundaryHalfedge(g))
    g = QuadMesh::next(mesh.opposite(g));
  return g;
}

Halfedge previousBoundaryHalfedge(const QuadMesh& mesh, Halfedge h)
{
  Halfedge g = QuadMesh::prev(h);
  while (!mesh.isBoundaryHalfedge(g))
    g = QuadMesh::prev(mesh.opposite(g));
  return g;
}

/// Closest parameter on the segment of halfedge h to `target`, in [0, 1].
double closestOnEdge(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  Halfedge h,
  const Vec3& target)
{
  const Vec3& a = positions[mesh.tail(h)];
  const Vec3 e = positions[mesh.tip(h)] - a;
  const double ee = e.squaredNorm();
  return ee > 0 ? std::clamp((target - a).dot(e) / ee, 0.0, 1.0) : 0.0;
}
} // namespace

//------------------------------------------------------------------------------
Vec3 evaluateSurface(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const SurfacePoint& p)
{
  const double x = p.uv.x(), y = p.uv.y();
  const auto& q = mesh.face(p.face);
  return ((1 - x) * (1 - y)) * positions[q[0]] + (x * (1 - y)) * positions[q[1]] +
    (x * y) * positions[q[2]] + ((1 - x) * y) * positions[q[3]];
}

//------------------------------------------------------------------------------
SurfacePoint projectOntoSurface(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const SurfacePoint& start,
  const Vec3& target,
  int maximumSteps,
  const std::vector<char>* barrier,
  double tolerance)
{
  SurfacePoint p = start;
  int crossingsInPlace = 0; // crossings without progress: the closest point is on that edge
  for (int step = 0; step < maximumSteps; ++step)
  {
    const auto& q = mesh.face(p.face);
    const Vec3 &a = positions[q[0]], &b = positions[q[1]], &c = positions[q[2]],
               &d = positions[q[3]];
    const double u = p.uv.x(), v = p.uv.y();
    const Vec3 x = ((1 - u) * (1 - v)) * a + (u * (1 - v)) * b + (u * v) * c + ((1 - u) * v) * d;
    const Vec3 du = (1 - v) * (b - a) + v * (c - d);
    const Vec3 dv = (1 - u) * (d - a) + u * (c - b);
    const Vec3 r = x - target;
    const double a11 = du.dot(du), a12 = du.dot(dv), a22 = dv.dot(dv);
    const double det = a11 * a22 - a12 * a12;
    if (!(std::abs(det) > 1e-300))
      break;
    const double g1 = du.dot(r), g2 = dv.dot(r);
    const Vec2 s(-(a22 * g1 - a12 * g2) / det, -(a11 * g2 - a12 * g1) / det);
    // Linear convergence off the surface (defaultProjectionTolerance): the tolerance decides
    // how many of the last steps are taken; the point is on the surface in any case.
    if (s.lpNorm<Eigen::Infinity>() < tolerance)
      break;
    // Where the step leaves the unit square, if it does.
    double exitAt = 1;
    int side = -1;
    const auto consider = [&](double delta, double from, int sideIfUp, int sideIfDown)
    {
      if (delta > 0 && from + delta > 1 && (1 - from) / delta < exitAt)
      {
        exitAt = (1 - from) / delta;
        side = sideIfUp;
      }
      else if (delta < 0 && from + delta < 0 && -from / delta < exitAt)
      {
        exitAt = -from / delta;
        side = sideIfDown;
      }
    };
    consider(s.x(), u, 1, 3);
    consider(s.y(), v, 2, 0);
    if (side < 0)
    {
      p.uv += s;
      crossingsInPlace = 0;
      continue;
    }
    const Halfedge exit = QuadMesh::halfedge(p.face, side);
    const Halfedge opposite = mesh.opposite(exit);
    if (opposite == invalidIndex || (barrier && (*barrier)[exit]))
    {
      const Vec2 slid = clampToSquare(p.uv + s); // slide along the boundary side
      if ((slid - p.uv).lpNorm<Eigen::Infinity>() < 1e-14)
        break;
      p.uv = slid;
      continue;
    }
    const Vec2 onEdge = clampToSquare(p.uv + exitAt * s);
    crossingsInPlace = exitAt < 1e-12 ? crossingsInPlace + 1 : 0;
    if (crossingsInPlace > 2)
      break;
    const double t = alongSide(side, onEdge);
    const int j = QuadMesh::cornerOf(opposite);
    p.face = QuadMesh::faceOf(opposite);
    p.uv = clampToSquare(cornerUv(j) + (1 - t) * (cornerUv(j + 1) - cornerUv(j)));
  }
  p.uv = clampToSquare(p.uv);
  return p;
}

//------------------------------------------------------------------------------
BoundaryPoint boundaryPointOf(const QuadMesh& mesh, const SurfacePoint& p, double tolerance)
{
  BoundaryPoint best;
  double nearest = tolerance;
  for (int s = 0; s < 4; ++s)
  {
    const Halfedge h = QuadMesh::halfedge(p.face, s);
    if (!mesh.isBoundaryHalfedge(h) || offSide(s, p.uv) > nearest)
      continue;
    nearest = offSide(s, p.uv);
    best.halfedge = h;
    best.t = std::clamp(alongSide(s, p.uv), 0.0, 1.0);
  }
  return best;
}

//------------------------------------------------------------------------------
SurfacePoint surfacePointOf(const BoundaryPoint& b)
{
  const int s = QuadMesh::cornerOf(b.halfedge);
  SurfacePoint p;
  p.face = QuadMesh::faceOf(b.halfedge);
  p.uv = clampToSquare(cornerUv(s) + b.t * (cornerUv(s + 1) - cornerUv(s)));
  return p;
}

//------------------------------------------------------------------------------
BoundaryPoint projectOntoBoundary(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const BoundaryPoint& start,
  const Vec3& target,
  int maximumSteps)
{
  LineWalk boundary;
  boundary.following = [&mesh](Halfedge h)
  { return mesh.isSingular(mesh.tip(h)) ? invalidIndex : nextBoundaryHalfedge(mesh, h); };
  boundary.preceding = [&mesh](Halfedge h)
  { return mesh.isSingular(mesh.tail(h)) ? invalidIndex : previousBoundaryHalfedge(mesh, h); };
  return slideAlongLine(mesh, positions, boundary, start, target, maximumSteps);
}

//------------------------------------------------------------------------------
BoundaryPoint slideAlongLine(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const LineWalk& line,
  const BoundaryPoint& start,
  const Vec3& target,
  int maximumSteps)
{
  BoundaryPoint b = start;
  b.t = closestOnEdge(mesh, positions, b.halfedge, target);
  for (int step = 0; step < maximumSteps; ++step)
  {
    const Halfedge next = b.t >= 1 ? line.following(b.halfedge)
      : b.t <= 0                   ? line.preceding(b.halfedge)
                                   : invalidIndex;
    if (next == invalidIndex)
      break;
    const double t = closestOnEdge(mesh, positions, next, target);
    if (b.t >= 1 ? t <= 0 : t >= 1)
      break; // the closest point is the vertex between the two edges
    b = { next, t };
  }
  return b;
}

} // namespace ql
