#include "Matching/CliqueCover.h"

#include <algorithm>
#include <cstdint>
#include <unordered_set>

namespace ql
{
namespace
{

std::uint64_t pairKey(int e, int f)
{
  if (e > f)
  {
    std::swap(e, f);
  }
  return (static_cast<std::uint64_t>(e) << 32) | static_cast<unsigned>(f);
}

} // namespace

//------------------------------------------------------------------------------------------------
std::vector<std::vector<int>> coverConflictsByCliques(const MatchingProblem& problem,
  const ConflictPairs& pairs)
{
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  std::vector<std::vector<int>> partners(numberOfEdges);
  std::unordered_set<std::uint64_t> listed;
  listed.reserve(pairs.size() * 2);
  for (const auto& [e, f] : pairs)
  {
    if (e != f && listed.insert(pairKey(e, f)).second)
    {
      partners[e].push_back(f);
      partners[f].push_back(e);
    }
  }
  std::vector<std::vector<int>> incident(problem.numberOfNodes);
  for (int e = 0; e < numberOfEdges; ++e)
  {
    incident[problem.edges[e].u].push_back(e);
    incident[problem.edges[e].v].push_back(e);
  }
  auto shareNode = [&](int e, int f)
  {
    const MatchingEdge& a = problem.edges[e];
    const MatchingEdge& b = problem.edges[f];
    return a.u == b.u || a.u == b.v || a.v == b.u || a.v == b.v;
  };
  auto compatible = [&](int e, int f)
  { return listed.count(pairKey(e, f)) != 0 || shareNode(e, f); };

  std::unordered_set<std::uint64_t> covered;
  std::vector<std::vector<int>> cliques;
  std::vector<int> clique;
  std::vector<int> candidates;
  for (const auto& [first, second] : pairs)
  {
    if (first == second || covered.count(pairKey(first, second)) != 0)
    {
      continue;
    }
    // Grow from the endpoint with more partners; candidates are its partners, most connected
    // first (ties by id), which keeps the result deterministic.
    const int seed = partners[first].size() >= partners[second].size() ? first : second;
    const int other = seed == first ? second : first;
    clique.assign({ seed, other });
    candidates = partners[seed];
    std::stable_sort(candidates.begin(),
      candidates.end(),
      [&](int a, int b)
      {
        return partners[a].size() != partners[b].size() ? partners[a].size() > partners[b].size()
                                                        : a < b;
      });
    // Then the edges sharing a node with the seed (compatible with it through its degree row)
    // that conflict with the other endpoint.
    for (int end : { problem.edges[seed].u, problem.edges[seed].v })
    {
      for (int g : incident[end])
      {
        if (g != seed && listed.count(pairKey(g, other)) != 0)
        {
          candidates.push_back(g);
        }
      }
    }
    for (int g : candidates)
    {
      if (g == other || std::find(clique.begin(), clique.end(), g) != clique.end())
      {
        continue;
      }
      if (std::all_of(clique.begin(), clique.end(), [&](int h) { return compatible(g, h); }))
      {
        clique.push_back(g);
      }
    }
    for (std::size_t i = 0; i < clique.size(); ++i)
    {
      for (std::size_t j = i + 1; j < clique.size(); ++j)
      {
        if (listed.count(pairKey(clique[i], clique[j])) != 0)
        {
          covered.insert(pairKey(clique[i], clique[j]));
        }
      }
    }
    std::sort(clique.begin(), clique.end());
    cliques.push_back(clique);
  }
  return cliques;
}

} // namespace ql
