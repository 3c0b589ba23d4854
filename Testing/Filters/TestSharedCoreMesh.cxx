#include "FilterTestUtilities.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "vtkConstrainedMatching.h"
#include "vtkPortGraphBuilder.h"
#include "vtkQuadLayoutRemesher.h"
#include "vtkQuadMeshConversion.h"
#include "vtkQuadMeshValidator.h"
#include "vtkSingularityExtractor.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

// The filters share one core mesh per input (issue 12): these tests check that it is shared
// where the data is the same and rebuilt as soon as it is not.

namespace arrays = vtkQuadLayoutArrays;

TEST(SharedCoreMesh, SameDataSharesChangedDataRebuilds)
{
  vtkSmartPointer<vtkPolyData> input = ql::test::toPolyData(ql::makeSubdividedCube(3));
  vtkNew<vtkSingularityExtractor> reporter; // only the error sink of SharedCoreOrError
  const auto first = vtkQuadMeshConversion::SharedCoreOrError(reporter, input);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->mesh.numberOfFaces(), 54);
  EXPECT_EQ(vtkQuadMeshConversion::SharedCoreOrError(reporter, input), first);

  vtkNew<vtkPolyData> shallow; // what a filter passes on
  shallow->ShallowCopy(input);
  EXPECT_EQ(vtkQuadMeshConversion::SharedCoreOrError(reporter, shallow), first);

  // The same points object and data array, moved in place: the MTime must make it miss.
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoints()->GetPoint(i, p);
    input->GetPoints()->SetPoint(i, 2 * p[0], 2 * p[1], 2 * p[2]);
  }
  input->GetPoints()->Modified();
  const auto moved = vtkQuadMeshConversion::SharedCoreOrError(reporter, input);
  ASSERT_NE(moved, nullptr);
  EXPECT_NE(moved, first);
  EXPECT_EQ(moved->geometry.points[5], 2 * first->geometry.points[5]);

  // The same cell array, its faces reversed in place: the same for the polygons' MTime.
  for (vtkIdType c = 0; c < input->GetNumberOfPolys(); ++c)
    input->GetPolys()->ReverseCellAtId(c);
  input->GetPolys()->Modified();
  const auto reversed = vtkQuadMeshConversion::SharedCoreOrError(reporter, input);
  ASSERT_NE(reversed, nullptr);
  EXPECT_NE(reversed, moved);
  const auto& before = moved->mesh.face(0);
  const auto& after = reversed->mesh.face(0);
  EXPECT_EQ(after[0], before[3]);
  EXPECT_EQ(after[3], before[0]);

  // New point and cell objects (a smaller cube deep-copied in): rebuilt too.
  vtkSmartPointer<vtkPolyData> smaller = ql::test::toPolyData(ql::makeSubdividedCube(2));
  input->GetPoints()->DeepCopy(smaller->GetPoints());
  input->GetPolys()->DeepCopy(smaller->GetPolys());
  const auto second = vtkQuadMeshConversion::SharedCoreOrError(reporter, input);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->mesh.numberOfFaces(), 24);
  EXPECT_EQ(second->geometry.points.size(), static_cast<size_t>(smaller->GetNumberOfPoints()));
}

TEST(SharedCoreMesh, WholeChainFollowsAnInPlaceChangeOfItsInput)
{
  vtkSmartPointer<vtkPolyData> input = ql::test::toPolyData(ql::makeSubdividedCube(3));
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputData(input);
  vtkNew<vtkSingularityExtractor> extractor;
  extractor->SetInputConnection(validator->GetOutputPort());
  vtkNew<vtkPortGraphBuilder> builder;
  builder->SetInputConnection(validator->GetOutputPort());
  vtkNew<vtkConstrainedMatching> matching;
  matching->SetInputConnection(0, builder->GetOutputPort(0));
  matching->SetGraphConnection(builder->GetOutputPort(1));
  vtkNew<vtkQuadLayoutRemesher> remesher;
  remesher->SetInputConnection(0, builder->GetOutputPort(0));
  remesher->SetSelectionConnection(matching->GetOutputPort(0));

  for (const int k : { 3, 2, 4 })
  {
    SCOPED_TRACE("cube subdivided " + std::to_string(k) + " times per edge");
    if (k != 3) // same objects, new content
    {
      vtkSmartPointer<vtkPolyData> next = ql::test::toPolyData(ql::makeSubdividedCube(k));
      input->GetPoints()->DeepCopy(next->GetPoints());
      input->GetPolys()->DeepCopy(next->GetPolys());
      input->Modified();
    }
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i) // moved in place: 10 times larger
    {
      double p[3];
      input->GetPoints()->GetPoint(i, p);
      input->GetPoints()->SetPoint(i, 10 * p[0], 10 * p[1], 10 * p[2]);
    }
    input->GetPoints()->Modified();
    double inputBounds[6];
    input->GetBounds(inputBounds);
    for (vtkAlgorithm* stage : { static_cast<vtkAlgorithm*>(extractor), // base complex
           static_cast<vtkAlgorithm*>(remesher) })
    {
      const auto outcome = ql::test::updateAndCollectErrors(stage);
      ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
    }
    // A stale core would report the previous cube's separatrices, a stale layout the
    // previous cube's faces in the labelled input.
    EXPECT_EQ(ql::test::fieldValue(extractor->GetOutput(), arrays::LongestSeparatrix), k);
    EXPECT_EQ(remesher->GetOutput(2)->GetNumberOfCells(), 6 * k * k);
    EXPECT_EQ(ql::test::fieldValue(remesher->GetOutput(0), arrays::NumberOfLayoutPatches), 6);
    double outputBounds[6]; // the remeshed cube has the input's corners, hence its bounds
    remesher->GetOutput(0)->GetBounds(outputBounds);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(outputBounds[i], inputBounds[i], 1e-9 * std::abs(inputBounds[i]) + 1e-12);
  }
}
