#include "FilterTestUtilities.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "vtkFeatureCurveExtractor.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <set>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
/// Runs the extractor with `angle` on `input`; fails the test on a filter error.
vtkSmartPointer<vtkPolyData> extract(vtkPolyData* input, double angle)
{
  vtkNew<vtkFeatureCurveExtractor> extractor;
  extractor->SetInputData(input);
  extractor->SetFeatureAngle(angle);
  const auto outcome = ql::test::updateAndCollectErrors(extractor);
  EXPECT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkSmartPointer<vtkPolyData> output = extractor->GetOutput();
  return output;
}

/// Marks the segments from point `a` along `points` as user feature edges of `mesh` (a polyline
/// cell with FeatureEdge = 1), and one unmarked line that must be ignored.
void addFeatureLine(vtkPolyData* mesh, const std::vector<vtkIdType>& points)
{
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
  const vtkIdType ignored[2] = { points[0], points[1] };
  lines->InsertNextCell(2, ignored);
  mesh->SetLines(lines);
  // Cell data covers lines then polygons (VTK's cell numbering: verts, lines, polys).
  vtkNew<vtkIntArray> marks;
  marks->SetName(arrays::FeatureEdge);
  marks->SetNumberOfValues(mesh->GetNumberOfCells());
  marks->Fill(0);
  marks->SetValue(0, 1);
  mesh->GetCellData()->AddArray(marks);
}

vtkIdType pointAt(vtkPolyData* mesh, double x, double y)
{
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double q[3];
    mesh->GetPoint(p, q);
    if (q[0] == x && q[1] == y && q[2] == 0)
      return p;
  }
  return -1;
}
} // namespace

TEST(vtkFeatureCurveExtractor, CubeCurvesCornersAndCounts)
{
  const int k = 3;
  vtkSmartPointer<vtkPolyData> cube = ql::test::toPolyData(ql::makeSubdividedCube(k));
  vtkSmartPointer<vtkPolyData> curves = extract(cube, 35);
  EXPECT_EQ(ql::test::fieldValue(curves, arrays::NumberOfFeatureEdges), 12 * k);
  EXPECT_EQ(ql::test::fieldValue(curves, arrays::NumberOfFeatureCurves), 12);
  EXPECT_EQ(ql::test::fieldValue(curves, arrays::NumberOfFeatureCorners), 8);
  // Same point ids as the input, so that curves and corners sit on the mesh in ParaView.
  ASSERT_EQ(curves->GetNumberOfPoints(), cube->GetNumberOfPoints());
  EXPECT_EQ(curves->GetNumberOfLines(), 12);
  EXPECT_EQ(curves->GetNumberOfVerts(), 8);
  auto* ids = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray(arrays::FeatureCurveId));
  auto* length = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray(arrays::Length));
  auto* corner =
    vtkUnsignedCharArray::SafeDownCast(curves->GetPointData()->GetArray(arrays::IsFeatureCorner));
  ASSERT_TRUE(ids && length && corner);
  std::set<int> seen;
  for (vtkIdType c = 0; c < curves->GetNumberOfCells(); ++c)
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    curves->GetCellPoints(c, npts, pts);
    if (ids->GetValue(c) < 0)
    {
      ASSERT_EQ(npts, 1);
      EXPECT_EQ(corner->GetValue(pts[0]), 1);
      continue;
    }
    seen.insert(ids->GetValue(c));
    EXPECT_EQ(npts, length->GetValue(c) + 1);
    EXPECT_EQ(corner->GetValue(pts[0]), 1); // open curves run corner to corner
    EXPECT_EQ(corner->GetValue(pts[npts - 1]), 1);
  }
  EXPECT_EQ(seen.size(), 12u);
  // Off: nothing.
  EXPECT_EQ(ql::test::fieldValue(extract(cube, 0), arrays::NumberOfFeatureEdges), 0);
}

TEST(vtkFeatureCurveExtractor, UserFeatureEdgeLines)
{
  vtkSmartPointer<vtkPolyData> grid = ql::test::toPolyData(ql::makeGrid(6, 6));
  addFeatureLine(grid, { pointAt(grid, 1, 3), pointAt(grid, 2, 3), pointAt(grid, 3, 3) });
  vtkSmartPointer<vtkPolyData> curves = extract(grid, 35);
  EXPECT_EQ(ql::test::fieldValue(curves, arrays::NumberOfFeatureEdges), 2); // not the unmarked
  EXPECT_EQ(ql::test::fieldValue(curves, arrays::NumberOfFeatureCurves), 1);
  EXPECT_EQ(ql::test::fieldValue(curves, arrays::NumberOfFeatureCorners), 2);
}

TEST(vtkFeatureCurveExtractor, MarkedSegmentThatIsNoEdgeIsAnError)
{
  vtkSmartPointer<vtkPolyData> grid = ql::test::toPolyData(ql::makeGrid(4, 4));
  addFeatureLine(grid, { pointAt(grid, 1, 1), pointAt(grid, 2, 2) }); // a diagonal
  vtkNew<vtkFeatureCurveExtractor> extractor;
  extractor->SetInputData(grid);
  const auto outcome = ql::test::updateAndCollectErrors(extractor);
  EXPECT_NE(outcome.filterError.find("Line cell 0"), std::string::npos) << outcome.filterError;
  EXPECT_NE(outcome.filterError.find("is not an edge"), std::string::npos) << outcome.filterError;
}

TEST(vtkFeatureCurveExtractor, InvalidMeshIsAnError)
{
  ql::PolygonMesh bad = ql::makeGrid(2, 2);
  bad.polygons[0].pop_back(); // a triangle
  vtkNew<vtkFeatureCurveExtractor> extractor;
  extractor->SetInputData(ql::test::toPolyData(bad));
  const auto outcome = ql::test::updateAndCollectErrors(extractor);
  EXPECT_NE(outcome.filterError.find("face 0"), std::string::npos) << outcome.filterError;
}
