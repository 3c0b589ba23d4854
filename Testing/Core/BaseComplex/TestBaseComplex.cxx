#include "BaseComplex/BaseComplex.h"
#include "BaseComplexChecks.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"

#include <gtest/gtest.h>

namespace
{
struct Extracted
{
  ql::QuadMesh mesh;
  ql::BaseComplex bc;
};

Extracted extract(const ql::PolygonMesh& polygons)
{
  Extracted e{ ql::toQuadMesh(polygons), {} };
  e.bc = ql::extractBaseComplex(e.mesh);
  return e;
}

/// The invariants every base complex satisfies, whatever the mesh.
void expectConsistent(const Extracted& e)
{
  EXPECT_EQ(ql::test::checkReverseTraces(e.mesh, e.bc.traces), "");
  int faces = 0;
  for (const auto& patch : e.bc.patches)
    faces += static_cast<int>(patch.faces.size());
  EXPECT_EQ(faces, e.mesh.numberOfFaces());
  if (e.bc.gridPatches == static_cast<int>(e.bc.patches.size()))
  {
    EXPECT_EQ(
      ql::test::eulerCharacteristicOfBaseComplexGraph(e.mesh, e.bc), e.mesh.eulerCharacteristic());
    for (const auto& patch : e.bc.patches)
      EXPECT_EQ(patch.rows * patch.columns, static_cast<int>(patch.faces.size()));
  }
}
} // namespace

TEST(BaseComplex, GridIsOnePatch)
{
  const Extracted e = extract(ql::makeGrid(5, 3));
  EXPECT_EQ(e.bc.numberOfSingularities, 4); // the convex corners, boundary valence 1
  EXPECT_TRUE(e.bc.traces.traces.empty());  // corners have no interior edge: no port
  ASSERT_EQ(e.bc.patches.size(), 1u);
  EXPECT_EQ(e.bc.patches[0].rows * e.bc.patches[0].columns, 15);
  EXPECT_TRUE((e.bc.patches[0].rows == 3 && e.bc.patches[0].columns == 5) ||
    (e.bc.patches[0].rows == 5 && e.bc.patches[0].columns == 3));
  expectConsistent(e);
}

TEST(BaseComplex, CubeHas24TracesAnd6Patches) // 8 valence-3 corners × 3 ports
{
  for (int k : { 1, 2, 4 })
  {
    const Extracted e = extract(ql::makeSubdividedCube(k));
    EXPECT_EQ(e.bc.numberOfSingularities, 8);
    EXPECT_EQ(e.bc.interiorSingularitiesByValence.at(3), 8);
    EXPECT_EQ(e.bc.traces.traces.size(), 24u);
    EXPECT_EQ(e.bc.separatrices.size(), 12u);
    EXPECT_EQ(e.bc.longestSeparatrix, k);
    ASSERT_EQ(e.bc.patches.size(), 6u);
    for (const auto& patch : e.bc.patches)
    {
      EXPECT_EQ(patch.rows, k);
      EXPECT_EQ(patch.columns, k);
    }
    expectConsistent(e);
  }
}

TEST(BaseComplex, TorusGridHasNoSingularityAndEmptyB)
{
  for (int twist : { 0, 2 })
  {
    const Extracted e = extract(ql::makeTorusGrid(10, 6, twist));
    EXPECT_EQ(e.bc.numberOfSingularities, 0);
    EXPECT_TRUE(e.bc.separatrices.empty());
    EXPECT_EQ(e.bc.patches.size(), 1u);
    EXPECT_EQ(e.bc.gridPatches, 0); // a torus is no grid
    expectConsistent(e);
  }
}

//  +-----------+      the outer corners are convex (valence 1, no port); the hole's corners
//  |   +---+   |      are concave (valence 3), each with 2 ports whose separatrices run to the
//  |   |   |   |      outer boundary: 8 separatrices ending at virtual nodes, 8 patches.
//  |   +---+   |
//  +-----------+
TEST(BaseComplex, GridWithSquareHole)
{
  const Extracted e = extract(ql::makeGridWithSquareHole(6, 2));
  EXPECT_EQ(e.bc.numberOfSingularities, 8);
  EXPECT_EQ(e.bc.boundarySingularitiesByValence.at(1), 4);
  EXPECT_EQ(e.bc.boundarySingularitiesByValence.at(3), 4);
  EXPECT_EQ(e.bc.separatrices.size(), 8u);
  for (int t : e.bc.separatrices)
    EXPECT_EQ(e.bc.traces.traces[t].end, ql::SeparatrixEnd::VirtualBoundary);
  EXPECT_EQ(e.bc.patches.size(), 8u);
  EXPECT_EQ(e.bc.gridPatches, 8);
  expectConsistent(e);
}

//  +---+
//  |   |          L shape: one concave corner (valence 3) whose two separatrices cut the
//  |   +-----+    L into 3 rectangles.
//  |         |
//  +---------+
TEST(BaseComplex, LShapedPolyomino)
{
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (i < 2 || j < 2)
        cells.emplace_back(i, j);
  const Extracted e = extract(ql::makePolyomino(cells));
  EXPECT_EQ(e.bc.boundarySingularitiesByValence.at(3), 1);
  EXPECT_EQ(e.bc.boundarySingularitiesByValence.at(1), 5);
  EXPECT_EQ(e.bc.separatrices.size(), 2u);
  EXPECT_EQ(e.bc.patches.size(), 3u);
  EXPECT_EQ(e.bc.gridPatches, 3);
  expectConsistent(e);
}

TEST(BaseComplex, StaircasePolyomino)
{
  // Steps of width 2: cells (i, j) with j < 2 * (4 - i / 2): three concave corners.
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 2 * (4 - i / 2); ++j)
      cells.emplace_back(i, j);
  const Extracted e = extract(ql::makePolyomino(cells));
  EXPECT_EQ(e.bc.boundarySingularitiesByValence.at(3), 3);
  EXPECT_EQ(e.bc.separatrices.size(), 6u);
  // The separatrices of a staircase run to the axes and cross each other: 3 columns-of-steps
  // times 3 rows-of-steps below the diagonal.
  EXPECT_EQ(e.bc.patches.size(), 10u);
  EXPECT_EQ(e.bc.gridPatches, 10);
  expectConsistent(e);
}

TEST(BaseComplex, CubeWithSplitFace)
{
  const Extracted e = extract(ql::makeCubeWithSplitFace(4));
  // 4 bottom cube corners and the 4 inner corners of the top inset are valence 3.
  EXPECT_EQ(e.bc.numberOfSingularities, 8);
  EXPECT_EQ(e.bc.interiorSingularitiesByValence.at(3), 8);
  EXPECT_EQ(e.bc.gridPatches, static_cast<int>(e.bc.patches.size()));
  expectConsistent(e);
}

TEST(BaseComplex, Valence2And8Vertices)
{
  for (int valence : { 2, 3, 5, 8 })
  {
    const Extracted e = extract(ql::makeSectorDisk(valence, 3));
    const int centre = 0;
    EXPECT_TRUE(e.mesh.isSingular(centre));
    EXPECT_EQ(e.mesh.valence(centre), valence);
    // Each centre port runs to the boundary (a virtual node) and cuts one sector from the next;
    // each sector's outer corner is a convex boundary corner (valence 1).
    EXPECT_EQ(e.bc.interiorSingularitiesByValence.at(valence), 1) << "valence " << valence;
    EXPECT_EQ(e.bc.separatrices.size(), static_cast<size_t>(valence)) << "valence " << valence;
    EXPECT_EQ(e.bc.patches.size(), static_cast<size_t>(valence)) << "valence " << valence;
    EXPECT_EQ(e.bc.gridPatches, valence);
    expectConsistent(e);
  }
}

TEST(BaseComplex, ShellPlateDefaultInput)
{
  const Extracted e = extract(ql::makeShellPlateWithHoles(2));
  EXPECT_EQ(e.bc.boundarySingularitiesByValence.at(3), 24); // 4 concave corners per hole
  EXPECT_EQ(e.mesh.boundaryLoops().size(), 7u);             // the rim and six holes
  EXPECT_EQ(e.bc.gridPatches, static_cast<int>(e.bc.patches.size()));
  EXPECT_GT(e.bc.patches.size(), 20u);
  expectConsistent(e);
}
