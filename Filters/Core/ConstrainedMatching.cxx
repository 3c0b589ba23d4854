#include "ConstrainedMatching.h"

#include "Assert.h"
#include "MatchingCheck.h"
#include "MatchingEngines.h"

#include <algorithm>
#include <cmath>

namespace ql
{

//------------------------------------------------------------------------------------------------
const char* toString(SolveStatus status)
{
  switch (status)
  {
    case SolveStatus::Optimal:
      return "Optimal";
    case SolveStatus::TimeLimit:
      return "TimeLimit";
    case SolveStatus::Infeasible:
      return "Infeasible";
    case SolveStatus::Failed:
      return "Failed";
  }
  return "Unknown";
}

//------------------------------------------------------------------------------------------------
const char* toString(SolverStrategy strategy)
{
  switch (strategy)
  {
    case SolverStrategy::LemonBranchAndBound:
      return "LemonBranchAndBound";
    case SolverStrategy::CbcLazyCliques:
      return "CbcLazyCliques";
    case SolverStrategy::CbcAllPairs:
      return "CbcAllPairs";
  }
  return "Unknown";
}

//------------------------------------------------------------------------------------------------
MatchingResult solveConstrainedMatching(const MatchingProblem& problem,
  const MatchingOptions& options)
{
  const detail::Deadline deadline(detail::Deadline::Clock::now(), options.timeLimitSeconds);
  MatchingResult result;
  // Preconditions: a well-formed problem whose B is feasible (DESIGN §3: B is always a perfect,
  // conflict-free matching of the port graph).
  std::string why = checkMatchingProblem(problem);
  if (why.empty() && options.strategy == SolverStrategy::CbcAllPairs && !problem.allConflicts)
  {
    why = "CbcAllPairs needs allConflicts";
  }
  const std::vector<int> base = why.empty() ? baseComplexEdges(problem) : std::vector<int>();
  if (why.empty())
  {
    const std::string baseWhy = checkMatching(problem, base);
    if (!baseWhy.empty())
    {
      why = "B is not a feasible solution: " + baseWhy;
    }
  }
  if (!why.empty())
  {
    result.status = SolveStatus::Failed;
    result.message = why;
    return result;
  }

  result = options.strategy == SolverStrategy::LemonBranchAndBound
    ? detail::solveByBranchAndBound(problem, options, deadline)
    : detail::solveByMip(problem, options, deadline);

  // Certificate of what is returned (DESIGN §5: never worse than B).
  if (result.status != SolveStatus::Failed || !result.selectedEdges.empty())
  {
    std::sort(result.selectedEdges.begin(), result.selectedEdges.end());
    QL_ASSERT(checkMatching(problem, result.selectedEdges).empty(),
      "solver returned an infeasible selection: " << checkMatching(problem, result.selectedEdges));
    QL_ASSERT(result.objective <= result.baseComplexObjective + 1e-9 * std::max(1.0,
                std::abs(result.baseComplexObjective)),
      "solver returned " << result.objective << ", worse than B's " << result.baseComplexObjective);
  }
  if (result.status == SolveStatus::Failed && result.selectedEdges.empty())
  {
    result.selectedEdges = base; // a failed engine still leaves the user B
    result.objective = matchingWeight(problem, base);
  }
  result.lowerBound = std::min(result.lowerBound, result.objective);
  result.gap = (result.objective - result.lowerBound) / std::max(1.0, std::abs(result.objective));
  result.solveSeconds = deadline.elapsed();
  return result;
}

} // namespace ql
