// Solvers of P1 (DESIGN §5), checked by certificates and against brute force (STYLE §7).

#include "Matching/CliqueCover.h"
#include "Matching/ConstrainedMatching.h"
#include "Matching/MatchingCheck.h"
#include "Matching/MatchingProbing.h"
#include "Matching/MinCostMatching.h"
#include "MatchingProblemGenerators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>

namespace
{

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Exhaustive optimum of P1 (conflicts from allConflicts, no-goods checked at the leaves);
/// +infinity when infeasible. For ≤ 14 nodes.
class BruteForce
{
public:
  BruteForce(const ql::MatchingProblem& problem, bool withConflicts = true)
    : problem_(problem)
    , incident_(problem.numberOfNodes)
    , matched_(problem.numberOfNodes, 0)
  {
    for (int e = 0; e < static_cast<int>(problem.edges.size()); ++e)
    {
      incident_[problem.edges[e].u].push_back(e);
      incident_[problem.edges[e].v].push_back(e);
    }
    if (withConflicts)
    {
      for (const auto& [e, f] : problem.allConflicts())
      {
        conflicts_.insert({ std::min(e, f), std::max(e, f) });
      }
    }
  }

  /// Called with every feasible selection the search reaches (each once, any order).
  std::function<void(const std::vector<int>&)> onFeasible;

  double solve()
  {
    best_ = kInfinity;
    recurse(0, 0.0);
    return best_;
  }

private:
  bool compatible(int e) const
  {
    for (int f : chosen_)
    {
      if (conflicts_.count({ std::min(e, f), std::max(e, f) }))
      {
        return false;
      }
    }
    return true;
  }

  void recurse(int p, double weight)
  {
    while (p < problem_.numberOfNodes && matched_[p])
    {
      ++p;
    }
    if (p == problem_.numberOfNodes)
    {
      std::set<int> chosen(chosen_.begin(), chosen_.end());
      for (const std::vector<int>& row : problem_.noGoods)
      {
        if (std::all_of(row.begin(), row.end(), [&](int e) { return chosen.count(e) != 0; }))
        {
          return;
        }
      }
      best_ = std::min(best_, weight);
      if (onFeasible)
      {
        onFeasible(chosen_);
      }
      return;
    }
    if (problem_.isVirtualNode[p])
    {
      matched_[p] = 1; // left free
      recurse(p + 1, weight);
      matched_[p] = 0;
    }
    for (int e : incident_[p])
    {
      const int q = problem_.edges[e].u == p ? problem_.edges[e].v : problem_.edges[e].u;
      if (matched_[q] || !compatible(e))
      {
        continue;
      }
      matched_[p] = matched_[q] = 1;
      chosen_.push_back(e);
      recurse(p + 1, weight + problem_.edges[e].weight);
      chosen_.pop_back();
      matched_[p] = matched_[q] = 0;
    }
  }

  const ql::MatchingProblem& problem_;
  std::vector<std::vector<int>> incident_;
  std::vector<char> matched_;
  std::vector<int> chosen_;
  std::set<std::pair<int, int>> conflicts_;
  double best_ = kInfinity;
};

/// Certificate of a result, TimeLimit ones included: feasible, objective consistent, never worse
/// than B, bound below, gap consistent with both (checkMatchingResult, whose rejections are tested
/// below); an Optimal one within the allowed gap.
void expectCertificate(const ql::MatchingProblem& problem,
  const ql::MatchingResult& result,
  const std::string& context,
  double allowedGap = 0.0)
{
  SCOPED_TRACE(context);
  ASSERT_TRUE(
    result.status == ql::SolveStatus::Optimal || result.status == ql::SolveStatus::TimeLimit)
    << ql::toString(result.status) << ": " << result.message;
  EXPECT_EQ(ql::checkMatchingResult(problem, result), "") << result.message;
  EXPECT_TRUE(std::is_sorted(result.selectedEdges.begin(), result.selectedEdges.end()));
  EXPECT_GE(result.gap, 0.0);
  if (result.status == ql::SolveStatus::Optimal)
  {
    EXPECT_LE(result.gap, allowedGap + 1e-9) << result.message;
  }
  else
  {
    EXPECT_FALSE(result.message.empty());
  }
}

/// Options that stop on work, not on the clock (no wall-clock assumption in a unit test): no
/// time limit to speak of, at most `maxNodes` nodes per tree or CBC solve.
ql::MatchingOptions budgeted(ql::SolverStrategy strategy, long long maxNodes = 200000)
{
  ql::MatchingOptions options;
  options.strategy = strategy;
  options.timeLimitSeconds = 1e9;
  options.maxNodes = maxNodes;
  return options;
}

std::string describe(std::uint32_t seed, ql::SolverStrategy strategy, const char* what = "")
{
  std::ostringstream out;
  out << "seed " << seed << ", " << ql::toString(strategy) << " " << what;
  return out.str();
}

ql::RandomMatchingProblemOptions smallOptions(std::uint32_t seed)
{
  ql::RandomMatchingProblemOptions options;
  options.seed = seed;
  options.virtualNodes = static_cast<int>(seed % 4);
  options.ordinaryNodes = 14 - options.virtualNodes - 2 * static_cast<int>(seed % 3);
  options.extraEdges = 6 + static_cast<int>(seed % 17);
  options.conflictProbability = seed % 2 ? 0.15 : 0.35;
  options.integerWeights = seed % 5 != 0;
  return options;
}

const ql::SolverStrategy kStrategies[] = { ql::SolverStrategy::LemonBranchAndBound,
  ql::SolverStrategy::CbcLazyCliques,
  ql::SolverStrategy::CbcAllPairs };

} // namespace

TEST(ConstrainedMatching, GadgetsMatchBruteForceWithoutConflicts)
{
  for (std::uint32_t seed = 1; seed <= 150; ++seed)
  {
    ql::RandomMatchingProblemOptions options = smallOptions(seed);
    options.virtualNodes = static_cast<int>(seed % 5); // odd and even node counts
    options.ordinaryNodes = 12 - options.virtualNodes + static_cast<int>(seed % 2);
    if (options.virtualNodes == 0 && options.ordinaryNodes % 2 == 1)
    {
      ++options.ordinaryNodes;
    }
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(options);
    const double expected = BruteForce(problem, false).solve();
    std::vector<double> cost;
    for (const ql::MatchingEdge& edge : problem.edges)
    {
      cost.push_back(edge.weight);
    }
    const std::vector<char> allowed(problem.edges.size(), 1);
    for (ql::VirtualNodeGadget gadget :
      { ql::VirtualNodeGadget::Clique, ql::VirtualNodeGadget::Copy })
    {
      ql::MinCostMatching matcher(problem, gadget);
      std::vector<int> selected;
      double value = 0.0;
      ASSERT_TRUE(matcher.solve(cost, allowed, selected, value)) << "seed " << seed;
      EXPECT_NEAR(value, expected, 1e-9)
        << "seed " << seed << " copy " << (gadget == ql::VirtualNodeGadget::Copy);
      // Degrees only: conflicts are ignored by the relaxation.
      std::vector<int> degree(problem.numberOfNodes, 0);
      for (int e : selected)
      {
        ++degree[problem.edges[e].u];
        ++degree[problem.edges[e].v];
      }
      for (int p = 0; p < problem.numberOfNodes; ++p)
      {
        EXPECT_TRUE(problem.isVirtualNode[p] ? degree[p] <= 1 : degree[p] == 1)
          << "seed " << seed << " node " << p;
      }
    }
  }
}

TEST(ConstrainedMatching, ReducedCostsBoundEveryMatchingThroughAnEdge)
{
  // Reduced-cost fixing (MinCostMatching's LP duals, blossoms included) is only valid if
  // value + rc_e <= the cheapest matching that selects e: checked against that matching, found by
  // forbidding every other edge at e's ends, on random graphs (odd cycles: blossoms) with both
  // gadgets and fractional costs.
  int positive = 0;
  for (std::uint32_t seed = 1; seed <= 80; ++seed)
  {
    ql::RandomMatchingProblemOptions options = smallOptions(seed);
    options.extraEdges = 10 + static_cast<int>(seed % 13);
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(options);
    std::vector<double> cost;
    for (const ql::MatchingEdge& edge : problem.edges)
    {
      cost.push_back(edge.weight + 0.25 * static_cast<double>((seed * 7 + cost.size()) % 5));
    }
    const int numberOfEdges = static_cast<int>(problem.edges.size());
    const std::vector<char> all(numberOfEdges, 1);
    for (ql::VirtualNodeGadget gadget :
      { ql::VirtualNodeGadget::Clique, ql::VirtualNodeGadget::Copy })
    {
      std::ostringstream context;
      context << "seed " << seed << " copy " << (gadget == ql::VirtualNodeGadget::Copy);
      const ql::MinCostMatching matcher(problem, gadget);
      std::vector<int> selected;
      std::vector<double> reducedCost;
      double value = 0.0;
      ASSERT_TRUE(matcher.solve(cost, all, selected, value, &reducedCost)) << context.str();
      ASSERT_EQ(static_cast<int>(reducedCost.size()), numberOfEdges);
      for (int e : selected)
      {
        EXPECT_NEAR(reducedCost[e], 0.0, 1e-7) << context.str() << " selected edge " << e;
      }
      for (int e = 0; e < numberOfEdges; ++e)
      {
        const ql::MatchingEdge& edge = problem.edges[e];
        EXPECT_GE(reducedCost[e], 0.0);
        if (problem.isVirtualNode[edge.u] && problem.isVirtualNode[edge.v])
        {
          continue; // forbidding the other edges would not force e
        }
        std::vector<char> throughE = all;
        for (int f = 0; f < numberOfEdges; ++f)
        {
          const ql::MatchingEdge& other = problem.edges[f];
          const bool touches =
            other.u == edge.u || other.u == edge.v || other.v == edge.u || other.v == edge.v;
          throughE[f] = f == e || !touches ? 1 : 0;
        }
        std::vector<int> forced;
        double forcedValue = 0.0;
        if (!matcher.solve(cost, throughE, forced, forcedValue))
        {
          continue; // no matching uses e: any bound holds
        }
        ASSERT_TRUE(std::binary_search(forced.begin(), forced.end(), e)) << context.str();
        EXPECT_LE(value + reducedCost[e], forcedValue + 1e-7) << context.str() << " edge " << e;
        positive += reducedCost[e] > 1e-6 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(positive, 100); // the bound is not vacuous
}

TEST(ConstrainedMatching, ReducedCostFixingKeepsTheOptimumAndItsBound)
{
  // The tree fixes edges by reduced costs against its incumbent: the optimum must stay CBC's (all
  // pairs up front, no fixing), and a budget-stopped tree's bound must stay below it.
  int fixedSomewhere = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed)
  {
    ql::CrossingSegmentsOptions instance;
    instance.columns = 16 + 2 * static_cast<int>(seed);
    instance.rows = 16;
    instance.radius = 2.0 + 0.5 * seed;
    instance.seed = seed;
    const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
    const ql::MatchingResult reference =
      ql::solveConstrainedMatching(problem, budgeted(ql::SolverStrategy::CbcAllPairs));
    ASSERT_EQ(reference.status, ql::SolveStatus::Optimal) << reference.message;
    for (long long budget : { 5LL, 50LL, 200000LL })
    {
      for (bool fallback : { false, true })
      {
        ql::MatchingOptions options = budgeted(ql::SolverStrategy::LemonBranchAndBound, budget);
        options.cbcFallback = fallback;
        options.decomposeComponents = false;
        const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
        std::ostringstream context;
        context << "seed " << seed << " budget " << budget << " fallback " << fallback << ": "
                << result.message;
        expectCertificate(problem, result, context.str());
        EXPECT_LE(result.lowerBound, reference.objective + 1e-9) << context.str();
        EXPECT_GE(result.objective, reference.objective - 1e-9) << context.str();
        if (result.status == ql::SolveStatus::Optimal)
        {
          EXPECT_NEAR(result.objective, reference.objective, 1e-9) << context.str();
        }
        const std::string::size_type at = result.message.find(" edges fixed by reduced costs");
        ASSERT_NE(at, std::string::npos) << context.str();
        const std::string::size_type from = result.message.rfind(' ', at - 1) + 1;
        fixedSomewhere += std::stoi(result.message.substr(from, at - from));
      }
    }
  }
  // Small random instances, where the root's incumbent is often close: against brute force.
  for (std::uint32_t seed = 1; seed <= 120; ++seed)
  {
    ql::RandomMatchingProblemOptions random = smallOptions(seed);
    random.extraEdges += 10;
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(random);
    const double expected = BruteForce(problem).solve();
    ql::MatchingOptions options = budgeted(ql::SolverStrategy::LemonBranchAndBound);
    options.decomposeComponents = false;
    options.cbcFallback = seed % 2 == 0;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    expectCertificate(problem, result, describe(seed, options.strategy, "fixing"));
    EXPECT_NEAR(result.objective, expected, 1e-9) << "seed " << seed << ": " << result.message;
    const std::string::size_type at = result.message.find(" edges fixed by reduced costs");
    ASSERT_NE(at, std::string::npos) << result.message;
    const std::string::size_type from = result.message.rfind(' ', at - 1) + 1;
    fixedSomewhere += std::stoi(result.message.substr(from, at - from));
  }
  EXPECT_GT(fixedSomewhere, 0); // the fixing took part
}

TEST(ConstrainedMatching, GadgetReportsNoMatching)
{
  // 0 - 1   2 (ordinary, isolated): no matching covers node 2.
  ql::MatchingProblem problem;
  problem.numberOfNodes = 4;
  problem.isVirtualNode = { 0, 0, 0, 1 };
  problem.edges = { { 0, 1, 1.0, true } };
  for (ql::VirtualNodeGadget gadget :
    { ql::VirtualNodeGadget::Clique, ql::VirtualNodeGadget::Copy })
  {
    std::vector<int> selected;
    double value = 0.0;
    EXPECT_FALSE(ql::MinCostMatching(problem, gadget).solve({ 1.0 }, { 1 }, selected, value));
  }
}

TEST(ConstrainedMatching, SmallRandomInstancesMatchBruteForce)
{
  for (std::uint32_t seed = 1; seed <= 120; ++seed)
  {
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    const double expected = BruteForce(problem).solve();
    ASSERT_LT(expected, kInfinity) << "seed " << seed; // B is feasible
    for (ql::SolverStrategy strategy : kStrategies)
    {
      ql::MatchingOptions options;
      options.strategy = strategy;
      const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
      expectCertificate(problem, result, describe(seed, strategy));
      EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << describe(seed, strategy);
      EXPECT_NEAR(result.objective, expected, 1e-9) << describe(seed, strategy) << result.message;
    }
    ql::MatchingOptions plain;
    plain.lagrangianBounds = false;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, plain);
    EXPECT_NEAR(result.objective, expected, 1e-9)
      << describe(seed, plain.strategy, "without Lagrangian");
  }
}

TEST(ConstrainedMatching, CbcFallbackProvesWhatTheBranchAndBoundLeaves)
{
  int fellBack = 0;
  for (std::uint32_t seed = 300; seed <= 330; ++seed)
  {
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    const double expected = BruteForce(problem).solve();
    // The default engine, but no matching at all for its tree (a budget, the same on any
    // machine); CBC then has a node budget, not a clock.
    ql::MatchingOptions options = budgeted(ql::SolverStrategy::LemonBranchAndBound);
    options.branchAndBoundMaximumMatchings = 0;
    options.decomposeComponents = false;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    expectCertificate(problem, result, describe(seed, options.strategy, "CBC fallback"));
    EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << describe(seed, options.strategy, "");
    EXPECT_NEAR(result.objective, expected, 1e-9)
      << describe(seed, options.strategy, "fallback") << result.message;
    fellBack += result.message.find("then CBC") != std::string::npos ? 1 : 0;
  }
  EXPECT_GT(fellBack, 0) << "no instance reached the CBC fallback";
}

TEST(ConstrainedMatching, HopelessRootHandsOverToCbcAtOnce)
{
  // Every root counts as hopeless: no multipliers, no tree nodes, CBC from the root's dive (on
  // the pair model, the start being poor); still brute force's optimum, proven.
  int handedOver = 0;
  for (std::uint32_t seed = 600; seed <= 630; ++seed)
  {
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    const double expected = BruteForce(problem).solve();
    ql::MatchingOptions options = budgeted(ql::SolverStrategy::LemonBranchAndBound);
    options.hopelessRootGap = -1.0;
    options.decomposeComponents = false;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    const std::string what = describe(seed, options.strategy, "hopeless root");
    expectCertificate(problem, result, what);
    EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << what << result.message;
    EXPECT_NEAR(result.objective, expected, 1e-9) << what << result.message;
    if (result.message.find("then CBC") != std::string::npos)
    {
      ++handedOver;
      EXPECT_NE(result.message.find("after 0 nodes"), std::string::npos) << what << result.message;
    }
  }
  EXPECT_GT(handedOver, 0) << "no instance was handed over";
}

TEST(ConstrainedMatching, TwoThreadPortfolioMatchesBruteForce)
{
  // CBC starts at once beside the tree; whichever proves first, the optimum is brute force's.
  int cbcRan = 0;
  for (std::uint32_t seed = 400; seed <= 440; ++seed)
  {
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    const double expected = BruteForce(problem).solve();
    ql::MatchingOptions options;
    options.threads = 2;
    options.sideBySide = true;
    // CBC starts even where the tree is done first (with 0 it raced the tree: on a loaded
    // machine the tree finished every instance before CBC's thread looked, 3 runs in 40).
    options.cbcStartDelaySeconds = -1.0;
    options.decomposeComponents = seed % 2 == 0;
    options.timeLimitSeconds = 30;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    expectCertificate(problem, result, describe(seed, options.strategy, "two threads"));
    EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << describe(seed, options.strategy, "");
    EXPECT_NEAR(result.objective, expected, 1e-9)
      << describe(seed, options.strategy, "two threads") << result.message;
    cbcRan += result.message.find("CBC: not started") == std::string::npos &&
        result.message.find("side by side") != std::string::npos
      ? 1
      : 0;
  }
  EXPECT_GT(cbcRan, 0) << "CBC never ran beside the tree";
}

namespace
{
/// Crossing-segment instances of seeds 1–3 with over 1000 conflict pairs: hard enough that the
/// tree search and CBC both run.
ql::MatchingProblem hardCrossingSegments(std::uint32_t seed)
{
  ql::CrossingSegmentsOptions instance;
  instance.columns = 16 + 4 * static_cast<int>(seed);
  instance.rows = 20;
  instance.radius = 4.0 + 0.5 * seed;
  instance.seed = seed;
  return ql::makeCrossingSegmentsProblem(instance);
}
} // namespace

TEST(ConstrainedMatching, TwoThreadsGiveTheOneThreadOptimum)
{
  // Crossing-segment instances hard enough for both searches to run: the same objective (the
  // selection may be another optimum), both certified.
  for (std::uint32_t seed = 1; seed <= 3; ++seed)
  {
    const ql::MatchingProblem problem = hardCrossingSegments(seed);
    ASSERT_GT(problem.allConflicts().size(), 1000u) << "seed " << seed;
    ql::MatchingOptions one;
    one.timeLimitSeconds = 60.0;
    ql::MatchingOptions two = one;
    two.threads = 2;
    two.sideBySide = seed != 2; // seed 2: the default two-thread schedule, CBC on two threads
    two.cbcStartDelaySeconds = 0.0;
    const ql::MatchingResult a = ql::solveConstrainedMatching(problem, one);
    const ql::MatchingResult b = ql::solveConstrainedMatching(problem, two);
    expectCertificate(problem, a, "one thread, seed " + std::to_string(seed));
    expectCertificate(problem, b, "two threads, seed " + std::to_string(seed) + b.message);
    ASSERT_EQ(a.status, ql::SolveStatus::Optimal) << a.message;
    ASSERT_EQ(b.status, ql::SolveStatus::Optimal) << b.message;
    EXPECT_NEAR(a.objective, b.objective, 1e-9) << "seed " << seed;
  }
}

TEST(ConstrainedMatching, CopyGadgetAndNoLagrangianMatchBruteForce)
{
  for (std::uint32_t seed = 200; seed <= 260; ++seed)
  {
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    const double expected = BruteForce(problem).solve();
    ql::MatchingOptions options;
    options.virtualNodeGadget = ql::VirtualNodeGadget::Copy;
    options.lagrangianBounds = seed % 2 == 0;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    expectCertificate(problem, result, describe(seed, options.strategy, "copy gadget"));
    EXPECT_NEAR(result.objective, expected, 1e-9) << describe(seed, options.strategy, "copy");
  }
}

TEST(ConstrainedMatching, RelativeGapIsHonoured)
{
  ql::CrossingSegmentsOptions instance;
  instance.columns = 14;
  instance.rows = 14;
  instance.radius = 5.0;
  instance.coneSlope = 1.2;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  for (ql::SolverStrategy strategy :
    { ql::SolverStrategy::LemonBranchAndBound, ql::SolverStrategy::CbcLazyCliques })
  {
    ql::MatchingOptions options = budgeted(strategy);
    options.relativeGap = 0.1;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    expectCertificate(problem, result, ql::toString(strategy), options.relativeGap);
    EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << ql::toString(strategy) << result.message;
    EXPECT_LE(result.gap, options.relativeGap + 1e-9);
  }
}

TEST(ConstrainedMatching, NoGoodRowsAreRespected)
{
  int tested = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed)
  {
    ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    const ql::MatchingResult first = ql::solveConstrainedMatching(problem);
    const std::vector<int> base = ql::baseComplexEdges(problem);
    // Forbid the optimum's non-B part (B must stay feasible), then a B-free pair of it.
    std::vector<int> row;
    std::set_difference(first.selectedEdges.begin(),
      first.selectedEdges.end(),
      base.begin(),
      base.end(),
      std::back_inserter(row));
    if (row.empty())
    {
      continue;
    }
    ++tested;
    std::reverse(row.begin(), row.end()); // any order is allowed
    problem.noGoods.push_back(row);
    if (row.size() >= 2)
    {
      problem.noGoods.push_back({ row[0], row[1] });
    }
    const double expected = BruteForce(problem).solve();
    for (ql::SolverStrategy strategy : kStrategies)
    {
      ql::MatchingOptions options;
      options.strategy = strategy;
      const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
      expectCertificate(problem, result, describe(seed, strategy, "with no-goods"));
      EXPECT_NEAR(result.objective, expected, 1e-9) << describe(seed, strategy, "with no-goods");
      EXPECT_NE(result.selectedEdges, first.selectedEdges) << describe(seed, strategy);
    }
  }
  EXPECT_GT(tested, 20);
}

TEST(ConstrainedMatching, TinyTimeLimitNeverWorseThanB)
{
  ql::CrossingSegmentsOptions instance; // hard: no engine proves it within a minute
  instance.columns = 20;
  instance.rows = 20;
  instance.radius = 5.0;
  instance.coneSlope = 1.4;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  for (ql::SolverStrategy strategy : kStrategies)
  {
    for (double limit : { 0.0, 1e-3, 0.05, 0.5, 2.5 })
    {
      ql::MatchingOptions options;
      options.strategy = strategy;
      options.timeLimitSeconds = limit;
      options.threads = limit == 2.5 ? 2 : 1; // the portfolio stops on time too
      const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
      std::ostringstream context;
      context << ql::toString(strategy) << " limit " << limit << ": " << result.message;
      expectCertificate(problem, result, context.str()); // TimeLimit results too: their gap
    }
  }
}

TEST(ConstrainedMatching, PreprocessedCbcStopsAtTheTimeLimit)
{
  // One thread, the tree's budget spent at once, CBC on a preprocessed model that it cannot
  // prove within the limit: CBC's own limit is off there (CBC 2.10.8 crashes when it strikes
  // inside a preprocessed search), so only our stop ends it, with the best found and its gap.
  ql::CrossingSegmentsOptions instance; // as above: no engine proves it within a minute
  instance.columns = 20;
  instance.rows = 20;
  instance.radius = 5.0;
  instance.coneSlope = 1.4;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  ql::MatchingOptions options;
  options.threads = 1;
  options.branchAndBoundMaximumMatchings = 0;
  options.decomposeComponents = false;
  options.fallbackMinimumSeconds = 0.5;
  options.cbcPreprocessMaximumRows = 1 << 30;
  // Straight to the preprocessed search: a loaded machine spends the limit in the root-first
  // solve (stopped by CBC's own limit, which is safe there), which would leave nothing to test.
  options.rootCutPassesBeforePreprocessing = 0;
  options.timeLimitSeconds = 1.5;
  const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
  EXPECT_EQ(result.status, ql::SolveStatus::TimeLimit) << result.message;
  EXPECT_NE(result.message.find("preprocessed"), std::string::npos) << result.message;
  expectCertificate(problem, result, result.message);
  EXPECT_GT(result.gap, 0.0) << result.message;
  // With the root-first solve (the default): wherever the limit strikes, the best found and its
  // gap.
  options.rootCutPassesBeforePreprocessing = ql::MatchingOptions().rootCutPassesBeforePreprocessing;
  const ql::MatchingResult rootFirst = ql::solveConstrainedMatching(problem, options);
  EXPECT_EQ(rootFirst.status, ql::SolveStatus::TimeLimit) << rootFirst.message;
  EXPECT_NE(rootFirst.message.find("root first"), std::string::npos) << rootFirst.message;
  expectCertificate(problem, rootFirst, rootFirst.message);
  EXPECT_GT(rootFirst.gap, 0.0) << rootFirst.message;
}

TEST(ConstrainedMatching, NodeBudgetStopsTheBranchAndBoundWithACertificate)
{
  // As above: the tree needs far more than 100 nodes. (CBC takes the budget too, but its root
  // cut loop is not counted in nodes, so a budget does not bound its work: not asserted.)
  ql::CrossingSegmentsOptions instance;
  instance.columns = 20;
  instance.rows = 20;
  instance.radius = 5.0;
  instance.coneSlope = 1.4;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  for (ql::SolverStrategy strategy : { ql::SolverStrategy::LemonBranchAndBound })
  {
    for (long long budget : { 1, 10, 100 })
    {
      ql::MatchingOptions options = budgeted(strategy, budget);
      options.cbcFallback = false; // the budget of the tree alone, in one tree
      options.decomposeComponents = false;
      options.lagrangianBounds = false; // a plain tree: one matching per node
      const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
      std::ostringstream context;
      context << ql::toString(strategy) << " budget " << budget << ": " << result.message;
      EXPECT_EQ(result.status, ql::SolveStatus::TimeLimit) << context.str();
      expectCertificate(problem, result, context.str());
      EXPECT_GT(result.gap, 0.0) << context.str();
      EXPECT_EQ(result.iterations, budget) << context.str();
      EXPECT_NE(result.message.find("node limit"), std::string::npos) << context.str();
      // The same budget stops at the same place: no clock involved.
      EXPECT_EQ(ql::solveConstrainedMatching(problem, options).selectedEdges, result.selectedEdges)
        << context.str();
    }
  }
}

TEST(ConstrainedMatching, EnginesAgreeOnCrossingSegmentInstances)
{
  for (std::uint32_t seed = 1; seed <= 3; ++seed)
  {
    const ql::MatchingProblem problem = hardCrossingSegments(seed);
    ASSERT_GT(problem.numberOfNodes, 200);
    ASSERT_GT(problem.allConflicts().size(), 1000u) << "seed " << seed;
    std::vector<double> objectives;
    for (ql::SolverStrategy strategy : kStrategies)
    {
      const ql::MatchingResult result = ql::solveConstrainedMatching(problem, budgeted(strategy));
      expectCertificate(problem, result, describe(seed, strategy) + result.message);
      EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << describe(seed, strategy);
      EXPECT_LT(result.objective, result.baseComplexObjective) << describe(seed, strategy);
      objectives.push_back(result.objective);
    }
    EXPECT_NEAR(objectives[0], objectives[1], 1e-9) << "seed " << seed;
    EXPECT_NEAR(objectives[0], objectives[2], 1e-9) << "seed " << seed;
  }
}

TEST(ConstrainedMatching, IndependentComponentsAddUp)
{
  // Two random instances side by side (the second one's ids shifted, its oracle translated, a
  // no-good row in it): one program with two components, whose optimum is the sum of theirs,
  // with or without splitting, and with the no-good row kept where it belongs.
  for (std::uint32_t seed = 1; seed <= 30; ++seed)
  {
    const ql::MatchingProblem a = ql::makeRandomMatchingProblem(smallOptions(seed));
    ql::MatchingProblem b = ql::makeRandomMatchingProblem(smallOptions(seed + 1000));
    int candidate = static_cast<int>(b.edges.size()) - 1;
    while (candidate > 0 && b.edges[candidate].inBaseComplex)
    {
      --candidate;
    }
    ASSERT_FALSE(b.edges[candidate].inBaseComplex);
    b.noGoods.push_back({ candidate }); // forbids a candidate of the second instance
    ql::MatchingProblem both = a;
    const int nodeShift = a.numberOfNodes;
    const int edgeShift = static_cast<int>(a.edges.size());
    both.numberOfNodes += b.numberOfNodes;
    both.isVirtualNode.insert(
      both.isVirtualNode.end(), b.isVirtualNode.begin(), b.isVirtualNode.end());
    for (ql::MatchingEdge edge : b.edges)
    {
      edge.u += nodeShift;
      edge.v += nodeShift;
      both.edges.push_back(edge);
    }
    both.noGoods.push_back({ b.noGoods.back().front() + edgeShift });
    ql::ConflictPairs all = a.allConflicts();
    for (const auto& [e, f] : b.allConflicts())
    {
      all.emplace_back(e + edgeShift, f + edgeShift);
    }
    ql::attachConflicts(both, all);
    const double expected = BruteForce(a).solve() + BruteForce(b).solve();
    for (bool decompose : { true, false })
    {
      ql::MatchingOptions options;
      options.decomposeComponents = decompose;
      const ql::MatchingResult result = ql::solveConstrainedMatching(both, options);
      const std::string what = describe(seed, options.strategy, decompose ? "split" : "whole");
      expectCertificate(both, result, what);
      EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << what;
      EXPECT_NEAR(result.objective, expected, 1e-9) << what << result.message;
      EXPECT_NEAR(result.lowerBound, expected, 1e-9) << what;
      EXPECT_FALSE(std::binary_search(
        result.selectedEdges.begin(), result.selectedEdges.end(), both.noGoods.back().front()))
        << what;
    }
  }
}

namespace
{
/// Problems side by side as one (ids shifted, every pair known): one component each at least.
ql::MatchingProblem sideBySide(const std::vector<ql::MatchingProblem>& parts)
{
  ql::MatchingProblem all;
  ql::ConflictPairs pairs;
  for (const ql::MatchingProblem& part : parts)
  {
    const int nodeShift = all.numberOfNodes;
    const int edgeShift = static_cast<int>(all.edges.size());
    all.numberOfNodes += part.numberOfNodes;
    all.isVirtualNode.insert(
      all.isVirtualNode.end(), part.isVirtualNode.begin(), part.isVirtualNode.end());
    for (ql::MatchingEdge edge : part.edges)
    {
      edge.u += nodeShift;
      edge.v += nodeShift;
      all.edges.push_back(edge);
    }
    for (const auto& [e, f] : part.allConflicts())
    {
      pairs.emplace_back(e + edgeShift, f + edgeShift);
    }
  }
  ql::attachConflicts(all, pairs);
  return all;
}
} // namespace

TEST(ConstrainedMatching, ComponentsLeftOpenByTheirTreesShareOneCbcModel)
{
  // Three independent instances; their trees get a few matchings each (a work budget), so some
  // are left open and go to CBC together as one model, split back afterwards: the optimum and
  // the bound are the sum of brute force's, on every model CBC may get: the tuned clique rows (a
  // good start), CBC's defaults on the clique rows (a poor start) or on one row per pair.
  int merged = 0;
  for (std::uint32_t seed = 500; seed <= 520; ++seed)
  {
    std::vector<ql::MatchingProblem> parts;
    double expected = 0.0;
    for (std::uint32_t k = 0; k < 3; ++k)
    {
      parts.push_back(ql::makeRandomMatchingProblem(smallOptions(seed + 100 * k)));
      expected += BruteForce(parts.back()).solve();
    }
    const ql::MatchingProblem problem = sideBySide(parts);
    struct Model
    {
      const char* message; ///< how the CBC stage names its rows
      bool goodStart;
      bool poorStartCliqueRows;
    };
    for (const Model& model : { Model{ "clique rows for", true, true },
           Model{ "clique rows with CBC's defaults", false, true },
           Model{ "pair rows", false, false } })
    {
      ql::MatchingOptions options = budgeted(ql::SolverStrategy::LemonBranchAndBound);
      options.branchAndBoundMaximumMatchings = 2;
      options.poorStartGap = model.goodStart ? 1e9 : -1.0;
      options.poorStartCliqueRows = model.poorStartCliqueRows;
      options.largeCliqueRowShare = 0.0;
      const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
      const std::string what = describe(seed, options.strategy, model.message);
      expectCertificate(problem, result, what);
      EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << what << result.message;
      EXPECT_NEAR(result.objective, expected, 1e-9) << what << result.message;
      EXPECT_NEAR(result.lowerBound, expected, 1e-9) << what << result.message;
      if (result.message.find("by one CBC model") != std::string::npos)
      {
        ++merged;
        EXPECT_NE(result.message.find(model.message), std::string::npos) << what << result.message;
      }
    }
  }
  EXPECT_GT(merged, 0) << "no component reached the shared CBC model";
}

TEST(MatchingProbing, RemovesExactlyWhatNoFeasibleSelectionUses)
{
  // A 4-cycle 0-1-3-2 whose two perfect matchings are {a, b} and {c, d}, a and b in conflict:
  // x_a = 1 excludes b (conflict), c and d (shared nodes) and leaves node 2 without an edge.
  ql::MatchingProblem square;
  square.numberOfNodes = 4;
  square.isVirtualNode.assign(4, 0);
  square.edges = {
    { 0, 1, 1.0, false }, { 2, 3, 1.0, false }, { 0, 2, 5.0, true }, { 1, 3, 5.0, true }
  };
  const ql::MatchingProbing fixed = ql::probeMatchingProblem(square, { { 0, 1 } });
  EXPECT_EQ(fixed.impossible, (std::vector<char>{ 1, 1, 0, 0 }));
  EXPECT_EQ(fixed.necessary, (std::vector<char>{ 0, 0, 1, 1 }));
  EXPECT_EQ(fixed.impossibleCount, 2);

  // Random instances against every feasible selection brute force reaches: no removed edge is in
  // any, every necessary edge is in all; the default engine on the probed problem still finds
  // brute force's optimum, and the same objective as without probing.
  int removed = 0, necessary = 0;
  for (std::uint32_t seed = 700; seed <= 820; ++seed)
  {
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    const ql::MatchingProbing probing = ql::probeMatchingProblem(problem, problem.allConflicts());
    const int numberOfEdges = static_cast<int>(problem.edges.size());
    std::vector<int> uses(numberOfEdges, 0);
    int selections = 0;
    BruteForce brute(problem);
    brute.onFeasible = [&](const std::vector<int>& chosen)
    {
      ++selections;
      for (int e : chosen)
      {
        ++uses[e];
      }
    };
    const double expected = brute.solve();
    ASSERT_GT(selections, 0) << "seed " << seed;
    for (int e = 0; e < numberOfEdges; ++e)
    {
      if (probing.impossible[e])
      {
        EXPECT_EQ(uses[e], 0) << "seed " << seed << ", edge " << e;
        EXPECT_FALSE(problem.edges[e].inBaseComplex) << "seed " << seed << ", edge " << e;
      }
      if (probing.necessary[e])
      {
        EXPECT_EQ(uses[e], selections) << "seed " << seed << ", edge " << e;
      }
      removed += probing.impossible[e];
      necessary += probing.necessary[e];
    }
    ql::MatchingOptions with, without;
    without.probing = false;
    const ql::MatchingResult a = ql::solveConstrainedMatching(problem, with);
    const ql::MatchingResult b = ql::solveConstrainedMatching(problem, without);
    expectCertificate(problem, a, describe(seed, with.strategy, "probed"));
    EXPECT_EQ(a.status, ql::SolveStatus::Optimal) << "seed " << seed << a.message;
    EXPECT_NEAR(a.objective, expected, 1e-9) << "seed " << seed << a.message;
    EXPECT_NEAR(b.objective, expected, 1e-9) << "seed " << seed << b.message;
  }
  EXPECT_GT(removed, 0) << "probing removed no edge on any instance";
  EXPECT_GT(necessary, 0) << "probing found no necessary edge on any instance";
}

TEST(ConstrainedMatching, RootFirstThenPreprocessingProvesTheOptimum)
{
  // A poor start hands over to CBC's defaults with its preprocessing due: CBC solves the root
  // alone first (capped cut passes, no branching) and preprocesses only when that leaves a gap.
  // The optimum and its bound are the reference's: brute force on small instances, CBC on every
  // pair on crossing-segment instances. Their roots all close, even after one cut pass; a root
  // that leaves a gap is PortGraphSharedMeshes.ProbingAndRootFirstKeepTheOptimum's.
  auto poorStart = [](int passes)
  {
    ql::MatchingOptions options = budgeted(ql::SolverStrategy::LemonBranchAndBound);
    options.branchAndBoundMaximumMatchings = 2;
    options.decomposeComponents = false;
    options.probing = false;
    options.poorStartGap = -1.0;
    options.largeCliqueRowShare = 0.0;
    options.cbcPreprocessMinimumRowShare = 0.0;
    options.rootCutPassesBeforePreprocessing = passes;
    return options;
  };
  int rootOnly = 0;
  auto check = [&](const ql::MatchingProblem& problem, double expected, const std::string& what)
  {
    for (int passes : { 1, 10 })
    {
      const ql::MatchingResult result = ql::solveConstrainedMatching(problem, poorStart(passes));
      expectCertificate(problem, result, what);
      EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << what << result.message;
      EXPECT_NEAR(result.objective, expected, 1e-9) << what << result.message;
      EXPECT_NEAR(result.lowerBound, expected, 1e-9) << what << result.message;
      rootOnly += result.message.find("root first") != std::string::npos ? 1 : 0;
    }
  };
  for (std::uint32_t seed = 900; seed <= 920; ++seed)
  {
    const ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(seed));
    check(problem, BruteForce(problem).solve(), describe(seed, ql::SolverStrategy::CbcAllPairs));
  }
  for (std::uint32_t seed = 1; seed <= 2; ++seed)
  {
    const ql::MatchingProblem problem = hardCrossingSegments(seed);
    const ql::MatchingResult reference =
      ql::solveConstrainedMatching(problem, budgeted(ql::SolverStrategy::CbcAllPairs));
    ASSERT_EQ(reference.status, ql::SolveStatus::Optimal) << reference.message;
    check(problem, reference.objective, "crossing segments, seed " + std::to_string(seed));
  }
  EXPECT_GT(rootOnly, 0) << "no instance reached the root-first solve";
}

TEST(ConstrainedMatching, IsDeterministic)
{
  ql::CrossingSegmentsOptions instance;
  instance.columns = 20;
  instance.rows = 12;
  instance.radius = 2.8;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  for (ql::SolverStrategy strategy :
    { ql::SolverStrategy::LemonBranchAndBound, ql::SolverStrategy::CbcLazyCliques })
  {
    ql::MatchingOptions options;
    options.strategy = strategy;
    const ql::MatchingResult a = ql::solveConstrainedMatching(problem, options);
    const ql::MatchingResult b = ql::solveConstrainedMatching(problem, options);
    EXPECT_EQ(a.selectedEdges, b.selectedEdges) << ql::toString(strategy);
    EXPECT_EQ(a.iterations, b.iterations) << ql::toString(strategy);
    EXPECT_EQ(a.conflictPairsFound, b.conflictPairsFound) << ql::toString(strategy);
  }
}

TEST(ConstrainedMatching, BadInputFails)
{
  ql::MatchingProblem problem = ql::makeRandomMatchingProblem(smallOptions(3));
  ql::MatchingProblem selfLoop = problem;
  selfLoop.edges.push_back({ 0, 0, 1.0, false });
  EXPECT_EQ(ql::solveConstrainedMatching(selfLoop).status, ql::SolveStatus::Failed);

  ql::MatchingProblem brokenBase = problem;
  for (ql::MatchingEdge& edge : brokenBase.edges)
  {
    edge.inBaseComplex = false; // B covers nothing now
  }
  const ql::MatchingResult result = ql::solveConstrainedMatching(brokenBase);
  EXPECT_EQ(result.status, ql::SolveStatus::Failed);
  EXPECT_NE(result.message.find("B is not a feasible solution"), std::string::npos)
    << result.message;

  ql::MatchingProblem noOracle = problem;
  noOracle.conflictsAmong = nullptr;
  EXPECT_EQ(ql::solveConstrainedMatching(noOracle).status, ql::SolveStatus::Failed);
}

TEST(ConstrainedMatching, EmptyProblemIsOptimal)
{
  ql::MatchingProblem problem;
  problem.conflictsAmong = [](const std::vector<int>&) { return ql::ConflictPairs(); };
  problem.allConflicts = []() { return ql::ConflictPairs(); };
  for (ql::SolverStrategy strategy : kStrategies)
  {
    ql::MatchingOptions options;
    options.strategy = strategy;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    EXPECT_EQ(result.status, ql::SolveStatus::Optimal) << ql::toString(strategy);
    EXPECT_TRUE(result.selectedEdges.empty());
  }
}

TEST(CliqueCover, CoversEveryPairWithValidCliques)
{
  ql::CrossingSegmentsOptions instance;
  instance.columns = 20;
  instance.rows = 10;
  instance.radius = 3.0;
  const ql::MatchingProblem problem = ql::makeCrossingSegmentsProblem(instance);
  const ql::ConflictPairs pairs = problem.allConflicts();
  std::set<std::pair<int, int>> listed(pairs.begin(), pairs.end());
  const std::vector<std::vector<int>> cliques = ql::coverConflictsByCliques(problem, pairs);
  std::set<std::pair<int, int>> covered;
  for (const std::vector<int>& clique : cliques)
  {
    ASSERT_GE(clique.size(), 2u);
    ASSERT_TRUE(std::is_sorted(clique.begin(), clique.end()));
    for (std::size_t i = 0; i < clique.size(); ++i)
    {
      for (std::size_t j = i + 1; j < clique.size(); ++j)
      {
        const ql::MatchingEdge& a = problem.edges[clique[i]];
        const ql::MatchingEdge& b = problem.edges[clique[j]];
        const bool shareNode = a.u == b.u || a.u == b.v || a.v == b.u || a.v == b.v;
        const bool conflict = listed.count({ clique[i], clique[j] }) != 0;
        EXPECT_TRUE(shareNode || conflict) << clique[i] << " " << clique[j];
        if (conflict)
        {
          covered.insert({ clique[i], clique[j] });
        }
      }
    }
  }
  EXPECT_EQ(covered.size(), listed.size());
  EXPECT_LT(cliques.size(), pairs.size()); // aggregation actually merges pairs
}

namespace
{
/// A square 0-1-2-3 and a virtual node 4: B = {0-1, 2-3} (weight 2 each), the candidates 0-3 and
/// 1-2 (weight 1 each, a conflicting pair), 0-2 and 1-3 (weight 0.5, free of conflicts but
/// forbidden together by a no-good row), and 3-4 to the virtual node.
ql::MatchingProblem checkerProblem()
{
  ql::MatchingProblem problem;
  problem.numberOfNodes = 5;
  problem.isVirtualNode = { 0, 0, 0, 0, 1 };
  problem.edges = { { 0, 1, 2.0, true },
    { 2, 3, 2.0, true },
    { 0, 3, 1.0, false },
    { 1, 2, 1.0, false },
    { 0, 2, 0.5, false },
    { 1, 3, 0.5, false },
    { 3, 4, 0.0, false } };
  ql::attachConflicts(problem, { { 2, 3 } });
  problem.noGoods = { { 5, 4 } };
  return problem;
}

/// `why` is rejected (non-empty) and names `reason`.
void expectRejected(const std::string& why, const std::string& reason)
{
  EXPECT_NE(why.find(reason), std::string::npos) << "'" << why << "' should say '" << reason << "'";
}
} // namespace

TEST(MatchingCheck, AcceptsTheSolutionsOfTheProblem)
{
  const ql::MatchingProblem problem = checkerProblem();
  EXPECT_EQ(ql::checkMatchingProblem(problem), "");
  EXPECT_EQ(ql::checkMatching(problem, { 0, 1 }), ""); // B
  EXPECT_EQ(ql::checkMatching(problem, { 1, 0 }), ""); // any order
  EXPECT_EQ(ql::baseComplexEdges(problem), (std::vector<int>{ 0, 1 }));
  EXPECT_DOUBLE_EQ(ql::matchingWeight(problem, { 2, 3 }), 2.0);
}

TEST(MatchingCheck, RejectsSelectionsThatAreNoSolution)
{
  const ql::MatchingProblem problem = checkerProblem();
  expectRejected(ql::checkMatching(problem, { 0 }), "ordinary node 2 has degree 0"); // not perfect
  expectRejected(ql::checkMatching(problem, { 0, 4, 1 }), "ordinary node 0 has degree 2");
  expectRejected(ql::checkMatching(problem, { 0, 1, 6 }), "ordinary node 3 has degree 2");
  expectRejected(ql::checkMatching(problem, { 2, 3 }), "conflicting pairs selected, e.g. (2, 3)");
  expectRejected(ql::checkMatching(problem, { 4, 5 }), "no-good row 0 is fully selected");
  expectRejected(ql::checkMatching(problem, { 0, 0, 1 }), "selected twice");
  expectRejected(ql::checkMatching(problem, { 0, 1, 7 }), "out of range");
  expectRejected(ql::checkMatching(problem, { -1, 0, 1 }), "out of range");
  // A virtual node may stay free but not be used twice.
  ql::MatchingProblem twoToVirtual = problem;
  twoToVirtual.edges.push_back({ 2, 4, 0.0, false });
  expectRejected(ql::checkMatching(twoToVirtual, { 0, 6, 7 }), "virtual node 4 has degree 2");
}

TEST(MatchingCheck, RejectsMalformedProblems)
{
  const ql::MatchingProblem good = checkerProblem();
  ql::MatchingProblem bad = good;
  bad.isVirtualNode.pop_back();
  expectRejected(ql::checkMatchingProblem(bad), "isVirtualNode has 4 entries for 5 nodes");
  bad = good;
  bad.edges.push_back({ 3, 3, 1.0, false });
  expectRejected(ql::checkMatchingProblem(bad), "edge 7 (3, 3) is a self-loop");
  bad = good;
  bad.edges.push_back({ 3, 5, 1.0, false });
  expectRejected(ql::checkMatchingProblem(bad), "outside [0, 5)");
  for (const std::vector<int>& row : { std::vector<int>{}, { 1, 1 }, { 0, 7 } })
  {
    bad = good;
    bad.noGoods.push_back(row);
    expectRejected(ql::checkMatchingProblem(bad), "no-good row 1 is empty, has an id out of range");
  }
  bad = good;
  bad.conflictsAmong = nullptr;
  expectRejected(ql::checkMatchingProblem(bad), "conflictsAmong is not set");
}

TEST(MatchingCheck, RejectsResultsWithWrongFigures)
{
  const ql::MatchingProblem problem = checkerProblem();
  ql::MatchingResult good;
  good.status = ql::SolveStatus::TimeLimit;
  good.selectedEdges = { 0, 1 };
  good.objective = 4.0;
  good.baseComplexObjective = 4.0;
  good.lowerBound = 1.0;
  good.gap = 0.75;
  EXPECT_EQ(ql::checkMatchingResult(problem, good), "");

  // Above B's: a feasible selection heavier than B (B made light, the no-good row dropped).
  ql::MatchingProblem cheapB = problem;
  cheapB.edges[0].weight = cheapB.edges[1].weight = 0.1;
  cheapB.noGoods.clear();
  ql::MatchingResult worse = good;
  worse.selectedEdges = { 4, 5 };
  worse.objective = 1.0;
  worse.baseComplexObjective = 0.2;
  worse.lowerBound = 0.2;
  worse.gap = 0.8;
  expectRejected(ql::checkMatchingResult(cheapB, worse), "objective 1 is above B's 0.2");

  ql::MatchingResult wrong = good;
  wrong.objective = 3.0;
  expectRejected(ql::checkMatchingResult(problem, wrong), "is not the selection's weight 4");
  wrong = good;
  wrong.baseComplexObjective = 5.0;
  expectRejected(ql::checkMatchingResult(problem, wrong), "is not B's weight 4");
  wrong = good;
  wrong.lowerBound = 4.5;
  wrong.gap = -0.125;
  expectRejected(ql::checkMatchingResult(problem, wrong), "lower bound 4.5 is above");
  wrong = good;
  wrong.gap = 0.5;
  expectRejected(ql::checkMatchingResult(problem, wrong), "gap 0.5 does not follow");
  wrong = good;
  wrong.selectedEdges = { 2, 3 };
  wrong.objective = 2.0;
  expectRejected(ql::checkMatchingResult(problem, wrong), "the selection is not a solution");
}
