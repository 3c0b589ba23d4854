// PatchQuality (Filters/Core/Remesh/PatchQuality.h) on grids whose patches are worked out by hand.
#include "Mesh/MeshGenerators.h"
#include "Remesh/PatchQuality.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
int cellOf(const ql::PolygonMesh& mesh, int f, int& i, int& j)
{
  double x = 1e9, y = 1e9;
  for (const int v : mesh.polygons[f])
  {
    x = std::min(x, mesh.points[v].x());
    y = std::min(y, mesh.points[v].y());
  }
  i = static_cast<int>(x);
  j = static_cast<int>(y);
  return f;
}
} // namespace

TEST(PatchQuality, RectanglesAndAnLShape)
{
  // 6×2 grid: patch 0 = [0,4]×[0,2] (4 by 2), patch 1 = [4,6]×[0,1] ∪ [4,5]×[1,2] (an L, 5
  // corners: not measured), the cell [5,6]×[1,2] ignored (-1).
  const ql::PolygonMesh mesh = ql::makeGrid(6, 2);
  std::vector<int> patchOfFace(mesh.polygons.size());
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
  {
    int i = 0, j = 0;
    cellOf(mesh, f, i, j);
    patchOfFace[f] = i < 4 ? 0 : (i == 5 && j == 1 ? -1 : 1);
  }
  const std::vector<ql::PatchQuality> q = ql::measurePatches(mesh, patchOfFace, 2);
  ASSERT_EQ(q.size(), 2u);
  ASSERT_TRUE(q[0].measured);
  EXPECT_FALSE(q[1].measured);
  double total = 0;
  for (double side : q[0].sideLengths)
  {
    EXPECT_TRUE(std::abs(side - 4) < 1e-12 || std::abs(side - 2) < 1e-12) << side;
    total += side;
  }
  EXPECT_NEAR(total, 12, 1e-12);
  EXPECT_NEAR(q[0].sideLengths[0], q[0].sideLengths[2], 1e-12); // opposite sides
  EXPECT_NEAR(q[0].aspectRatio, 2, 1e-12);
  EXPECT_NEAR(q[0].minimumCornerAngle, 90, 1e-9);
  EXPECT_NEAR(q[0].maximumCornerAngle, 90, 1e-9);
  EXPECT_NEAR(q[0].meanCornerAngle, 90, 1e-9);
}

TEST(PatchQuality, SheardPatchAndSummary)
{
  // A 2×2 grid sheared by x += y: one patch, a parallelogram with sides 2 and 2√2, corners 45°
  // and 135°; and a 1×1 square patch beside nothing (a second mesh) for the summary.
  ql::PolygonMesh sheared = ql::makeGrid(2, 2);
  for (ql::Vec3& p : sheared.points)
    p.x() += p.y();
  const std::vector<int> one(sheared.polygons.size(), 0);
  const std::vector<ql::PatchQuality> q = ql::measurePatches(sheared, one, 1);
  ASSERT_TRUE(q[0].measured);
  EXPECT_NEAR(q[0].aspectRatio, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q[0].minimumCornerAngle, 45, 1e-9);
  EXPECT_NEAR(q[0].maximumCornerAngle, 135, 1e-9);
  EXPECT_NEAR(q[0].meanCornerAngle, 90, 1e-9);

  const ql::PolygonMesh square = ql::makeGrid(1, 1);
  std::vector<ql::PatchQuality> both = q;
  both.push_back(ql::measurePatches(square, { 0 }, 1)[0]);
  both.push_back(ql::PatchQuality()); // not measured: left out of the summary
  ql::QualitySummary aspect, angle;
  ql::summarisePatches(both, aspect, angle);
  EXPECT_NEAR(aspect.minimum, 1, 1e-12);
  EXPECT_NEAR(aspect.maximum, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(aspect.mean, (1 + std::sqrt(2.0)) / 2, 1e-12);
  EXPECT_NEAR(angle.minimum, 45, 1e-9);
  EXPECT_NEAR(angle.maximum, 135, 1e-9);
  EXPECT_NEAR(angle.mean, 90, 1e-9);
}

TEST(PatchQuality, SidesOfZeroLengthGiveAnInfiniteAspectRatio)
{
  // A 2×1 patch flattened onto its bottom side (its left and right sides of length 0, as
  // coincident input points make them) and one flattened to 1e-200: infinite, not ~1e300 (a
  // finite figure whose square overflows made the XML writer fall back to appended data).
  for (const double height : { 0.0, 1e-200 })
  {
    ql::PolygonMesh flat = ql::makeGrid(2, 1);
    for (ql::Vec3& p : flat.points)
      p.y() *= height;
    const std::vector<ql::PatchQuality> q =
      ql::measurePatches(flat, std::vector<int>(flat.polygons.size(), 0), 1);
    ASSERT_TRUE(q[0].measured);
    EXPECT_TRUE(std::isinf(q[0].aspectRatio) && q[0].aspectRatio > 0) << q[0].aspectRatio;
    ql::QualitySummary aspect, angle;
    ql::summarisePatches(q, aspect, angle);
    EXPECT_TRUE(std::isinf(aspect.maximum) && std::isinf(aspect.mean));
  }
}
