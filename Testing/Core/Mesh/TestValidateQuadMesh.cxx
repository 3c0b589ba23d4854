#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
bool mentions(const ql::ValidationReport& report, ql::ProblemKind kind, const std::string& text)
{
  for (const auto& p : report.problems)
    if (p.kind == kind && p.message.find(text) != std::string::npos)
      return true;
  return false;
}
} // namespace

TEST(ValidateQuadMesh, GeneratedMeshesAreValid)
{
  for (const ql::PolygonMesh& mesh : { ql::makeGrid(4, 3),
         ql::makeSubdividedCube(3),
         ql::makeTorusGrid(6, 4, 1),
         ql::makeGridWithSquareHole(8, 2),
         ql::makeSectorDisk(2, 2),
         ql::makeSectorDisk(3, 2),
         ql::makeSectorDisk(8, 2),
         ql::makeCubeWithSplitFace(4),
         ql::makeShellPlateWithHoles(1) })
  {
    const ql::ValidationReport report = ql::validateQuadMesh(mesh);
    EXPECT_TRUE(report.isValid()) << report.summary();
    EXPECT_EQ(report.connectedComponents, 1);
  }
}

TEST(ValidateQuadMesh, EmptyMesh)
{
  const auto report = ql::validateQuadMesh(ql::PolygonMesh{});
  EXPECT_FALSE(report.isValid());
  EXPECT_EQ(report.count(ql::ProblemKind::EmptyMesh), 1);
}

TEST(ValidateQuadMesh, ReportsNonQuadFacesWithTheirSize)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 1);
  mesh.points.emplace_back(3, 0.5, 0);
  mesh.polygons.push_back({ 4, 6, 5 }); // a triangle as face 2, glued to edge (4, 5)
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_FALSE(report.isValid());
  EXPECT_EQ(report.count(ql::ProblemKind::NonQuadFace), 1);
  EXPECT_TRUE(mentions(report, ql::ProblemKind::NonQuadFace, "face 2 has 3 corners"))
    << report.summary();
  EXPECT_EQ(report.faceValidity[2], ql::FaceIsNotQuad);
  EXPECT_EQ(report.faceValidity[0], 0u);
}

TEST(ValidateQuadMesh, ReportsRepeatedVertexAndDegenerateFace)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 1);
  mesh.polygons.push_back({ 0, 1, 1, 3 });
  mesh.points.emplace_back(5, 5, 0);
  mesh.points.emplace_back(6, 5, 0);
  mesh.points.emplace_back(7, 5, 0);
  mesh.points.emplace_back(8, 5, 0); // four collinear points: zero area
  mesh.polygons.push_back({ 6, 7, 8, 9 });
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_TRUE(mentions(report, ql::ProblemKind::RepeatedVertex, "face 2 lists point 1 twice"));
  EXPECT_TRUE(mentions(report, ql::ProblemKind::DegenerateFace, "face 3"));
  EXPECT_FALSE(report.isValid());
}

TEST(ValidateQuadMesh, NoUsableFaceIsReported)
{
  // Every face repeats a point, so no face takes part in edges: the edge sort has nothing to
  // sort (FuzzValidator found undefined behaviour there under UBSan: pointer arithmetic on the
  // empty list's null data()).
  ql::PolygonMesh mesh;
  for (int i = 0; i < 4; ++i)
    mesh.points.emplace_back(i, i % 2, 0);
  mesh.polygons.push_back({ 0, 1, 1, 2 });
  mesh.polygons.push_back({ 3, 3, 2, 0 });
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_TRUE(mentions(report, ql::ProblemKind::RepeatedVertex, "face 0 lists point 1 twice"));
  EXPECT_TRUE(mentions(report, ql::ProblemKind::RepeatedVertex, "face 1 lists point 3 twice"));
  EXPECT_FALSE(report.isValid());
}

TEST(ValidateQuadMesh, ReportsNonManifoldEdgeAndVertex)
{
  // Three quads on edge (0, 1); plus a bow tie at point 9.
  ql::PolygonMesh mesh;
  for (int i = 0; i < 14; ++i)
    mesh.points.emplace_back(i, i * i % 7, i % 3);
  mesh.polygons = {
    { 0, 1, 2, 3 }, { 1, 0, 4, 5 }, { 1, 0, 6, 7 }, { 8, 9, 10, 11 }, { 9, 12, 13, 2 }
  };
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_EQ(report.count(ql::ProblemKind::NonManifoldEdge), 1);
  EXPECT_TRUE(mentions(report, ql::ProblemKind::NonManifoldEdge, "edge (0, 1) is shared by 3"));
  EXPECT_TRUE(mentions(report, ql::ProblemKind::NonManifoldVertex, "point 9"));
  EXPECT_TRUE(report.faceValidity[1] & ql::FaceHasNonManifoldEdge);
  EXPECT_FALSE(report.isValid());
}

TEST(ValidateQuadMesh, RepairsOrientationOfAnOrientableMesh)
{
  ql::PolygonMesh mesh = ql::makeGrid(3, 3);
  std::reverse(mesh.polygons[4].begin(), mesh.polygons[4].end()); // flip the centre face
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_FALSE(report.isValid());
  EXPECT_EQ(report.count(ql::ProblemKind::InconsistentOrientation), 4);
  EXPECT_TRUE(report.faceValidity[4] & ql::FaceIsInconsistentlyOriented);

  ql::ValidationOptions repair;
  repair.repairOrientation = true;
  const auto repaired = ql::validateQuadMesh(mesh, repair);
  EXPECT_TRUE(repaired.isValid()) << repaired.summary();
  EXPECT_EQ(repaired.flippedFaces, 1);
  EXPECT_TRUE(ql::validateQuadMesh(repaired.repaired).isValid());
}

TEST(ValidateQuadMesh, MoebiusStripIsNotOrientable)
{
  // A strip of 6 quads closed with a half twist.
  ql::PolygonMesh mesh;
  const int n = 6;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2 * M_PI * i / n;
    mesh.points.emplace_back(std::cos(a), std::sin(a), -0.3);
    mesh.points.emplace_back(std::cos(a), std::sin(a), 0.3);
  }
  for (int i = 0; i < n; ++i)
  {
    const int a = 2 * i, b = a + 1;
    if (i + 1 < n)
      mesh.polygons.push_back({ a, a + 2, b + 2, b });
    else
      mesh.polygons.push_back({ a, 1, 0, b }); // the twist: bottom meets top
  }
  ql::ValidationOptions repair;
  repair.repairOrientation = true;
  const auto report = ql::validateQuadMesh(mesh, repair);
  EXPECT_EQ(report.count(ql::ProblemKind::NonOrientable), 1);
  EXPECT_FALSE(report.isValid());
  EXPECT_EQ(report.flippedFaces, 0);
}

TEST(ValidateQuadMesh, NonFiniteCoordinatesAndUnusedPoints)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 2);
  const auto centre = std::find(mesh.points.begin(), mesh.points.end(), ql::Vec3(1, 1, 0));
  ASSERT_NE(centre, mesh.points.end());
  const int centreId = static_cast<int>(centre - mesh.points.begin());
  centre->x() = std::numeric_limits<double>::quiet_NaN();
  mesh.points.emplace_back(9, 9, 9); // unused point 9
  mesh.points.emplace_back(std::numeric_limits<double>::infinity(), 0, 0);
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_EQ(report.count(ql::ProblemKind::NonFiniteCoordinate), 2);
  EXPECT_TRUE(mentions(report,
    ql::ProblemKind::NonFiniteCoordinate,
    "point " + std::to_string(centreId) + " has a non-finite"));
  EXPECT_EQ(report.count(ql::ProblemKind::UnusedPoint), 2);
  EXPECT_TRUE(mentions(report, ql::ProblemKind::UnusedPoint, "point 9"));
  EXPECT_FALSE(report.isValid());
  for (int f = 0; f < 4; ++f) // the centre point is in every face
    EXPECT_TRUE(report.faceValidity[f] & ql::FaceHasNonFinitePoint);
}

TEST(ValidateQuadMesh, UnusedPointsAreHarmlessAndCanBeDropped)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 1);
  mesh.points.insert(mesh.points.begin(), ql::Vec3(7, 7, 7)); // point 0 unused
  for (auto& polygon : mesh.polygons)
    for (int& id : polygon)
      ++id;
  EXPECT_TRUE(ql::validateQuadMesh(mesh).isValid());
  ql::ValidationOptions drop;
  drop.dropUnusedPoints = true;
  const auto report = ql::validateQuadMesh(mesh, drop);
  EXPECT_EQ(report.droppedPoints, 1);
  EXPECT_EQ(report.repaired.points.size(), 6u);
  EXPECT_EQ(report.repairedToInputPoint[0], 1);
  EXPECT_EQ(ql::validateQuadMesh(report.repaired).count(ql::ProblemKind::UnusedPoint), 0);
}

TEST(ValidateQuadMesh, SeveralComponentsAreValid)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 2);
  const ql::PolygonMesh cube = ql::makeSubdividedCube(2);
  const int offset = static_cast<int>(mesh.points.size());
  for (const auto& p : cube.points)
    mesh.points.push_back(p + ql::Vec3(10, 0, 0));
  for (auto polygon : cube.polygons)
  {
    for (int& id : polygon)
      id += offset;
    mesh.polygons.push_back(polygon);
  }
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_TRUE(report.isValid()) << report.summary();
  EXPECT_EQ(report.connectedComponents, 2);
}

TEST(ValidateQuadMesh, PointIdOutOfRange)
{
  ql::PolygonMesh mesh = ql::makeGrid(1, 1);
  mesh.polygons.push_back({ 0, 1, 17, 3 });
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_TRUE(mentions(report, ql::ProblemKind::PointIdOutOfRange, "face 1 uses point id 17"));
  EXPECT_FALSE(report.isValid());
  EXPECT_THROW(ql::toQuadMesh(mesh), ql::InvalidMeshError);
}

TEST(ValidateQuadMesh, DegenerateFacesAreReportedAndRejectedOnRequest)
{
  // A QuadriFlow-style face: distinct point ids, two of them at the same position.
  ql::PolygonMesh mesh = ql::makeGrid(2, 1);
  mesh.points[mesh.polygons[1][1]] = mesh.points[mesh.polygons[1][2]];
  mesh.points[mesh.polygons[1][0]] = mesh.points[mesh.polygons[1][3]];
  const auto report = ql::validateQuadMesh(mesh);
  EXPECT_EQ(report.count(ql::ProblemKind::DegenerateFace), 1);
  EXPECT_TRUE(report.faceValidity[1] & ql::FaceIsDegenerate);
  EXPECT_TRUE(report.isValid()) << "degenerate faces are harmless by default";
  ql::ValidationOptions strict;
  strict.degenerateFacesAreErrors = true;
  EXPECT_FALSE(ql::validateQuadMesh(mesh, strict).isValid());
}
