#include "Matching/MatchingCheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ql
{

//------------------------------------------------------------------------------------------------
double matchingWeight(const MatchingProblem& problem, const std::vector<int>& edges)
{
  double sum = 0.0;
  for (int e : edges)
  {
    sum += problem.edges[e].weight;
  }
  return sum;
}

//------------------------------------------------------------------------------------------------
std::vector<int> baseComplexEdges(const MatchingProblem& problem)
{
  std::vector<int> base;
  for (int e = 0; e < static_cast<int>(problem.edges.size()); ++e)
  {
    if (problem.edges[e].inBaseComplex)
    {
      base.push_back(e);
    }
  }
  return base;
}

//------------------------------------------------------------------------------------------------
std::string checkMatchingProblem(const MatchingProblem& problem)
{
  std::ostringstream why;
  if (problem.numberOfNodes < 0 ||
    static_cast<int>(problem.isVirtualNode.size()) != problem.numberOfNodes)
  {
    why << "isVirtualNode has " << problem.isVirtualNode.size() << " entries for "
        << problem.numberOfNodes << " nodes";
    return why.str();
  }
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  for (int e = 0; e < numberOfEdges; ++e)
  {
    const MatchingEdge& edge = problem.edges[e];
    if (edge.u < 0 || edge.v < 0 || edge.u >= problem.numberOfNodes ||
      edge.v >= problem.numberOfNodes || edge.u == edge.v)
    {
      why << "edge " << e << " (" << edge.u << ", " << edge.v << ") is a self-loop or has a node "
          << "id outside [0, " << problem.numberOfNodes << ")";
      return why.str();
    }
  }
  for (std::size_t i = 0; i < problem.noGoods.size(); ++i)
  {
    std::vector<int> ids = problem.noGoods[i];
    std::sort(ids.begin(), ids.end());
    if (ids.empty() || ids.front() < 0 || ids.back() >= numberOfEdges ||
      std::adjacent_find(ids.begin(), ids.end()) != ids.end())
    {
      why << "no-good row " << i << " is empty, has an id out of range or a duplicate";
      return why.str();
    }
  }
  if (!problem.conflictsAmong)
  {
    return "conflictsAmong is not set";
  }
  return "";
}

//------------------------------------------------------------------------------------------------
std::string checkMatching(const MatchingProblem& problem, const std::vector<int>& edges)
{
  std::ostringstream why;
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  std::vector<int> sorted = edges;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty() && (sorted.front() < 0 || sorted.back() >= numberOfEdges))
  {
    return "an edge id is out of range";
  }
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
  {
    return "an edge is selected twice";
  }
  std::vector<int> degree(problem.numberOfNodes, 0);
  for (int e : sorted)
  {
    ++degree[problem.edges[e].u];
    ++degree[problem.edges[e].v];
  }
  for (int p = 0; p < problem.numberOfNodes; ++p)
  {
    const bool isVirtual = problem.isVirtualNode[p] != 0;
    if (degree[p] > 1 || (!isVirtual && degree[p] != 1))
    {
      why << (isVirtual ? "virtual" : "ordinary") << " node " << p << " has degree " << degree[p];
      return why.str();
    }
  }
  const ConflictPairs conflicts = problem.conflictsAmong(sorted);
  if (!conflicts.empty())
  {
    why << conflicts.size() << " conflicting pairs selected, e.g. (" << conflicts.front().first
        << ", " << conflicts.front().second << ")";
    return why.str();
  }
  std::vector<char> selected(numberOfEdges, 0);
  for (int e : sorted)
  {
    selected[e] = 1;
  }
  for (std::size_t i = 0; i < problem.noGoods.size(); ++i)
  {
    const std::vector<int>& row = problem.noGoods[i];
    if (!row.empty() &&
      std::all_of(row.begin(), row.end(), [&](int e) { return selected[e] != 0; }))
    {
      why << "no-good row " << i << " is fully selected";
      return why.str();
    }
  }
  return "";
}

//------------------------------------------------------------------------------------------------
std::string checkMatchingResult(const MatchingProblem& problem, const MatchingResult& result)
{
  const std::string selection = checkMatching(problem, result.selectedEdges);
  if (!selection.empty())
  {
    return "the selection is not a solution: " + selection;
  }
  const double base = matchingWeight(problem, baseComplexEdges(problem));
  const double weight = matchingWeight(problem, result.selectedEdges);
  const double tolerance = 1e-9 * std::max({ 1.0, std::abs(base), std::abs(weight) });
  std::ostringstream why;
  if (std::abs(result.objective - weight) > tolerance)
  {
    why << "objective " << result.objective << " is not the selection's weight " << weight;
  }
  else if (std::abs(result.baseComplexObjective - base) > tolerance)
  {
    why << "baseComplexObjective " << result.baseComplexObjective << " is not B's weight " << base;
  }
  else if (result.objective > base + tolerance)
  {
    why << "objective " << result.objective << " is above B's " << base;
  }
  else if (!(result.lowerBound <= result.objective + tolerance))
  {
    why << "lower bound " << result.lowerBound << " is above the objective " << result.objective;
  }
  else if (!(std::abs(result.gap -
               (result.objective - result.lowerBound) /
                 std::max(1.0, std::abs(result.objective))) <= 1e-9))
  {
    why << "gap " << result.gap << " does not follow from objective " << result.objective
        << " and lower bound " << result.lowerBound;
  }
  return why.str();
}

} // namespace ql
