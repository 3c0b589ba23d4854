#include "Matching/MatchingProbing.h"

#include "Common/Assert.h"
#include "Matching/MatchingEngines.h"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <utility>

namespace ql
{
namespace
{

constexpr signed char kFree = -1;

/// The rows of P1 as propagation rules over edge values (free, 0, 1), with a trail to undo a probe.
class Propagator
{
public:
  Propagator(const MatchingProblem& problem, const ConflictPairs& pairs)
    : problem_(problem)
    , incident_(problem.numberOfNodes)
    , partners_(detail::partnerLists(pairs, problem.edges.size()))
    , rowsOf_(problem.edges.size())
    , value_(problem.edges.size(), kFree)
  {
    for (int e = 0; e < static_cast<int>(problem.edges.size()); ++e)
    {
      incident_[problem.edges[e].u].push_back(e);
      incident_[problem.edges[e].v].push_back(e);
    }
    for (int r = 0; r < static_cast<int>(problem.noGoods.size()); ++r)
    {
      for (int e : problem.noGoods[r])
      {
        rowsOf_[e].push_back(r);
      }
    }
  }

  /// The consequences of the nodes alone (an ordinary node with one edge takes it).
  bool start()
  {
    for (int p = 0; p < problem_.numberOfNodes; ++p)
    {
      if (!checkNode(p))
      {
        return false;
      }
    }
    return propagate();
  }

  /// Sets x_e = value and propagates; false on a contradiction (the values are then partial:
  /// undo to a mark taken before).
  bool assign(int e, signed char value)
  {
    queue_.emplace_back(e, value);
    return propagate();
  }
  std::size_t mark() const { return trail_.size(); }
  void undo(std::size_t mark)
  {
    while (trail_.size() > mark)
    {
      value_[trail_.back()] = kFree;
      trail_.pop_back();
    }
  }
  signed char value(int e) const { return value_[e]; }
  long long work() const { return work_; }

private:
  /// An ordinary node without a selected edge: none free is a contradiction, one free is taken.
  bool checkNode(int p) { return problem_.isVirtualNode[p] || oneEdgeTakes(incident_[p], 1); }

  /// A no-good row with all but one edge selected excludes the last one.
  bool checkRow(int r) { return oneEdgeTakes(problem_.noGoods[r], 0); }

  /// A clause over `edges`: satisfied once one of them has `value`; with none free it is a
  /// contradiction (false), with one free that one gets `value`.
  bool oneEdgeTakes(const std::vector<int>& edges, signed char value)
  {
    int free = -1, freeCount = 0;
    for (int f : edges)
    {
      if (value_[f] == value)
      {
        return true;
      }
      if (value_[f] == kFree)
      {
        free = f;
        ++freeCount;
      }
    }
    if (freeCount == 1)
    {
      queue_.emplace_back(free, value);
    }
    return freeCount > 0;
  }

  bool propagate()
  {
    bool consistent = true;
    for (std::size_t next = 0; next < queue_.size() && consistent; ++next)
    {
      const auto [e, value] = queue_[next];
      ++work_;
      if (value_[e] == value)
      {
        continue;
      }
      if (value_[e] != kFree)
      {
        consistent = false;
        break;
      }
      value_[e] = value;
      trail_.push_back(e);
      const MatchingEdge& edge = problem_.edges[e];
      if (value == 1)
      {
        for (int end : { edge.u, edge.v })
        {
          for (int f : incident_[end])
          {
            if (f != e)
            {
              queue_.emplace_back(f, 0);
            }
          }
        }
        for (int f : partners_[e])
        {
          queue_.emplace_back(f, 0);
        }
        for (int r : rowsOf_[e])
        {
          consistent = consistent && checkRow(r);
        }
      }
      else
      {
        consistent = checkNode(edge.u) && checkNode(edge.v);
      }
    }
    queue_.clear();
    return consistent;
  }

  const MatchingProblem& problem_;
  std::vector<std::vector<int>> incident_, partners_, rowsOf_;
  std::vector<signed char> value_;
  std::vector<int> trail_;
  std::vector<std::pair<int, signed char>> queue_;
  long long work_ = 0;
};

} // namespace

//------------------------------------------------------------------------------------------------
MatchingProbing probeMatchingProblem(const MatchingProblem& problem,
  const ConflictPairs& pairs,
  int maximumPasses)
{
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  Propagator propagator(problem, pairs);
  MatchingProbing result;
  result.impossible.assign(numberOfEdges, 0);
  result.necessary.assign(numberOfEdges, 0);
  const bool feasible = propagator.start();
  QL_ASSERT(feasible, "probing found no feasible selection although B is one");
  // A fixing found in one pass may enable others in the next, each pass costing a probe per free
  // edge; the work cap (counted assignments, not time: the same fixings on every machine) keeps
  // long implication chains on large instances from costing more than the engines.
  const long long workCap =
    200LL * (static_cast<long long>(numberOfEdges) + static_cast<long long>(pairs.size()));
  bool changed = true;
  while (changed && result.passes < maximumPasses && propagator.work() < workCap)
  {
    changed = false;
    ++result.passes;
    for (int e = 0; e < numberOfEdges && propagator.work() < workCap; ++e)
    {
      for (signed char probe : { 1, 0 })
      {
        if (propagator.value(e) != kFree)
        {
          break;
        }
        const std::size_t mark = propagator.mark();
        const bool consistent = propagator.assign(e, probe);
        propagator.undo(mark);
        if (!consistent)
        {
          // x_e = probe has no feasible completion: x_e is the other value in every solution.
          const bool still = propagator.assign(e, static_cast<signed char>(1 - probe));
          QL_ASSERT(still, "probing found no feasible selection although B is one");
          changed = true;
        }
      }
    }
  }
  for (int e = 0; e < numberOfEdges; ++e)
  {
    result.impossible[e] = propagator.value(e) == 0 ? 1 : 0;
    result.necessary[e] = propagator.value(e) == 1 ? 1 : 0;
    result.impossibleCount += result.impossible[e];
  }
  return result;
}

//------------------------------------------------------------------------------------------------
MatchingProblem keepEdges(const MatchingProblem& problem,
  const ConflictPairs& pairs,
  const std::vector<char>& keep,
  std::vector<int>& keptEdges)
{
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  MatchingProblem kept;
  std::vector<int> newEdge(numberOfEdges, -1), newNode(problem.numberOfNodes, -1);
  keptEdges.clear();
  for (int e = 0; e < numberOfEdges; ++e)
  {
    if (!keep[e])
    {
      continue;
    }
    MatchingEdge edge = problem.edges[e];
    for (int* end : { &edge.u, &edge.v })
    {
      if (newNode[*end] < 0)
      {
        newNode[*end] = kept.numberOfNodes++;
        kept.isVirtualNode.push_back(problem.isVirtualNode[*end]);
      }
      *end = newNode[*end];
    }
    newEdge[e] = static_cast<int>(keptEdges.size());
    keptEdges.push_back(e);
    kept.edges.push_back(edge);
  }
  auto keptPairs = std::make_shared<ConflictPairs>();
  for (const auto& [e, f] : pairs)
  {
    if (newEdge[e] >= 0 && newEdge[f] >= 0)
    {
      keptPairs->emplace_back(std::min(newEdge[e], newEdge[f]), std::max(newEdge[e], newEdge[f]));
    }
  }
  for (const std::vector<int>& row : problem.noGoods)
  {
    std::vector<int> local;
    for (int e : row)
    {
      local.push_back(newEdge[e]);
    }
    if (std::find(local.begin(), local.end(), -1) == local.end())
    {
      kept.noGoods.push_back(std::move(local));
    }
  }
  detail::attachPairOracles(keptPairs, kept);
  return kept;
}

} // namespace ql
