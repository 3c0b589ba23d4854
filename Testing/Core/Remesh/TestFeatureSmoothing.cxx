// Smoothing that keeps the input's feature curves (DESIGN §8, issue 15) on a folded plate, a
// sheet-metal part with one straight crease: the plate itself, perturbed on its surface, is the
// mesh to smooth. Points on the crease must stay on the crease line and slide along it, the
// crease's ends (feature corners on the boundary) must not move, and no other point may cross
// the crease. Without the feature curves the same smoothing does take points off the crease,
// so the test sees the constraint; a mesh without feature edges is smoothed exactly as without;
// points placed near the crease snap onto it.
#include "Mesh/FeatureCurves.h"
#include "Mesh/MeshGenerators.h"
#include "Remesh/FeatureSnapping.h"
#include "Remesh/SlidingLines.h"
#include "Remesh/SurfaceSmoothing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
constexpr int nx = 8, ny = 6, foldColumn = 4;
constexpr double tolerance = 1e-9;

ql::QuadMesh connectivity(const ql::PolygonMesh& mesh)
{
  std::vector<std::array<ql::Vertex, 4>> faces;
  for (const auto& q : mesh.polygons)
    faces.push_back({ q[0], q[1], q[2], q[3] });
  return ql::QuadMesh(static_cast<int>(mesh.points.size()), faces);
}

Eigen::Vector2d cornerUv(int c)
{
  static const double x[4] = { 0, 1, 1, 0 }, y[4] = { 0, 0, 1, 1 };
  return Eigen::Vector2d(x[c & 3], y[c & 3]);
}

bool onCrease(const ql::Vec3& p)
{
  return std::abs(p.x() - foldColumn) < tolerance && std::abs(p.z()) < tolerance;
}

/// The plate as the mesh to smooth, every point moved on the surface: crease points 0.3 of an
/// edge along the crease, interior points 0.2 of the way into one of their faces.
struct Perturbed
{
  ql::PolygonMesh input;
  ql::QuadMesh mesh;
  ql::PolygonMesh output;
  std::vector<ql::SurfacePoint> where;
};

Perturbed perturbedPlate(double foldDegrees)
{
  Perturbed p;
  p.input = ql::makeFoldedPlate(nx, ny, foldColumn, foldDegrees);
  p.mesh = connectivity(p.input);
  p.output = p.input;
  p.where.assign(p.input.points.size(), ql::SurfacePoint{});
  std::vector<char> placed(p.input.points.size(), 0);
  for (ql::Face f = 0; f < p.mesh.numberOfFaces(); ++f)
    for (int c = 0; c < 4; ++c)
    {
      const ql::Vertex v = p.mesh.face(f)[c];
      if (placed[v] || p.mesh.isBoundaryVertex(v))
        continue;
      const ql::Vertex next = p.mesh.face(f)[(c + 1) % 4];
      const bool crease = onCrease(p.input.points[v]);
      if (crease && !onCrease(p.input.points[next]))
        continue; // a crease point moves along a crease side of one of its faces
      const Eigen::Vector2d toward = crease ? cornerUv(c + 1) : Eigen::Vector2d(0.5, 0.5);
      p.where[v] = { f, cornerUv(c) + (crease ? 0.3 : 0.2) * (toward - cornerUv(c)) };
      placed[v] = 1;
    }
  for (ql::Face f = 0; f < p.mesh.numberOfFaces(); ++f)
    for (int c = 0; c < 4; ++c)
      if (!placed[p.mesh.face(f)[c]])
      {
        p.where[p.mesh.face(f)[c]] = { f, cornerUv(c) };
        placed[p.mesh.face(f)[c]] = 1;
      }
  for (size_t v = 0; v < p.where.size(); ++v)
    p.output.points[v] = ql::evaluateSurface(p.mesh, p.input.points, p.where[v]);
  return p;
}
} // namespace

TEST(FeatureSmoothing, CreasePointsStayOnTheCreaseOfAFoldedPlate)
{
  Perturbed p = perturbedPlate(60);
  const ql::FeatureCurves features = ql::findFeatureCurves(p.mesh, p.input.points);
  ASSERT_EQ(features.numberOfFeatureEdges, ny);
  ASSERT_EQ(features.curves.size(), 1u);
  const std::vector<ql::Vec3> before = p.output.points;
  const std::vector<char> movable(before.size(), 1);
  ql::SmoothingOptions options;
  options.acceptedQuality = 0; // let every non-inverting move through: the constraint must hold
  const ql::SmoothingResult result =
    ql::smoothOnSurface(p.mesh, p.input.points, p.output, p.where, movable, options, &features);
  EXPECT_GT(result.moves, 0);
  int creasePoints = 0, slid = 0;
  for (size_t v = 0; v < before.size(); ++v)
  {
    const ql::Vec3& from = before[v];
    const ql::Vec3& to = p.output.points[v];
    EXPECT_LT((to - ql::evaluateSurface(p.mesh, p.input.points, p.where[v])).norm(), 1e-12);
    if (onCrease(from))
    {
      ++creasePoints;
      EXPECT_TRUE(onCrease(to)) << "crease point " << v << " left the crease: " << to.transpose();
      EXPECT_GE(to.y(), 0 - tolerance);
      EXPECT_LE(to.y(), ny + tolerance);
      if (p.mesh.isBoundaryVertex(static_cast<ql::Vertex>(v)))
        EXPECT_EQ(to, from) << "crease end " << v << " (a feature corner) moved";
      else if ((to - from).norm() > 1e-3)
        ++slid;
    }
    else if (std::abs(from.z()) < tolerance) // the flat side: never onto the folded one
      EXPECT_LT(std::abs(to.z()), tolerance) << "point " << v << " crossed the crease";
    else // the folded side: never onto the flat one
      EXPECT_GT(to.x(), foldColumn - tolerance) << "point " << v << " crossed the crease";
  }
  EXPECT_EQ(creasePoints, ny + 1);
  EXPECT_GT(slid, 0) << "the crease points should slide along the crease towards even spacing";
}

TEST(FeatureSmoothing, WithoutTheCurvesSmoothingLeavesTheCrease)
{
  Perturbed p = perturbedPlate(60);
  const std::vector<ql::Vec3> before = p.output.points;
  ql::SmoothingOptions options;
  options.acceptedQuality = 0;
  ql::smoothOnSurface(p.mesh,
    p.input.points,
    p.output,
    p.where,
    std::vector<char>(before.size(), 1),
    options,
    nullptr);
  int left = 0;
  for (size_t v = 0; v < before.size(); ++v)
    if (onCrease(before[v]) && !onCrease(p.output.points[v]))
      ++left;
  EXPECT_GT(left, 0);
}

TEST(FeatureSmoothing, MeshWithoutFeatureEdgesIsSmoothedAsWithout)
{
  Perturbed with = perturbedPlate(20), without = perturbedPlate(20); // 20° < the 35° threshold
  const ql::FeatureCurves features = ql::findFeatureCurves(with.mesh, with.input.points);
  ASSERT_EQ(features.numberOfFeatureEdges, 0);
  const std::vector<char> movable(with.output.points.size(), 1);
  ql::smoothOnSurface(
    with.mesh, with.input.points, with.output, with.where, movable, {}, &features);
  ql::smoothOnSurface(
    without.mesh, without.input.points, without.output, without.where, movable, {}, nullptr);
  EXPECT_EQ(with.output.points, without.output.points);
}

TEST(FeatureSmoothing, SlidingLinesFollowTheCreaseOnBothSides)
{
  const ql::PolygonMesh input = ql::makeFoldedPlate(nx, ny, foldColumn, 60);
  const ql::QuadMesh mesh = connectivity(input);
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, input.points);
  const ql::SlidingLines lines = ql::buildSlidingLines(mesh, &features);
  ASSERT_TRUE(lines.hasFeatures);
  const ql::FeatureCurve& curve = features.curves.front();
  ASSERT_FALSE(curve.closed);
  const int n = static_cast<int>(curve.halfedges.size());
  for (int i = 0; i < n; ++i)
  {
    const ql::Halfedge h = curve.halfedges[i], o = mesh.opposite(h);
    EXPECT_EQ(lines.following[h], i + 1 < n ? curve.halfedges[i + 1] : ql::invalidIndex);
    EXPECT_EQ(
      lines.preceding[o], i + 1 < n ? mesh.opposite(curve.halfedges[i + 1]) : ql::invalidIndex);
    if (lines.following[h] != ql::invalidIndex)
      EXPECT_EQ(mesh.tail(lines.following[h]), mesh.tip(h));
    if (lines.following[o] != ql::invalidIndex)
      EXPECT_EQ(mesh.tail(lines.following[o]), mesh.tip(o));
  }
  // The crease ends on the boundary: corners, where the boundary loop stops too.
  EXPECT_TRUE(lines.isCorner[curve.vertices.front()]);
  EXPECT_TRUE(lines.isCorner[curve.vertices.back()]);
  for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (mesh.isBoundaryHalfedge(h) && lines.isCorner[mesh.tip(h)])
      EXPECT_EQ(lines.following[h], ql::invalidIndex);
}

TEST(FeatureSmoothing, PointsNearTheCreaseSnapOntoIt)
{
  // The plate with its inner crease points moved 0.2 of a unit diagonally into a face: off the
  // crease, closer to it than half their shortest edge; the far points stay where they are.
  const ql::PolygonMesh input = ql::makeFoldedPlate(nx, ny, foldColumn, 60);
  const ql::QuadMesh mesh = connectivity(input);
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, input.points);
  const ql::SlidingLines lines = ql::buildSlidingLines(mesh, &features);
  ql::PolygonMesh output = input;
  std::vector<ql::SurfacePoint> where(input.points.size());
  std::vector<char> placed(input.points.size(), 0), moved(input.points.size(), 0);
  for (ql::Face f = 0; f < mesh.numberOfFaces(); ++f)
    for (int c = 0; c < 4; ++c)
    {
      const ql::Vertex v = mesh.face(f)[c];
      if (placed[v])
        continue;
      placed[v] = 1;
      moved[v] = onCrease(input.points[v]) && !mesh.isBoundaryVertex(v);
      where[v] = { f,
        cornerUv(c) + (moved[v] ? 0.2 : 0.0) * (Eigen::Vector2d(0.5, 0.5) - cornerUv(c)) };
      output.points[v] = ql::evaluateSurface(mesh, input.points, where[v]);
    }
  const std::vector<ql::Vec3> before = output.points;
  const int snapped = ql::snapToFeatureCurves(
    mesh, input.points, lines, { output, where, std::vector<char>(before.size(), 1) }, 0.5, 0.0);
  EXPECT_EQ(snapped, ny - 1);
  for (size_t v = 0; v < before.size(); ++v)
  {
    if (moved[v])
      EXPECT_TRUE(onCrease(output.points[v])) << "point " << v << " not snapped";
    else
      EXPECT_EQ(output.points[v], before[v]) << "point " << v << " moved";
    EXPECT_LT((output.points[v] - ql::evaluateSurface(mesh, input.points, where[v])).norm(), 1e-12);
  }
}
