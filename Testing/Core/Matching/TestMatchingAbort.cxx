// MatchingOptions::progress (STYLE's progress/abort hook): the callback is asked during a long
// solve, and a `false` from it stops the solve with status Aborted and a feasible selection no
// worse than B.
#include "Matching/ConstrainedMatching.h"
#include "Matching/MatchingCheck.h"
#include "MatchingProblemGenerators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
/// Crossing segments on a size × size grid. At 20, CBC all-pairs proves the optimum in ~5 s and
/// the default engine (probing, then the tree and CBC's root) in ~1 s; at 30 neither does within
/// a minute (QuadLayoutCompareEngines --crossing 30x30:5:1.4).
ql::MatchingProblem hardProblem(int size = 20)
{
  ql::CrossingSegmentsOptions instance;
  instance.columns = size;
  instance.rows = size;
  instance.radius = 5.0;
  instance.coneSlope = 1.4;
  return ql::makeCrossingSegmentsProblem(instance);
}
} // namespace

TEST(MatchingAbort, AbortedSolveKeepsAFeasibleSelectionNoWorseThanB)
{
  const ql::MatchingProblem problem =
    hardProblem(30); // the default engine proves the smaller one in ~1 s
  const double base = ql::matchingWeight(problem, ql::baseComplexEdges(problem));
  // The branch-and-bound (the default) asks between nodes; a running CBC solve is not
  // interrupted (MatchingOptions::progress), so CBC is left out of a test that must be quick.
  for (ql::SolverStrategy strategy : { ql::SolverStrategy::LemonBranchAndBound })
  {
    int calls = 0;
    ql::MatchingOptions options;
    options.strategy = strategy;
    options.timeLimitSeconds = 60.0;
    options.progress = [&calls](const ql::MatchingProgress& report)
    {
      EXPECT_GE(report.timeUsed, 0.0);
      EXPECT_LE(report.timeUsed, 1.0);
      return ++calls < 3; // stop at the third report (~0.3 s)
    };
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    SCOPED_TRACE(ql::toString(strategy) + std::string(": ") + result.message);
    EXPECT_EQ(result.status, ql::SolveStatus::Aborted);
    EXPECT_GE(calls, 3);
    EXPECT_EQ(ql::checkMatching(problem, result.selectedEdges), "");
    EXPECT_NEAR(result.objective, ql::matchingWeight(problem, result.selectedEdges), 1e-9);
    EXPECT_LE(result.objective, base + 1e-9);
    EXPECT_LE(result.lowerBound, result.objective + 1e-9);
    // Aborted, not TimeLimit: the callback's false stopped it before the 60 s limit (no wall-clock
    // bound here: at load 17 the solve up to the third report took 43 s of wall time).
  }
}

TEST(MatchingAbort, AbortStopsTheDefaultEnginesCbcStage)
{
  // One thread, no share for the tree: CBC (on the clique rows) runs almost the whole solve, and
  // the callback's false must stop it long before the time limit.
  const ql::MatchingProblem problem = hardProblem();
  const double base = ql::matchingWeight(problem, ql::baseComplexEdges(problem));
  int calls = 0;
  ql::MatchingOptions options;
  options.timeLimitSeconds = 60.0;
  options.branchAndBoundMaximumMatchings = 0;
  options.decomposeComponents = false; // one Deadline: its callback is asked every 0.1 s
  // CBC's preprocessing (7 047 rows here) cannot be interrupted, so the abort would wait for it
  // (4 s, 36 s under AddressSanitizer): this test is about the search, which the monitor stops.
  options.cbcPreprocessMaximumRows = 0;
  options.progress = [&calls](const ql::MatchingProgress&) { return ++calls < 5; };
  const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
  SCOPED_TRACE(result.message);
  EXPECT_NE(result.message.find("tree, then CBC"), std::string::npos); // CBC did run
  EXPECT_EQ(result.status, ql::SolveStatus::Aborted);
  EXPECT_GE(calls, 5);
  EXPECT_EQ(ql::checkMatching(problem, result.selectedEdges), "");
  EXPECT_LE(result.objective, base + 1e-9);
  EXPECT_LE(result.lowerBound, result.objective + 1e-9);
  // Aborted, not TimeLimit: the monitor stopped CBC before the 60 s limit (no wall-clock bound,
  // which a loaded machine breaks).
}

TEST(MatchingAbort, ProgressThatNeverStopsChangesNothing)
{
  ql::CrossingSegmentsOptions instance; // small: solved to optimality at once
  instance.columns = 4;
  instance.rows = 4;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  ql::MatchingOptions plain;
  ql::MatchingOptions watched;
  watched.progress = [](const ql::MatchingProgress&) { return true; };
  const ql::MatchingResult a = ql::solveConstrainedMatching(problem, plain);
  const ql::MatchingResult b = ql::solveConstrainedMatching(problem, watched);
  EXPECT_EQ(a.status, ql::SolveStatus::Optimal);
  EXPECT_EQ(b.status, ql::SolveStatus::Optimal);
  EXPECT_EQ(a.selectedEdges, b.selectedEdges);
  EXPECT_DOUBLE_EQ(a.objective, b.objective);
}

namespace
{
/// Checks the figures of every report against B and the final result: each incumbent is a real
/// selection's objective (at most B's, never below the final objective), each bound at most the
/// incumbent and the final objective. Returns how many reports carried both.
int expectHonestFigures(const std::vector<ql::MatchingProgress>& reports,
  double base,
  const ql::MatchingResult& result)
{
  int withBoth = 0;
  double previous = std::numeric_limits<double>::infinity();
  for (const ql::MatchingProgress& report : reports)
  {
    if (std::isnan(report.incumbent))
    {
      continue;
    }
    EXPECT_LE(report.incumbent, base + 1e-9);
    EXPECT_GE(report.incumbent, result.objective - 1e-9);
    EXPECT_LE(report.incumbent, previous + 1e-9); // the incumbent only improves
    previous = report.incumbent;
    if (!std::isnan(report.bound))
    {
      EXPECT_LE(report.bound, report.incumbent + 1e-9);
      EXPECT_LE(report.bound, result.objective + 1e-9);
      ++withBoth;
    }
  }
  return withBoth;
}
} // namespace

TEST(MatchingAbort, ReportsCarryIncumbentAndBound)
{
  // The default engine (over the components) and, in the second solve, CBC on one model. The
  // default engine needs the larger instance: it proves the smaller one before its eighth report.
  for (bool cbcStage : { false, true })
  {
    const ql::MatchingProblem problem = hardProblem(cbcStage ? 20 : 30);
    const double base = ql::matchingWeight(problem, ql::baseComplexEdges(problem));
    std::vector<ql::MatchingProgress> reports;
    ql::MatchingOptions options;
    options.timeLimitSeconds = 600.0; // the abort below ends it
    if (cbcStage)
    {
      options.branchAndBoundMaximumMatchings = 0;
      options.decomposeComponents = false;
    }
    // Stops at the first report from the eighth on that knows a bound (how many reports come
    // before the root is solved depends on the machine: under AddressSanitizer the eight first
    // ones of the 30 × 30 instance all came before CBC's root).
    options.progress = [&reports](const ql::MatchingProgress& report)
    {
      reports.push_back(report);
      return reports.size() < 8 || std::isnan(report.bound) || std::isnan(report.incumbent);
    };
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    SCOPED_TRACE(result.message);
    EXPECT_EQ(result.status, ql::SolveStatus::Aborted);
    ASSERT_GE(reports.size(), 8u);
    EXPECT_GE(expectHonestFigures(reports, base, result), 1);
  }
}
