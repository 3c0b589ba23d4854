#include "FilterTestUtilities.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "vtkSingularityExtractor.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

namespace arrays = vtkQuadLayoutArrays;

TEST(vtkSingularityExtractor, CubeOutputs)
{
  vtkNew<vtkSingularityExtractor> extractor;
  extractor->SetInputData(ql::test::toPolyData(ql::makeSubdividedCube(3)));
  const auto outcome = ql::test::updateAndCollectErrors(extractor);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;

  vtkPolyData* mesh = extractor->GetOutput(0);
  EXPECT_EQ(mesh->GetNumberOfCells(), 54);
  ASSERT_NE(vtkIntArray::SafeDownCast(mesh->GetPointData()->GetArray(arrays::Valence)), nullptr);
  ASSERT_NE(vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetArray(arrays::IsSingular)),
    nullptr);
  ASSERT_NE(vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetArray(arrays::IsBoundary)),
    nullptr);
  auto* patch =
    vtkIntArray::SafeDownCast(mesh->GetCellData()->GetArray(arrays::BaseComplexPatchId));
  ASSERT_NE(patch, nullptr);
  EXPECT_EQ(patch->GetRange()[0], 0.0);
  EXPECT_EQ(patch->GetRange()[1], 5.0);
  EXPECT_EQ(ql::test::fieldValue(mesh, arrays::NumberOfSingularities), 8);
  EXPECT_EQ(ql::test::fieldValue(mesh, arrays::NumberOfSeparatrices), 12);
  EXPECT_EQ(ql::test::fieldValue(mesh, arrays::NumberOfTraces), 24);
  EXPECT_EQ(ql::test::fieldValue(mesh, arrays::NumberOfBaseComplexPatches), 6);
  EXPECT_EQ(ql::test::fieldValue(mesh, arrays::LongestSeparatrix), 3);

  vtkPolyData* singular = extractor->GetSingularitiesOutput();
  EXPECT_EQ(singular->GetNumberOfVerts(), 8);
  auto* valence = singular->GetPointData()->GetArray(arrays::Valence);
  ASSERT_NE(valence, nullptr);
  EXPECT_EQ(valence->GetRange()[0], 3.0);
  EXPECT_EQ(valence->GetRange()[1], 3.0);
  EXPECT_NE(
    vtkIdTypeArray::SafeDownCast(singular->GetPointData()->GetArray(arrays::PointId)), nullptr);

  vtkPolyData* lines = extractor->GetSeparatricesOutput();
  EXPECT_EQ(lines->GetNumberOfLines(), 12);
  auto* from = vtkIdTypeArray::SafeDownCast(lines->GetCellData()->GetArray(arrays::PortFrom));
  auto* to = vtkIdTypeArray::SafeDownCast(lines->GetCellData()->GetArray(arrays::PortTo));
  auto* length = vtkIntArray::SafeDownCast(lines->GetCellData()->GetArray(arrays::Length));
  auto* end = vtkIntArray::SafeDownCast(lines->GetCellData()->GetArray(arrays::EndKind));
  ASSERT_TRUE(from && to && length && end);
  auto* isSingular = mesh->GetPointData()->GetArray(arrays::IsSingular);
  for (vtkIdType c = 0; c < 12; ++c)
  {
    EXPECT_EQ(length->GetValue(c), 3);
    EXPECT_EQ(end->GetValue(c), 0);
    EXPECT_EQ(isSingular->GetTuple1(from->GetValue(c)), 1.0); // a port leaves a singularity
    EXPECT_EQ(lines->GetCell(c)->GetNumberOfPoints(), 4);
    EXPECT_EQ(lines->GetCell(c)->GetPointId(0), from->GetValue(c));
    EXPECT_EQ(lines->GetCell(c)->GetPointId(1), to->GetValue(c));
  }
}

TEST(vtkSingularityExtractor, BoundarySeparatricesEndAtVirtualNodes)
{
  vtkNew<vtkSingularityExtractor> extractor;
  extractor->SetInputData(ql::test::toPolyData(ql::makeGridWithSquareHole(6, 2)));
  extractor->Update();
  vtkPolyData* lines = extractor->GetSeparatricesOutput();
  ASSERT_EQ(lines->GetNumberOfLines(), 8);
  auto* end = lines->GetCellData()->GetArray(arrays::EndKind);
  for (vtkIdType c = 0; c < 8; ++c)
    EXPECT_EQ(end->GetTuple1(c), 1.0);
  EXPECT_EQ(ql::test::fieldValue(extractor->GetOutput(), arrays::NumberOfBoundarySingularities), 8);
}

TEST(vtkSingularityExtractor, TorusHasNothingToExtract)
{
  vtkNew<vtkSingularityExtractor> extractor;
  extractor->SetInputData(ql::test::toPolyData(ql::makeTorusGrid(8, 6)));
  const auto outcome = ql::test::updateAndCollectErrors(extractor);
  EXPECT_TRUE(outcome.filterError.empty());
  EXPECT_EQ(extractor->GetSingularitiesOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(extractor->GetSeparatricesOutput()->GetNumberOfLines(), 0);
  EXPECT_EQ(ql::test::fieldValue(extractor->GetOutput(), arrays::NumberOfBaseComplexPatches), 1);
}

TEST(vtkSingularityExtractor, RejectsTriangles) // the error path (VTK's TestGlyph3D.cxx style)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 1);
  mesh.polygons[1] = { 1, 4, 5 };
  vtkNew<vtkSingularityExtractor> extractor;
  extractor->SetInputData(ql::test::toPolyData(mesh));
  const auto outcome = ql::test::updateAndCollectErrors(extractor);
  EXPECT_NE(outcome.filterError.find("not a valid quad mesh"), std::string::npos)
    << outcome.filterError;
  EXPECT_NE(outcome.filterError.find("face 1"), std::string::npos) << outcome.filterError;
  EXPECT_TRUE(outcome.executiveError);
  EXPECT_EQ(extractor->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkSingularityExtractor, SameInputSameOutput)
{
  auto input = ql::test::toPolyData(ql::makeShellPlateWithHoles(1));
  vtkNew<vtkSingularityExtractor> first, second;
  first->SetInputData(input);
  second->SetInputData(input);
  first->Update();
  second->Update();
  auto* a = first->GetOutput()->GetCellData()->GetArray(arrays::BaseComplexPatchId);
  auto* b = second->GetOutput()->GetCellData()->GetArray(arrays::BaseComplexPatchId);
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    ASSERT_EQ(a->GetTuple1(i), b->GetTuple1(i));
  EXPECT_EQ(first->GetSeparatricesOutput()->GetNumberOfLines(),
    second->GetSeparatricesOutput()->GetNumberOfLines());
}
