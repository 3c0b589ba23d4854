#include "Mesh/MeshGenerators.h"
#include "Mesh/QuadMesh.h"
#include "Mesh/ValidateQuadMesh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <set>

namespace
{
ql::QuadMesh quads(int n, std::vector<std::array<int, 4>> faces)
{
  return ql::QuadMesh(n, std::move(faces));
}
} // namespace

//  3 --- 2
//  |  0  |      one quad: every edge on the boundary, four valence-1 corners
//  0 --- 1
TEST(QuadMesh, SingleQuadNavigation)
{
  const ql::QuadMesh mesh = quads(4, { { 0, 1, 2, 3 } });
  EXPECT_EQ(mesh.numberOfEdges(), 4);
  EXPECT_EQ(mesh.eulerCharacteristic(), 1);
  for (ql::Halfedge h = 0; h < 4; ++h)
  {
    EXPECT_TRUE(mesh.isBoundaryHalfedge(h));
    EXPECT_EQ(mesh.tail(h), h);
    EXPECT_EQ(mesh.tip(h), (h + 1) % 4);
    EXPECT_EQ(ql::QuadMesh::next(ql::QuadMesh::prev(h)), h);
  }
  EXPECT_EQ(mesh.boundaryLoops().size(), 1u);
  EXPECT_TRUE(mesh.isSingular(0)); // boundary valence 1
  EXPECT_FALSE(mesh.isPort(0));    // boundary edges are not ports
}

TEST(QuadMesh, GridRotationIsCounterClockwise)
{
  const ql::PolygonMesh grid = ql::makeGrid(3, 3);
  const ql::QuadMesh mesh = ql::toQuadMesh(grid);
  EXPECT_EQ(mesh.eulerCharacteristic(), 1);
  EXPECT_EQ(mesh.boundaryLoops().size(), 1u);
  EXPECT_EQ(mesh.boundaryLoops()[0].size(), 12u);
  for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
  {
    const auto out = mesh.outgoing(v);
    ASSERT_EQ(static_cast<int>(out.size()), mesh.valence(v));
    for (size_t k = 0; k + 1 < out.size(); ++k)
    {
      // consecutive outgoing directions turn left (+90° in the plane z = 0)
      const ql::Vec3 a = grid.points[mesh.tip(out[k])] - grid.points[v];
      const ql::Vec3 b = grid.points[mesh.tip(out[k + 1])] - grid.points[v];
      EXPECT_GT(a.cross(b).z(), 0.0) << "vertex " << v;
      EXPECT_EQ(mesh.nextOutgoingCw(out[k + 1]), out[k]);
    }
    if (mesh.isRegularInterior(v))
      for (ql::Halfedge h : out)
      { // β goes straight: same direction after the step
        const ql::Halfedge in = mesh.opposite(h);
        const ql::Halfedge straight = mesh.straightStep(in);
        const ql::Vec3 d0 = grid.points[mesh.tip(in)] - grid.points[mesh.tail(in)];
        const ql::Vec3 d1 = grid.points[mesh.tip(straight)] - grid.points[mesh.tail(straight)];
        EXPECT_NEAR((d0 - d1).norm(), 0.0, 1e-12);
      }
  }
}

TEST(QuadMesh, ClosedSurfacesHaveTheirEulerCharacteristic)
{
  EXPECT_EQ(ql::toQuadMesh(ql::makeSubdividedCube(3)).eulerCharacteristic(), 2);
  EXPECT_EQ(ql::toQuadMesh(ql::makeTorusGrid(8, 5)).eulerCharacteristic(), 0);
  EXPECT_EQ(ql::toQuadMesh(ql::makeTorusGrid(8, 5, 3)).eulerCharacteristic(), 0);
  EXPECT_EQ(ql::toQuadMesh(ql::makeCubeWithSplitFace(4)).eulerCharacteristic(), 2);
  EXPECT_TRUE(ql::toQuadMesh(ql::makeSubdividedCube(2)).boundaryLoops().empty());
}

TEST(QuadMesh, GridWithHoleHasTwoBoundaryLoops)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeGridWithSquareHole(6, 2));
  EXPECT_EQ(mesh.boundaryLoops().size(), 2u);
  EXPECT_EQ(mesh.eulerCharacteristic(), 0);
}

TEST(QuadMesh, RejectsBadConnectivityNamingTheElement)
{
  // Two quads sharing edge (1, 2) in the same direction.
  try
  {
    quads(6, { { 0, 1, 2, 3 }, { 4, 1, 2, 5 } });
    FAIL() << "inconsistent orientation accepted";
  }
  catch (const ql::InvalidMeshError& e)
  {
    EXPECT_NE(std::string(e.what()).find("edge (1, 2)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("orientation"), std::string::npos) << e.what();
  }
  EXPECT_THROW(quads(4, { { 0, 1, 2, 2 } }), ql::InvalidMeshError);
  EXPECT_THROW(quads(4, { { 0, 1, 2, 7 } }), ql::InvalidMeshError);
  // Three quads on one edge.
  EXPECT_THROW(quads(8, { { 0, 1, 2, 3 }, { 1, 0, 4, 5 }, { 1, 0, 6, 7 } }), ql::InvalidMeshError);
  // Bow tie: two quads touching at point 2 only.
  try
  {
    quads(7, { { 0, 1, 2, 3 }, { 2, 4, 5, 6 } });
    FAIL() << "bow tie accepted";
  }
  catch (const ql::InvalidMeshError& e)
  {
    EXPECT_NE(std::string(e.what()).find("point 2"), std::string::npos) << e.what();
  }
}
