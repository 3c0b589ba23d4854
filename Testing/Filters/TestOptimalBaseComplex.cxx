#include "FilterTestUtilities.h"
#include "StageChain.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "vtkConstrainedMatching.h"
#include "vtkOptimalBaseComplex.h"
#include "vtkPortGraphBuilder.h"
#include "vtkQuadLayoutRemesher.h"

#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <vector>

namespace arrays = vtkQuadLayoutArrays;

TEST(vtkOptimalBaseComplex, SameResultAsTheExplicitChain)
{
  auto input = ql::test::toPolyData(ql::makeShellPlateWithHoles(2));
  ql::test::StageChain chain(input);
  chain.remesher->Update();
  vtkNew<vtkOptimalBaseComplex> whole;
  whole->SetInputData(input);
  const auto outcome = ql::test::updateAndCollectErrors(whole);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkPolyData* out = whole->GetOutput(0);
  vtkPolyData* explicitOut = chain.remesher->GetOutput(0);
  // The same remesh, not only as many quads: every point and every quad's corners.
  ASSERT_EQ(out->GetNumberOfPolys(), explicitOut->GetNumberOfPolys());
  ASSERT_EQ(out->GetNumberOfPoints(), explicitOut->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(out->GetPoint(i)[k], explicitOut->GetPoint(i)[k]) << "point " << i;
  vtkNew<vtkIdList> corners, explicitCorners;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, corners);
    explicitOut->GetCellPoints(c, explicitCorners);
    ASSERT_EQ(corners->GetNumberOfIds(), explicitCorners->GetNumberOfIds()) << "cell " << c;
    for (vtkIdType k = 0; k < corners->GetNumberOfIds(); ++k)
      ASSERT_EQ(corners->GetId(k), explicitCorners->GetId(k)) << "cell " << c;
  }
  EXPECT_EQ(ql::test::fieldValue(out, arrays::Objective),
    ql::test::fieldValue(chain.matching->GetOutput(), arrays::Objective));
  EXPECT_EQ(ql::test::stringField(out, arrays::Status), "Optimal");
  EXPECT_GT(ql::test::fieldValue(out, arrays::NumberOfGraphEdges), 0);
  EXPECT_EQ(whole->GetLayoutOutput()->GetNumberOfLines(),
    chain.remesher->GetLayoutOutput()->GetNumberOfLines());
  EXPECT_EQ(whole->GetSelectionOutput()->GetNumberOfLines(),
    chain.matching->GetOutput()->GetNumberOfLines());

  whole->SetSizingMode(vtkQuadLayoutRemesher::SizingUniformGrid);
  whole->SetGridResolution(2);
  whole->Update();
  EXPECT_EQ(whole->GetOutput(0)->GetNumberOfPolys(),
    4 * ql::test::fieldValue(whole->GetOutput(0), arrays::NumberOfLayoutPatches));
}

TEST(vtkOptimalBaseComplex, ReportsAnInnerStageError)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 1);
  mesh.polygons[1] = { 1, 4, 5 };
  vtkNew<vtkOptimalBaseComplex> whole;
  whole->SetInputData(ql::test::toPolyData(mesh));
  const auto outcome = ql::test::updateAndCollectErrors(whole);
  EXPECT_NE(outcome.filterError.find("not a valid quad mesh"), std::string::npos)
    << outcome.filterError;
  EXPECT_TRUE(outcome.executiveError);
  // The inner stage's message, named by its ParaView label, without VTK's prefix of it.
  EXPECT_NE(outcome.filterError.find("Port Graph Builder: Input is not a valid quad mesh"),
    std::string::npos)
    << outcome.filterError;
  EXPECT_EQ(outcome.filterError.find("vtkPortGraphBuilder ("), std::string::npos)
    << outcome.filterError;
  EXPECT_NE(outcome.filterError.find("face 1 has 3 corners, expected 4"), std::string::npos)
    << outcome.filterError;
}

TEST(vtkOptimalBaseComplex, StrategyIsClampedToTheEngines)
{
  vtkNew<vtkOptimalBaseComplex> whole;
  whole->SetStrategy(-1);
  EXPECT_EQ(whole->GetStrategy(), vtkConstrainedMatching::LemonBranchAndBound);
  whole->SetStrategy(7);
  EXPECT_EQ(whole->GetStrategy(), vtkConstrainedMatching::CbcAllPairs);
}

// The whole-chain filter hands FeatureAngle to its remesher: on a folded plate, whose crease
// (10 long, so more than the 4 h a kept curve needs) the remesh samples off the grid lines at
// h = 1.3, each angle gives the explicit chain's points
// for that angle, and keeping the crease (35) moves points that ignoring it (0) does not.
TEST(vtkOptimalBaseComplex, FeatureAngleReachesTheRemesh)
{
  auto input = ql::test::toPolyData(ql::makeFoldedPlate(9, 10, 4, 60.0));
  std::vector<std::vector<double>> pointsByAngle;
  for (double angle : { 0.0, 35.0 })
  {
    ql::test::StageChain chain(input);
    chain.remesher->SetTargetEdgeLength(1.3);
    chain.remesher->SetFeatureAngle(angle);
    chain.remesher->Update();
    vtkNew<vtkOptimalBaseComplex> whole;
    whole->SetInputData(input);
    whole->SetTargetEdgeLength(1.3);
    whole->SetFeatureAngle(angle);
    const auto outcome = ql::test::updateAndCollectErrors(whole);
    ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
    vtkPoints* expected = chain.remesher->GetOutput(0)->GetPoints();
    vtkPoints* actual = whole->GetOutput(0)->GetPoints();
    ASSERT_EQ(actual->GetNumberOfPoints(), expected->GetNumberOfPoints()) << angle;
    std::vector<double> coordinates;
    for (vtkIdType i = 0; i < actual->GetNumberOfPoints(); ++i)
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(actual->GetPoint(i)[k], expected->GetPoint(i)[k]) << "point " << i;
        coordinates.push_back(actual->GetPoint(i)[k]);
      }
    pointsByAngle.push_back(coordinates);
  }
  EXPECT_NE(pointsByAngle[0], pointsByAngle[1]);
}
