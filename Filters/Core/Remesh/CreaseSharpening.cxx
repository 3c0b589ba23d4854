#include "Remesh/CreaseSharpening.h"

#include "Remesh/SharpEdgeGuard.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

namespace ql
{

namespace
{

/// The input vertex a surface point sits on (a corner of its face), or invalidIndex.
Vertex inputVertexOf(const QuadMesh& input, const SurfacePoint& p)
{
  constexpr double eps = 1e-9;
  const auto at = [&](double x, double y)
  { return std::abs(p.uv.x() - x) < eps && std::abs(p.uv.y() - y) < eps; };
  if (p.face == invalidIndex)
    return invalidIndex;
  static const double corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (int c = 0; c < 4; ++c)
    if (at(corner[c][0], corner[c][1]))
      return input.face(p.face)[c];
  return invalidIndex;
}

/// A quad's figures the moves must not spoil.
struct QuadFigures
{
  double jacobian = 0; ///< least scaled Jacobian of its corners (against its diagonals' normal)
  double aspect = 0;   ///< longest over shortest edge
  double area = 0;     ///< half the norm of its diagonals' cross product
};

QuadFigures figuresOf(const std::array<int, 4>& q, const std::vector<Vec3>& points)
{
  QuadFigures figures;
  const Vec3 cross = (points[q[2]] - points[q[0]]).cross(points[q[3]] - points[q[1]]);
  figures.area = 0.5 * cross.norm();
  const Vec3 normal = figures.area > 0 ? Vec3(cross.normalized()) : Vec3::Zero();
  double shortest = std::numeric_limits<double>::infinity(), longest = 0;
  figures.jacobian = 1;
  for (int c = 0; c < 4; ++c)
  {
    const Vec3 next = points[q[(c + 1) & 3]] - points[q[c]];
    const Vec3 previous = points[q[(c + 3) & 3]] - points[q[c]];
    const double lengths = next.norm() * previous.norm();
    figures.jacobian =
      std::min(figures.jacobian, lengths > 0 ? next.cross(previous).dot(normal) / lengths : -1.0);
    shortest = std::min(shortest, next.norm());
    longest = std::max(longest, next.norm());
  }
  figures.aspect = shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity();
  return figures;
}

/// An output edge between two pinned points that must be (or stay) at least `bound` degrees.
struct Crease
{
  int faces[2] = { -1, -1 };
  double bound = 0;
  bool blunt = false; ///< below its bound before
};

} // namespace

//------------------------------------------------------------------------------
CreaseSharpening sharpenCreases(const QuadMesh& input,
  const std::vector<Vec3>& inputPositions,
  const FeatureCurves& features,
  PolygonMesh& output,
  std::vector<SurfacePoint>& surfacePoints,
  const std::vector<char>& movable,
  double degrees,
  double margin,
  double minimumJacobian,
  double maximumAspect,
  double aspectGrowth,
  double areaFactor)
{
  CreaseSharpening result;
  if (!(degrees > 0) || features.numberOfFeatureEdges == 0)
    return result;
  std::vector<std::array<int, 4>> quads;
  for (const std::vector<int>& p : output.polygons)
    if (p.size() == 4)
      quads.push_back({ p[0], p[1], p[2], p[3] });
  const int numberOfQuads = static_cast<int>(quads.size());
  // The edges between two pinned points, as (lower point, higher point, quad).
  std::vector<std::tuple<int, int, int>> edges;
  for (int f = 0; f < numberOfQuads; ++f)
    for (int c = 0; c < 4; ++c)
    {
      const int a = quads[f][c], b = quads[f][(c + 1) & 3];
      if (!movable[a] && !movable[b])
        edges.emplace_back(std::min(a, b), std::max(a, b), f);
    }
  std::sort(edges.begin(), edges.end());
  std::vector<Crease> creases;
  for (size_t i = 0; i + 1 < edges.size(); ++i)
  {
    const auto [a, b, f] = edges[i];
    if (std::get<0>(edges[i + 1]) != a || std::get<1>(edges[i + 1]) != b ||
      (i + 2 < edges.size() && std::get<0>(edges[i + 2]) == a && std::get<1>(edges[i + 2]) == b))
      continue;
    Crease crease;
    crease.faces[0] = f;
    crease.faces[1] = std::get<2>(edges[i + 1]);
    const double now = SharpEdgeGuard::dihedralDegrees(
      quads[crease.faces[0]], quads[crease.faces[1]], output.points);
    // On an input feature edge sharper than the angle: as sharp as it, up to the margin.
    double wanted = 0;
    const Vertex u = inputVertexOf(input, surfacePoints[a]),
                 v = inputVertexOf(input, surfacePoints[b]);
    if (u != invalidIndex && v != invalidIndex)
      for (const Halfedge g : input.outgoing(u))
        if (input.tip(g) == v && features.isFeatureHalfedge[g])
          wanted = dihedralAngleDegrees(input, inputPositions, g);
    if (wanted > degrees)
    {
      crease.bound = std::min(wanted, degrees + margin);
      crease.blunt = now < crease.bound;
      ++result.creaseEdges;
      result.blunt += crease.blunt;
    }
    else if (now > degrees)
      crease.bound = std::min(now, degrees + margin); // sharp as placed: stays so (the guard's)
    else
      continue;
    creases.push_back(crease);
    ++i;
  }
  if (result.blunt == 0)
    return result;

  // Per quad its creases; per point its quads (CSR).
  std::vector<std::vector<int>> creasesOfQuad(numberOfQuads);
  for (size_t e = 0; e < creases.size(); ++e)
    for (const int f : creases[e].faces)
      creasesOfQuad[f].push_back(static_cast<int>(e));
  std::vector<std::vector<int>> quadsOfPoint(output.points.size());
  for (int f = 0; f < numberOfQuads; ++f)
    for (const int p : quads[f])
      quadsOfPoint[p].push_back(f);
  std::vector<char> barrier(features.isFeatureHalfedge.begin(), features.isFeatureHalfedge.end());
  const auto angleOf = [&](int e)
  {
    return SharpEdgeGuard::dihedralDegrees(
      quads[creases[e].faces[0]], quads[creases[e].faces[1]], output.points);
  };
  const auto shortfall = [&](int e) { return std::max(0.0, creases[e].bound - angleOf(e)); };
  // The quads' figures before the pass: every move is held to them, so that the moves together
  // spoil no quad by more than the allowances.
  std::vector<QuadFigures> original(numberOfQuads);
  for (int f = 0; f < numberOfQuads; ++f)
    original[f] = figuresOf(quads[f], output.points);

  // Moves point p to the best trial position, if any reduces the shortfall of the creases of its
  // quads without lifting one below its bound or spoiling a quad. True when it moved.
  const auto improve = [&](int p)
  {
    const std::vector<int>& around = quadsOfPoint[p];
    std::vector<int> near;
    for (const int f : around)
      near.insert(near.end(), creasesOfQuad[f].begin(), creasesOfQuad[f].end());
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    std::vector<char> met(near.size());
    double before = 0;
    for (size_t k = 0; k < near.size(); ++k)
    {
      const double s = shortfall(near[k]);
      before += s;
      met[k] = s == 0;
    }
    std::vector<int> neighbours;
    for (const int f : around)
    {
      const int c =
        static_cast<int>(std::find(quads[f].begin(), quads[f].end(), p) - quads[f].begin());
      neighbours.push_back(quads[f][(c + 1) & 3]);
      neighbours.push_back(quads[f][(c + 3) & 3]);
    }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    const Vec3 start = output.points[p];
    const SurfacePoint startPoint = surfacePoints[p];
    double best = before - 1e-6;
    SurfacePoint bestPoint;
    bool found = false;
    for (const int w : neighbours)
      for (const double t : { 0.1, 0.2, 0.3, 0.45 })
      {
        const SurfacePoint trial = projectOntoSurface(
          input, inputPositions, startPoint, start + t * (output.points[w] - start), 64, &barrier);
        output.points[p] = evaluateSurface(input, inputPositions, trial);
        bool valid = true;
        for (size_t k = 0; k < around.size() && valid; ++k)
        {
          const QuadFigures now = figuresOf(quads[around[k]], output.points);
          const QuadFigures& was = original[around[k]];
          valid = now.jacobian >= std::min(was.jacobian, minimumJacobian) &&
            now.aspect <= std::max(aspectGrowth * was.aspect, maximumAspect) &&
            now.area * areaFactor >= was.area && now.area <= areaFactor * was.area;
        }
        double after = 0;
        for (size_t k = 0; k < near.size() && valid; ++k)
        {
          const double s = shortfall(near[k]);
          valid = !met[k] || s == 0;
          after += s;
        }
        if (valid && after < best)
        {
          best = after;
          bestPoint = trial;
          found = true;
        }
      }
    output.points[p] = start;
    if (!found)
      return false;
    surfacePoints[p] = bestPoint;
    output.points[p] = evaluateSurface(input, inputPositions, bestPoint);
    return true;
  };

  for (int round = 0; round < 8; ++round)
  {
    bool moved = false;
    for (size_t e = 0; e < creases.size(); ++e)
    {
      if (shortfall(static_cast<int>(e)) == 0)
        continue;
      std::vector<int> points;
      for (const int f : creases[e].faces)
        for (const int p : quads[f])
          if (movable[p])
            points.push_back(p);
      std::sort(points.begin(), points.end());
      points.erase(std::unique(points.begin(), points.end()), points.end());
      for (const int p : points)
        if (improve(p))
        {
          ++result.moves;
          moved = true;
        }
    }
    if (!moved)
      break;
  }
  for (size_t e = 0; e < creases.size(); ++e)
    result.sharpened += creases[e].blunt && shortfall(static_cast<int>(e)) == 0;
  return result;
}

} // namespace ql
