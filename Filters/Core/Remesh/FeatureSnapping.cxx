#include "Remesh/FeatureSnapping.h"

#include "Remesh/SurfaceSmoothing.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace ql
{

namespace
{
/// The faces around every output point, and whether it is on the output's boundary.
struct Stars
{
  std::vector<std::vector<int>> faces;
  std::vector<char> boundary;
};

Stars buildStars(const PolygonMesh& mesh)
{
  Stars stars;
  stars.faces.assign(mesh.points.size(), {});
  stars.boundary.assign(mesh.points.size(), 0);
  // A sorted vector, not a std::map: on a 68 k-quad remesh the map was a third of this step.
  std::vector<std::pair<int, int>> directed;
  directed.reserve(4 * mesh.polygons.size());
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
    for (int k = 0; k < 4; ++k)
    {
      stars.faces[mesh.polygons[f][k]].push_back(f);
      directed.emplace_back(mesh.polygons[f][k], mesh.polygons[f][(k + 1) % 4]);
    }
  std::sort(directed.begin(), directed.end());
  for (const auto& [from, to] : directed)
    if (!std::binary_search(directed.begin(), directed.end(), std::make_pair(to, from)))
      stars.boundary[from] = stars.boundary[to] = 1;
  return stars;
}

/// Per input vertex: whether a face around it has a feature halfedge, i.e. whether
/// nearestCurvePoint can find anything from a face with this corner.
std::vector<char> nearFeatures(const QuadMesh& input, const SlidingLines& lines)
{
  std::vector<char> near(input.numberOfVertices(), 0);
  for (Face f = 0; f < input.numberOfFaces(); ++f)
    for (int s = 0; s < 4; ++s)
      if (lines.isFeatureHalfedge[QuadMesh::halfedge(f, s)])
      {
        for (const Vertex v : input.face(f))
          near[v] = 1;
        break;
      }
  return near;
}

double worstAround(const PolygonMesh& mesh, const std::vector<int>& faces)
{
  double worst = std::numeric_limits<double>::max();
  for (const int f : faces)
  {
    const auto& q = mesh.polygons[f];
    const auto& p = mesh.points;
    worst = std::min(worst, quadScaledJacobian(p[q[0]], p[q[1]], p[q[2]], p[q[3]]));
  }
  return worst;
}

double shortestEdge(const PolygonMesh& mesh, int v, const std::vector<int>& faces)
{
  double shortest = std::numeric_limits<double>::max();
  for (const int f : faces)
    for (int k = 0; k < 4; ++k)
      if (mesh.polygons[f][k] == v)
        for (const int w : { mesh.polygons[f][(k + 1) % 4], mesh.polygons[f][(k + 3) % 4] })
          shortest = std::min(shortest, (mesh.points[w] - mesh.points[v]).norm());
  return shortest;
}

/// The nearest point to `x` on the feature halfedges of the input faces that share a vertex
/// with `face`.
BoundaryPoint nearestCurvePoint(const QuadMesh& input,
  const std::vector<Vec3>& positions,
  const SlidingLines& lines,
  Face face,
  const Vec3& x,
  double& distance)
{
  BoundaryPoint best;
  distance = std::numeric_limits<double>::max();
  for (const Vertex corner : input.face(face))
    for (const Halfedge out : input.outgoing(corner))
      for (int s = 0; s < 4; ++s)
      {
        const Halfedge h = QuadMesh::halfedge(QuadMesh::faceOf(out), s);
        if (!lines.isFeatureHalfedge[h])
          continue;
        const Vec3& a = positions[input.tail(h)];
        const Vec3 e = positions[input.tip(h)] - a;
        const double ee = e.squaredNorm();
        const double t = ee > 0 ? std::clamp((x - a).dot(e) / ee, 0.0, 1.0) : 0.0;
        const double d = (a + t * e - x).norm();
        if (d < distance)
        {
          distance = d;
          best = { h, t };
        }
      }
  return best;
}
} // namespace

//------------------------------------------------------------------------------
int snapToFeatureCurves(const QuadMesh& input,
  const std::vector<Vec3>& positions,
  const SlidingLines& lines,
  PolygonMesh& mesh,
  std::vector<SurfacePoint>& where,
  const std::vector<char>& movable,
  double reach,
  double acceptedQuality)
{
  if (!lines.hasFeatures)
    return 0;
  const Stars stars = buildStars(mesh);
  const std::vector<char> near = nearFeatures(input, lines);
  int snapped = 0;
  for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v)
  {
    const auto& corners = input.face(where[v].face);
    const bool nearCurve =
      std::any_of(corners.begin(), corners.end(), [&](Vertex c) { return near[c] != 0; });
    if (!nearCurve || !movable[v] || stars.boundary[v] || stars.faces[v].empty() ||
      featurePointOf(input, lines, where[v]).halfedge != invalidIndex ||
      featureVertexAt(input, lines, where[v]) != invalidIndex)
      continue;
    double distance = 0;
    const BoundaryPoint onCurve =
      nearestCurvePoint(input, positions, lines, where[v].face, mesh.points[v], distance);
    if (onCurve.halfedge == invalidIndex ||
      !(distance < reach * shortestEdge(mesh, v, stars.faces[v])))
      continue;
    const double before = worstAround(mesh, stars.faces[v]);
    const Vec3 old = mesh.points[v];
    const SurfacePoint landing = surfacePointOf(onCurve);
    mesh.points[v] = evaluateSurface(input, positions, landing);
    const double after = worstAround(mesh, stars.faces[v]);
    if (after > 0 && after >= std::min(before, acceptedQuality))
    {
      where[v] = landing;
      ++snapped;
    }
    else
      mesh.points[v] = old;
  }
  return snapped;
}

} // namespace ql
