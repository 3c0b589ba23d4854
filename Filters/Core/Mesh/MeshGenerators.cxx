#include "Mesh/MeshGenerators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace ql
{

namespace
{
constexpr double pi = 3.14159265358979323846;

/// Collects quads whose corners are named by integer keys; equal keys are one point.
class KeyedQuadBuilder
{
public:
  using Key = std::tuple<int, int, int, int>;

  int point(const Key& key, const Vec3& position)
  {
    const auto [it, inserted] = ids_.emplace(key, static_cast<int>(mesh_.points.size()));
    if (inserted)
      mesh_.points.push_back(position);
    return it->second;
  }
  /// Corners are given as ids already made, in order: ids must not depend on the unspecified
  /// evaluation order of function arguments.
  void quad(const std::array<int, 4>& ids)
  {
    mesh_.polygons.push_back({ ids[0], ids[1], ids[2], ids[3] });
  }
  PolygonMesh take() { return std::move(mesh_); }

private:
  std::map<Key, int> ids_;
  PolygonMesh mesh_;
};
} // namespace

//------------------------------------------------------------------------------
PolygonMesh makePolyomino(const std::vector<std::pair<int, int>>& cells)
{
  const std::set<std::pair<int, int>> unique(cells.begin(), cells.end());
  KeyedQuadBuilder builder;
  const auto corner = [&](int x, int y) { return builder.point({ x, y, 0, 0 }, Vec3(x, y, 0.0)); };
  for (const auto& [i, j] : unique)
  {
    std::array<int, 4> ids;
    ids[0] = corner(i, j);
    ids[1] = corner(i + 1, j);
    ids[2] = corner(i + 1, j + 1);
    ids[3] = corner(i, j + 1);
    builder.quad(ids);
  }
  return builder.take();
}

//------------------------------------------------------------------------------
PolygonMesh makeGrid(int nx, int ny)
{
  std::vector<std::pair<int, int>> cells;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      cells.emplace_back(i, j);
  return makePolyomino(cells);
}

//------------------------------------------------------------------------------
PolygonMesh makeGridWithSquareHole(int n, int hole)
{
  const int lo = (n - hole) / 2, hi = lo + hole;
  std::vector<std::pair<int, int>> cells;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (!(i >= lo && i < hi && j >= lo && j < hi))
        cells.emplace_back(i, j);
  return makePolyomino(cells);
}

//------------------------------------------------------------------------------
PolygonMesh makeSubdividedCube(int k)
{
  KeyedQuadBuilder builder;
  const auto lattice = [&](const Eigen::Vector3i& p) {
    return builder.point({ p.x(), p.y(), p.z(), 0 }, p.cast<double>());
  };
  // Each side: origin and two axes whose cross product points outwards.
  const Eigen::Vector3i X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1), O(0, 0, 0);
  const std::tuple<Eigen::Vector3i, Eigen::Vector3i, Eigen::Vector3i> sides[6] = {
    { O, Y, X },     // z = 0, normal -z
    { k * Z, X, Y }, // z = k, normal +z
    { O, X, Z },     // y = 0, normal -y
    { k * Y, Z, X }, // y = k, normal +y
    { O, Z, Y },     // x = 0, normal -x
    { k * X, Y, Z }, // x = k, normal +x
  };
  for (const auto& [origin, u, v] : sides)
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b)
      {
        const Eigen::Vector3i p = origin + a * u + b * v;
        std::array<int, 4> ids;
        ids[0] = lattice(p);
        ids[1] = lattice(p + u);
        ids[2] = lattice(p + u + v);
        ids[3] = lattice(p + v);
        builder.quad(ids);
      }
  return builder.take();
}

//------------------------------------------------------------------------------
PolygonMesh makeCubeWithSplitFace(int k)
{
  // The top face z = k is replaced by an inset pattern: an inner k×k square joined to the
  // outer rim by four trapezoids of k×k quads each. The top cube corners become regular
  // (two trapezoids meet there) and the inner square's corners become valence-3 vertices.
  PolygonMesh cube = makeSubdividedCube(k);
  PolygonMesh result;
  result.points = cube.points;
  std::map<std::tuple<long, long, long>, int> idOf;
  const auto key = [](const Vec3& p)
  {
    return std::make_tuple(
      std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6));
  };
  for (int i = 0; i < static_cast<int>(cube.points.size()); ++i)
    idOf[key(cube.points[i])] = i;
  for (const auto& q : cube.polygons)
  {
    bool top = true;
    for (int id : q)
      top = top && cube.points[id].z() == k;
    if (!top)
      result.polygons.push_back(q);
  }
  const auto point = [&](const Vec3& p)
  {
    const auto [it, inserted] = idOf.emplace(key(p), static_cast<int>(result.points.size()));
    if (inserted)
      result.points.push_back(p);
    return it->second;
  };
  const double c = 0.5 * k, inner = 0.25 * k; // inner square [c-inner, c+inner]^2
  const Vec3 outer[4] = { { 0, 0, double(k) },
    { double(k), 0, double(k) },
    { double(k), double(k), double(k) },
    { 0, double(k), double(k) } };
  Vec3 in[4];
  for (int i = 0; i < 4; ++i)
    in[i] = Vec3(c + (outer[i].x() - c) * inner / c, c + (outer[i].y() - c) * inner / c, k);
  const auto bilinear =
    [](const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01, double s, double t)
  { return ((1 - s) * (1 - t)) * p00 + (s * (1 - t)) * p10 + (s * t) * p11 + ((1 - s) * t) * p01; };
  const auto gridQuad = [&](const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01)
  {
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b)
      {
        const auto at = [&](int i, int j)
        { return point(bilinear(p00, p10, p11, p01, double(i) / k, double(j) / k)); };
        std::vector<int> ids(4);
        ids[0] = at(a, b);
        ids[1] = at(a + 1, b);
        ids[2] = at(a + 1, b + 1);
        ids[3] = at(a, b + 1);
        result.polygons.push_back(ids);
      }
  };
  gridQuad(in[0], in[1], in[2], in[3]);
  for (int i = 0; i < 4; ++i)
    gridQuad(outer[i], outer[(i + 1) % 4], in[(i + 1) % 4], in[i]);
  return result;
}

//------------------------------------------------------------------------------
PolygonMesh makeTorusGrid(int nu, int nv, int twist)
{
  PolygonMesh mesh;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
    {
      const double u = 2 * pi * (i + double(twist) * j / nv) / nu, v = 2 * pi * j / nv;
      mesh.points.emplace_back((1 + 0.35 * std::cos(v)) * std::cos(u),
        (1 + 0.35 * std::cos(v)) * std::sin(u),
        0.35 * std::sin(v));
    }
  const auto id = [&](int i, int j)
  {
    if (j == nv)
    {
      j = 0;
      i += twist;
    }
    return ((i % nu) + nu) % nu + nu * j;
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      mesh.polygons.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  return mesh;
}

//------------------------------------------------------------------------------
PolygonMesh makeCappedCylinder(int k, int rows, double height)
{
  PolygonMesh mesh;
  // Cap point (i, j) of the k×k grid: the square point scaled by |p|_inf / |p|_2 onto the disk.
  const auto capPoint = [&](int i, int j, double z)
  {
    const double x = 2.0 * i / k - 1, y = 2.0 * j / k - 1;
    const double r = std::hypot(x, y), s = r > 0 ? std::max(std::abs(x), std::abs(y)) / r : 0;
    mesh.points.emplace_back(s * x, s * y, z);
    return static_cast<int>(mesh.points.size()) - 1;
  };
  std::vector<int> cap[2]; // bottom (z = 0), top (z = height): (k + 1)² ids, row-major
  for (int c = 0; c < 2; ++c)
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i <= k; ++i)
        cap[c].push_back(capPoint(i, j, c * height));
  const auto capId = [&](int c, int i, int j)
  { return cap[c][static_cast<size_t>(j) * (k + 1) + i]; };
  // The caps' boundary vertex b (0 .. 4k - 1), counter-clockwise seen from +z.
  const auto boundary = [&](int c, int b)
  {
    b %= 4 * k;
    return b < k  ? capId(c, b, 0)
      : b < 2 * k ? capId(c, k, b - k)
      : b < 3 * k ? capId(c, 3 * k - b, k)
                  : capId(c, 0, 4 * k - b);
  };
  std::vector<int> side(static_cast<size_t>(4 * k) * (rows + 1));
  for (int r = 0; r <= rows; ++r)
    for (int b = 0; b < 4 * k; ++b)
    {
      int& id = side[static_cast<size_t>(r) * 4 * k + b];
      if (r == 0 || r == rows)
        id = boundary(r == 0 ? 0 : 1, b);
      else
      {
        const Vec3 p = mesh.points[boundary(0, b)]; // a copy: emplace_back may reallocate
        mesh.points.emplace_back(p.x(), p.y(), height * r / rows);
        id = static_cast<int>(mesh.points.size()) - 1;
      }
    }
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i)
    {
      // Top faces +z, bottom faces -z: both outward.
      mesh.polygons.push_back(
        { capId(1, i, j), capId(1, i + 1, j), capId(1, i + 1, j + 1), capId(1, i, j + 1) });
      mesh.polygons.push_back(
        { capId(0, i, j), capId(0, i, j + 1), capId(0, i + 1, j + 1), capId(0, i + 1, j) });
    }
  const auto sideId = [&](int b, int r)
  { return side[static_cast<size_t>(r) * 4 * k + (b % (4 * k))]; };
  for (int r = 0; r < rows; ++r)
    for (int b = 0; b < 4 * k; ++b)
      mesh.polygons.push_back(
        { sideId(b, r), sideId(b + 1, r), sideId(b + 1, r + 1), sideId(b, r + 1) });
  return mesh;
}

//------------------------------------------------------------------------------
PolygonMesh makeSectorDisk(int valence, int size)
{
  KeyedQuadBuilder builder;
  // Sector s spans spokes s and s+1; a point (a, b) of its grid is named by the spoke it lies on
  // when a or b is 0, so that neighbouring sectors share their spokes.
  const auto position = [&](int s, int a, int b)
  {
    if (valence <= 2)
    { // two sheets over the same quarter plane, bent up and down: no zero-area face
      const double x = (s == 0) ? a : b, y = (s == 0) ? b : a;
      return Vec3(x, y, (s == 0 ? 0.5 : -0.5) * a * b / size);
    }
    const double angle0 = 2 * pi * s / valence, angle1 = 2 * pi * (s + 1) / valence;
    return Vec3(a * std::cos(angle0) + b * std::cos(angle1),
      a * std::sin(angle0) + b * std::sin(angle1),
      0.0);
  };
  const auto point = [&](int s, int a, int b)
  {
    if (a == 0 && b == 0)
      return builder.point({ 0, 0, 0, 0 }, Vec3::Zero());
    if (b == 0)
      return builder.point({ 1, s % valence, a, 0 }, position(s, a, b));
    if (a == 0)
      return builder.point({ 1, (s + 1) % valence, b, 0 }, position(s, a, b));
    return builder.point({ 2, s, a, b }, position(s, a, b));
  };
  for (int s = 0; s < valence; ++s)
    for (int a = 0; a < size; ++a)
      for (int b = 0; b < size; ++b)
      {
        std::array<int, 4> ids;
        ids[0] = point(s, a, b);
        ids[1] = point(s, a + 1, b);
        ids[2] = point(s, a + 1, b + 1);
        ids[3] = point(s, a, b + 1);
        builder.quad(ids);
      }
  return builder.take();
}

//------------------------------------------------------------------------------
PolygonMesh makeFoldedPlate(int nx, int ny, int foldColumn, double foldDegrees)
{
  PolygonMesh mesh = makeGrid(nx, ny);
  const double angle = foldDegrees * 3.14159265358979323846 / 180.0;
  for (Vec3& p : mesh.points)
    if (p.x() > foldColumn)
    {
      const double d = p.x() - foldColumn;
      p = Vec3(foldColumn + d * std::cos(angle), p.y(), d * std::sin(angle));
    }
  return mesh;
}

//------------------------------------------------------------------------------
PolygonMesh makeShellPlateWithHoles(int resolution)
{
  // Plate of 24 × 12 units with two rows of three rectangular holes staggered by half a unit: the
  // holes' concave corners are boundary vertices of valence 3 whose separatrices run past each
  // other one or two cells apart, the near-miss strips that an optimal layout merges.
  const int r = std::max(resolution, 1);
  struct Hole
  {
    double x0, y0, x1, y1; // in units
  };
  const Hole holes[] = { { 3, 3, 7, 7 },
    { 10, 3.5, 14, 7.5 },
    { 17, 2.5, 21, 6.5 },
    { 3.5, 8.5, 6.5, 10.5 },
    { 10.5, 9, 13.5, 10.5 },
    { 16.5, 8, 20.5, 10 } };
  const auto cell = [&](double units) { return static_cast<int>(std::floor(units * r)); };
  std::vector<std::pair<int, int>> cells;
  for (int j = 0; j < 12 * r; ++j)
    for (int i = 0; i < 24 * r; ++i)
    {
      bool inHole = false;
      for (const Hole& h : holes)
        inHole = inHole || (i >= cell(h.x0) && i < cell(h.x1) && j >= cell(h.y0) && j < cell(h.y1));
      if (!inHole)
        cells.emplace_back(i, j);
    }
  PolygonMesh mesh = makePolyomino(cells);
  // Bend the plate gently around a cylinder of radius 40 units (a shell panel), unit = 1/r.
  const double radius = 40.0 * r;
  for (Vec3& p : mesh.points)
  {
    const double angle = p.x() / radius;
    p = Vec3(radius * std::sin(angle), p.y(), radius * (1 - std::cos(angle))) / r;
  }
  return mesh;
}

} // namespace ql

namespace ql
{

//------------------------------------------------------------------------------
PolygonMesh makeGridWithRotatedEdge(int nx, int ny, int i, int j)
{
  PolygonMesh mesh;
  const auto id = [&](int x, int y) { return y * (nx + 1) + x; };
  for (int y = 0; y <= ny; ++y)
    for (int x = 0; x <= nx; ++x)
      mesh.points.emplace_back(double(x), double(y), 0.0);
  mesh.points[id(i + 1, j)].y() -= 0.25;     // B
  mesh.points[id(i + 1, j + 1)].y() += 0.25; // E
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x)
      if (y != j || (x != i && x != i + 1))
        mesh.polygons.push_back({ id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1) });
  const int a = id(i, j), b = id(i + 1, j), c = id(i + 2, j), d = id(i + 2, j + 1),
            e = id(i + 1, j + 1), f = id(i, j + 1);
  mesh.polygons.push_back({ a, b, c, d });
  mesh.polygons.push_back({ a, d, e, f });
  return mesh;
}

} // namespace ql
