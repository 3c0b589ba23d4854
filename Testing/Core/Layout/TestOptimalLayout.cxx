#include "Layout/OptimalLayout.h"
#include "Matching/MatchingCheck.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraphProblem.h"

#include <gtest/gtest.h>

namespace
{
/// Stops on work, not on the clock (no wall-clock assumption behind "Optimal").
ql::OptimalLayoutOptions budgeted()
{
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 1e9;
  options.matching.maxNodes = 100000;
  return options;
}

/// The certificates of an optimised layout (DESIGN §5–6).
void expectCertified(const ql::QuadMesh& mesh,
  const ql::PortGraph& graph,
  const ql::OptimalLayoutResult& result,
  double alpha)
{
  EXPECT_EQ(result.matching.status, ql::SolveStatus::Optimal) << result.matching.message;
  const ql::MatchingProblem problem = ql::makeMatchingProblem(mesh, graph, alpha);
  EXPECT_EQ(ql::checkMatchingResult(problem, result.matching), "");
  EXPECT_TRUE(result.check.isValid())
    << (result.check.problems.empty() ? "" : result.check.problems[0].message);
  EXPECT_EQ(result.check.eulerCharacteristic, mesh.eulerCharacteristic());
  EXPECT_LE(static_cast<int>(result.layout.patches.size()), result.baseComplexPatches);
  for (const auto& patch : result.layout.patches)
    EXPECT_TRUE(patch.isValid());
}
} // namespace

TEST(OptimalLayout, ShellPlateGetsCoarser)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeShellPlateWithHoles(2));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  for (double alpha : { 1.0, 10.0 })
  {
    ql::OptimalLayoutOptions options = budgeted();
    options.alpha = alpha;
    const ql::OptimalLayoutResult result = ql::optimiseLayout(mesh, graph, options);
    SCOPED_TRACE(alpha);
    expectCertified(mesh, graph, result, alpha);
    EXPECT_FALSE(result.fellBackToBaseComplex);
    // Coarser than B, not merely no finer (expectCertified's bound): the plate's holes leave B
    // patches that the optimum merges, at a lower objective than B's.
    EXPECT_LT(result.matching.objective, result.matching.baseComplexObjective);
    EXPECT_LT(static_cast<int>(result.layout.patches.size()), result.baseComplexPatches);
  }
}

TEST(OptimalLayout, CubeKeepsItsSixPatches)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeSubdividedCube(3));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  const ql::OptimalLayoutResult result = ql::optimiseLayout(mesh, graph, budgeted());
  expectCertified(mesh, graph, result, 10.0);
  EXPECT_EQ(result.layout.patches.size(), 6u);
  EXPECT_EQ(result.baseComplexPatches, 6);
}

TEST(OptimalLayout, TorusHasNothingToOptimise)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeTorusGrid(8, 4));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  const ql::OptimalLayoutResult result = ql::optimiseLayout(mesh, graph, budgeted());
  EXPECT_TRUE(result.nothingToOptimise);
  EXPECT_NE(result.message.find("no layout to optimise"), std::string::npos) << result.message;
}

TEST(OptimalLayout, SameInputSameLayout)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeShellPlateWithHoles(2));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  const auto a = ql::optimiseLayout(mesh, graph, budgeted());
  const auto b = ql::optimiseLayout(mesh, graph, budgeted());
  EXPECT_EQ(a.matching.selectedEdges, b.matching.selectedEdges);
  EXPECT_EQ(a.layout.patchOfFace, b.layout.patchOfFace);
}
