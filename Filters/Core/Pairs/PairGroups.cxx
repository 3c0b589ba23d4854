#include "Pairs/PairGroups.h"

#include <algorithm>
#include <utility>

namespace ql
{

//------------------------------------------------------------------------------
PairNeighbourhood::PairNeighbourhood(const QuadMesh& mesh,
  const PortGraph& graph,
  const MatchingProblem& original,
  const std::vector<SingularityPair>& candidates,
  std::vector<int> pairOfEdge)
  : mesh_(mesh)
  , graph_(graph)
  , original_(original)
  , candidates_(candidates)
  , edgesAtNode_(original.numberOfNodes)
  , baseEdgeAtNode_(original.numberOfNodes, -1)
  , pairsAtVertex_(mesh.numberOfVertices())
  , pairOfEdge_(std::move(pairOfEdge))
{
  for (int e = 0; e < static_cast<int>(original.edges.size()); ++e)
  {
    const MatchingEdge& edge = original.edges[e];
    edgesAtNode_[edge.u].push_back(e);
    edgesAtNode_[edge.v].push_back(e);
    if (edge.inBaseComplex)
      baseEdgeAtNode_[edge.u] = baseEdgeAtNode_[edge.v] = e;
  }
  for (int p = 0; p < static_cast<int>(candidates.size()); ++p)
  {
    pairsAtVertex_[candidates[p].valence3].push_back(p);
    pairsAtVertex_[candidates[p].valence5].push_back(p);
  }
}

//------------------------------------------------------------------------------
std::vector<int> PairNeighbourhood::orphanedPorts(const std::vector<int>& pairs) const
{
  std::vector<int> removedNodes, deletedEdges;
  for (const int p : pairs)
  {
    const SingularityPair& pair = candidates_[p];
    removedNodes.insert(removedNodes.end(), pair.portNodes.begin(), pair.portNodes.end());
    deletedEdges.insert(
      deletedEdges.end(), pair.separatingEdges.begin(), pair.separatingEdges.end());
  }
  std::sort(removedNodes.begin(), removedNodes.end());
  for (const int node : removedNodes)
    deletedEdges.insert(deletedEdges.end(), edgesAtNode_[node].begin(), edgesAtNode_[node].end());
  std::sort(deletedEdges.begin(), deletedEdges.end());
  deletedEdges.erase(std::unique(deletedEdges.begin(), deletedEdges.end()), deletedEdges.end());
  const auto isRemoved = [&](int node)
  { return std::binary_search(removedNodes.begin(), removedNodes.end(), node); };
  std::vector<int> touched;
  for (const int e : deletedEdges)
    for (const int node : { original_.edges[e].u, original_.edges[e].v })
      if (!isRemoved(node) && !original_.isVirtualNode[node])
        touched.push_back(node);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  const auto gone = [&](int e)
  {
    if (std::binary_search(deletedEdges.begin(), deletedEdges.end(), e))
      return true;
    const int crossed = pairOfEdge_.empty() ? -1 : pairOfEdge_[e];
    return crossed >= 0 && std::find(pairs.begin(), pairs.end(), crossed) == pairs.end();
  };
  std::vector<int> orphans;
  for (const int node : touched)
    if (std::all_of(edgesAtNode_[node].begin(), edgesAtNode_[node].end(), gone))
      orphans.push_back(node);
  return orphans;
}

//------------------------------------------------------------------------------
int PairNeighbourhood::pairTakingBaseEdge(int node, const std::vector<int>& pairs) const
{
  const int b = baseEdgeAtNode_[node];
  if (b < 0)
    return -1;
  const int partner = original_.edges[b].u == node ? original_.edges[b].v : original_.edges[b].u;
  for (const int p : pairs)
  {
    const SingularityPair& pair = candidates_[p];
    if (std::binary_search(pair.portNodes.begin(), pair.portNodes.end(), partner) ||
      std::binary_search(pair.separatingEdges.begin(), pair.separatingEdges.end(), b))
      return p;
  }
  return -1;
}

//------------------------------------------------------------------------------
int PairNeighbourhood::pairAtPort(int node, const std::vector<int>& pairs) const
{
  if (node >= graph_.numberOfPorts())
    return -1; // a virtual node
  const Vertex v = mesh_.tail(graph_.portOfNode[node]);
  std::vector<Vertex> taken;
  for (const int p : pairs)
  {
    taken.push_back(candidates_[p].valence3);
    taken.push_back(candidates_[p].valence5);
  }
  std::sort(taken.begin(), taken.end());
  const auto isTaken = [&](Vertex w) { return std::binary_search(taken.begin(), taken.end(), w); };
  if (isTaken(v))
    return -1;
  for (const int p : pairsAtVertex_[v])
    if (!isTaken(candidates_[p].valence3) && !isTaken(candidates_[p].valence5))
      return p;
  return -1;
}

} // namespace ql
