#include "Layout/OptimalLayout.h"
#include "Matching/MatchingCheck.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "Pairs/PairRemovalLayout.h"
#include "Pairs/SingularityPairs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace
{
// The 12×12 grid with the edge between cells (5, 5) and (6, 5) rotated: vertex ids y·13 + x.
constexpr int n = 12, ci = 5, cj = 5;
constexpr int A = cj * (n + 1) + ci, B = A + 1, D = (cj + 1) * (n + 1) + ci + 2, E = D - 1;

ql::OptimalLayoutOptions budgeted()
{
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 1e9;
  options.matching.maxNodes = 100000;
  return options;
}

bool hasPair(const std::vector<ql::SingularityPair>& pairs, ql::Vertex v3, ql::Vertex v5)
{
  return std::any_of(pairs.begin(),
    pairs.end(),
    [&](const ql::SingularityPair& p) { return p.valence3 == v3 && p.valence5 == v5; });
}

/// Invariants of every candidate pair (SingularityPairs.h).
void expectCandidateInvariants(const ql::QuadMesh& mesh,
  const ql::PortGraph& graph,
  const std::vector<ql::SingularityPair>& pairs,
  int maximumSize)
{
  std::set<std::pair<int, int>> seen;
  for (size_t k = 0; k < pairs.size(); ++k)
  {
    const ql::SingularityPair& p = pairs[k];
    EXPECT_FALSE(mesh.isBoundaryVertex(p.valence3));
    EXPECT_FALSE(mesh.isBoundaryVertex(p.valence5));
    EXPECT_EQ(mesh.valence(p.valence3), 3);
    EXPECT_EQ(mesh.valence(p.valence5), 5);
    EXPECT_LE(p.size(), maximumSize);
    EXPECT_TRUE(seen.insert({ p.valence3, p.valence5 }).second) << "pair listed twice";
    const ql::PortGraphEdge& e = graph.edges[p.edge];
    EXPECT_EQ(std::min(e.vertexA, e.vertexB), std::min(p.valence3, p.valence5));
    EXPECT_EQ(std::max(e.vertexA, e.vertexB), std::max(p.valence3, p.valence5));
    ASSERT_EQ(p.portNodes.size(), 8u);
    for (const int node : p.portNodes)
    {
      const ql::Vertex v = mesh.tail(graph.portOfNode[node]);
      EXPECT_TRUE(v == p.valence3 || v == p.valence5);
    }
    for (const int s : p.separatingEdges)
    {
      const ql::PortGraphEdge& other = graph.edges[s];
      EXPECT_FALSE(std::binary_search(p.portNodes.begin(), p.portNodes.end(), other.nodeA));
      EXPECT_FALSE(std::binary_search(p.portNodes.begin(), p.portNodes.end(), other.nodeB));
      // It shares a face with the joining edge.
      bool sharesFace = false;
      for (const auto& a : e.pieces)
        for (const auto& b : other.pieces)
          sharesFace = sharesFace || a.face == b.face;
      EXPECT_TRUE(sharesFace);
    }
    if (k > 0)
      EXPECT_LE(pairs[k - 1].size(), p.size()) << "not closest first";
  }
}
} // namespace

TEST(SingularityPairs, RotatedEdgeGivesTwoAdjacentPairs)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeGridWithRotatedEdge(n, n, ci, cj));
  ASSERT_EQ(mesh.valence(A), 5);
  ASSERT_EQ(mesh.valence(B), 3);
  ASSERT_EQ(mesh.valence(D), 5);
  ASSERT_EQ(mesh.valence(E), 3);
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::SingularityPairOptions options;
  options.maximumSize = 4;
  const auto pairs = ql::findSingularityPairs(mesh, graph, options);
  expectCandidateInvariants(mesh, graph, pairs, options.maximumSize);
  EXPECT_TRUE(hasPair(pairs, B, A));
  EXPECT_TRUE(hasPair(pairs, E, D));
  ASSERT_GE(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].size(), 1); // the two on one grid edge come first
  EXPECT_EQ(pairs[1].size(), 1);
  // A size limit of 0 admits nothing.
  options.maximumSize = 0;
  EXPECT_TRUE(ql::findSingularityPairs(mesh, graph, options).empty());
}

TEST(SingularityPairs, RemovingBothPairsLeavesOnePatch)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeGridWithRotatedEdge(n, n, ci, cj));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  for (const auto choice : { ql::PairChoice::Greedy, ql::PairChoice::Joint })
  {
    SCOPED_TRACE(choice == ql::PairChoice::Greedy ? "greedy" : "joint");
    ql::PairRemovalOptions removal;
    removal.pairWeight = 10;
    removal.choice = choice;
    const ql::PairRemovalLayoutResult result =
      ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), removal);
    const ql::OptimalLayoutResult& optimal = result.optimal;
    EXPECT_EQ(optimal.matching.status, ql::SolveStatus::Optimal) << optimal.matching.message;
    EXPECT_FALSE(optimal.fellBackToBaseComplex) << optimal.message;
    EXPECT_EQ(ql::checkMatchingResult(result.program, result.programMatching), "");
    EXPECT_TRUE(optimal.check.isValid())
      << (optimal.check.problems.empty() ? "" : optimal.check.problems[0].message);
    ASSERT_EQ(result.removed.size(), 2u);
    // Without singularities inside the grid, the layout is the square itself.
    EXPECT_EQ(optimal.layout.patches.size(), 1u);
    EXPECT_EQ(optimal.check.eulerCharacteristic, mesh.eulerCharacteristic());
    EXPECT_DOUBLE_EQ(optimal.matching.objective, 0.0);
    EXPECT_LT(optimal.layout.patches.size(), static_cast<size_t>(optimal.baseComplexPatches));

    // The check accepts exactly the removed pairs inside: not without them, not with one only.
    const auto pairs = result.removedPairs();
    EXPECT_FALSE(ql::checkLayout(mesh, optimal.layout).isValid());
    EXPECT_FALSE(ql::checkLayout(mesh, optimal.layout, { pairs[0] }).isValid());
    EXPECT_TRUE(ql::checkLayout(mesh, optimal.layout, pairs).isValid());
    // B's layout ends separatrices at the pairs: declaring them removed does not make it valid.
    std::vector<int> base(graph.numberOfBaseEdges);
    for (int e = 0; e < graph.numberOfBaseEdges; ++e)
      base[e] = e;
    const ql::Layout baseLayout = ql::buildLayout(mesh, ql::linesOfEdges(graph, base));
    EXPECT_FALSE(ql::checkLayout(mesh, baseLayout, pairs).isValid());
  }
}

TEST(SingularityPairs, NoCandidateIsTheOrdinaryOptimum)
{
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeGridWithRotatedEdge(n, n, ci, cj));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::PairRemovalOptions removal;
  removal.pairs.maximumSize = 0;
  const auto withRemoval = ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), removal);
  const auto without = ql::optimiseLayout(mesh, graph, budgeted());
  EXPECT_TRUE(withRemoval.removed.empty());
  EXPECT_EQ(withRemoval.optimal.matching.selectedEdges, without.matching.selectedEdges);
  EXPECT_DOUBLE_EQ(withRemoval.optimal.matching.objective, without.matching.objective);
  EXPECT_EQ(withRemoval.optimal.layout.patches.size(), without.layout.patches.size());
}

TEST(SingularityPairs, PairWeightTradesObjective)
{
  // A larger reward never removes fewer pairs, and the layout objective it pays is never lower.
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeGridWithRotatedEdge(n, n, ci, cj));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  const auto without = ql::optimiseLayout(mesh, graph, budgeted());
  size_t lastRemoved = 0;
  for (double weight : { 0.0, 5.0, 50.0 })
  {
    ql::PairRemovalOptions removal;
    removal.pairWeight = weight;
    const auto result = ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), removal);
    SCOPED_TRACE(weight);
    EXPECT_TRUE(result.optimal.check.isValid());
    EXPECT_GE(result.removed.size(), lastRemoved);
    EXPECT_LE(result.optimal.matching.objective - weight * result.removed.size(),
      without.matching.objective + 1e-9);
    EXPECT_EQ(ql::checkMatchingResult(result.program, result.programMatching), "");
    lastRemoved = result.removed.size();
  }
}

TEST(SingularityPairs, RefusedPairsAreNeitherCandidatesNorRemoved)
{
  // The remesh's feedback (quadlayout run) refuses pairs whose region folded: a refused pair is
  // dropped from the candidates, the others are still tried.
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::makeGridWithRotatedEdge(n, n, ci, cj));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  const auto first =
    ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), ql::PairRemovalOptions{});
  ASSERT_FALSE(first.removed.empty());
  const auto refused = first.removedPairs().front();
  ql::PairRemovalOptions removal;
  removal.refused = { refused };
  const auto second = ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), removal);
  EXPECT_EQ(second.candidates.size(), first.candidates.size() - 1);
  EXPECT_FALSE(hasPair(second.candidates, refused.first, refused.second));
  for (const auto& pair : second.removedPairs())
    EXPECT_NE(pair, refused);
  EXPECT_TRUE(second.optimal.check.isValid());
  EXPECT_EQ(ql::checkMatchingResult(second.program, second.programMatching), "");
}
