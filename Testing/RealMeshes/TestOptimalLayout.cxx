// The optimised layout on the shared real meshes: certificates everywhere, and the reference
// prototype's optimum (DESIGN "Reference results", α = 10, ε = 0) where it was computed.
#include "FilterTestUtilities.h"

#include "Layout/OptimalLayout.h"
#include "Matching/MatchingCheck.h"
#include "Matching/MinCostMatching.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraphProblem.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <map>

namespace
{
ql::QuadMesh loadMesh(const std::string& path)
{
  const ql::PolygonMesh polygons = ql::test::readMesh(path);
  return ql::toQuadMesh(polygons);
}

struct Reference
{
  double baseObjective, conflictFreeBound, optimum;
  int basePatches, patches;
};

/// Stops on work, not on the clock (no wall-clock assumption): a budget far above what any of
/// these meshes needs, so that a regression shows as a TimeLimit status, not as a hang.
ql::OptimalLayoutOptions budgeted()
{
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 1e9;
  options.matching.maxNodes = 200000;
  return options;
}

/// DESIGN.md "Reference results" (the independent Python prototype + CBC): B's objective, the
/// conflict-free bound, the optimum, B's patches, the optimum's patches.
const std::map<std::string, Reference> reference = {
  { "qex_duck_miq28.obj", { 32, 32, 32, 16, 16 } },
  { "qex_duck_miq8.obj", { 534, 479, 503, 267, 131 } },
  { "qex_fandisk.obj", { 1140, 675, 675, 330, 94 } },
  { "qm_aquadom_quad.obj", { 229, 208, 208, 23, 15 } },
  { "quadwild_pattern_patch5.obj", { 66, 66, 66, 10, 10 } },
  { "qex_botijo_quadcover.obj", { 1606, 1418, 1434, 534, 258 } },
};
} // namespace

TEST(OptimalLayoutSharedMeshes, MatchesTheReferencePrototype)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const auto& [file, expected] : reference)
  {
    SCOPED_TRACE(file);
    const ql::QuadMesh mesh = loadMesh(shared + "/data/real/" + file);
    const ql::PortGraph graph = ql::buildPortGraph(mesh);
    const ql::OptimalLayoutResult result = ql::optimiseLayout(mesh, graph, budgeted());
    ASSERT_EQ(result.matching.status, ql::SolveStatus::Optimal) << result.matching.message;
    EXPECT_EQ(result.matching.baseComplexObjective, expected.baseObjective);
    EXPECT_EQ(result.baseComplexPatches, expected.basePatches);
    EXPECT_EQ(result.matching.objective, expected.optimum);
    EXPECT_LE(result.matching.lowerBound, result.matching.objective + 1e-9);
    EXPECT_TRUE(result.check.isValid());
    EXPECT_EQ(static_cast<int>(result.layout.patches.size()), expected.patches);
    const ql::MatchingProblem problem = ql::makeMatchingProblem(mesh, graph, 10.0);
    EXPECT_EQ(ql::checkMatchingResult(problem, result.matching), "");
    // The conflict-free relaxation (LEMON's matching, no conflict row) against the prototype's
    // own: the same problem, so the same minimum, and no more than the optimum.
    std::vector<double> cost;
    for (const ql::MatchingEdge& edge : problem.edges)
      cost.push_back(edge.weight);
    std::vector<int> selected;
    double conflictFree = 0.0;
    ASSERT_TRUE(ql::MinCostMatching(problem, ql::VirtualNodeGadget::Automatic)
                  .solve(cost, std::vector<char>(problem.edges.size(), 1), selected, conflictFree));
    EXPECT_NEAR(conflictFree, expected.conflictFreeBound, 1e-6);
    EXPECT_LE(conflictFree, result.matching.objective + 1e-9);
  }
}

TEST(OptimalLayoutSharedMeshes, EveryRealMeshGivesAValidCoarserLayout)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const auto rows = ql::test::meshTable(shared + "/data/real", "B patches");
  for (const auto& row : rows)
  {
    const std::string file = row.at("file");
    SCOPED_TRACE(file);
    const ql::QuadMesh mesh = loadMesh(shared + "/data/real/" + file);
    ql::PortGraphOptions graphOptions;
    graphOptions.epsilon = 0.05;
    const ql::PortGraph graph = ql::buildPortGraph(mesh, graphOptions);
    // Proven optimal on every mesh within the work budget (no clock: a regression in the exact
    // solve shows as a TimeLimit status here; speed is the engines benchmark's business).
    const ql::OptimalLayoutResult result = ql::optimiseLayout(mesh, graph, budgeted());
    if (result.nothingToOptimise)
      continue;
    EXPECT_EQ(result.matching.status, ql::SolveStatus::Optimal) << result.matching.message;
    EXPECT_LE(result.matching.objective, result.matching.baseComplexObjective + 1e-9);
    EXPECT_LE(result.matching.lowerBound, result.matching.objective + 1e-9);
    // No finer than B, not always coarser: B is optimal on some meshes (qex_duck_miq28 and
    // quadwild_pattern_patch5 in the reference table above keep B's patches).
    EXPECT_LE(static_cast<int>(result.layout.patches.size()), result.baseComplexPatches);
    // The optimum's own layout, valid: the safety net's fallback to B is not needed on any
    // shared mesh (it used to be accepted here, which let a fallback pass unseen).
    EXPECT_TRUE(result.check.isValid()) << result.message;
    EXPECT_FALSE(result.fellBackToBaseComplex) << result.message;
    EXPECT_EQ(result.noGoodRounds, 0) << "C_flat should make no-good rounds unnecessary";
    const ql::MatchingProblem problem = ql::makeMatchingProblem(mesh, graph, 10.0);
    EXPECT_EQ(ql::checkMatchingResult(problem, result.matching), "");
  }
}
