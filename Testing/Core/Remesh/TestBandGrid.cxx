// The chart of a regular annulus of the cut mesh (BandGrid.h, issue 15): found on the side of a
// capped cylinder cut along its rims, refused on what is no annulus grid, and the pairing of the
// two rims' samples that keeps the rows between them straight.
#include "Mesh/FeatureCurves.h"
#include "Mesh/FeatureCut.h"
#include "Mesh/MeshGenerators.h"
#include "Remesh/BandGrid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
ql::QuadMesh connectivity(const ql::PolygonMesh& mesh)
{
  std::vector<std::array<ql::Vertex, 4>> faces;
  for (const auto& q : mesh.polygons)
    faces.push_back({ q[0], q[1], q[2], q[3] });
  return ql::QuadMesh(static_cast<int>(mesh.points.size()), faces);
}

/// The first boundary halfedge of face f, or invalidIndex.
ql::Halfedge boundaryOf(const ql::QuadMesh& mesh, ql::Face f)
{
  for (int c = 0; c < 4; ++c)
    if (mesh.isBoundaryHalfedge(ql::QuadMesh::halfedge(f, c)))
      return ql::QuadMesh::halfedge(f, c);
  return ql::invalidIndex;
}
} // namespace

TEST(BandGrid, SideOfACutCappedCylinderIsABand)
{
  const int k = 4, rows = 5;
  const double height = 2;
  const ql::PolygonMesh input = ql::makeCappedCylinder(k, rows, height);
  const ql::QuadMesh mesh = connectivity(input);
  ASSERT_EQ(mesh.eulerCharacteristic(), 2);
  const ql::FeatureCut cut =
    ql::cutAlongFeatureCurves(mesh, ql::findFeatureCurves(mesh, input.points));
  const ql::QuadMesh cutMesh = cut.mesh();
  const std::vector<ql::Vec3> points = cut.carry(input.points);
  // The side's faces come after the two caps' 2 k² (makeCappedCylinder's order).
  const ql::Face first = 2 * k * k;
  const int sideFaces = 4 * k * rows;
  ql::Band band;
  ASSERT_TRUE(ql::findBand(cutMesh, points, boundaryOf(cutMesh, first), sideFaces, band));
  EXPECT_EQ(band.around, 4 * k);
  EXPECT_EQ(band.across, rows);
  EXPECT_EQ(static_cast<int>(band.faces.size()), sideFaces);
  EXPECT_NEAR(band.acrossLength, height, 1e-9);
  // The rims are polygons inscribed in the unit circle: a little under 2π.
  EXPECT_LT(band.aroundLength, 2 * M_PI);
  EXPECT_GT(band.aroundLength, 0.95 * 2 * M_PI);
  // Every chart point lies on the side; the rims at z = 0 and z = height.
  for (double u = 0; u < band.around; u += 0.37)
    for (double v = 0; v <= band.across; v += 0.5)
    {
      const ql::Vec3 p = ql::evaluateSurface(cutMesh, points, band.point(u, v));
      EXPECT_NEAR(p.z(), height * v / rows, 1e-9);
      EXPECT_LE(std::hypot(p.x(), p.y()), 1 + 1e-9);
    }
  // Rim 0 runs +u at v = 0, rim 1 -u at v = across: each rim halfedge's tail is at its chart u.
  for (int side = 0; side < 2; ++side)
    for (const ql::Halfedge h : band.rim[side])
    {
      const double u = band.rimU(side, h, 0);
      ASSERT_GE(u, 0);
      const ql::Vec3 tail = points[cutMesh.tail(h)];
      const ql::Vec3 at = ql::evaluateSurface(cutMesh, points, band.point(u, side * rows));
      EXPECT_NEAR((tail - at).norm(), 0, 1e-9);
    }
  EXPECT_LT(band.rimU(0, band.rim[1].front(), 0), 0); // not on rim 0
}

TEST(BandGrid, WhatIsNoAnnulusGridIsRefused)
{
  ql::Band band;
  // A strip with two ends: its first row does not close.
  const ql::PolygonMesh strip = ql::makeGrid(6, 2);
  const ql::QuadMesh grid = connectivity(strip);
  EXPECT_FALSE(ql::findBand(grid, strip.points, boundaryOf(grid, 0), 12, band));
  // A cap of the cut cylinder (a disk with corners): no annulus either.
  const ql::PolygonMesh input = ql::makeCappedCylinder(3, 2, 1);
  const ql::QuadMesh mesh = connectivity(input);
  const ql::FeatureCut cut =
    ql::cutAlongFeatureCurves(mesh, ql::findFeatureCurves(mesh, input.points));
  const ql::QuadMesh cutMesh = cut.mesh();
  const std::vector<ql::Vec3> points = cut.carry(input.points);
  EXPECT_FALSE(ql::findBand(cutMesh, points, boundaryOf(cutMesh, 1), 9, band));
  // The side with a face count that is not its own: the rows do not cover it exactly.
  EXPECT_FALSE(ql::findBand(cutMesh, points, boundaryOf(cutMesh, 18), 25, band));
  EXPECT_TRUE(ql::findBand(cutMesh, points, boundaryOf(cutMesh, 18), 24, band));
  // An interior halfedge is no start.
  EXPECT_FALSE(ql::findBand(cutMesh, points, ql::QuadMesh::halfedge(20, 1), 24, band));
}

TEST(BandGrid, RimSamplesArePairedWithTheLeastShear)
{
  // Rim 1's samples are rim 0's moved by +0.25 around, listed from a different start (sorted in
  // [0, around)): the pairing finds the shift that undoes the listing and the unwrap across 0.
  const int around = 8;
  const std::vector<double> u0{ 0.5, 2.5, 4.5, 6.5 };
  const std::vector<double> u1{ 0.75, 2.75, 4.75, 6.75 };
  int shift = -1;
  std::vector<double> paired = ql::pairRimSamples(u0, u1, around, shift);
  EXPECT_EQ(shift, 0);
  for (size_t i = 0; i < u0.size(); ++i)
    EXPECT_NEAR(paired[i] - u0[i], 0.25, 1e-12);
  // Moved by -0.75: rim 0's first sample (0.5) pairs with rim 1's last (7.75), unwrapped to
  // -0.25 (shift 0 would pair it with 1.75, +1.25 away).
  const std::vector<double> u2{ 1.75, 3.75, 5.75, 7.75 };
  paired = ql::pairRimSamples(u0, u2, around, shift);
  EXPECT_EQ(shift, 3);
  for (size_t i = 0; i < u0.size(); ++i)
    EXPECT_NEAR(paired[i] - u0[i], -0.75, 1e-12);
}
