#ifndef QL_MATCHING_ENGINES_H
#define QL_MATCHING_ENGINES_H

// The engines behind solveConstrainedMatching (DESIGN §5) and what they share. Internal to the
// core: include ConstrainedMatching.h instead.

#include "Matching/ConstrainedMatching.h"
#include "Matching/MatchingProblem.h"
#include "Matching/MipSolver.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <unordered_set>
#include <utility>
#include <vector>

namespace ql
{
namespace detail
{

/// Wall-clock budget of one solve, and the caller's progress/abort callback
/// (MatchingOptions::progress): expired() once the time is up or the callback said stop.
/// The engines note() their incumbent and bound as they improve; the callback gets them with
/// the time used. note() is thread-safe (the portfolio's two searches share one Deadline).
class Deadline
{
public:
  using Clock = std::chrono::steady_clock;
  using Progress = std::function<bool(const MatchingProgress&)>;
  Deadline(Clock::time_point start, double seconds, Progress progress = Progress())
    : start_(start)
    , seconds_(seconds)
    , progress_(std::move(progress))
    , lastReport_(start - std::chrono::seconds(1)) // ask at the first check
  {
  }
  Deadline(const Deadline&) = delete;
  Deadline& operator=(const Deadline&) = delete;
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double remaining() const { return seconds_ - elapsed(); }
  bool expired() const { return remaining() <= 0.0 || aborted(); }
  /// The callback said stop. It is asked at the first check, then at most every 0.1 s
  /// (expired() sits in hot loops).
  bool aborted() const
  {
    if (aborted_ || !progress_)
      return aborted_;
    const Clock::time_point now = Clock::now();
    if (now - lastReport_ >= std::chrono::milliseconds(100))
    {
      lastReport_ = now;
      MatchingProgress report;
      report.timeUsed = std::min(
        1.0, seconds_ > 0 ? std::chrono::duration<double>(now - start_).count() / seconds_ : 1.0);
      figures(report.incumbent, report.bound);
      aborted_ = !progress_(report);
    }
    return aborted_;
  }
  /// A feasible objective and a lower bound of the problem being solved (either may be
  /// ±infinity: not known); the reports carry the best of each so far.
  void note(double incumbent, double bound) const
  {
    if (!progress_)
      return;
    std::lock_guard<std::mutex> lock(figuresMutex_);
    incumbent_ = std::min(incumbent_, incumbent);
    bound_ = std::max(bound_, bound);
  }
  /// The part of the whole problem solved apart from what note() speaks of (other components:
  /// their objective and bound; NaN bound while one of them has none). Forgets the notes.
  void setOffset(double incumbent, double bound) const
  {
    std::lock_guard<std::mutex> lock(figuresMutex_);
    offsetIncumbent_ = incumbent;
    offsetBound_ = bound;
    incumbent_ = std::numeric_limits<double>::infinity();
    bound_ = -std::numeric_limits<double>::infinity();
  }

private:
  void figures(double& incumbent, double& bound) const
  {
    std::lock_guard<std::mutex> lock(figuresMutex_);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    incumbent = std::isfinite(incumbent_) ? offsetIncumbent_ + incumbent_ : nan;
    bound = std::isfinite(bound_) ? offsetBound_ + bound_ : nan;
  }

  Clock::time_point start_;
  double seconds_;
  Progress progress_;
  mutable Clock::time_point lastReport_;
  mutable bool aborted_ = false;
  mutable std::mutex figuresMutex_;
  mutable double incumbent_ = std::numeric_limits<double>::infinity();
  mutable double bound_ = -std::numeric_limits<double>::infinity();
  mutable double offsetIncumbent_ = 0.0;
  mutable double offsetBound_ = 0.0;
};

/// The conflict pairs found so far by `conflictsAmong` (the lazy rows of DESIGN §5), each once,
/// in discovery order, with per-edge partner lists.
class ConflictStore
{
public:
  explicit ConflictStore(int numberOfEdges)
    : partners_(numberOfEdges)
  {
  }
  /// Adds the pairs not seen before; returns how many were new. Pairs are normalised to e < f.
  int add(const ConflictPairs& pairs)
  {
    int added = 0;
    for (auto [e, f] : pairs)
    {
      if (e == f)
      {
        continue;
      }
      if (e > f)
      {
        std::swap(e, f);
      }
      const std::uint64_t key = (static_cast<std::uint64_t>(e) << 32) | static_cast<unsigned>(f);
      if (seen_.insert(key).second)
      {
        pairs_.emplace_back(e, f);
        partners_[e].push_back(f);
        partners_[f].push_back(e);
        ++added;
      }
    }
    return added;
  }
  const ConflictPairs& pairs() const { return pairs_; }
  const std::vector<int>& partners(int e) const { return partners_[e]; }
  int size() const { return static_cast<int>(pairs_.size()); }

private:
  ConflictPairs pairs_;
  std::vector<std::vector<int>> partners_;
  std::unordered_set<std::uint64_t> seen_;
};

/// A feasible solution of P1 and its objective.
struct Incumbent
{
  std::vector<int> edges; ///< sorted
  double objective = 0.0;
};

/// B, the base complex's edges (baseComplexEdges) and their weight: the start of every search.
Incumbent baseComplexIncumbent(const MatchingProblem& problem);

/// Edges the tree's root fixed to 0 by reduced costs against its incumbent (valid for every
/// solution better than it), and a lower bound on every solution that selects a fixed edge.
struct EdgeFixings
{
  std::vector<char> allowed; ///< per edge, 0 = fixed to 0; empty = nothing fixed
  double bound = std::numeric_limits<double>::infinity();
};

/// The best solution of two searches running side by side (the portfolio: the tree on one
/// thread, CBC on the other), and the flag that stops both once one has a proof. Thread-safe.
/// As a MipMonitor it speaks in column values (one per edge, 1 = selected).
class SharedIncumbent final : public MipMonitor
{
public:
  /// `abortWatch`: a deadline whose expiry or progress callback also stops the search (read from
  /// one thread only: Deadline is not thread-safe).
  SharedIncumbent(const MatchingProblem& problem,
    const Incumbent& start,
    const Deadline* abortWatch = nullptr);
  /// Keeps `candidate` when it is better than the best so far; true if it was.
  bool offer(const Incumbent& candidate);
  /// Copies the best solution into `into` when it is better than `objective`; true if it was.
  bool fetchBetter(double objective, Incumbent& into);
  Incumbent best();
  void requestStop() { stop_ = true; }
  /// The tree's root (relaxation and first dive) is done: its incumbent is a good MIP start.
  /// `conflictFreeBound`: the root relaxation's value, a lower bound on the optimum.
  void markRootDone(double conflictFreeBound)
  {
    rootBound_ = conflictFreeBound;
    rootDone_ = true;
  }
  bool rootDone() const { return rootDone_; }
  /// The bound given to markRootDone (read after rootDone()).
  double rootBound() const { return rootBound_; }
  bool stopRequested() override
  {
    return stop_ || (abortWatch_ != nullptr && abortWatch_->expired());
  }
  void solutionFound(const std::vector<double>& values, double objective) override;
  /// Passed on to the abort watch's progress figures, capped by capBound's value.
  void boundFound(double bound) override
  {
    if (abortWatch_ != nullptr)
      abortWatch_->note(std::numeric_limits<double>::infinity(), std::min(bound, boundCap_));
  }
  /// The solver's bound covers only its allowed columns: a solution with a fixed one costs at
  /// least `bound` (EdgeFixings::bound), so the whole problem's bound is the lower of the two.
  void capBound(double bound) { boundCap_ = bound; }
  bool betterSolution(double objective, std::vector<double>& values, double& found) override;

private:
  const MatchingProblem& problem_;
  const Deadline* abortWatch_;
  std::mutex mutex_;
  Incumbent best_;
  std::atomic<double> bestObjective_;
  std::atomic<bool> stop_{ false };
  std::atomic<bool> rootDone_{ false };
  double boundCap_ = std::numeric_limits<double>::infinity();
  std::atomic<double> rootBound_{ -std::numeric_limits<double>::infinity() };
};

/// Per edge of `numberOfEdges`, its partners in `pairs` (both ends of each pair), in the pairs'
/// order.
std::vector<std::vector<int>> partnerLists(const ConflictPairs& pairs, std::size_t numberOfEdges);

/// A sub-problem's oracles from its own list of every pair. `conflictsAmong` answers from
/// partner lists (the global oracle costs O(mesh) per call, which thousands of small components
/// multiply: 6 s instead of 0.3 s on qm_hedgehog_spikes).
void attachPairOracles(const std::shared_ptr<ConflictPairs>& pairs, MatchingProblem& sub);

/// Engine 1: best-first branch-and-bound on LEMON matchings. Precondition: the problem passed
/// checkMatchingProblem and B passed checkMatching. With `shared`, it trades incumbents with a
/// search beside it and stops (status TimeLimit, its bound kept) when that one asks. It stops the
/// same way after `maximumMatchings` LEMON solves (< 0: no budget).
MatchingResult solveByBranchAndBound(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  SharedIncumbent* shared = nullptr,
  long long maximumMatchings = -1,
  EdgeFixings* fixings = nullptr);

/// The root of engine 1 without the tree: the conflict-free bound, then dives (forbid one edge of
/// every violated pair, re-solve) for a feasible solution at least as good as `start`. Fills
/// `conflicts` with what the oracle reported. Returns the best solution found.
Incumbent diveForIncumbent(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  const Incumbent& start,
  ConflictStore& conflicts,
  double& rootBound);

/// Engine 2: CBC in an outer row-generation loop (CbcLazyCliques) or with every pair up front
/// (CbcAllPairs). Same preconditions.
/// `cliqueRowsOfAllPairs`: with CbcAllPairs, the pairs go in as the rows of a clique cover
/// (CliqueCover.h) instead of one row each: the same integer points, a tighter and smaller LP.
/// `monitor`: polled by CBC between nodes (see MipMonitor). `fixings`: columns fixed to 0 (their
/// pairs leave the model); the bound returned is then min(CBC's, fixings->bound).
/// `monitorStopsAtDeadline`: the monitor stops CBC once `deadline` expires, so CBC may preprocess
/// a model of at most MatchingOptions::cbcPreprocessMaximumRows conflict rows
/// (MipSolver::setPreprocessing). `cliqueModelTuning`: clique rows get MipSolver's tuning for a
/// good start (false: CBC's defaults on them).
MatchingResult solveByMip(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  bool cliqueRowsOfAllPairs = false,
  MipMonitor* monitor = nullptr,
  const EdgeFixings* fixings = nullptr,
  bool monitorStopsAtDeadline = false,
  bool cliqueModelTuning = true);

/// The tree's share of a one-thread default solve (MatchingOptions::cbcFallback): LEMON
/// matchings, fewer when each is large.
long long treeMatchingBudget(const MatchingProblem& problem, const MatchingOptions& options);

/// The one-thread hand-over: CBC on the clique-covered pairs for the rest of the time, from the
/// tree's selection (`tree`, status TimeLimit) and without the edges `fixings` fixed to 0.
/// Returns the better selection of both, the better bound, Optimal when CBC proved it.
MatchingResult continueWithCbc(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  const MatchingResult& tree,
  const EdgeFixings& fixings);

/// The default engine (LemonBranchAndBound with allConflicts): on two threads the tree and CBC
/// on the clique-covered pairs side by side, first proof wins; on one thread the tree for a
/// short share of the time, then CBC for the rest (MatchingOptions::cbcFallback).
MatchingResult solveByPortfolio(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline);

} // namespace detail
} // namespace ql

#endif
