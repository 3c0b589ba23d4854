// User feature edges given as OBJ `l` lines, end to end: vtkQuadMeshReader -> vtkQuadMeshValidator
// -> vtkFeatureCut -> builder -> matching -> vtkQuadLayoutRemesher keeps a crease that is too
// flat for the dihedral-angle test, at the default feature angle and with the angle test off.
#include "FilterTestUtilities.h"
#include "FoldedPlateChecks.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "vtkFeatureCut.h"
#include "vtkQuadMeshReader.h"
#include "vtkQuadMeshValidator.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
constexpr int nx = 8, ny = 6, fold = 4;
constexpr double foldDegrees =
  20; // below the default FeatureAngle of 35°: the angle test misses it

/// Writes makeFoldedPlate(nx, ny, fold, foldDegrees) as OBJ to `path`, with `lines` appended
/// (OBJ statements; `crease` stands for one `l` polyline along the crease, bottom to top).
std::string writePlate(const std::string& name, const std::string& lines)
{
  const ql::PolygonMesh plate = ql::makeFoldedPlate(nx, ny, fold, foldDegrees);
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream file(path);
  file.precision(17);
  std::vector<std::pair<double, int>> crease; // (y, OBJ index) of the vertices on x = fold
  for (size_t p = 0; p < plate.points.size(); ++p)
  {
    const ql::Vec3& x = plate.points[p];
    file << "v " << x.x() << " " << x.y() << " " << x.z() << "\n";
    if (x.x() == fold && x.z() == 0)
      crease.emplace_back(x.y(), static_cast<int>(p) + 1);
  }
  for (const std::vector<int>& polygon : plate.polygons)
  {
    file << "f";
    for (const int v : polygon)
      file << " " << v + 1;
    file << "\n";
  }
  std::sort(crease.begin(), crease.end());
  EXPECT_EQ(crease.size(), static_cast<size_t>(ny + 1));
  if (lines == "crease")
  {
    file << "l";
    for (const auto& [y, index] : crease)
      file << " " << index;
    file << "\n";
  }
  else
    file << lines;
  return path;
}

struct Cut
{
  vtkSmartPointer<vtkPolyData> validated;
  vtkSmartPointer<vtkPolyData> opened;
  std::string error;
};

/// reader -> validator -> vtkFeatureCut(angle) on the file.
Cut readAndCut(const std::string& path, double angle)
{
  vtkNew<vtkQuadMeshReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkFeatureCut> cutter;
  cutter->SetInputConnection(validator->GetOutputPort());
  cutter->SetFeatureAngle(angle);
  const auto outcome = ql::test::updateAndCollectErrors(cutter);
  Cut cut;
  cut.error = outcome.filterError;
  cut.validated = validator->GetOutput();
  EXPECT_TRUE(validator->GetIsValid()) << validator->GetProblemSummary();
  cut.opened = cutter->GetOutput();
  return cut;
}

} // namespace

TEST(FeatureEdgesFromOBJ, AFoldBelowTheFeatureAngleIsNoFeatureWithoutLines)
{
  // The control: without `l` lines the 20° crease is not found, so what the next tests keep is
  // owed to the lines.
  const std::string path = writePlate("plate_nolines.obj", "");
  const Cut cut = readAndCut(path, 35);
  ASSERT_TRUE(cut.error.empty()) << cut.error;
  EXPECT_EQ(ql::test::fieldValue(cut.opened, arrays::NumberOfFeatureEdges), 0);
  EXPECT_EQ(ql::test::fieldValue(cut.opened, arrays::NumberOfCutPoints), 0);
  std::remove(path.c_str());
}

TEST(FeatureEdgesFromOBJ, CreaseGivenAsLineIsCutAndGluedBack)
{
  const std::string path = writePlate("plate_crease.obj", "crease");
  for (const double angle : { 35.0, 0.0 })
  {
    SCOPED_TRACE("FeatureAngle " + std::to_string(angle));
    const Cut cut = readAndCut(path, angle);
    ASSERT_TRUE(cut.error.empty()) << cut.error;
    // The validator passes the line cell and its FeatureEdge mark on.
    EXPECT_EQ(cut.validated->GetNumberOfLines(), 1);
    vtkDataArray* marks = cut.validated->GetCellData()->GetArray(arrays::FeatureEdge);
    ASSERT_NE(marks, nullptr);
    EXPECT_EQ(marks->GetComponent(0, 0), 1);
    EXPECT_EQ(ql::test::fieldValue(cut.opened, arrays::NumberOfFeatureEdges), ny);
    EXPECT_EQ(ql::test::fieldValue(cut.opened, arrays::NumberOfFeatureCurves), 1);
    // The crease runs boundary to boundary: the plate falls apart into its two flanges, each
    // crease vertex doubled.
    EXPECT_EQ(ql::test::fieldValue(cut.opened, arrays::NumberOfCutPoints), ny + 1);
    EXPECT_EQ(cut.opened->GetNumberOfPoints(), (nx + 2) * (ny + 1));
    ql::test::expectFoldedPlateGluedBack(cut.opened, fold, ny);
  }
  std::remove(path.c_str());
}

TEST(FeatureEdgesFromOBJ, LineSegmentThatIsNoMeshEdgeIsAnErrorNamingIt)
{
  // Opposite corners of the first quad: a diagonal, not an edge.
  const std::vector<int> quad = ql::makeFoldedPlate(nx, ny, fold, foldDegrees).polygons[0];
  const std::string path = writePlate("plate_diagonal.obj",
    "l " + std::to_string(quad[0] + 1) + " " + std::to_string(quad[2] + 1) + "\n");
  const Cut cut = readAndCut(path, 35);
  EXPECT_NE(cut.error.find("Line cell 0"), std::string::npos) << cut.error;
  const std::string segment = "from point " + std::to_string(quad[0]) + " to point " +
    std::to_string(quad[2]) + " is not an edge";
  EXPECT_NE(cut.error.find(segment), std::string::npos) << cut.error;
  std::remove(path.c_str());
}
