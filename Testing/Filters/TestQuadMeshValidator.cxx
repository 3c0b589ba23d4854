#include "FilterTestUtilities.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "vtkQuadMeshValidator.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedIntArray.h>

#include <gtest/gtest.h>

namespace arrays = vtkQuadLayoutArrays;

TEST(vtkQuadMeshValidator, ValidMeshPassesThroughAnnotated)
{
  auto input = ql::test::toPolyData(ql::makeSubdividedCube(2));
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputData(input);
  const auto outcome = ql::test::updateAndCollectErrors(validator);
  EXPECT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkPolyData* output = validator->GetOutput();
  EXPECT_EQ(output->GetNumberOfCells(), 24);
  EXPECT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints());
  EXPECT_EQ(ql::test::fieldValue(output, arrays::IsValidQuadMesh), 1);
  EXPECT_TRUE(validator->GetIsValid());
  auto* validity =
    vtkUnsignedIntArray::SafeDownCast(output->GetCellData()->GetArray(arrays::QuadValidity));
  ASSERT_NE(validity, nullptr);
  EXPECT_EQ(validity->GetNumberOfValues(), 24);
  EXPECT_EQ(validity->GetRange()[1], 0.0);
  EXPECT_EQ(ql::test::fieldValue(output, "NumberOfNonQuadFaces"), 0);
  EXPECT_EQ(ql::test::fieldValue(output, arrays::ConnectedComponents), 1);
}

TEST(vtkQuadMeshValidator, AnnotatesEveryBadFaceInsteadOfFailing)
{
  ql::PolygonMesh mesh = ql::makeGrid(3, 1);
  mesh.polygons.push_back({ 0, 1, 5 }); // face 3: a triangle (and a third face on 0-1)
  std::reverse(mesh.polygons[1].begin(), mesh.polygons[1].end()); // face 1 flipped
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputData(ql::test::toPolyData(mesh));
  const auto outcome = ql::test::updateAndCollectErrors(validator);
  EXPECT_TRUE(outcome.filterError.empty());
  EXPECT_FALSE(outcome.executiveError);
  vtkPolyData* output = validator->GetOutput();
  EXPECT_EQ(ql::test::fieldValue(output, arrays::IsValidQuadMesh), 0);
  EXPECT_EQ(ql::test::fieldValue(output, "NumberOfNonQuadFaces"), 1);
  EXPECT_GE(ql::test::fieldValue(output, "NumberOfInconsistentlyOrientedEdges"), 1);
  auto* validity = output->GetCellData()->GetArray(arrays::QuadValidity);
  EXPECT_TRUE(static_cast<unsigned>(validity->GetTuple1(3)) & ql::FaceIsNotQuad);
  EXPECT_TRUE(static_cast<unsigned>(validity->GetTuple1(1)) & ql::FaceIsInconsistentlyOriented);
  auto* messages = vtkStringArray::SafeDownCast(
    output->GetFieldData()->GetAbstractArray(arrays::ValidationMessages));
  ASSERT_NE(messages, nullptr);
  bool namesTheTriangle = false;
  for (vtkIdType i = 0; i < messages->GetNumberOfValues(); ++i)
    namesTheTriangle |= messages->GetValue(i).find("face 3 has 3 corners") != std::string::npos;
  EXPECT_TRUE(namesTheTriangle);
}

TEST(vtkQuadMeshValidator, RepairsOrientationAndDropsUnusedPoints)
{
  ql::PolygonMesh mesh = ql::makeGrid(3, 3);
  std::reverse(mesh.polygons[4].begin(), mesh.polygons[4].end());
  mesh.points.emplace_back(100, 100, 100); // unused
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputData(ql::test::toPolyData(mesh));
  validator->RepairOrientationOn();
  validator->DropUnusedPointsOn();
  validator->Update();
  vtkPolyData* output = validator->GetOutput();
  EXPECT_EQ(ql::test::fieldValue(output, arrays::IsValidQuadMesh), 1);
  EXPECT_EQ(ql::test::fieldValue(output, arrays::FlippedFaces), 1);
  EXPECT_EQ(ql::test::fieldValue(output, arrays::DroppedPoints), 1);
  EXPECT_EQ(output->GetNumberOfPoints(), 16);
  EXPECT_NE(output->GetPointData()->GetArray(arrays::OriginalPointId), nullptr);

  // The repaired output validates cleanly on its own.
  vtkNew<vtkQuadMeshValidator> again;
  again->SetInputData(output);
  again->Update();
  EXPECT_EQ(ql::test::fieldValue(again->GetOutput(), "NumberOfInconsistentlyOrientedEdges"), 0);
  EXPECT_EQ(ql::test::fieldValue(again->GetOutput(), "NumberOfUnusedPoints"), 0);
}

TEST(vtkQuadMeshValidator, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputData(empty);
  const auto outcome = ql::test::updateAndCollectErrors(validator);
  EXPECT_TRUE(outcome.filterError.empty());
  EXPECT_EQ(validator->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_FALSE(validator->GetIsValid());
}
