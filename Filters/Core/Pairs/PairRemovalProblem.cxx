#include "Pairs/PairRemovalProblem.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace ql
{

namespace
{
/// What the conflict callbacks need, shared by both of them.
struct RemovalConflicts
{
  MatchingProblem original;
  int numberOfOriginalEdges = 0;
  /// Per removal edge: the edges it conflicts with (original and removal ids), sorted.
  std::vector<std::vector<int>> conflictsOfRemoval;

  /// Adds the removal conflicts among the sorted `selected` to `pairs`, each once as (e < f).
  void addRemovalConflicts(const std::vector<int>& selected, ConflictPairs& pairs) const
  {
    const auto firstRemoval =
      std::lower_bound(selected.begin(), selected.end(), numberOfOriginalEdges);
    for (auto r = firstRemoval; r != selected.end(); ++r)
      for (const int c : conflictsOfRemoval[*r - numberOfOriginalEdges])
        if ((c < numberOfOriginalEdges || c > *r) &&
          std::binary_search(selected.begin(), selected.end(), c))
          pairs.emplace_back(std::min(c, *r), std::max(c, *r));
  }
};

/// Per node, the original edges at it.
std::vector<std::vector<int>> edgesAtNodes(const MatchingProblem& problem)
{
  std::vector<std::vector<int>> at(problem.numberOfNodes);
  for (int e = 0; e < static_cast<int>(problem.edges.size()); ++e)
  {
    at[problem.edges[e].u].push_back(e);
    at[problem.edges[e].v].push_back(e);
  }
  return at;
}

bool shareSingularity(const SingularityPair& a, const SingularityPair& b)
{
  return a.valence3 == b.valence3 || a.valence5 == b.valence5;
}
} // namespace

//------------------------------------------------------------------------------
PairRemovalProblem makePairRemovalProblem(const MatchingProblem& original,
  std::vector<SingularityPair> pairs,
  double pairWeight)
{
  PairRemovalProblem removal;
  removal.problem = original;
  removal.numberOfOriginalEdges = static_cast<int>(original.edges.size());
  removal.pairs = std::move(pairs);
  auto shared = std::make_shared<RemovalConflicts>();
  shared->original = original;
  shared->numberOfOriginalEdges = removal.numberOfOriginalEdges;
  const auto at = edgesAtNodes(original);
  const int numberOfPairs = static_cast<int>(removal.pairs.size());
  for (int p = 0; p < numberOfPairs; ++p)
  {
    const SingularityPair& pair = removal.pairs[p];
    // Edges at the pair's ports and edges separating it: x_e = 0 once the pair is removed.
    std::vector<int> excluded = pair.separatingEdges;
    for (const int node : pair.portNodes)
      excluded.insert(excluded.end(), at[node].begin(), at[node].end());
    for (int q = 0; q < numberOfPairs; ++q)
      if (q != p && shareSingularity(pair, removal.pairs[q]))
        for (int k = 0; k < 4; ++k)
          excluded.push_back(removal.numberOfOriginalEdges + 4 * q + k);
    std::sort(excluded.begin(), excluded.end());
    excluded.erase(std::unique(excluded.begin(), excluded.end()), excluded.end());
    for (int k = 0; k < 4; ++k)
    {
      removal.problem.edges.push_back(
        { pair.portNodes[2 * k], pair.portNodes[2 * k + 1], -pairWeight / 4, false });
      removal.pairOfEdge.push_back(p);
      shared->conflictsOfRemoval.push_back(excluded);
    }
  }
  removal.problem.conflictsAmong = [shared](const std::vector<int>& selected)
  {
    const auto firstRemoval =
      std::lower_bound(selected.begin(), selected.end(), shared->numberOfOriginalEdges);
    ConflictPairs pairs =
      shared->original.conflictsAmong(std::vector<int>(selected.begin(), firstRemoval));
    shared->addRemovalConflicts(selected, pairs);
    return pairs;
  };
  if (original.allConflicts)
    removal.problem.allConflicts = [shared]()
    {
      ConflictPairs pairs = shared->original.allConflicts();
      for (int r = 0; r < static_cast<int>(shared->conflictsOfRemoval.size()); ++r)
      {
        const int id = shared->numberOfOriginalEdges + r;
        for (const int c : shared->conflictsOfRemoval[r])
          if (c < shared->numberOfOriginalEdges || c > id)
            pairs.emplace_back(std::min(c, id), std::max(c, id));
      }
      return pairs;
    };
  return removal;
}

//------------------------------------------------------------------------------
std::vector<int> removedPairs(const PairRemovalProblem& removal,
  const std::vector<int>& selectedEdges)
{
  std::vector<int> pairs;
  for (const int e : selectedEdges)
    if (e >= removal.numberOfOriginalEdges)
      pairs.push_back(removal.pairOfEdge[e - removal.numberOfOriginalEdges]);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

//------------------------------------------------------------------------------
std::vector<int> originalEdges(const PairRemovalProblem& removal,
  const std::vector<int>& selectedEdges)
{
  std::vector<int> edges;
  for (const int e : selectedEdges)
    if (e < removal.numberOfOriginalEdges)
      edges.push_back(e);
  return edges;
}

//------------------------------------------------------------------------------
std::vector<int> removalEdgesOfPair(const PairRemovalProblem& removal, int pair)
{
  std::vector<int> edges;
  for (int k = 0; k < 4; ++k)
    edges.push_back(removal.numberOfOriginalEdges + 4 * pair + k);
  return edges;
}

} // namespace ql

namespace ql
{

namespace
{
/// The conflicts of `original` among edges of `fixed`, translated both ways.
ConflictPairs translatedConflicts(const ConflictPairs& originalPairs,
  const std::vector<int>& edgeOfOriginal)
{
  ConflictPairs pairs;
  for (const auto& [e, f] : originalPairs)
  {
    const int a = edgeOfOriginal[e], b = edgeOfOriginal[f];
    if (a >= 0 && b >= 0)
      pairs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}
} // namespace

//------------------------------------------------------------------------------
FixedRemovalProblem makeFixedRemovalProblem(const MatchingProblem& original,
  const std::vector<SingularityPair>& removed,
  const std::vector<char>& crossing)
{
  FixedRemovalProblem fixed;
  MatchingProblem& problem = fixed.problem;
  problem.numberOfNodes = original.numberOfNodes;
  problem.isVirtualNode = original.isVirtualNode;
  std::vector<char> deleted(original.edges.size(), 0), removedNode(original.numberOfNodes, 0);
  if (!crossing.empty())
    deleted = crossing; // a crossing edge only exists while its pair is removed
  for (const SingularityPair& pair : removed)
    for (const int e : pair.crossingEdges)
      deleted[e] = 0;
  for (const SingularityPair& pair : removed)
  {
    for (const int node : pair.portNodes)
      removedNode[node] = 1;
    for (const int e : pair.separatingEdges)
      deleted[e] = 1;
  }
  double total = 1.0;
  for (size_t e = 0; e < original.edges.size(); ++e)
  {
    const MatchingEdge& edge = original.edges[e];
    total += std::abs(edge.weight);
    if (removedNode[edge.u] || removedNode[edge.v])
      deleted[e] = 1;
  }
  for (int node = 0; node < original.numberOfNodes; ++node)
    if (removedNode[node])
      problem.isVirtualNode[node] = 1; // out of the perfect-matching rows, without edges
  fixed.penaltyWeight = total;
  fixed.edgeOfOriginal.assign(original.edges.size(), -1);
  std::vector<char> lostBaseEdge(original.numberOfNodes, 0);
  for (size_t e = 0; e < original.edges.size(); ++e)
  {
    const MatchingEdge& edge = original.edges[e];
    if (deleted[e])
    {
      if (edge.inBaseComplex)
        lostBaseEdge[edge.u] = lostBaseEdge[edge.v] = 1;
      continue;
    }
    fixed.edgeOfOriginal[e] = static_cast<int>(problem.edges.size());
    fixed.originalOfEdge.push_back(static_cast<int>(e));
    problem.edges.push_back(edge);
  }
  for (int node = 0; node < original.numberOfNodes; ++node)
    if (lostBaseEdge[node] && !removedNode[node])
    {
      const int own = problem.numberOfNodes++;
      problem.isVirtualNode.push_back(1);
      problem.edges.push_back({ node, own, fixed.penaltyWeight, true });
      fixed.originalOfEdge.push_back(-1);
    }
  for (const std::vector<int>& row : original.noGoods)
  {
    std::vector<int> kept;
    for (const int e : row)
      if (fixed.edgeOfOriginal[e] >= 0)
        kept.push_back(fixed.edgeOfOriginal[e]);
    if (kept.size() == row.size())
      problem.noGoods.push_back(std::move(kept));
  }
  auto shared =
    std::make_shared<std::pair<MatchingProblem, std::vector<int>>>(original, fixed.originalOfEdge);
  auto edgeOfOriginal = std::make_shared<std::vector<int>>(fixed.edgeOfOriginal);
  problem.conflictsAmong = [shared, edgeOfOriginal](const std::vector<int>& selected)
  {
    std::vector<int> originals;
    for (const int e : selected)
      if (shared->second[e] >= 0)
        originals.push_back(shared->second[e]);
    std::sort(originals.begin(), originals.end());
    return translatedConflicts(shared->first.conflictsAmong(originals), *edgeOfOriginal);
  };
  if (original.allConflicts)
    problem.allConflicts = [shared, edgeOfOriginal]()
    { return translatedConflicts(shared->first.allConflicts(), *edgeOfOriginal); };
  return fixed;
}

//------------------------------------------------------------------------------
std::vector<int> originalEdges(const FixedRemovalProblem& fixed, const std::vector<int>& selected)
{
  std::vector<int> edges;
  for (const int e : selected)
    if (fixed.originalOfEdge[e] >= 0)
      edges.push_back(fixed.originalOfEdge[e]);
  std::sort(edges.begin(), edges.end());
  return edges;
}

//------------------------------------------------------------------------------
bool usesPenaltyEdge(const FixedRemovalProblem& fixed, const std::vector<int>& selected)
{
  return std::any_of(
    selected.begin(), selected.end(), [&](int e) { return fixed.originalOfEdge[e] < 0; });
}

} // namespace ql
