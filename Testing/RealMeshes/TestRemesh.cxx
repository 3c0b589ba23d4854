// The whole chain on every shared mesh (real and QuadriFlow): the optimised layout remeshed,
// checked against the invariants of DESIGN §6 — pure quads, manifold, oriented, the input's χ,
// boundary loops and singular valences, patches × K² faces, on the input surface — with the
// K×K grid and with the default chord sizing and smoothing (DESIGN §7), whose element quality
// (Verdict, through vtkMeshQuality) must meet issue 10's bounds against the input's.
#include "BaseComplexChecks.h"
#include "ElementQuality.h"
#include "FilterTestUtilities.h"
#include "SurfaceDistance.h"

#include "BaseComplex/BaseComplex.h"
#include "Layout/OptimalLayout.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "Remesh/PatchRemesher.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>

namespace
{
/// Bounds a mesh cannot meet because of its layout, each with the reason (issue 10 asks for an
/// explicit, explained list rather than weaker bounds). Keys: file name; values: bound names
/// as used in checkSizedRemesh.
const std::map<std::string, std::set<std::string>>& knownLayoutLimits()
{
  static const std::map<std::string, std::set<std::string>> limits = {};
  return limits;
}

double bboxDiagonal(const ql::PolygonMesh& input)
{
  Eigen::Vector3d lo = input.points[0], hi = input.points[0];
  for (const auto& p : input.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

/// The default sizing (chords, h = the input's mean edge length, smoothing): the invariants of
/// the K×K case but the face count, and issue 10's quality bounds against the input.
void checkSizedRemesh(const std::string& path,
  const ql::PolygonMesh& input,
  const ql::QuadMesh& mesh,
  const ql::Layout& layout)
{
  const ql::RemeshResult remeshed = ql::remeshLayout(mesh, input.points, layout);
  ASSERT_EQ(remeshed.status, ql::RemeshStatus::Remeshed) << remeshed.message;
  const ql::ValidationReport report = ql::validateQuadMesh(remeshed.mesh);
  ASSERT_TRUE(report.isValid()) << report.summary();
  const ql::QuadMesh out = ql::toQuadMesh(remeshed.mesh);
  EXPECT_EQ(out.eulerCharacteristic(), mesh.eulerCharacteristic());
  EXPECT_EQ(out.boundaryLoops().size(), mesh.boundaryLoops().size());
  EXPECT_EQ(ql::test::singularValenceHistogram(out), ql::test::singularValenceHistogram(mesh));
  EXPECT_EQ(ql::extractBaseComplex(out).patches.size(), layout.patches.size())
    << "smoothing keeps the patch structure";
  long long gridFaces = 0;
  for (const auto& [n1, n2] : remeshed.patchGrid)
    gridFaces += static_cast<long long>(n1) * n2;
  EXPECT_EQ(static_cast<long long>(remeshed.mesh.polygons.size()), gridFaces);
  EXPECT_LE(ql::test::maximumDistanceToBilinearSurface(input, remeshed.mesh.points),
    1e-9 * bboxDiagonal(input));

  const ql::test::QualityFigures in = ql::test::measureQuality(input);
  const ql::test::QualityFigures q = ql::test::measureQuality(remeshed.mesh);
  const std::string file = path.substr(path.find_last_of('/') + 1);
  std::printf("[quality] %s | target %.0f | in: %s | out: %s\n",
    file.c_str(),
    remeshed.targetFaces,
    ql::test::describe(in).c_str(),
    ql::test::describe(q).c_str());
  const auto limits = knownLayoutLimits().find(file);
  const auto bound = [&](const char* name)
  { return limits == knownLayoutLimits().end() || !limits->second.count(name); };
  if (bound("poor"))
    EXPECT_LE(q.poorFraction, in.poorFraction + 0.002) << "scaled Jacobian < 0.2";
  if (bound("inverted") && q.inverted > 0)
    EXPECT_LE(q.inverted, in.inverted) << "inverted elements";
  if (bound("area"))
    EXPECT_LE(q.areaSpread, std::max(1.5 * in.areaSpread, 6.0)) << "area p99/p1";
  if (bound("aspect"))
    EXPECT_LE(q.aspectRatioP99, std::max(1.25 * in.aspectRatioP99, 2.5)) << "aspect ratio p99";
  if (bound("faces"))
    EXPECT_NEAR(double(q.quads), remeshed.targetFaces, 0.25 * remeshed.targetFaces)
      << "face count against the target";
  EXPECT_GE(remeshed.smoothing.worstQualityAfter, remeshed.smoothing.worstQualityBefore)
    << "smoothing never lowers the worst element";
}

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
  if (result.nothingToOptimise)
    return;
  EXPECT_TRUE(result.check.isValid());
  for (const ql::LayoutPatch& patch : result.layout.patches)
    ASSERT_TRUE(patch.isValid());
  const int patches = static_cast<int>(result.layout.patches.size());
  EXPECT_LE(patches, static_cast<int>(ql::extractBaseComplex(mesh).patches.size()));

  const int k = 3;
  ql::RemeshOptions remeshOptions;
  remeshOptions.sizing = ql::RemeshSizing::UniformGrid;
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

  EXPECT_LE(ql::test::maximumDistanceToBilinearSurface(input, remeshed.mesh.points),
    1e-9 * bboxDiagonal(input));

  checkSizedRemesh(path, input, mesh, result.layout);
}
} // namespace

TEST(RemeshSharedMeshes, RealMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    GTEST_SKIP() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const auto& row : ql::test::readMarkdownTable(shared + "/data/real/README.md", "B patches"))
    checkWholeChain(shared + "/data/real/" + row.at("file"));
}

TEST(RemeshSharedMeshes, QuadriflowMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    GTEST_SKIP() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const auto& row :
    ql::test::readMarkdownTable(shared + "/data/quadriflow/README.md", "patches"))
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
