// The default engine of P1 (DESIGN §5) when every conflict pair is listed: the LEMON tree and
// CBC on the clique-covered pairs, one after the other (CBC on MatchingOptions::threads), or side
// by side on two threads with MatchingOptions::sideBySide (first proof wins, incumbents shared
// both ways).

#include "Matching/CliqueCover.h"
#include "Matching/MatchingCheck.h"
#include "Matching/MatchingEngines.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

namespace ql
{
namespace detail
{

//------------------------------------------------------------------------------------------------
SharedIncumbent::SharedIncumbent(const MatchingProblem& problem,
  const Incumbent& start,
  const Deadline* abortWatch)
  : problem_(problem)
  , abortWatch_(abortWatch)
  , best_(start)
  , bestObjective_(start.objective)
{
}

//------------------------------------------------------------------------------------------------
bool SharedIncumbent::offer(const Incumbent& candidate)
{
  if (candidate.objective >= bestObjective_)
  {
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (candidate.objective >= best_.objective)
  {
    return false;
  }
  best_ = candidate;
  bestObjective_ = candidate.objective;
  if (abortWatch_ != nullptr)
  {
    abortWatch_->note(candidate.objective, -std::numeric_limits<double>::infinity());
  }
  return true;
}

//------------------------------------------------------------------------------------------------
bool SharedIncumbent::fetchBetter(double objective, Incumbent& into)
{
  if (bestObjective_ >= objective)
  {
    return false; // the common case, without the lock
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (best_.objective >= objective)
  {
    return false;
  }
  into = best_;
  return true;
}

//------------------------------------------------------------------------------------------------
Incumbent SharedIncumbent::best()
{
  std::lock_guard<std::mutex> lock(mutex_);
  return best_;
}

//------------------------------------------------------------------------------------------------
void SharedIncumbent::solutionFound(const std::vector<double>& values, double objective)
{
  if (objective >= bestObjective_)
  {
    return;
  }
  Incumbent candidate;
  for (int e = 0; e < static_cast<int>(values.size()); ++e)
  {
    if (values[e] > 0.5)
    {
      candidate.edges.push_back(e);
    }
  }
  // CBC's rows are the whole of P1, but take nothing on trust: the certificate decides.
  candidate.objective = matchingWeight(problem_, candidate.edges);
  if (checkMatching(problem_, candidate.edges).empty())
  {
    offer(candidate);
  }
}

//------------------------------------------------------------------------------------------------
bool SharedIncumbent::betterSolution(double objective, std::vector<double>& values, double& found)
{
  Incumbent better;
  if (!fetchBetter(objective, better))
  {
    return false;
  }
  values.assign(problem_.edges.size(), 0.0);
  for (int e : better.edges)
  {
    values[e] = 1.0;
  }
  found = better.objective;
  return true;
}

namespace
{

//------------------------------------------------------------------------------------------------
/// One result from the two searches' results: the best selection, the better bound, Optimal
/// when either proved it.
MatchingResult combine(const MatchingResult& tree, const MatchingResult& mip, const char* how)
{
  const bool mipUsable = mip.status != SolveStatus::Failed && !mip.selectedEdges.empty();
  MatchingResult best = mipUsable && mip.objective < tree.objective ? mip : tree;
  best.baseComplexObjective = tree.baseComplexObjective;
  best.lowerBound = mipUsable ? std::max(tree.lowerBound, mip.lowerBound) : tree.lowerBound;
  const bool proven =
    tree.status == SolveStatus::Optimal || (mipUsable && mip.status == SolveStatus::Optimal);
  best.status = proven ? SolveStatus::Optimal : SolveStatus::TimeLimit;
  if (proven)
  {
    // The prover's bound holds for the best of both selections, which is at most its own.
    best.lowerBound = std::max(
      best.lowerBound, tree.status == SolveStatus::Optimal ? tree.lowerBound : mip.lowerBound);
  }
  best.iterations = tree.iterations + mip.iterations;
  best.conflictRowsUsed = std::max(tree.conflictRowsUsed, mip.conflictRowsUsed);
  best.conflictPairsFound = std::max(tree.conflictPairsFound, mip.conflictPairsFound);
  best.message = std::string(how) + "; tree: " + tree.message + "; CBC: " + mip.message;
  return best;
}

//------------------------------------------------------------------------------------------------
MatchingResult solveSideBySide(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline)
{
  const Incumbent base = baseComplexIncumbent(problem);
  SharedIncumbent shared(problem, base);
  MatchingOptions mipOptions = options;
  mipOptions.strategy = SolverStrategy::CbcAllPairs;
  mipOptions.threads = 1; // the other core runs the tree
  MatchingResult mip;
  // A negative delay: CBC always runs, the tree's end does not stop it before it has started
  // (MatchingOptions::cbcStartDelaySeconds).
  const bool cbcAlwaysRuns = options.cbcStartDelaySeconds < 0.0;
  std::atomic<bool> cbcStarted{ false };
  std::thread cbc(
    [&]()
    {
      // Most instances take the tree a few milliseconds: CBC starts only when it is still busy,
      // and from the tree's first dive (a poor start costs CBC seconds of heuristics).
      const Deadline delay(Deadline::Clock::now(), std::max(0.0, options.cbcStartDelaySeconds));
      while (
        (!delay.expired() || !shared.rootDone()) && !shared.stopRequested() && !deadline.expired())
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      cbcStarted = true;
      if (shared.stopRequested())
      {
        mip.status = SolveStatus::Failed;
        mip.message = "not started: the tree finished first";
        return;
      }
      // A root dive far above the conflict-free bound is a poor start: CBC's cuts and heuristics
      // (on the clique rows, or one row per pair), unless the cliques are large (as on one
      // thread, MatchingOptions::poorStartCliqueRows).
      bool tuned = true;
      if (shared.rootDone())
      {
        const double start = shared.best().objective;
        const double pairs = static_cast<double>(problem.allConflicts().size());
        const bool poor =
          start - shared.rootBound() > options.hopelessRootGap * std::max(1.0, std::abs(start));
        tuned = !poor ||
          static_cast<double>(coverConflictsByCliques(problem, problem.allConflicts()).size()) <=
            options.largeCliqueRowShare * pairs;
      }
      mip = solveByMip(problem,
        mipOptions,
        deadline,
        tuned || options.poorStartCliqueRows,
        &shared,
        nullptr,
        false,
        tuned);
      if (mip.status == SolveStatus::Optimal)
      {
        shared.requestStop();
      }
    });
  MatchingResult tree = solveByBranchAndBound(problem, options, deadline, &shared);
  while (cbcAlwaysRuns && !cbcStarted && !deadline.expired())
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  shared.requestStop();
  cbc.join();
  // Each side's selection may be older than the shared best: return the shared best.
  MatchingResult result = combine(tree, mip, "tree and CBC side by side");
  const Incumbent best = shared.best();
  if (best.objective < result.objective)
  {
    result.selectedEdges = best.edges;
    result.objective = best.objective;
  }
  return result;
}

//------------------------------------------------------------------------------------------------
MatchingResult solveOneAfterTheOther(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline)
{
  EdgeFixings fixings;
  MatchingResult first = solveByBranchAndBound(
    problem, options, deadline, nullptr, treeMatchingBudget(problem, options), &fixings);
  if (first.status != SolveStatus::TimeLimit ||
    deadline.remaining() < options.fallbackMinimumSeconds)
  {
    return first;
  }
  return continueWithCbc(problem, options, deadline, first, fixings);
}

} // namespace

//------------------------------------------------------------------------------------------------
long long treeMatchingBudget(const MatchingProblem& problem, const MatchingOptions& options)
{
  // A number of matchings, fewer when each is large.
  const long long byWork = static_cast<long long>(
    options.branchAndBoundMatchingWork / std::max<std::size_t>(1, problem.edges.size()));
  return std::min(options.branchAndBoundMaximumMatchings, byWork);
}

//------------------------------------------------------------------------------------------------
MatchingResult continueWithCbc(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  const MatchingResult& tree,
  const EdgeFixings& fixings)
{
  MatchingOptions second = options;
  second.strategy = SolverStrategy::CbcAllPairs;
  Incumbent start;
  start.edges = tree.selectedEdges;
  start.objective = tree.objective;
  // Hands the tree's incumbent to CBC as its start, and the caller's abort to CBC's events.
  SharedIncumbent shared(problem, start, &deadline);
  shared.capBound(fixings.bound);
  deadline.note(tree.objective, tree.lowerBound);
  // A poor start: the plain pair model with CBC's heuristics (MatchingOptions::poorStartGap).
  const double startGap =
    (tree.objective - tree.lowerBound) / std::max(1.0, std::abs(tree.objective));
  // Unless the cliques are large: their LP is then far tighter than the pairs' (torus_f30000 at
  // ε = 0: 2 223 clique rows for 15 487 pairs, 1.6 s tuned, 11 s on the pair model).
  const bool largeCliques = tree.conflictRowsUsed > 0 &&
    tree.conflictRowsUsed <= options.largeCliqueRowShare * tree.conflictPairsFound;
  const bool goodStart = startGap <= options.poorStartGap;
  const bool cliqueModel = goodStart || largeCliques || options.poorStartCliqueRows;
  // `shared` watches the deadline: CBC may preprocess (MatchingOptions::cbcPreprocessMaximumRows).
  const MatchingResult mip = solveByMip(
    problem, second, deadline, cliqueModel, &shared, &fixings, true, goodStart || largeCliques);
  return combine(tree, mip, "tree, then CBC");
}

//------------------------------------------------------------------------------------------------
MatchingResult solveByPortfolio(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline)
{
  const bool withCbc = options.cbcFallback && problem.allConflicts &&
    static_cast<long long>(problem.allConflicts().size()) <= options.fallbackMaximumPairs;
  if (!withCbc)
  {
    return solveByBranchAndBound(problem, options, deadline);
  }
  return options.threads >= 2 && options.sideBySide
    ? solveSideBySide(problem, options, deadline)
    : solveOneAfterTheOther(problem, options, deadline);
}

} // namespace detail
} // namespace ql
