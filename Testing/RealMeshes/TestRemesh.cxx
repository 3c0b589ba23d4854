// The whole chain on every shared mesh (real and QuadriFlow): the optimised layout remeshed,
// checked against the invariants of DESIGN §6 — pure quads, manifold, oriented, the input's χ,
// boundary loops and singular valences, patches × K² faces, on the input surface.
#include "BaseComplexChecks.h"
#include "FilterTestUtilities.h"
#include "SurfaceDistance.h"

#include "BaseComplex/BaseComplex.h"
#include "Layout/OptimalLayout.h"
#include "Matching/MatchingCheck.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraphProblem.h"
#include "Remesh/PatchRemesher.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <map>

namespace
{
void checkWholeChain(const std::string& path)
{
  SCOPED_TRACE(path);
  const ql::PolygonMesh input = ql::test::readMesh(path);
  const ql::QuadMesh mesh = ql::toQuadMesh(input);

  ql::PortGraphOptions graphOptions;
  graphOptions.epsilon = 0.05;
  const ql::PortGraph graph = ql::buildPortGraph(mesh, graphOptions);
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 3; // a TimeLimit layout must be just as valid
  const ql::OptimalLayoutResult result = ql::optimiseLayout(mesh, graph, options);
  ASSERT_NE(result.matching.status, ql::SolveStatus::Failed) << result.matching.message;
  // A TimeLimit result too: never worse than B, its bound and gap consistent.
  EXPECT_EQ(
    ql::checkMatchingResult(ql::makeMatchingProblem(mesh, graph, 10.0), result.matching), "");
  if (result.nothingToOptimise)
    return;
  EXPECT_TRUE(result.check.isValid());
  for (const ql::LayoutPatch& patch : result.layout.patches)
    ASSERT_TRUE(patch.isValid());
  const int patches = static_cast<int>(result.layout.patches.size());
  EXPECT_LE(patches, static_cast<int>(ql::extractBaseComplex(mesh).patches.size()));

  const int k = 3;
  ql::RemeshOptions remeshOptions;
  remeshOptions.resolution = k;
  const ql::RemeshResult remeshed =
    ql::remeshLayout(mesh, input.points, result.layout, remeshOptions);
  ASSERT_EQ(remeshed.status, ql::RemeshStatus::Remeshed) << remeshed.message;
  EXPECT_EQ(static_cast<int>(remeshed.mesh.polygons.size()), patches * k * k);
  const ql::ValidationReport report = ql::validateQuadMesh(remeshed.mesh);
  ASSERT_TRUE(report.isValid()) << report.summary();
  const ql::QuadMesh out = ql::toQuadMesh(remeshed.mesh);
  EXPECT_EQ(out.eulerCharacteristic(), mesh.eulerCharacteristic());
  EXPECT_EQ(out.boundaryLoops().size(), mesh.boundaryLoops().size());
  EXPECT_EQ(ql::test::singularValenceHistogram(out), ql::test::singularValenceHistogram(mesh));
  EXPECT_EQ(static_cast<int>(ql::extractBaseComplex(out).patches.size()), patches)
    << "the remeshed mesh's own base complex is the layout";

  Eigen::Vector3d lo = input.points[0], hi = input.points[0];
  for (const auto& p : input.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  EXPECT_LE(
    ql::test::maximumDistanceToBilinearSurface(input, remeshed.mesh.points), 1e-9 * diagonal);
}
} // namespace

TEST(RemeshSharedMeshes, RealMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const auto& row : ql::test::meshTable(shared + "/data/real", "B patches"))
    checkWholeChain(shared + "/data/real/" + row.at("file"));
}

TEST(RemeshSharedMeshes, QuadriflowMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const auto& row : ql::test::meshTable(shared + "/data/quadriflow", "patches"))
    checkWholeChain(shared + "/data/quadriflow/" + row.at("file"));
}

TEST(RemeshSharedMeshes, SurfaceDistanceCheckerSeesOffSurfacePoints)
{
  const ql::PolygonMesh grid = ql::makeSubdividedCube(2);
  const std::vector<ql::Vec3> onSurface = { { 0.5, 1.25, 0 }, { 2, 0.3, 1.7 }, { 1, 1, 2 } };
  EXPECT_LT(ql::test::maximumDistanceToBilinearSurface(grid, onSurface), 1e-12);
  const std::vector<ql::Vec3> off = { { 0.5, 1.25, -0.01 } };
  EXPECT_NEAR(ql::test::maximumDistanceToBilinearSurface(grid, off), 0.01, 1e-9);
}
