#include "Remesh/FeatureSnapping.h"

#include "Remesh/SurfaceSmoothing.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace ql
{

namespace
{
/// The faces around every output point (CSR, in face order), and whether it is on the output's
/// boundary: an edge v → w is when no face around w has w → v. (A sort of all directed edges and
/// a binary search per edge, or a vector per point, were most of this step on a 68 k-quad remesh.)
struct Stars
{
  std::vector<int> first, faces;
  std::vector<char> boundary;
  int size(int v) const { return first[v + 1] - first[v]; }
};

Stars buildStars(const PolygonMesh& mesh)
{
  Stars stars;
  const size_t n = mesh.points.size();
  stars.first.assign(n + 1, 0);
  stars.boundary.assign(n, 0);
  for (const auto& q : mesh.polygons)
    for (const int v : q)
      ++stars.first[v + 1];
  for (size_t v = 0; v < n; ++v)
    stars.first[v + 1] += stars.first[v];
  stars.faces.resize(stars.first[n]);
  std::vector<int> fill(stars.first.begin(), stars.first.end() - 1);
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
    for (const int v : mesh.polygons[f])
      stars.faces[fill[v]++] = f;
  for (const auto& q : mesh.polygons)
    for (int k = 0; k < 4; ++k)
    {
      const int from = q[k], to = q[(k + 1) % 4];
      bool twin = false;
      for (int i = stars.first[to]; i < stars.first[to + 1] && !twin; ++i)
      {
        const auto& other = mesh.polygons[stars.faces[i]];
        for (int j = 0; j < 4; ++j)
          twin = twin || (other[j] == to && other[(j + 1) % 4] == from);
      }
      if (!twin)
        stars.boundary[from] = stars.boundary[to] = 1;
    }
  return stars;
}

/// The faces of v's star.
struct StarFaces
{
  const int *begin_, *end_;
  const int* begin() const { return begin_; }
  const int* end() const { return end_; }
};

StarFaces starOf(const Stars& stars, int v)
{
  return { stars.faces.data() + stars.first[v], stars.faces.data() + stars.first[v + 1] };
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

double worstAround(const PolygonMesh& mesh, const StarFaces& faces)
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

double shortestEdge(const PolygonMesh& mesh, int v, const StarFaces& faces)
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
  const SurfaceRemesh& remesh,
  double reach,
  double acceptedQuality)
{
  if (!lines.hasFeatures)
    return 0;
  PolygonMesh& mesh = remesh.mesh;
  std::vector<SurfacePoint>& where = remesh.where;
  const std::vector<char>& movable = remesh.movable;
  const Stars stars = buildStars(mesh);
  const std::vector<char> near = nearFeatures(input, lines);
  int snapped = 0;
  for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v)
  {
    const auto& corners = input.face(where[v].face);
    const bool nearCurve =
      std::any_of(corners.begin(), corners.end(), [&](Vertex c) { return near[c] != 0; });
    if (!nearCurve || !movable[v] || stars.boundary[v] || stars.size(v) == 0 ||
      featurePointOf(input, lines, where[v]).halfedge != invalidIndex ||
      featureVertexAt(input, lines, where[v]) != invalidIndex)
      continue;
    double distance = 0;
    const BoundaryPoint onCurve =
      nearestCurvePoint(input, positions, lines, where[v].face, mesh.points[v], distance);
    if (onCurve.halfedge == invalidIndex ||
      !(distance < reach * shortestEdge(mesh, v, starOf(stars, v))))
      continue;
    const double before = worstAround(mesh, starOf(stars, v));
    const Vec3 old = mesh.points[v];
    const SurfacePoint landing = surfacePointOf(onCurve);
    mesh.points[v] = evaluateSurface(input, positions, landing);
    const double after = worstAround(mesh, starOf(stars, v));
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
