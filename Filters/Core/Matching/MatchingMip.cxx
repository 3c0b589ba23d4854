// Engine 2 of P1 (DESIGN §5): the binary program in CBC (through MipSolver), with the conflicts
// found so far as clique rows and an outer row-generation loop (solve, ask the oracle about the
// solution, add what it violates, solve again), or every pair up front for comparison.

#include "Common/Assert.h"
#include "Matching/CliqueCover.h"
#include "Matching/MatchingCheck.h"
#include "Matching/MatchingEngines.h"
#include "Matching/MipSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ql
{
namespace detail
{
namespace
{

constexpr double kInfinity = std::numeric_limits<double>::infinity();

//------------------------------------------------------------------------------------------------
/// Degree rows, conflict rows (each a set with Σ x <= 1) and no-good rows; returns the number of
/// conflict rows added.
int buildModel(MipSolver& solver,
  const MatchingProblem& problem,
  const std::vector<std::vector<int>>& conflictRows,
  const std::vector<int>& start,
  const std::vector<char>& allowed)
{
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  std::vector<std::vector<int>> incident(problem.numberOfNodes);
  for (int e = 0; e < numberOfEdges; ++e)
  {
    solver.addColumn(problem.edges[e].weight, 0.0, allowed[e] ? 1.0 : 0.0, true);
    incident[problem.edges[e].u].push_back(e);
    incident[problem.edges[e].v].push_back(e);
  }
  for (int p = 0; p < problem.numberOfNodes; ++p)
  {
    const bool isVirtual = problem.isVirtualNode[p] != 0;
    if (incident[p].empty() && isVirtual)
    {
      continue;
    }
    solver.addRow(
      incident[p], std::vector<double>(incident[p].size(), 1.0), isVirtual ? -kInfinity : 1.0, 1.0);
  }
  for (const std::vector<int>& row : conflictRows)
  {
    solver.addRow(row, std::vector<double>(row.size(), 1.0), -kInfinity, 1.0);
  }
  for (const std::vector<int>& row : problem.noGoods)
  {
    solver.addRow(
      row, std::vector<double>(row.size(), 1.0), -kInfinity, static_cast<double>(row.size()) - 1.0);
  }
  std::vector<double> values(numberOfEdges, 0.0);
  for (int e : start)
  {
    values[e] = 1.0;
  }
  solver.setMipStart(values);
  return static_cast<int>(conflictRows.size());
}

//------------------------------------------------------------------------------------------------
/// This round's conflict rows: every pair found so far, or a clique cover of them.
/// Pairs with an edge fixed to 0 are left out (the column bound already keeps them apart).
std::vector<std::vector<int>> conflictRows(const MatchingProblem& problem,
  const ConflictStore& conflicts,
  bool allPairs,
  const std::vector<char>& allowed)
{
  ConflictPairs pairs;
  pairs.reserve(conflicts.pairs().size());
  for (const auto& [e, f] : conflicts.pairs())
  {
    if (allowed[e] && allowed[f])
    {
      pairs.emplace_back(e, f);
    }
  }
  if (!allPairs)
  {
    return coverConflictsByCliques(problem, pairs);
  }
  std::vector<std::vector<int>> rows;
  for (const auto& [e, f] : pairs)
  {
    rows.push_back({ e, f });
  }
  return rows;
}

/// The lower bound on P1 that a round proves: each round's model is a relaxation of P1, so its
/// bound is valid for P1 (-infinity when the round proved none).
double roundBound(const MipSolver& solver, MipStatus status)
{
  if (status == MipStatus::Optimal)
  {
    return std::min(solver.bestBound(), solver.objective());
  }
  return std::isfinite(solver.bestBound()) ? solver.bestBound() : -kInfinity;
}

/// The edges a MIP solution selects (binary columns, read with a tolerance).
std::vector<int> edgesAtOne(const std::vector<double>& values, int numberOfEdges)
{
  std::vector<int> selected;
  for (int e = 0; e < numberOfEdges; ++e)
  {
    if (values[e] > 0.5)
    {
      selected.push_back(e);
    }
  }
  return selected;
}

} // namespace

//------------------------------------------------------------------------------------------------
MatchingResult solveByMip(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  bool cliqueRowsOfAllPairs,
  MipMonitor* monitor,
  const EdgeFixings* fixings,
  bool monitorStopsAtDeadline,
  bool cliqueModelTuning)
{
  MatchingResult result;
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  const bool allPairs = options.strategy == SolverStrategy::CbcAllPairs;
  ConflictStore conflicts(numberOfEdges);

  Incumbent best;
  best.edges = baseComplexEdges(problem);
  best.objective = matchingWeight(problem, best.edges);
  result.baseComplexObjective = best.objective;

  // The MIP start and the conflict-free bound come from engine 1's root and dives; its oracle
  // answers are the first lazy rows.
  double lowerBound = -kInfinity;
  if (monitor == nullptr)
  {
    best = diveForIncumbent(problem, options, deadline, best, conflicts, lowerBound);
  }
  else
  {
    // The tree beside (or before) this search has dived already: start from its best.
    std::vector<double> values;
    double found = 0.0;
    if (monitor->betterSolution(best.objective, values, found))
    {
      best.edges.clear();
      for (int e = 0; e < numberOfEdges; ++e)
      {
        if (values[e] > 0.5)
        {
          best.edges.push_back(e);
        }
      }
      best.objective = matchingWeight(problem, best.edges);
    }
  }
  if (allPairs)
  {
    QL_ASSERT(static_cast<bool>(problem.allConflicts), "CbcAllPairs needs allConflicts");
    conflicts.add(problem.allConflicts());
  }

  // Columns fixed to 0 by the tree's reduced costs, except those the start selects (a start
  // found after the fixing may, within the fixing's tolerance).
  std::vector<char> allowed(numberOfEdges, 1);
  double fixedBound = kInfinity;
  if (fixings != nullptr && static_cast<int>(fixings->allowed.size()) == numberOfEdges)
  {
    allowed = fixings->allowed;
    fixedBound = fixings->bound;
    for (int e : best.edges)
    {
      allowed[e] = 1;
    }
  }

  SolveStatus status = SolveStatus::TimeLimit;
  std::string why = "time or node limit before the MIP finished";
  int rounds = 0;
  int rowsUsed = 0;
  bool preprocessed = false;
  if (best.objective <= lowerBound)
  {
    // The dive reached the conflict-free bound (always so without edges): nothing for CBC.
    status = SolveStatus::Optimal;
    why.clear();
  }
  while (status == SolveStatus::TimeLimit && !deadline.expired())
  {
    ++rounds;
    std::unique_ptr<MipSolver> solver = makeCbcMipSolver();
    rowsUsed = buildModel(*solver,
      problem,
      conflictRows(problem, conflicts, allPairs && !cliqueRowsOfAllPairs, allowed),
      best.edges,
      allowed);
    solver->setTimeLimit(deadline.remaining());
    solver->setNodeLimit(options.maxNodes);
    solver->setThreads(options.threads, options.deterministic);
    solver->setRelativeGap(options.relativeGap);
    solver->setMonitor(monitor);
    solver->setCliqueModelTuning(cliqueModelTuning && !(allPairs && !cliqueRowsOfAllPairs));
    // Preprocessing pays on small models whose cliques are small (MatchingOptions).
    preprocessed = monitorStopsAtDeadline && monitor != nullptr &&
      rowsUsed <= options.cbcPreprocessMaximumRows &&
      rowsUsed >= options.cbcPreprocessMinimumRowShare * static_cast<double>(conflicts.size());
    solver->setPreprocessing(preprocessed);
    const MipStatus mipStatus = solver->solve();
    if (mipStatus == MipStatus::Failed || mipStatus == MipStatus::Infeasible)
    {
      // The start B satisfies every row, so neither should happen.
      status = SolveStatus::Failed;
      why = mipStatus == MipStatus::Failed ? "CBC failed" : "CBC reports the relaxation infeasible";
      break;
    }
    lowerBound = std::max(lowerBound, roundBound(*solver, mipStatus));
    if (mipStatus == MipStatus::NoSolution)
    {
      break;
    }
    const std::vector<int> selected = edgesAtOne(solver->solution(), numberOfEdges);
    const ConflictPairs violated = problem.conflictsAmong(selected);
    if (violated.empty())
    {
      QL_ASSERT(checkMatching(problem, selected).empty(),
        "CBC solution is not a matching: " << checkMatching(problem, selected));
      const double objective = matchingWeight(problem, selected);
      if (objective < best.objective)
      {
        best.edges = selected;
        best.objective = objective;
      }
      if (mipStatus == MipStatus::Optimal)
      {
        status = SolveStatus::Optimal;
        why.clear();
      }
      break;
    }
    const int added = conflicts.add(violated);
    QL_ASSERT(added > 0, "CBC selected a conflicting pair that is already a row");
    if (mipStatus != MipStatus::Optimal && options.maxNodes > 0)
    {
      break; // the node budget struck: no further round (as when the clock has run out)
    }
  }

  // A solution with a fixed edge costs at least fixedBound (at least the start's objective, up to
  // the tolerance of the fixing): the proof covers them when the optimum found is no worse.
  lowerBound = std::min(lowerBound, fixedBound);
  if (status == SolveStatus::Optimal &&
    fixedBound < best.objective -
        std::max(options.relativeGap, 1e-9) * std::max(1.0, std::abs(best.objective)))
  {
    status = SolveStatus::TimeLimit;
    why = "a region fixed by reduced costs is not covered by the proof";
  }
  result.status = status;
  result.selectedEdges = best.edges;
  result.objective = best.objective;
  if (status == SolveStatus::Optimal)
  {
    const double scale = std::max(1.0, std::abs(best.objective));
    lowerBound = std::max(lowerBound, best.objective - options.relativeGap * scale);
  }
  result.lowerBound = std::min(lowerBound, best.objective);
  result.conflictRowsUsed = rowsUsed;
  result.conflictPairsFound = conflicts.size();
  result.iterations = rounds;
  std::ostringstream message;
  message << (why.empty() ? "optimal" : why) << " after " << rounds << " CBC rounds, " << rowsUsed
          << (allPairs && !cliqueRowsOfAllPairs ? " pair rows"
                 : cliqueModelTuning            ? " clique rows"
                                                : " clique rows with CBC's defaults")
          << " for " << conflicts.size() << " conflict pairs"
          << (preprocessed ? ", preprocessed" : "");
  result.message = message.str();
  return result;
}

} // namespace detail
} // namespace ql
