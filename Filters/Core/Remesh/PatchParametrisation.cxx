#include "Remesh/PatchParametrisation.h"

#include "Common/Assert.h"

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <map>

namespace ql
{

//------------------------------------------------------------------------------
namespace
{
using Vec2 = Eigen::Vector2d;

Vec2 toVec2(const ExactPoint& p)
{
  return Vec2(double(p.x) / double(p.denominator), double(p.y) / double(p.denominator));
}

/// Polygon edge c of a half-arc: its face and end points in that face.
struct EdgeOnFace
{
  Face face;
  Vec2 from, to;
};

EdgeOnFace edgeOf(const Layout& layout, int c)
{
  return { layout.polygons[layout.polygonOfCorner[c]].face,
    toVec2(layout.corners[c].position),
    toVec2(layout.corners[layout.nextCorner(c)].position) };
}

SurfacePoint clamped(Face f, const Vec2& local)
{
  return { f, Vec2(std::clamp(local.x(), 0.0, 1.0), std::clamp(local.y(), 0.0, 1.0)) };
}

/// The square's point at fraction t of side s (corner s to corner s + 1).
Vec2 onSquareSide(int s, double t)
{
  static const Vec2 corner[5] = { Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0) };
  return (1 - t) * corner[s] + t * corner[s + 1];
}

/// Floater's mean-value weights of the map's triangles (angles and lengths in 3D).
std::vector<std::map<int, double>> meanValueWeights(const std::vector<Vec3>& x,
  const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<std::map<int, double>> w(x.size());
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
      const Vec3 a = x[j] - x[i], b = x[l] - x[i];
      const double ra = std::max(a.norm(), 1e-300), rb = std::max(b.norm(), 1e-300);
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      const double half = std::tan(angle / 2);
      w[i][j] += half / ra;
      w[i][l] += half / rb;
    }
  return w;
}
} // namespace

//------------------------------------------------------------------------------
bool isValidWithRemovedInside(const Layout& layout, int p, const std::vector<Vertex>& removed)
{
  const LayoutPatch& patch = layout.patches[p];
  if (patch.boundaryCycles.size() != 1 || patch.visits.size() != 4 || patch.convexCorners != 4 ||
    patch.hasNodelessBoundary)
    return false;
  return std::all_of(patch.innerSingularNodes.begin(),
    patch.innerSingularNodes.end(),
    [&](int node)
    { return std::binary_search(removed.begin(), removed.end(), layout.nodes[node].vertex); });
}

//------------------------------------------------------------------------------
namespace
{
/// The map's triangles: each convex polygon of the patch around its centroid (never
/// degenerate, unlike a fan). Gives the map vertex of every arrangement point on a corner.
std::map<int, int> triangulatePatch(PatchParametrisation& map, const Layout& layout, int p)
{
  std::map<int, int> vertexOfPoint; // arrangement point -> map vertex
  const auto vertexAt = [&](int point, Face face, const Vec2& local)
  {
    const auto [it, inserted] = vertexOfPoint.emplace(point, static_cast<int>(map.point.size()));
    if (inserted)
      map.point.push_back(clamped(face, local));
    return it->second;
  };
  for (const int polygon : layout.patches[p].polygons)
  {
    const LayoutPolygon& P = layout.polygons[polygon];
    Vec2 centroid = Vec2::Zero();
    for (int c = P.firstCorner; c < P.firstCorner + P.numberOfCorners; ++c)
      centroid += toVec2(layout.corners[c].position) / P.numberOfCorners;
    const int centre = static_cast<int>(map.point.size());
    map.point.push_back(clamped(P.face, centroid));
    for (int c = P.firstCorner; c < P.firstCorner + P.numberOfCorners; ++c)
    {
      const int d = layout.nextCorner(c);
      const Vec2 a = toVec2(layout.corners[c].position), b = toVec2(layout.corners[d].position);
      map.triangles.push_back({ centre,
        vertexAt(layout.corners[c].point, P.face, a),
        vertexAt(layout.corners[d].point, P.face, b) });
      map.triangleFace.push_back(P.face);
      map.triangleLocal.push_back({ centroid, a, b });
    }
  }
  return vertexOfPoint;
}

//------------------------------------------------------------------------------
/// The patch's boundary onto the unit square by integer-grid arc length, side s onto the
/// square's side s: writes the boundary vertices' map.uv, which must already hold one entry per
/// map vertex (parametrisePatch sizes it after triangulatePatch); returns which map vertices are
/// fixed.
std::vector<char> mapBoundaryOntoSquare(PatchParametrisation& map,
  const Layout& layout,
  int p,
  const std::map<int, int>& vertexOfPoint)
{
  std::vector<char> fixed(map.point.size(), 0);
  const std::vector<int>& cycle = layout.patches[p].boundaryCycles.front();
  for (int s = 0; s < 4; ++s)
  {
    const std::vector<int>& edges = layout.halfArcs[cycle[s]].edges;
    double total = 0;
    for (const int c : edges)
    {
      const EdgeOnFace e = edgeOf(layout, c);
      total += (e.to - e.from).norm();
    }
    double along = 0;
    for (const int c : edges)
    {
      const auto it = vertexOfPoint.find(layout.corners[c].point);
      QL_ASSERT(it != vertexOfPoint.end(), "a boundary point of patch " << p << " is no corner");
      map.uv[it->second] = onSquareSide(s, along / total);
      fixed[it->second] = 1;
      const EdgeOnFace e = edgeOf(layout, c);
      along += (e.to - e.from).norm();
    }
  }
  return fixed;
}

//------------------------------------------------------------------------------
/// The inner vertices' uv from the mean-value system (weights of the 3D triangles) with the
/// boundary fixed (map.uv sized, its `fixed` entries set: mapBoundaryOntoSquare); false when the
/// system is singular.
bool solveMeanValueSystem(PatchParametrisation& map,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed)
{
  const int n = static_cast<int>(map.point.size());
  std::vector<Vec3> x(n);
  for (int i = 0; i < n; ++i)
    x[i] = evaluateSurface(mesh, positions, map.point[i]);
  const auto w = meanValueWeights(x, map.triangles);
  std::vector<int> unknown(n, -1);
  int unknowns = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed[i])
      unknown[i] = unknowns++;
  if (unknowns == 0)
    return true;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 2);
  for (int i = 0; i < n; ++i)
    if (!fixed[i])
      for (const auto& [j, wij] : w[i])
      {
        entries.emplace_back(unknown[i], unknown[i], wij);
        if (fixed[j])
          rhs.row(unknown[i]) += wij * map.uv[j].transpose();
        else
          entries.emplace_back(unknown[i], unknown[j], -wij);
      }
  Eigen::SparseMatrix<double> A(unknowns, unknowns);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  if (lu.info() != Eigen::Success)
    return false;
  const Eigen::MatrixXd solution = lu.solve(rhs);
  for (int i = 0; i < n; ++i)
    if (!fixed[i])
      map.uv[i] = solution.row(unknown[i]).transpose();
  return true;
}

//------------------------------------------------------------------------------
/// Whether every map triangle is counter-clockwise in uv (positive area): the map is then
/// one-to-one inside the square, its boundary being mapped onto the square's in order (Tutte,
/// Floater); a triangle of zero or negative area means it folds over.
bool everyTriangleKeepsItsOrientation(const PatchParametrisation& map)
{
  return std::all_of(map.triangles.begin(),
    map.triangles.end(),
    [&](const std::array<int, 3>& t)
    {
      const Vec2 a = map.uv[t[1]] - map.uv[t[0]], b = map.uv[t[2]] - map.uv[t[0]];
      return a.x() * b.y() - a.y() * b.x() > 0;
    });
}
} // namespace

//------------------------------------------------------------------------------
PatchParametrisation parametrisePatch(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const Layout& layout,
  int p)
{
  PatchParametrisation map;
  const std::map<int, int> vertexOfPoint = triangulatePatch(map, layout, p);
  map.uv.assign(map.point.size(), Vec2::Zero());
  const std::vector<char> fixed = mapBoundaryOntoSquare(map, layout, p, vertexOfPoint);
  if (!solveMeanValueSystem(map, mesh, positions, fixed))
  {
    map.message = "patch " + std::to_string(p) + ": the mean-value system is singular";
    return map;
  }
  if (!everyTriangleKeepsItsOrientation(map))
  {
    map.message = "patch " + std::to_string(p) + ": its map onto the square folds over";
    return map;
  }
  map.bijective = true;
  return map;
}

//------------------------------------------------------------------------------
SurfacePoint PatchParametrisation::locate(const Eigen::Vector2d& target) const
{
  double best = -1e300;
  int bestTriangle = -1;
  Eigen::Vector3d bestLambda(1, 0, 0);
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
  {
    const Vec2 a = uv[triangles[t][0]], b = uv[triangles[t][1]], c = uv[triangles[t][2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (!(std::abs(area) > 0))
      continue;
    const Vec2 q = target - a;
    const double l1 = (q.x() * (c - a).y() - q.y() * (c - a).x()) / area;
    const double l2 = ((b - a).x() * q.y() - (b - a).y() * q.x()) / area;
    const Eigen::Vector3d lambda(1 - l1 - l2, l1, l2);
    if (lambda.minCoeff() > best)
    {
      best = lambda.minCoeff();
      bestTriangle = t;
      bestLambda = lambda;
    }
  }
  QL_ASSERT(bestTriangle >= 0, "an empty parametrisation");
  const Eigen::Vector3d lambda = bestLambda.cwiseMax(0.0) / bestLambda.cwiseMax(0.0).sum();
  const auto& local = triangleLocal[bestTriangle];
  return clamped(
    triangleFace[bestTriangle], lambda[0] * local[0] + lambda[1] * local[1] + lambda[2] * local[2]);
}

} // namespace ql
