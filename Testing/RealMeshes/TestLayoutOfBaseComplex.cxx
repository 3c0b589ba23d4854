// The layout of B and its remesh on the shared meshes (../shared/data/real and quadriflow):
// the layout's patches are B's patches (same face partition), the layout is valid, and the
// K = 3 remesh keeps χ, the boundary loops and the singular valences. Skips when the shared
// folder is absent (fails when QUADLAYOUT_REQUIRE_SHARED_DATA is on).
#include "BaseComplexChecks.h"
#include "FilterTestUtilities.h"

#include "BaseComplex/BaseComplex.h"
#include "Layout/LayoutCheck.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraph.h"
#include "Remesh/PatchRemesher.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <map>

namespace
{
/// Every candidate of G swapped into B (replacing the B edges at its ports): the arrangement
/// builds without a broken invariant, and every valid result remeshes with the invariants.
void checkCandidateSwaps(const ql::QuadMesh& mesh,
  const ql::PolygonMesh& polygons,
  const ql::BaseComplex& bc)
{
  const ql::PortGraph graph = ql::buildPortGraph(mesh, bc.traces);
  int valid = 0;
  for (int e = graph.numberOfBaseEdges; e < static_cast<int>(graph.edges.size()); ++e)
  {
    const ql::PortGraphEdge& c = graph.edges[e];
    std::vector<ql::SelectedLine> lines{ ql::selectedLineOfPieces(c.pieces) };
    for (int b = 0; b < graph.numberOfBaseEdges; ++b)
    {
      const ql::PortGraphEdge& edge = graph.edges[b];
      if (edge.nodeA != c.nodeA && edge.nodeA != c.nodeB && edge.nodeB != c.nodeA &&
        edge.nodeB != c.nodeB)
        lines.push_back(ql::selectedLineOfPieces(edge.pieces));
    }
    const ql::Layout layout = ql::buildLayout(mesh, lines);
    const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
    bool allDisks = true;
    for (const ql::LayoutProblem& problem : check.problems)
      allDisks = allDisks && problem.kind != ql::LayoutProblemKind::NotADisk &&
        problem.kind != ql::LayoutProblemKind::SingularVertexInside;
    if (allDisks) // the Euler formula holds for every decomposition into disks
      EXPECT_EQ(check.eulerCharacteristic, mesh.eulerCharacteristic()) << "candidate " << e;
    if (!check.isValid())
      continue;
    ++valid;
    ql::RemeshOptions options;
    options.sizing = ql::RemeshSizing::UniformGrid;
    options.resolution = 2;
    const ql::RemeshResult result = ql::remeshLayout(mesh, polygons.points, layout, options);
    ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed) << "candidate " << e;
    const ql::QuadMesh remeshed = ql::toQuadMesh(result.mesh);
    EXPECT_EQ(remeshed.eulerCharacteristic(), mesh.eulerCharacteristic()) << "candidate " << e;
    EXPECT_EQ(
      static_cast<int>(result.mesh.polygons.size()), 4 * static_cast<int>(layout.patches.size()));
    EXPECT_EQ(
      ql::test::singularValenceHistogram(remeshed), ql::test::singularValenceHistogram(mesh))
      << "candidate " << e;
  }
  std::cout << "[ layout ]   " << graph.edges.size() - graph.numberOfBaseEdges
            << " candidates swapped into B, " << valid << " valid layouts remeshed\n";
}

void checkLayoutAndRemesh(const std::string& path)
{
  SCOPED_TRACE(path);
  const ql::PolygonMesh polygons = ql::test::readMesh(path);
  const ql::ValidationReport report = ql::validateQuadMesh(polygons);
  ASSERT_TRUE(report.isValid()) << report.summary();
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const ql::BaseComplex bc = ql::extractBaseComplex(mesh);

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ql::Layout layout = ql::buildLayout(mesh, ql::layoutLinesOfBaseComplex(mesh, bc.traces));
  const auto t1 = Clock::now();
  ASSERT_EQ(layout.patches.size(), bc.patches.size());
  std::map<int, int> layoutOfB, bOfLayout;
  for (ql::Face f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const int b = bc.patchOfFace[f], l = layout.patchOfFace[f];
    ASSERT_EQ(layoutOfB.emplace(b, l).first->second, l) << "face " << f;
    ASSERT_EQ(bOfLayout.emplace(l, b).first->second, b) << "face " << f;
  }
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
  const bool allGrids = bc.gridPatches == static_cast<int>(bc.patches.size());
  if (bc.numberOfSingularities > 0 && allGrids)
  {
    for (const ql::LayoutProblem& problem : check.problems)
      ADD_FAILURE() << problem.message;
  }
  ql::RemeshOptions options;
  options.sizing = ql::RemeshSizing::UniformGrid;
  options.resolution = 3;
  const auto t2 = Clock::now();
  const ql::RemeshResult result = ql::remeshLayout(mesh, polygons.points, layout, options);
  const auto t3 = Clock::now();
  if (bc.numberOfSingularities == 0)
    EXPECT_EQ(result.status, ql::RemeshStatus::PassedThrough);
  else if (allGrids)
  {
    ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed) << result.message;
    const ql::ValidationReport out = ql::validateQuadMesh(result.mesh);
    ASSERT_TRUE(out.isValid()) << out.summary();
    const ql::QuadMesh remeshed = ql::toQuadMesh(result.mesh);
    EXPECT_EQ(static_cast<int>(result.mesh.polygons.size()),
      result.remeshedPatches * 9 + result.passedThroughFaces);
    EXPECT_EQ(remeshed.eulerCharacteristic(), mesh.eulerCharacteristic());
    EXPECT_EQ(remeshed.boundaryLoops().size(), mesh.boundaryLoops().size());
    EXPECT_EQ(
      ql::test::singularValenceHistogram(remeshed), ql::test::singularValenceHistogram(mesh));
  }
  if (mesh.numberOfFaces() <= 1100 && bc.numberOfSingularities > 0 && allGrids)
    checkCandidateSwaps(mesh, polygons, bc);
  const auto ms = [](Clock::duration d)
  { return std::chrono::duration<double, std::milli>(d).count(); };
  std::cout << "[ layout ] " << path.substr(path.find_last_of('/') + 1) << ": F "
            << mesh.numberOfFaces() << ", B patches " << bc.patches.size() << ", layout patches "
            << layout.patches.size() << ", nodes " << layout.nodes.size() << ", arcs "
            << layout.arcs.size() << ", problems " << check.problems.size() << ", remesh faces "
            << result.mesh.polygons.size() << " (" << result.passedThroughFaces
            << " passed through), layout " << ms(t1 - t0) << " ms, remesh " << ms(t3 - t2)
            << " ms\n";
}
} // namespace

TEST(LayoutSharedMeshes, RealMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const auto rows = ql::test::meshTable(shared + "/data/real", "B patches");
  ASSERT_GE(rows.size(), 10u);
  for (const auto& row : rows)
    checkLayoutAndRemesh(shared + "/data/real/" + row.at("file"));
}

TEST(LayoutSharedMeshes, QuadriflowMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const auto rows = ql::test::meshTable(shared + "/data/quadriflow", "patches");
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows)
    checkLayoutAndRemesh(shared + "/data/quadriflow/" + row.at("file"));
}
