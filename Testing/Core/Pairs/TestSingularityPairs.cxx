#include "Layout/OptimalLayout.h"
#include "Matching/ConstrainedMatching.h"
#include "Matching/MatchingCheck.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "Pairs/PairCrossings.h"
#include "Pairs/PairGroups.h"
#include "Pairs/PairRemovalLayout.h"
#include "Pairs/SingularityPairs.h"
#include "PortGraph/PortGraphProblem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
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

namespace
{
/// The n×n grid with the edge between cells (x, j) and (x + 1, j) rotated for every x of
/// `columns` (makeGridWithRotatedEdge's construction, hexagons apart): 3–5 pairs along row j.
ql::PolygonMesh gridWithRotatedEdges(int size, int j, const std::vector<int>& columns)
{
  ql::PolygonMesh mesh;
  const auto id = [&](int x, int y) { return y * (size + 1) + x; };
  for (int y = 0; y <= size; ++y)
    for (int x = 0; x <= size; ++x)
      mesh.points.emplace_back(double(x), double(y), 0.0);
  const auto rotated = [&](int x)
  {
    return std::any_of(columns.begin(), columns.end(), [&](int i) { return x == i || x == i + 1; });
  };
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      if (y != j || !rotated(x))
        mesh.polygons.push_back({ id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1) });
  for (const int i : columns)
  {
    mesh.points[id(i + 1, j)].y() -= 0.25;
    mesh.points[id(i + 1, j + 1)].y() += 0.25;
    const int a = id(i, j), b = id(i + 1, j), c = id(i + 2, j), d = id(i + 2, j + 1),
              e = id(i + 1, j + 1), f = id(i, j + 1);
    mesh.polygons.push_back({ a, b, c, d });
    mesh.polygons.push_back({ a, d, e, f });
  }
  return mesh;
}
} // namespace

TEST(SingularityPairs, CrossingEdgesGiveOrphanedPortsAPartner)
{
  // Three rotated edges on one row: the separatrices of the outer hexagons' singularities end at
  // the middle one's. Removing the middle hexagon's two pairs alone leaves the ports facing it
  // without any edge in G (every candidate from them ended at or was stopped by the removed
  // pairs); the crossing edges past the removed region give them one.
  const ql::QuadMesh mesh = ql::toQuadMesh(gridWithRotatedEdges(19, 9, { 2, 8, 14 }));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  auto candidates = ql::findSingularityPairs(mesh, graph);
  const auto plainCandidates = candidates;
  const ql::PairCrossingGraph crossing = ql::addPairCrossings(mesh, graph, candidates);
  ASSERT_EQ(crossing.numberOfOriginalEdges, static_cast<int>(graph.edges.size()));
  ASSERT_EQ(crossing.pairOfEdge.size(), crossing.graph.edges.size());
  ASSERT_GT(crossing.graph.edges.size(), graph.edges.size());
  expectCandidateInvariants(mesh, crossing.graph, candidates, 8);
  for (int e = 0; e < static_cast<int>(crossing.graph.edges.size()); ++e)
  {
    const int p = crossing.pairOfEdge[e];
    if (e < crossing.numberOfOriginalEdges)
    {
      EXPECT_EQ(p, -1);
      continue;
    }
    ASSERT_GE(p, 0);
    const ql::SingularityPair& pair = candidates[p];
    const ql::PortGraphEdge& edge = crossing.graph.edges[e];
    SCOPED_TRACE("crossing edge " + std::to_string(e));
    EXPECT_TRUE(std::binary_search(pair.crossingEdges.begin(), pair.crossingEdges.end(), e));
    // An ordinary candidate: ports at singular vertices other than its pair's, 1 <= m <= n.
    EXPECT_FALSE(edge.inBaseComplex);
    EXPECT_GE(edge.offset, 1);
    EXPECT_LE(edge.offset, edge.base);
    for (const ql::Vertex v : { edge.vertexA, edge.vertexB })
    {
      EXPECT_TRUE(mesh.isSingular(v));
      EXPECT_NE(v, pair.valence3);
      EXPECT_NE(v, pair.valence5);
    }
    EXPECT_EQ(mesh.tail(edge.portA), edge.vertexA);
    EXPECT_EQ(mesh.tail(edge.portB), edge.vertexB);
    // It does not cut its pair apart, and passes through no face twice.
    EXPECT_FALSE(std::binary_search(pair.separatingEdges.begin(), pair.separatingEdges.end(), e));
    std::set<ql::Face> faces;
    for (const ql::SeparatrixPiece& piece : edge.pieces)
      EXPECT_TRUE(faces.insert(piece.face).second);
  }

  // The two pairs of the middle hexagon (vertex id = y·20 + x).
  std::vector<int> middle;
  for (int p = 0; p < static_cast<int>(candidates.size()); ++p)
    if (candidates[p].size() == 1 && candidates[p].offset == 0 &&
      std::abs(candidates[p].valence3 % 20 - 9) <= 1 &&
      std::abs(candidates[p].valence5 % 20 - 9) <= 1)
      middle.push_back(p);
  ASSERT_EQ(middle.size(), 2u);
  const ql::MatchingProblem plain = ql::makeMatchingProblem(mesh, graph, 0.0);
  const ql::PairNeighbourhood without(mesh, graph, plain, plainCandidates);
  EXPECT_FALSE(without.orphanedPorts(middle).empty()) << "G alone would have an edge for them";
  const ql::MatchingProblem augmented = ql::makeMatchingProblem(mesh, crossing.graph, 0.0);
  const ql::PairNeighbourhood with(
    mesh, crossing.graph, augmented, candidates, crossing.pairOfEdge);
  EXPECT_TRUE(with.orphanedPorts(middle).empty());
  // Proposition 1 with the middle pairs removed: infeasible on G (a penalty edge), feasible with
  // the crossing edges, whose layout is valid with the pairs inside.
  std::vector<ql::SingularityPair> removedPlain, removedCrossing;
  std::vector<std::pair<ql::Vertex, ql::Vertex>> removedVertices;
  for (const int p : middle)
  {
    removedPlain.push_back(plainCandidates[p]);
    removedCrossing.push_back(candidates[p]);
    removedVertices.emplace_back(candidates[p].valence3, candidates[p].valence5);
  }
  ql::MatchingOptions solve;
  solve.timeLimitSeconds = 1e9;
  solve.maxNodes = 100000;
  const ql::FixedRemovalProblem onG = ql::makeFixedRemovalProblem(plain, removedPlain);
  const ql::MatchingResult gResult = ql::solveConstrainedMatching(onG.problem, solve);
  EXPECT_TRUE(gResult.status == ql::SolveStatus::Infeasible ||
    ql::usesPenaltyEdge(onG, gResult.selectedEdges));
  std::vector<char> isCrossing;
  for (const int p : crossing.pairOfEdge)
    isCrossing.push_back(p >= 0 ? 1 : 0);
  const ql::FixedRemovalProblem withCrossing =
    ql::makeFixedRemovalProblem(augmented, removedCrossing, isCrossing);
  const ql::MatchingResult cResult = ql::solveConstrainedMatching(withCrossing.problem, solve);
  ASSERT_EQ(cResult.status, ql::SolveStatus::Optimal) << cResult.message;
  EXPECT_FALSE(ql::usesPenaltyEdge(withCrossing, cResult.selectedEdges));
  const std::vector<int> chosen = ql::originalEdges(withCrossing, cResult.selectedEdges);
  EXPECT_TRUE(std::any_of(
    chosen.begin(), chosen.end(), [&](int e) { return e >= crossing.numberOfOriginalEdges; }))
    << "feasible without a crossing edge";
  for (const int e : chosen)
    if (e >= crossing.numberOfOriginalEdges)
      EXPECT_NE(std::find(middle.begin(), middle.end(), crossing.pairOfEdge[e]), middle.end())
        << "a crossing edge of a pair that is not removed";
  const ql::Layout layout = ql::buildLayout(mesh, ql::linesOfEdges(crossing.graph, chosen));
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout, removedVertices);
  EXPECT_TRUE(check.isValid()) << (check.problems.empty() ? "" : check.problems[0].message);
  // The greedy with the crossing edges removes at least as many pairs, and a layout that holds
  // crossing edges holds only those of removed pairs, valid with them inside.
  ql::PairRemovalOptions options;
  options.crossingEdges = false;
  const auto before = ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), options);
  options.crossingEdges = true;
  const auto after = ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), options);
  EXPECT_EQ(before.crossingEdges, 0);
  EXPECT_GT(after.crossingEdges, 0);
  EXPECT_GE(after.removed.size(), before.removed.size());
  EXPECT_TRUE(after.optimal.check.isValid());
  EXPECT_EQ(ql::checkMatchingResult(after.program, after.programMatching), "");
  int selectedCrossing = 0;
  for (const int e : after.optimal.matching.selectedEdges)
    if (e >= static_cast<int>(graph.edges.size()))
    {
      ++selectedCrossing;
      const int p = crossing.pairOfEdge[e];
      EXPECT_TRUE(std::binary_search(after.removed.begin(), after.removed.end(), p));
    }
  EXPECT_EQ(selectedCrossing, after.crossingEdgesSelected);
}

TEST(SingularityPairs, TheNodeBudgetScalesWithTheInstance)
{
  // The greedy's node budget is counted work per instance size: min(maximumTotalNodes,
  // max(attemptMaximumNodes, maximumTotalWork / (V·E))), never below one attempt's budget, never
  // above the node cap, growing with the work allowed; the attempts stop once they pass it.
  const ql::QuadMesh mesh = ql::toQuadMesh(gridWithRotatedEdges(19, 9, { 2, 8, 14 }));
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  long long last = 0;
  for (const long long work : { 1LL, 1000000LL, 100000000LL, 1LL << 62 })
  {
    SCOPED_TRACE(work);
    ql::PairRemovalOptions removal;
    removal.maximumTotalWork = work;
    const auto result = ql::optimiseLayoutRemovingPairs(mesh, graph, budgeted(), removal);
    EXPECT_GE(result.nodeBudget, removal.attemptMaximumNodes);
    EXPECT_LE(result.nodeBudget, removal.maximumTotalNodes);
    EXPECT_GE(result.nodeBudget, last);
    EXPECT_LT(result.attemptNodes, result.nodeBudget + removal.attemptMaximumNodes);
    EXPECT_TRUE(result.optimal.check.isValid());
    if (work == 1)
      EXPECT_EQ(result.nodeBudget, removal.attemptMaximumNodes);
    if (work == 1LL << 62)
      EXPECT_EQ(result.nodeBudget, removal.maximumTotalNodes);
    last = result.nodeBudget;
  }
}
