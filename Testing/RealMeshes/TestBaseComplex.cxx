// The shared real meshes (../shared/data): counts against their READMEs' tables, and the
// independent base complex cross-checks. Skips when the shared folder is absent (fails when
// QUADLAYOUT_REQUIRE_SHARED_DATA is on).
#include "BaseComplexChecks.h"
#include "FilterTestUtilities.h"

#include "BaseComplex/BaseComplex.h"
#include "Mesh/ValidateQuadMesh.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace
{
struct Loaded
{
  ql::PolygonMesh polygons;
  ql::ValidationReport report;
};

Loaded load(const std::string& path)
{
  Loaded loaded;
  loaded.polygons = ql::test::readMesh(path);
  loaded.report = ql::validateQuadMesh(loaded.polygons);
  return loaded;
}

/// Checks one README row: V, F, loops, χ, singular vertices, B patches, and the cross-checks.
void checkAgainstTable(const std::string& path,
  int vertices,
  int faces,
  int loops,
  int chi,
  int singular,
  int patches)
{
  SCOPED_TRACE(path);
  const Loaded loaded = load(path);
  ASSERT_TRUE(loaded.report.isValid()) << loaded.report.summary();
  EXPECT_EQ(static_cast<int>(loaded.polygons.points.size()), vertices);
  EXPECT_EQ(static_cast<int>(loaded.polygons.polygons.size()), faces);
  const ql::QuadMesh mesh = ql::toQuadMesh(loaded.polygons);
  EXPECT_EQ(static_cast<int>(mesh.boundaryLoops().size()), loops);
  EXPECT_EQ(mesh.eulerCharacteristic(), chi);
  const ql::BaseComplex bc = ql::extractBaseComplex(mesh);
  EXPECT_EQ(bc.numberOfSingularities, singular);
  EXPECT_EQ(static_cast<int>(bc.patches.size()), patches);
  EXPECT_EQ(ql::test::checkReverseTraces(mesh, bc.traces), "");
  if (bc.numberOfSingularities > 0)
  {
    EXPECT_EQ(bc.gridPatches, static_cast<int>(bc.patches.size())) << "non-grid patches of B";
    EXPECT_EQ(ql::test::eulerCharacteristicOfBaseComplexGraph(mesh, bc), chi);
  }
}

std::string sharedOrSkipMessage()
{
  return ql::test::sharedDirectory();
}
} // namespace

TEST(SharedMeshes, RealMeshesMatchTheirTable)
{
  const std::string shared = sharedOrSkipMessage();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const auto rows = ql::test::meshTable(shared + "/data/real", "B patches");
  ASSERT_GE(rows.size(), 10u);
  for (const auto& row : rows)
    checkAgainstTable(shared + "/data/real/" + row.at("file"),
      ql::test::leadingInteger(row.at("V")),
      ql::test::leadingInteger(row.at("F")),
      ql::test::leadingInteger(row.at("loops")),
      ql::test::leadingInteger(row.at("χ")),
      ql::test::leadingInteger(row.at("singular")),
      ql::test::leadingInteger(row.at("B patches")));
}

TEST(SharedMeshes, QuadriflowMeshesMatchTheirTable)
{
  const std::string shared = sharedOrSkipMessage();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const auto rows = ql::test::meshTable(shared + "/data/quadriflow", "patches");
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows)
    checkAgainstTable(shared + "/data/quadriflow/" + row.at("file"),
      ql::test::leadingInteger(row.at("V")),
      ql::test::leadingInteger(row.at("F")),
      ql::test::leadingInteger(row.at("bl")),
      ql::test::leadingInteger(row.at("chi")),
      ql::test::leadingInteger(row.at("sing [i3/i5/i6+/bnd]")),
      ql::test::leadingInteger(row.at("patches")));
}

TEST(SharedMeshes, BadMeshesAreRejectedWithTheirProblems)
{
  const std::string shared = sharedOrSkipMessage();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const std::string bad = shared + "/data/real/bad/";
  {
    const Loaded control = load(bad + "crane_spot_control.obj"); // triangles, quads, pentagons
    EXPECT_FALSE(control.report.isValid());
    EXPECT_GT(control.report.count(ql::ProblemKind::NonQuadFace), 0);
    EXPECT_NE(control.report.summary().find("corners, expected 4"), std::string::npos);
  }
  {
    const Loaded nonManifold = load(bad + "osd_catmark_nonman_edges.obj");
    EXPECT_FALSE(nonManifold.report.isValid());
    EXPECT_GT(nonManifold.report.count(ql::ProblemKind::NonManifoldEdge), 0);
    EXPECT_GT(nonManifold.report.count(ql::ProblemKind::NonManifoldVertex), 0);
    EXPECT_GT(nonManifold.report.count(ql::ProblemKind::NonQuadFace), 0);
    EXPECT_GT(nonManifold.report.count(ql::ProblemKind::DegenerateFace) +
        nonManifold.report.count(ql::ProblemKind::RepeatedVertex),
      0);
    EXPECT_THROW(ql::toQuadMesh(nonManifold.polygons), ql::InvalidMeshError);
  }
  // 31 components of valid quads: accepted, each component processed on its own.
  const auto badRows = ql::test::meshTable(shared + "/data/real", "B patches", 1, "bad");
  const auto carRow = std::find_if(badRows.begin(),
    badRows.end(),
    [](const ql::test::TableRow& row) { return row.at("file") == "bad/osd_catmark_car.obj"; });
  ASSERT_NE(carRow, badRows.end());
  const Loaded car = load(bad + "osd_catmark_car.obj");
  EXPECT_TRUE(car.report.isValid()) << car.report.summary();
  EXPECT_EQ(car.report.connectedComponents, 31);
  const ql::QuadMesh mesh = ql::toQuadMesh(car.polygons);
  const ql::BaseComplex bc = ql::extractBaseComplex(mesh);
  EXPECT_EQ(mesh.eulerCharacteristic(), ql::test::leadingInteger(carRow->at("χ")));
  EXPECT_EQ(bc.numberOfSingularities, ql::test::leadingInteger(carRow->at("singular")));
  EXPECT_EQ(static_cast<int>(bc.patches.size()), ql::test::leadingInteger(carRow->at("B patches")));
}
