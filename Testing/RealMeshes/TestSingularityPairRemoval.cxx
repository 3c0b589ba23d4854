// Singularity-pair removal (DESIGN §9) on shared meshes with many close 3–5 pairs: the result
// is certified, its layout valid with the removed pairs inside, and its remesh a valid quad mesh
// with the input's χ and boundary loops and exactly 2 × removed fewer singular vertices, with no
// more inverted elements than the remesh without removal, and crossing edges only of removed pairs.
// A representative subset (the run is a P1 solve per tried pair); the closing note of issue 16 has
// every mesh.
#include "FilterTestUtilities.h"
#include "vtkQuadElementQuality.h"

#include "Layout/OptimalLayout.h"
#include "Matching/MatchingCheck.h"
#include "Mesh/ValidateQuadMesh.h"
#include "Pairs/PairRemovalLayout.h"
#include "Remesh/PatchRemesher.h"
#include "Remesh/SurfaceSmoothing.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace
{
int singularVertices(const ql::QuadMesh& mesh)
{
  int count = 0;
  for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    count += mesh.isSingular(v) ? 1 : 0;
  return count;
}

long long invertedElements(const ql::PolygonMesh& mesh)
{
  return vtkQuadElementQuality::Measure(ql::test::toPolyData(mesh)).inverted;
}

void checkRemoval(const std::string& path)
{
  SCOPED_TRACE(path);
  const ql::PolygonMesh input = ql::test::readMesh(path);
  const ql::QuadMesh mesh = ql::toQuadMesh(input);
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 1e9;
  options.matching.maxNodes = 20000; // a work budget: the same result on every machine
  const ql::OptimalLayoutResult plain = ql::optimiseLayout(mesh, graph, options);
  const ql::PairRemovalOptions removalOptions;
  const ql::PairRemovalLayoutResult removal =
    ql::optimiseLayoutRemovingPairs(mesh, graph, options, removalOptions);
  const ql::OptimalLayoutResult& optimal = removal.optimal;

  // The pairs: candidates of the right valences, removed ones disjoint.
  std::vector<ql::Vertex> removed;
  for (const auto& [v3, v5] : removal.removedPairs())
  {
    EXPECT_EQ(mesh.valence(v3), 3);
    EXPECT_EQ(mesh.valence(v5), 5);
    removed.insert(removed.end(), { v3, v5 });
  }
  std::sort(removed.begin(), removed.end());
  EXPECT_TRUE(std::adjacent_find(removed.begin(), removed.end()) == removed.end());
  EXPECT_GE(removal.removed.size(), 1u) << "no pair removed among " << removal.candidates.size();

  // The solve and its layout.
  EXPECT_EQ(ql::checkMatchingResult(removal.program, removal.programMatching), "");
  EXPECT_FALSE(optimal.fellBackToBaseComplex) << optimal.message;
  EXPECT_TRUE(optimal.check.isValid())
    << (optimal.check.problems.empty() ? "" : optimal.check.problems[0].message);
  EXPECT_TRUE(ql::checkLayout(mesh, optimal.layout, removal.removedPairs()).isValid());
  EXPECT_LE(optimal.matching.objective,
    plain.matching.objective + removalOptions.pairWeight * removal.removed.size() + 1e-9);
  // Crossing edges (ids past G's) are selected only where their pair is removed.
  int crossing = 0;
  for (const int e : optimal.matching.selectedEdges)
  {
    ASSERT_LT(e, static_cast<int>(removal.graph.edges.size()));
    if (e < static_cast<int>(graph.edges.size()))
      continue;
    ++crossing;
    const auto owner = std::find_if(removal.candidates.begin(),
      removal.candidates.end(),
      [&](const ql::SingularityPair& p)
      { return std::binary_search(p.crossingEdges.begin(), p.crossingEdges.end(), e); });
    ASSERT_NE(owner, removal.candidates.end());
    EXPECT_TRUE(std::binary_search(removal.removed.begin(),
      removal.removed.end(),
      static_cast<int>(owner - removal.candidates.begin())));
  }
  EXPECT_EQ(crossing, removal.crossingEdgesSelected);

  // The remesh.
  ql::RemeshOptions remeshOptions;
  const ql::RemeshResult without =
    ql::remeshLayout(mesh, input.points, plain.layout, remeshOptions);
  remeshOptions.removedSingularities = removed;
  const ql::RemeshResult with = ql::remeshLayout(mesh, input.points, optimal.layout, remeshOptions);
  ASSERT_EQ(with.status, ql::RemeshStatus::Remeshed) << with.message;
  ASSERT_EQ(without.status, ql::RemeshStatus::Remeshed) << without.message;
  const ql::QuadMesh output = ql::toQuadMesh(with.mesh);
  EXPECT_EQ(singularVertices(output), singularVertices(mesh) - static_cast<int>(removed.size()));
  EXPECT_EQ(output.eulerCharacteristic(), mesh.eulerCharacteristic());
  EXPECT_EQ(output.boundaryLoops().size(), mesh.boundaryLoops().size());
  EXPECT_LE(invertedElements(with.mesh), invertedElements(without.mesh));
}
} // namespace

TEST(SingularityPairRemoval, QuadriflowAndRealMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const char* file :
    { "quadriflow/torus_f2000_s0.obj", "quadriflow/torus_f2000_s3.obj", "real/qex_duck_miq8.obj" })
    checkRemoval(shared + "/data/" + file);
}

TEST(SingularityPairRemoval, ThePairsDoNotDependOnTheClock)
{
  // The greedy's budget is counted work (attempts × nodes), not a wall-clock limit: with a time
  // limit far below the greedy's own time (suzanne_subdiv_f500: ~3.5 CPU s of attempts) the
  // same pairs are removed as without any limit. (With the greedy stopped at the time limit,
  // as before, the short limit removed fewer, and which ones depended on the machine's load.)
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const ql::QuadMesh mesh =
    ql::toQuadMesh(ql::test::readMesh(shared + "/data/quadriflow/suzanne_subdiv_f500_s0.obj"));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::OptimalLayoutOptions unlimited;
  unlimited.matching.timeLimitSeconds = 1e9;
  unlimited.matching.maxNodes = 20000;
  ql::OptimalLayoutOptions limited = unlimited;
  limited.matching.timeLimitSeconds = 1.0; // the plain solve takes ~0.05 s
  const ql::PairRemovalOptions removal;
  const ql::PairRemovalLayoutResult a =
    ql::optimiseLayoutRemovingPairs(mesh, graph, unlimited, removal);
  const ql::PairRemovalLayoutResult b =
    ql::optimiseLayoutRemovingPairs(mesh, graph, limited, removal);
  ASSERT_GE(a.removed.size(), 2u);
  EXPECT_FALSE(a.safetyCapStruck);
  if (b.safetyCapStruck ||
    ql::optimiseLayout(mesh, graph, limited).matching.status != ql::SolveStatus::Optimal)
    GTEST_SKIP() << "the machine is too loaded for even the plain solve within 1 s";
  EXPECT_EQ(a.removed, b.removed);
  EXPECT_EQ(a.attempts, b.attempts);
  EXPECT_EQ(a.optimal.matching.selectedEdges, b.optimal.matching.selectedEdges);
  EXPECT_EQ(a.crossingEdges, b.crossingEdges);
  EXPECT_EQ(a.nodeBudget, b.nodeBudget);
}

TEST(SingularityPairRemoval, UntanglingRepairsTheMappedPatches)
{
  // cylinder_f1500: with its pairs removed, the grids of the patches mapped across them are
  // sheared into folds that the smoothing's own goal does not undo; the untangling moves
  // (SmoothingOptions::untangle, on in the remesh of a layout with removed pairs) do.
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const ql::PolygonMesh input =
    ql::test::readMesh(shared + "/data/quadriflow/cylinder_f1500_s0.obj");
  const ql::QuadMesh mesh = ql::toQuadMesh(input);
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 1e9;
  options.matching.maxNodes = 20000;
  const ql::PairRemovalLayoutResult removal =
    ql::optimiseLayoutRemovingPairs(mesh, graph, options, ql::PairRemovalOptions{});
  ASSERT_GE(removal.removed.size(), 1u);
  ql::RemeshOptions remeshOptions;
  for (const auto& [v3, v5] : removal.removedPairs())
    remeshOptions.removedSingularities.insert(remeshOptions.removedSingularities.end(), { v3, v5 });
  std::sort(remeshOptions.removedSingularities.begin(), remeshOptions.removedSingularities.end());
  remeshOptions.smoothing.sweeps = 0; // the grids as sampled
  const ql::RemeshResult sampled =
    ql::remeshLayout(mesh, input.points, removal.optimal.layout, remeshOptions);
  ASSERT_EQ(sampled.status, ql::RemeshStatus::Remeshed) << sampled.message;
  const long long folded = invertedElements(sampled.mesh);
  ASSERT_GT(folded, 0) << "the sampled grids are not folded: the test no longer tests";
  std::vector<char> movable(sampled.mesh.points.size(), 1);
  const auto smoothed = [&](bool untangle)
  {
    ql::PolygonMesh output = sampled.mesh;
    std::vector<ql::SurfacePoint> where = sampled.surfacePoints;
    ql::SmoothingOptions smoothing;
    smoothing.untangle = untangle;
    const ql::SmoothingResult result =
      ql::smoothOnSurface(mesh, input.points, output, where, movable, smoothing);
    EXPECT_GE(result.worstQualityAfter, result.worstQualityBefore);
    return invertedElements(output);
  };
  const long long plain = smoothed(false), untangled = smoothed(true);
  EXPECT_LT(untangled, plain) << folded << " folded as sampled";
}
