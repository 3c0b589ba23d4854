#include "FilterTestUtilities.h"
#include "FoldedPlateChecks.h"
#include "StageChain.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "vtkFeatureCut.h"
#include "vtkQuadMeshConversion.h"
#include "vtkSingularityExtractor.h"

#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
/// Layout patches of the chain builder -> matching -> remesher (K = 2 grid) on `mesh`.
long long layoutPatches(vtkPolyData* mesh, vtkPolyData* arcs = nullptr)
{
  ql::test::StageChain chain(mesh);
  chain.remesher->SetSizingMode(vtkQuadLayoutRemesher::SizingUniformGrid);
  chain.remesher->SetGridResolution(2);
  const auto outcome = ql::test::updateAndCollectErrors(chain.remesher);
  EXPECT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  if (arcs)
    arcs->DeepCopy(chain.remesher->GetLayoutOutput());
  return ql::test::fieldValue(chain.remesher->GetOutput(), arrays::NumberOfLayoutPatches);
}

vtkSmartPointer<vtkPolyData> cut(vtkPolyData* input, double angle)
{
  vtkNew<vtkFeatureCut> cutter;
  cutter->SetInputData(input);
  cutter->SetFeatureAngle(angle);
  const auto outcome = ql::test::updateAndCollectErrors(cutter);
  EXPECT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkSmartPointer<vtkPolyData> output = cutter->GetOutput();
  return output;
}
} // namespace

TEST(vtkFeatureCut, FoldedPlateCreaseBecomesLayoutArcs)
{
  // An 8 × 6 L-shaped plate (its concave corner gives the layout something to optimise) folded by
  // 60° along x = 3, a line that crosses the whole plate.
  const int ny = 6, fold = 3;
  std::vector<std::pair<int, int>> cells;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < 8; ++i)
      if (i < 5 || j < 3)
        cells.emplace_back(i, j);
  ql::PolygonMesh folded = ql::makePolyomino(cells);
  const double angle = 60 * 3.14159265358979323846 / 180;
  for (ql::Vec3& p : folded.points)
    if (p.x() > fold)
      p =
        ql::Vec3(fold + (p.x() - fold) * std::cos(angle), p.y(), (p.x() - fold) * std::sin(angle));
  vtkSmartPointer<vtkPolyData> plate = ql::test::toPolyData(folded);
  vtkSmartPointer<vtkPolyData> opened = cut(plate, 35);
  EXPECT_EQ(ql::test::fieldValue(opened, arrays::NumberOfFeatureEdges), ny);
  EXPECT_EQ(ql::test::fieldValue(opened, arrays::NumberOfCutPoints), ny + 1);
  EXPECT_EQ(ql::test::fieldValue(opened, arrays::NumberOfUncutFeatureEdges), 0);
  ASSERT_EQ(opened->GetNumberOfPoints(), plate->GetNumberOfPoints() + ny + 1);
  EXPECT_EQ(opened->GetNumberOfPolys(), plate->GetNumberOfPolys());
  // Every copy sits where the point it copies sits.
  auto* inputPoint =
    vtkIdTypeArray::SafeDownCast(opened->GetPointData()->GetArray(arrays::InputPointId));
  ASSERT_NE(inputPoint, nullptr);
  for (vtkIdType p = 0; p < opened->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    opened->GetPoint(p, a);
    plate->GetPoint(inputPoint->GetValue(p), b);
    EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << p;
  }

  // Cut, no arc crosses the crease (no arc has points strictly on both flanges), and arcs along
  // the crease cover it once from each flange.
  vtkNew<vtkPolyData> arcs;
  EXPECT_GT(layoutPatches(opened, arcs), layoutPatches(plate));
  const auto onCrease = [&](const double* p)
  { return std::abs(p[0] - fold) < 1e-12 && std::abs(p[2]) < 1e-12; };
  int creaseSegments = 0;
  for (vtkIdType c = 0; c < arcs->GetNumberOfCells(); ++c)
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    arcs->GetCellPoints(c, npts, pts);
    bool left = false, right = false;
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[3], q[3];
      arcs->GetPoint(pts[i], p);
      left = left || (!onCrease(p) && p[2] < 1e-12);
      right = right || (!onCrease(p) && p[2] > 1e-12);
      if (i + 1 < npts)
      {
        arcs->GetPoint(pts[i + 1], q);
        creaseSegments += onCrease(p) && onCrease(q);
      }
    }
    EXPECT_FALSE(left && right) << "arc " << c << " crosses the crease";
  }
  EXPECT_EQ(creaseSegments, 2 * ny);
}

TEST(vtkFeatureCut, NoFeaturesGivesTheInputAndItsLayout)
{
  vtkSmartPointer<vtkPolyData> plate = ql::test::toPolyData(ql::makeShellPlateWithHoles(1));
  vtkSmartPointer<vtkPolyData> same = cut(plate, 35);
  EXPECT_EQ(ql::test::fieldValue(same, arrays::NumberOfFeatureEdges), 0);
  EXPECT_EQ(same->GetNumberOfPoints(), plate->GetNumberOfPoints());
  EXPECT_EQ(same->GetPolys()->GetData()->GetVoidPointer(0),
    plate->GetPolys()->GetData()->GetVoidPointer(0)); // the very same connectivity
  EXPECT_EQ(layoutPatches(same), layoutPatches(plate));
  // Off on a mesh with creases: the same, too.
  vtkSmartPointer<vtkPolyData> cube = ql::test::toPolyData(ql::makeSubdividedCube(3));
  EXPECT_EQ(cut(cube, 0)->GetNumberOfPoints(), cube->GetNumberOfPoints());
}

TEST(vtkFeatureCut, HandsOnTheCoreThatToCoreWouldBuild)
{
  // The cut attaches its mesh's core (issue 12) instead of leaving the next stage to convert
  // and validate the cut mesh: it must be exactly the one the conversion gives.
  vtkSmartPointer<vtkPolyData> cube = ql::test::toPolyData(ql::makeSubdividedCube(3));
  vtkSmartPointer<vtkPolyData> opened = cut(cube, 35);
  vtkNew<vtkSingularityExtractor> reporter; // only the error sink of SharedCoreOrError
  const auto shared = vtkQuadMeshConversion::SharedCoreOrError(reporter, opened);
  ASSERT_NE(shared, nullptr);
  ql::PolygonMesh geometry;
  ql::QuadMesh mesh;
  std::string why;
  ASSERT_TRUE(vtkQuadMeshConversion::ToCore(opened, geometry, mesh, why)) << why;
  EXPECT_EQ(shared->geometry.points, geometry.points);
  EXPECT_EQ(shared->mesh.faces(), mesh.faces());
  ASSERT_EQ(shared->mesh.numberOfHalfedges(), mesh.numberOfHalfedges());
  for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    EXPECT_EQ(shared->mesh.opposite(h), mesh.opposite(h)) << "halfedge " << h;
  EXPECT_EQ(shared->mesh.numberOfVertices(), static_cast<int>(opened->GetNumberOfPoints()));
}

TEST(vtkFeatureCut, CubeFallsApartIntoItsSides)
{
  const int k = 3;
  vtkSmartPointer<vtkPolyData> cube = ql::test::toPolyData(ql::makeSubdividedCube(k));
  vtkSmartPointer<vtkPolyData> opened = cut(cube, 35);
  EXPECT_EQ(opened->GetNumberOfPoints(), 6 * (k + 1) * (k + 1));
  EXPECT_EQ(ql::test::fieldValue(opened, arrays::NumberOfFeatureCorners), 8);
}

TEST(vtkFeatureCut, SizedRemeshOfTheCutMeshIsGluedBack)
{
  // vtkFeatureCut -> builder -> matching -> vtkQuadLayoutRemesher (chord sizing, the default):
  // the remesher reads InputPointId and glues the cut (DESIGN §8). The output is one mesh of the
  // uncut plate: one boundary loop (the cut would leave the crease open as a second loop's
  // sides), and every crease point of the input an output point whose quads lie on both flanges.
  const int fold = 4;
  const ql::PolygonMesh folded = ql::makeFoldedPlate(8, 6, fold, 60);
  vtkSmartPointer<vtkPolyData> plate = ql::test::toPolyData(folded);
  vtkSmartPointer<vtkPolyData> opened = cut(plate, 35);
  ql::test::expectFoldedPlateGluedBack(opened, fold, 6);
}

TEST(vtkFeatureCut, KeepCreaseQuadsWholeHoldsTheBentQuadBesideACrease)
{
  // Two quads, 2 units across and 1 along their crease x = 2: a flat one and one folded up 25°
  // whose outer corners are pushed ±0.48 off its plane (FeatureGlue's
  // AQuadThatKeepsACreaseIsNotSplitIntoRows): only whole is it sharper than 35° against the
  // flat one. At h = 1, KeepCreaseQuadsWhole (the default) leaves it whole, 1 + 2 faces; off,
  // it is sized into 2 rows like the flat one, 2 + 2 faces.
  const double fold = 25 * M_PI / 180, twist = 0.48;
  ql::PolygonMesh pair = ql::makeGrid(2, 1);
  for (ql::Vec3& p : pair.points)
  {
    const double d = 2 * (p.x() - 1), offset = (p.y() > 0.5 ? 1 : -1) * twist;
    p = d <= 0 ? ql::Vec3(2 * p.x(), p.y(), 0)
               : ql::Vec3(2 + d * std::cos(fold) - offset * std::sin(fold),
                   p.y(),
                   d * std::sin(fold) + offset * std::cos(fold));
  }
  vtkSmartPointer<vtkPolyData> opened = cut(ql::test::toPolyData(pair), 35);
  for (const bool whole : { true, false })
  {
    SCOPED_TRACE(whole ? "kept whole" : "as sized");
    ql::test::StageChain chain(opened);
    EXPECT_TRUE(chain.remesher->GetKeepCreaseQuadsWhole()); // the default
    chain.remesher->SetKeepCreaseQuadsWhole(whole);
    chain.remesher->SetTargetEdgeLength(1);
    const auto outcome = ql::test::updateAndCollectErrors(chain.remesher);
    ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
    EXPECT_EQ(chain.remesher->GetOutput()->GetNumberOfCells(), whole ? 3 : 4);
    std::ostringstream printed;
    chain.remesher->Print(printed);
    EXPECT_NE(printed.str().find(whole ? "KeepCreaseQuadsWhole: 1" : "KeepCreaseQuadsWhole: 0"),
      std::string::npos);
  }
}
