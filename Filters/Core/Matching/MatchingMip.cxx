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
#include <memory>
#include <sstream>
#include <string>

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

/// True when `bound` proves `objective` optimal (within the relative gap; by at least 1 less when
/// every weight is an integer, as the branch-and-bound prunes).
bool gapClosed(const MatchingProblem& problem, double bound, double objective, double relativeGap)
{
  const bool integral = std::all_of(problem.edges.begin(),
    problem.edges.end(),
    [](const MatchingEdge& edge)
    { return std::abs(edge.weight - std::round(edge.weight)) <= 1e-9; });
  const double scale = std::max(1.0, std::abs(objective));
  const double slack = std::max(relativeGap * scale, integral ? 1.0 - 1e-6 : 1e-9 * scale);
  return std::isfinite(bound) && bound > objective - slack;
}

/// Engine 2's solve, step by step: the start, the columns left by the tree's fixings, the rounds
/// of CBC (each adding the conflicts its solution violates), the result.
class MipRounds
{
public:
  MipRounds(const MatchingProblem& problem,
    const MatchingOptions& options,
    const Deadline& deadline,
    MipMonitor* monitor,
    bool cliqueRowsOfAllPairs)
    : problem_(problem)
    , options_(options)
    , deadline_(deadline)
    , monitor_(monitor)
    , allPairs_(options.strategy == SolverStrategy::CbcAllPairs)
    , pairRows_(allPairs_ && !cliqueRowsOfAllPairs)
    , conflicts_(static_cast<int>(problem.edges.size()))
    , allowed_(problem.edges.size(), 1)
  {
    best_ = baseComplexIncumbent(problem);
    baseObjective_ = best_.objective;
  }

  //----------------------------------------------------------------------------------------------
  /// The MIP start and the conflict-free bound from engine 1's root and dives (its oracle answers
  /// are the first lazy rows), or the best of the search beside (or before) this one.
  void start()
  {
    if (monitor_ == nullptr)
    {
      best_ = diveForIncumbent(problem_, options_, deadline_, best_, conflicts_, lowerBound_);
    }
    else
    {
      std::vector<double> values;
      double found = 0.0;
      if (monitor_->betterSolution(best_.objective, values, found))
      {
        best_.edges = edgesAtOne(values, static_cast<int>(problem_.edges.size()));
        best_.objective = matchingWeight(problem_, best_.edges);
      }
    }
    if (allPairs_)
    {
      QL_ASSERT(static_cast<bool>(problem_.allConflicts), "CbcAllPairs needs allConflicts");
      conflicts_.add(problem_.allConflicts());
    }
    if (best_.objective <= lowerBound_)
    {
      // The dive reached the conflict-free bound (always so without edges): nothing for CBC.
      status_ = SolveStatus::Optimal;
      why_.clear();
    }
  }

  /// Columns fixed to 0 by the tree's reduced costs, except those the start selects (a start
  /// found after the fixing may, within the fixing's tolerance).
  void fixColumns(const EdgeFixings* fixings)
  {
    if (fixings != nullptr && fixings->allowed.size() == problem_.edges.size())
    {
      allowed_ = fixings->allowed;
      fixedBound_ = fixings->bound;
      for (int e : best_.edges)
      {
        allowed_[e] = 1;
      }
    }
  }

  //----------------------------------------------------------------------------------------------
  /// CBC rounds until a conflict-free solution is proven optimal, the time is up or CBC stops.
  /// `mayPreprocess`: the monitor stops CBC at the deadline (MatchingEngines.h). Clique rows get
  /// MipSolver's tuning as setCliqueTuning said.
  void run(bool mayPreprocess)
  {
    while (status_ == SolveStatus::TimeLimit && !deadline_.expired())
    {
      ++rounds_;
      const std::vector<std::vector<int>> rows =
        conflictRows(problem_, conflicts_, pairRows_, allowed_);
      rowsUsed_ = static_cast<int>(rows.size());
      // Preprocessing pays on small models whose cliques are small (MatchingOptions).
      preprocessed_ = mayPreprocess && monitor_ != nullptr &&
        rowsUsed_ <= options_.cbcPreprocessMaximumRows &&
        rowsUsed_ >= options_.cbcPreprocessMinimumRowShare * static_cast<double>(conflicts_.size());
      const bool tuned = cliqueTuning_ && !pairRows_;
      // CBC's defaults and its preprocessing: the root alone first, which may close the gap
      // without paying for the preprocessing (MatchingOptions::rootCutPassesBeforePreprocessing).
      if (preprocessed_ && !tuned && allPairs_ && options_.rootCutPassesBeforePreprocessing > 0)
      {
        rootFirst_ = true;
        if (!solveRound(rows, false, tuned, options_.rootCutPassesBeforePreprocessing))
        {
          break;
        }
        if (status_ != SolveStatus::TimeLimit || deadline_.expired())
        {
          break;
        }
      }
      if (!solveRound(rows, preprocessed_, tuned, 0))
      {
        break;
      }
    }
  }

  //----------------------------------------------------------------------------------------------
  MatchingResult result() const
  {
    MatchingResult result;
    result.baseComplexObjective = baseObjective_;
    // A solution with a fixed edge costs at least fixedBound (at least the start's objective, up
    // to the tolerance of the fixing): the proof covers them when the optimum found is no worse.
    double lowerBound = std::min(lowerBound_, fixedBound_);
    SolveStatus status = status_;
    std::string why = why_;
    if (status == SolveStatus::Optimal &&
      fixedBound_ < best_.objective -
          std::max(options_.relativeGap, 1e-9) * std::max(1.0, std::abs(best_.objective)))
    {
      status = SolveStatus::TimeLimit;
      why = "a region fixed by reduced costs is not covered by the proof";
    }
    result.status = status;
    result.selectedEdges = best_.edges;
    result.objective = best_.objective;
    if (status == SolveStatus::Optimal)
    {
      const double scale = std::max(1.0, std::abs(best_.objective));
      lowerBound = std::max(lowerBound, best_.objective - options_.relativeGap * scale);
    }
    result.lowerBound = std::min(lowerBound, best_.objective);
    result.conflictRowsUsed = rowsUsed_;
    result.conflictPairsFound = conflicts_.size();
    result.iterations = rounds_;
    std::ostringstream message;
    message << (why.empty() ? "optimal" : why) << " after " << rounds_ << " CBC rounds, "
            << rowsUsed_
            << (pairRows_          ? " pair rows"
                   : cliqueTuning_ ? " clique rows"
                                   : " clique rows with CBC's defaults")
            << " for " << conflicts_.size() << " conflict pairs"
            << (rootFirst_ ? (preprocessedRan_ ? ", root first, then preprocessed" : ", root first")
                   : preprocessed_ ? ", preprocessed"
                                   : "");
    result.message = message.str();
    return result;
  }

  void setCliqueTuning(bool on) { cliqueTuning_ = on; }

private:
  //----------------------------------------------------------------------------------------------
  /// One CBC solve of `rows` from the best start; false when the rounds must stop (a failure, or
  /// no solution).
  bool solveRound(const std::vector<std::vector<int>>& rows,
    bool preprocess,
    bool tuned,
    int rootCutPasses)
  {
    std::unique_ptr<MipSolver> solver = makeCbcMipSolver();
    buildModel(*solver, problem_, rows, best_.edges, allowed_);
    solver->setTimeLimit(deadline_.remaining());
    solver->setNodeLimit(options_.maxNodes);
    solver->setThreads(options_.threads, options_.deterministic);
    solver->setRelativeGap(options_.relativeGap);
    solver->setMonitor(monitor_);
    solver->setCliqueModelTuning(tuned);
    solver->setPreprocessing(preprocess);
    solver->setRootOnly(rootCutPasses);
    preprocessedRan_ = preprocessedRan_ || preprocess;
    const MipStatus mipStatus = solver->solve();
    if (mipStatus == MipStatus::Failed || mipStatus == MipStatus::Infeasible)
    {
      // The start B satisfies every row, so neither should happen.
      status_ = SolveStatus::Failed;
      why_ =
        mipStatus == MipStatus::Failed ? "CBC failed" : "CBC reports the relaxation infeasible";
      return false;
    }
    lowerBound_ = std::max(lowerBound_, roundBound(*solver, mipStatus));
    if (mipStatus == MipStatus::NoSolution)
    {
      return false;
    }
    const std::vector<int> selected =
      edgesAtOne(solver->solution(), static_cast<int>(problem_.edges.size()));
    const ConflictPairs violated = problem_.conflictsAmong(selected);
    if (violated.empty())
    {
      QL_ASSERT(checkMatching(problem_, selected).empty(),
        "CBC solution is not a matching: " << checkMatching(problem_, selected));
      const double objective = matchingWeight(problem_, selected);
      if (objective < best_.objective)
      {
        best_.edges = selected;
        best_.objective = objective;
      }
      // A root stopped by its node limit may still have closed the gap (run starts a root-only
      // solve only with every pair in the model).
      const bool proven = mipStatus == MipStatus::Optimal ||
        (rootCutPasses > 0 &&
          gapClosed(problem_, solver->bestBound(), best_.objective, options_.relativeGap));
      if (proven)
      {
        status_ = SolveStatus::Optimal;
        why_.clear();
      }
      // A root-only solve not proven hands on to the full solve of the same round.
      return rootCutPasses > 0 && !proven;
    }
    const int added = conflicts_.add(violated);
    QL_ASSERT(added > 0, "CBC selected a conflicting pair that is already a row");
    // The node budget struck: no further round (as when the clock has run out).
    return mipStatus == MipStatus::Optimal || options_.maxNodes <= 0;
  }

  const MatchingProblem& problem_;
  const MatchingOptions& options_;
  const Deadline& deadline_;
  MipMonitor* monitor_;
  const bool allPairs_;
  const bool pairRows_; ///< one row per pair (CbcAllPairs as the comparison model)
  ConflictStore conflicts_;
  std::vector<char> allowed_;
  Incumbent best_;
  double baseObjective_ = 0.0;
  double lowerBound_ = -kInfinity;
  double fixedBound_ = kInfinity;
  SolveStatus status_ = SolveStatus::TimeLimit;
  std::string why_ = "time or node limit before the MIP finished";
  int rounds_ = 0;
  int rowsUsed_ = 0;
  bool preprocessed_ = false;
  bool preprocessedRan_ = false;
  bool rootFirst_ = false;
  bool cliqueTuning_ = true;
};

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
  MipRounds rounds(problem, options, deadline, monitor, cliqueRowsOfAllPairs);
  rounds.setCliqueTuning(cliqueModelTuning);
  rounds.start();
  rounds.fixColumns(fixings);
  rounds.run(monitorStopsAtDeadline);
  return rounds.result();
}

} // namespace detail
} // namespace ql
