#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "Pairs/PairGroups.h"
#include "Pairs/SingularityPairs.h"
#include "PortGraph/PortGraphProblem.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace
{
// The 12×12 grid with one edge rotated (as TestSingularityPairs): two adjacent 3–5 pairs whose
// separatrices end at each other, so a pair removed alone leaves the other's ports alone.
constexpr int n = 12, ci = 5, cj = 5;

struct Fixture
{
  ql::QuadMesh mesh = ql::toQuadMesh(ql::makeGridWithRotatedEdge(n, n, ci, cj));
  ql::PortGraph graph = ql::buildPortGraph(mesh);
  ql::MatchingProblem problem = ql::makeMatchingProblem(mesh, graph, 10.0);
  std::vector<ql::SingularityPair> pairs = ql::findSingularityPairs(mesh, graph);
};

/// The definition, computed the slow way: a port, neither removed nor virtual, all of whose edges
/// end at a removed port or separate a removed pair.
std::vector<int> orphansByDefinition(const Fixture& f, const std::vector<int>& removed)
{
  std::vector<char> removedNode(f.problem.numberOfNodes, 0), deleted(f.problem.edges.size(), 0);
  for (const int p : removed)
  {
    for (const int node : f.pairs[p].portNodes)
      removedNode[node] = 1;
    for (const int e : f.pairs[p].separatingEdges)
      deleted[e] = 1;
  }
  std::vector<int> degree(f.problem.numberOfNodes, 0);
  for (size_t e = 0; e < f.problem.edges.size(); ++e)
  {
    const ql::MatchingEdge& edge = f.problem.edges[e];
    if (!deleted[e] && !removedNode[edge.u] && !removedNode[edge.v])
      ++degree[edge.u], ++degree[edge.v];
  }
  std::vector<int> orphans;
  for (int node = 0; node < f.problem.numberOfNodes; ++node)
    if (!removedNode[node] && !f.problem.isVirtualNode[node] && degree[node] == 0)
      orphans.push_back(node);
  return orphans;
}

bool sharesSingularity(const ql::SingularityPair& a, const ql::SingularityPair& b)
{
  return a.valence3 == b.valence3 || a.valence5 == b.valence5;
}
} // namespace

TEST(PairGroups, OrphanedPortsMatchTheirDefinition)
{
  const Fixture f;
  ASSERT_GE(f.pairs.size(), 2u);
  const ql::PairNeighbourhood neighbourhood(f.mesh, f.graph, f.problem, f.pairs);
  EXPECT_TRUE(neighbourhood.orphanedPorts({}).empty());
  bool someAlone = false;
  for (int p = 0; p < static_cast<int>(f.pairs.size()); ++p)
  {
    EXPECT_EQ(neighbourhood.orphanedPorts({ p }), orphansByDefinition(f, { p })) << "pair " << p;
    someAlone = someAlone || !neighbourhood.orphanedPorts({ p }).empty();
    for (int q = p + 1; q < static_cast<int>(f.pairs.size()); ++q)
      if (!sharesSingularity(f.pairs[p], f.pairs[q]))
        EXPECT_EQ(neighbourhood.orphanedPorts({ p, q }), orphansByDefinition(f, { p, q }));
  }
  // The two closest pairs go only together (their separatrices end at each other).
  EXPECT_TRUE(someAlone);
}

TEST(PairGroups, LonelyPortsLeadToTheirNeighbourPair)
{
  const Fixture f;
  const ql::PairNeighbourhood neighbourhood(f.mesh, f.graph, f.problem, f.pairs);
  int grown = 0;
  for (int p = 0; p < static_cast<int>(f.pairs.size()); ++p)
    for (const int node : neighbourhood.orphanedPorts({ p }))
    {
      // The pair that took the port's B edge is p, the one removed.
      EXPECT_EQ(neighbourhood.pairTakingBaseEdge(node, { p }), p);
      const int q = neighbourhood.pairAtPort(node, { p });
      if (q < 0)
        continue;
      ++grown;
      // q holds the port's singularity, shares none with p, and is the closest such candidate.
      const ql::Vertex v = f.mesh.tail(f.graph.portOfNode[node]);
      EXPECT_TRUE(f.pairs[q].valence3 == v || f.pairs[q].valence5 == v);
      EXPECT_FALSE(sharesSingularity(f.pairs[p], f.pairs[q]));
      for (int r = 0; r < q; ++r)
        EXPECT_FALSE((f.pairs[r].valence3 == v || f.pairs[r].valence5 == v) &&
          !sharesSingularity(f.pairs[p], f.pairs[r]))
          << "a closer candidate " << r << " was free";
      // Taken once q is in the group too.
      EXPECT_EQ(neighbourhood.pairAtPort(node, { p, q }), -1);
    }
  EXPECT_GT(grown, 0);
  // A virtual node has no pair.
  EXPECT_EQ(neighbourhood.pairAtPort(f.graph.numberOfPorts(), {}), -1);
}
