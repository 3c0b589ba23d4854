#include "FilterTestUtilities.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "vtkQuadMeshValidator.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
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

TEST(vtkQuadMeshValidator, DroppingUnusedPointsRenumbersLineCells)
{
  // A 3 x 3 grid behind an unused first point, so every kept point moves down by one; two
  // lines with a FeatureEdge cell value: one along the grid's first row, one to the unused point.
  const ql::PolygonMesh grid = ql::makeGrid(3, 3);
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(100, 100, 100);
  for (const ql::Vec3& p : grid.points)
    points->InsertNextPoint(p.x(), p.y(), p.z());
  vtkNew<vtkCellArray> lines;
  const vtkIdType row[3] = { 1, 2, 3 };
  const vtkIdType toUnused[2] = { 4, 0 };
  lines->InsertNextCell(3, row);
  lines->InsertNextCell(2, toUnused);
  vtkNew<vtkCellArray> polygons;
  for (const auto& polygon : grid.polygons)
  {
    std::vector<vtkIdType> ids;
    for (const int v : polygon)
      ids.push_back(v + 1);
    polygons->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetLines(lines);
  input->SetPolys(polygons);
  vtkNew<vtkIntArray> feature;
  feature->SetName("FeatureEdge");
  feature->InsertNextValue(1);
  feature->InsertNextValue(2);
  for (vtkIdType f = 0; f < input->GetNumberOfPolys(); ++f)
    feature->InsertNextValue(0);
  input->GetCellData()->AddArray(feature);

  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputData(input);
  validator->DropUnusedPointsOn();
  const auto outcome = ql::test::updateAndCollectErrors(validator);
  EXPECT_TRUE(outcome.filterError.empty());
  EXPECT_NE(outcome.warning.find("(first: cell 1)"), std::string::npos) << outcome.warning;
  vtkPolyData* output = validator->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), 16);
  ASSERT_EQ(output->GetNumberOfLines(), 1);
  vtkNew<vtkIdList> ids;
  output->GetCellPoints(0, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 3);
  for (vtkIdType k = 0; k < 3; ++k)
  {
    double kept[3];
    output->GetPoint(ids->GetId(k), kept);
    EXPECT_EQ(kept[0], grid.points[k].x());
    EXPECT_EQ(kept[1], grid.points[k].y());
  }
  auto* keptFeature = output->GetCellData()->GetArray("FeatureEdge");
  ASSERT_NE(keptFeature, nullptr);
  ASSERT_EQ(keptFeature->GetNumberOfTuples(), output->GetNumberOfCells());
  EXPECT_EQ(keptFeature->GetTuple1(0), 1);
  EXPECT_EQ(keptFeature->GetTuple1(1), 0);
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
