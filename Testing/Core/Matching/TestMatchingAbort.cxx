// MatchingOptions::progress (STYLE's progress/abort hook): the callback is asked during a long
// solve, and a `false` from it stops the solve with status Aborted and a feasible selection no
// worse than B.
#include "Matching/ConstrainedMatching.h"
#include "Matching/MatchingCheck.h"
#include "MatchingProblemGenerators.h"

#include <gtest/gtest.h>

namespace
{
ql::MatchingProblem hardProblem()
{
  ql::CrossingSegmentsOptions instance; // no engine proves it within a minute
  instance.columns = 20;
  instance.rows = 20;
  instance.radius = 5.0;
  instance.coneSlope = 1.4;
  return ql::makeCrossingSegmentsProblem(instance);
}
} // namespace

TEST(MatchingAbort, AbortedSolveKeepsAFeasibleSelectionNoWorseThanB)
{
  const ql::MatchingProblem problem = hardProblem();
  const double base = ql::matchingWeight(problem, ql::baseComplexEdges(problem));
  // The branch-and-bound (the default) asks between nodes; a running CBC solve is not
  // interrupted (MatchingOptions::progress), so CBC is left out of a test that must be quick.
  for (ql::SolverStrategy strategy : { ql::SolverStrategy::LemonBranchAndBound })
  {
    int calls = 0;
    ql::MatchingOptions options;
    options.strategy = strategy;
    options.timeLimitSeconds = 60.0;
    options.progress = [&calls](double used)
    {
      EXPECT_GE(used, 0.0);
      EXPECT_LE(used, 1.0);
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
    EXPECT_LT(result.solveSeconds, 30.0); // far below the 60 s limit: the abort stopped it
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
  options.progress = [&calls](double) { return ++calls < 5; };
  const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
  SCOPED_TRACE(result.message);
  EXPECT_NE(result.message.find("tree, then CBC"), std::string::npos); // CBC did run
  EXPECT_EQ(result.status, ql::SolveStatus::Aborted);
  EXPECT_GE(calls, 5);
  EXPECT_EQ(ql::checkMatching(problem, result.selectedEdges), "");
  EXPECT_LE(result.objective, base + 1e-9);
  EXPECT_LE(result.lowerBound, result.objective + 1e-9);
  EXPECT_LT(result.solveSeconds, 30.0); // far below the 60 s limit: the abort stopped CBC
}

TEST(MatchingAbort, ProgressThatNeverStopsChangesNothing)
{
  ql::CrossingSegmentsOptions instance; // small: solved to optimality at once
  instance.columns = 4;
  instance.rows = 4;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  ql::MatchingOptions plain;
  ql::MatchingOptions watched;
  watched.progress = [](double) { return true; };
  const ql::MatchingResult a = ql::solveConstrainedMatching(problem, plain);
  const ql::MatchingResult b = ql::solveConstrainedMatching(problem, watched);
  EXPECT_EQ(a.status, ql::SolveStatus::Optimal);
  EXPECT_EQ(b.status, ql::SolveStatus::Optimal);
  EXPECT_EQ(a.selectedEdges, b.selectedEdges);
  EXPECT_DOUBLE_EQ(a.objective, b.objective);
}
