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

using Graph = lemon::SmartGraph;

//------------------------------------------------------------------------------------------------
/// The graph LEMON matches for MinCostMatching::solve: the problem's allowed edges (weight
/// -cost, LEMON maximises) and the virtual nodes' gadget of zero-weight slack edges, so that its
/// perfect matchings are the problem's matchings that cover every ordinary node. Real edges come
/// first: LEMON edge id i < realEdge.size() is problem edge realEdge[i] (of the first copy).
struct GadgetGraph
{
  Graph graph;
  Graph::EdgeMap<double> weight;
  std::vector<int> realEdge; ///< LEMON edge id (first copy) -> problem edge id
  int copies;                ///< 2 for the Copy gadget (the graph twice), else 1

  GadgetGraph(const MatchingProblem& problem,
    const std::vector<int>& virtualNodes,
    bool copy,
    const std::vector<double>& cost,
    const std::vector<char>& allowed)
    : weight(graph)
    , copies(copy ? 2 : 1)
  {
    const int n = problem.numberOfNodes;
    const int numberOfEdges = static_cast<int>(problem.edges.size());
    const int numberOfVirtual = static_cast<int>(virtualNodes.size());
    // Clique gadget: one extra slack node when n is odd, joined to every virtual node; then any
    // set of free virtual nodes (of the parity of n) plus that node has even size and is a
    // clique.
    const bool paritySlack = !copy && n % 2 == 1;
    graph.reserveNode(copies * n + (paritySlack ? 1 : 0));
    nodes_.reserve(copies * n + 1);
    for (int i = 0; i < copies * n + (paritySlack ? 1 : 0); ++i)
    {
      nodes_.push_back(graph.addNode());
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
    realEdge.reserve(allowedCount);
    addAllowedEdges(problem, cost, allowed, 0, true);
    if (copy)
    {
      addAllowedEdges(problem, cost, allowed, n, false);
      for (int p : virtualNodes)
      {
        weight[graph.addEdge(nodes_[p], nodes_[n + p])] = 0.0;
      }
    }
    else
    {
      for (int i = 0; i < numberOfVirtual; ++i)
      {
        for (int j = i + 1; j < numberOfVirtual; ++j)
        {
          weight[graph.addEdge(nodes_[virtualNodes[i]], nodes_[virtualNodes[j]])] = 0.0;
        }
        if (paritySlack)
        {
          weight[graph.addEdge(nodes_[virtualNodes[i]], nodes_[n])] = 0.0;
        }
      }
    }
  }

private:
  /// The allowed edges between the nodes from `nodeOffset` on (the first copy or the second);
  /// `recorded`: listed in realEdge.
  void addAllowedEdges(const MatchingProblem& problem,
    const std::vector<double>& cost,
    const std::vector<char>& allowed,
    int nodeOffset,
    bool recorded)
  {
    for (int e = 0; e < static_cast<int>(problem.edges.size()); ++e)
    {
      if (allowed[e])
      {
        const MatchingEdge& edge = problem.edges[e];
        weight[graph.addEdge(nodes_[nodeOffset + edge.u], nodes_[nodeOffset + edge.v])] = -cost[e];
        if (recorded)
        {
          realEdge.push_back(e);
        }
      }
    }
  }

  std::vector<Graph::Node> nodes_;
};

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
  const int numberOfEdges = static_cast<int>(problem_.edges.size());
  QL_ASSERT(static_cast<int>(cost.size()) == numberOfEdges &&
      static_cast<int>(allowed.size()) == numberOfEdges,
    "cost/allowed sized " << cost.size() << "/" << allowed.size() << " for " << numberOfEdges);
  if (problem_.numberOfNodes % 2 == 1 && virtualNodes_.empty())
  {
    return false; // odd number of nodes that all need a partner
  }
  const GadgetGraph lemonGraph(
    problem_, virtualNodes_, gadget_ == VirtualNodeGadget::Copy, cost, allowed);
  lemon::MaxWeightedPerfectMatching<Graph, Graph::EdgeMap<double>> matching(
    lemonGraph.graph, lemonGraph.weight);
  if (!matching.run())
  {
    return false;
  }
  selected.clear();
  value = 0.0;
  for (int i = 0; i < static_cast<int>(lemonGraph.realEdge.size()); ++i)
  {
    if (matching.matching(lemonGraph.graph.edgeFromId(i)))
    {
      selected.push_back(lemonGraph.realEdge[i]);
      value += cost[lemonGraph.realEdge[i]];
    }
  }
  if (reducedCosts != nullptr)
  {
    reducedCosts->assign(numberOfEdges, 0.0);
    dualSlacks(lemonGraph.graph,
      matching,
      lemonGraph.weight,
      lemonGraph.realEdge,
      lemonGraph.copies,
      *reducedCosts);
  }
  return true;
}

} // namespace ql
