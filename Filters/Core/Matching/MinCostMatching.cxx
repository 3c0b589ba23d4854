#include "Matching/MinCostMatching.h"

#include "Common/Assert.h"

#include <lemon/matching.h>
#include <lemon/smart_graph.h>

#include <algorithm>

namespace ql
{
namespace
{

//------------------------------------------------------------------------------------------------
/// Per problem edge, the slack y_u + y_v + Σ_{blossoms B ∋ u, v} z_B - w_e of LEMON's optimal dual
/// (maximisation of w = -cost, so w·x <= dual - Σ slack_e x_e for every perfect matching x),
/// averaged over the copies of the edge (Copy gadget: a matching x of the problem is (x, x) in
/// the doubled graph and costs half of it). Real edges are LEMON edges 0 .. copies·|realEdge|-1.
template<class Graph, class Matching, class WeightMap>
void dualSlacks(const Graph& graph,
  const Matching& matching,
  const WeightMap& weight,
  const std::vector<int>& realEdge,
  int copies,
  std::vector<double>& slack)
{
  // The blossoms containing each node (nested blossoms are nested ranges of LEMON's node list).
  std::vector<std::vector<int>> blossomsOf(graph.maxNodeId() + 1);
  for (int k = 0; k < matching.blossomNum(); ++k)
  {
    for (typename Matching::BlossomIt it(matching, k); it != lemon::INVALID; ++it)
    {
      blossomsOf[graph.id(typename Graph::Node(it))].push_back(k);
    }
  }
  const double scale = Matching::dualScale;
  const int allowedCount = static_cast<int>(realEdge.size());
  for (int i = 0; i < copies * allowedCount; ++i)
  {
    const typename Graph::Edge edge = graph.edgeFromId(i);
    const int u = graph.id(graph.u(edge)), v = graph.id(graph.v(edge));
    double dual = (matching.nodeValue(graph.u(edge)) + matching.nodeValue(graph.v(edge))) / scale;
    for (int k : blossomsOf[u])
    {
      if (std::find(blossomsOf[v].begin(), blossomsOf[v].end(), k) != blossomsOf[v].end())
      {
        dual += matching.blossomValue(k) / scale;
      }
    }
    slack[realEdge[i % allowedCount]] += std::max(0.0, dual - weight[edge]) / copies;
  }
}

} // namespace

//------------------------------------------------------------------------------------------------
MinCostMatching::MinCostMatching(const MatchingProblem& problem, VirtualNodeGadget gadget)
  : problem_(problem)
  , gadget_(gadget)
{
  for (int p = 0; p < problem.numberOfNodes; ++p)
  {
    if (problem.isVirtualNode[p])
    {
      virtualNodes_.push_back(p);
    }
  }
  if (gadget_ == VirtualNodeGadget::Automatic)
  {
    const double numberOfVirtual = static_cast<double>(virtualNodes_.size());
    const double cliqueEdges = numberOfVirtual * (numberOfVirtual + 1.0) / 2.0;
    gadget_ = cliqueEdges <= static_cast<double>(problem.edges.size()) + 64.0
      ? VirtualNodeGadget::Clique
      : VirtualNodeGadget::Copy;
  }
}

//------------------------------------------------------------------------------------------------
bool MinCostMatching::solve(const std::vector<double>& cost,
  const std::vector<char>& allowed,
  std::vector<int>& selected,
  double& value,
  std::vector<double>* reducedCosts) const
{
  using Graph = lemon::SmartGraph;
  const int n = problem_.numberOfNodes;
  const int numberOfEdges = static_cast<int>(problem_.edges.size());
  QL_ASSERT(static_cast<int>(cost.size()) == numberOfEdges &&
      static_cast<int>(allowed.size()) == numberOfEdges,
    "cost/allowed sized " << cost.size() << "/" << allowed.size() << " for " << numberOfEdges);
  const bool copy = gadget_ == VirtualNodeGadget::Copy;
  const int numberOfVirtual = static_cast<int>(virtualNodes_.size());
  // Clique gadget: one extra slack node when n is odd, joined to every virtual node; then any
  // set of free virtual nodes (of the parity of n) plus that node has even size and is a clique.
  const bool paritySlack = !copy && n % 2 == 1;
  if (n % 2 == 1 && numberOfVirtual == 0)
  {
    return false; // odd number of nodes that all need a partner
  }
  const int copies = copy ? 2 : 1;
  Graph graph;
  graph.reserveNode(copies * n + (paritySlack ? 1 : 0));
  std::vector<Graph::Node> nodes;
  nodes.reserve(copies * n + 1);
  for (int i = 0; i < copies * n + (paritySlack ? 1 : 0); ++i)
  {
    nodes.push_back(graph.addNode());
  }
  int allowedCount = 0;
  for (int e = 0; e < numberOfEdges; ++e)
  {
    allowedCount += allowed[e] ? 1 : 0;
  }
  const int slackCount = copy
    ? numberOfVirtual
    : numberOfVirtual * (numberOfVirtual - 1) / 2 + (paritySlack ? numberOfVirtual : 0);
  graph.reserveEdge(copies * allowedCount + slackCount);
  Graph::EdgeMap<double> weight(graph);
  std::vector<int> realEdge; // LEMON edge id (first copy) -> problem edge id
  realEdge.reserve(allowedCount);
  // Real edges first, so that LEMON edge id i < allowedCount is realEdge[i] of the first copy.
  for (int e = 0; e < numberOfEdges; ++e)
  {
    if (allowed[e])
    {
      const MatchingEdge& edge = problem_.edges[e];
      const Graph::Edge added = graph.addEdge(nodes[edge.u], nodes[edge.v]);
      weight[added] = -cost[e];
      realEdge.push_back(e);
    }
  }
  if (copy)
  {
    for (int e = 0; e < numberOfEdges; ++e)
    {
      if (allowed[e])
      {
        const MatchingEdge& edge = problem_.edges[e];
        weight[graph.addEdge(nodes[n + edge.u], nodes[n + edge.v])] = -cost[e];
      }
    }
    for (int p : virtualNodes_)
    {
      weight[graph.addEdge(nodes[p], nodes[n + p])] = 0.0;
    }
  }
  else
  {
    for (int i = 0; i < numberOfVirtual; ++i)
    {
      for (int j = i + 1; j < numberOfVirtual; ++j)
      {
        weight[graph.addEdge(nodes[virtualNodes_[i]], nodes[virtualNodes_[j]])] = 0.0;
      }
      if (paritySlack)
      {
        weight[graph.addEdge(nodes[virtualNodes_[i]], nodes[n])] = 0.0;
      }
    }
  }

  lemon::MaxWeightedPerfectMatching<Graph, Graph::EdgeMap<double>> matching(graph, weight);
  if (!matching.run())
  {
    return false;
  }
  selected.clear();
  value = 0.0;
  for (int i = 0; i < allowedCount; ++i)
  {
    if (matching.matching(graph.edgeFromId(i)))
    {
      selected.push_back(realEdge[i]);
      value += cost[realEdge[i]];
    }
  }
  if (reducedCosts != nullptr)
  {
    reducedCosts->assign(numberOfEdges, 0.0);
    dualSlacks(graph, matching, weight, realEdge, copy ? 2 : 1, *reducedCosts);
  }
  return true;
}

} // namespace ql
