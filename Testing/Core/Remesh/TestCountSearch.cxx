// searchCounts (CountSearch.h): the exact search of the glue's small merged components, against
// enumeration of every count vector on seeded random programs, and on hand-built ones.
#include "Remesh/CountSearch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{

/// A count with cost weight × |n - wanted| in [lower, upper] (upper may be unbounded).
ql::ConvexCount absolute(long long lower, long long upper, long long wanted, double weight)
{
  ql::ConvexCount c;
  c.lower = lower;
  c.upper = upper;
  c.breaks = { lower };
  c.values = { weight * std::abs(double(lower - wanted)) };
  if (wanted > lower && wanted <= upper)
  {
    c.breaks.push_back(wanted);
    c.values.push_back(0);
  }
  c.slopeAbove = wanted > upper ? -weight : weight;
  return c;
}

/// The least objective over every count vector within the (finite) bounds that satisfies the
/// rows; +infinity when none does.
double enumerated(const std::vector<ql::ConvexCount>& counts, const std::vector<ql::CountRow>& rows)
{
  std::vector<long long> n(counts.size());
  for (size_t k = 0; k < counts.size(); ++k)
    n[k] = counts[k].lower;
  double best = std::numeric_limits<double>::infinity();
  while (true)
  {
    bool holds = true;
    for (const ql::CountRow& row : rows)
    {
      long long sum = 0;
      for (const auto& [k, a] : row)
        sum += a * n[size_t(k)];
      holds = holds && sum == 0;
    }
    if (holds)
    {
      double cost = 0;
      for (size_t k = 0; k < counts.size(); ++k)
        cost += counts[k].cost(n[k]);
      best = std::min(best, cost);
    }
    size_t k = 0;
    while (k < counts.size() && n[k] == counts[k].upper)
      n[k] = counts[k].lower, ++k;
    if (k == counts.size())
      return best;
    ++n[k];
  }
}

/// What searchCounts gives against the enumeration: Infeasible where neither finds counts,
/// Optimal where both do and the search's objective is the enumerated one, else Mismatch.
enum class Enumerated
{
  Infeasible,
  Optimal,
  Mismatch
};
Enumerated searchAgainstEnumeration(const std::vector<ql::ConvexCount>& counts,
  const std::vector<ql::CountRow>& rows,
  std::vector<long long>& values,
  double& objective)
{
  const ql::MipStatus status = ql::searchCounts(counts, rows, 100000, values, objective);
  const double expected = enumerated(counts, rows);
  if (std::isinf(expected))
  {
    EXPECT_EQ(status, ql::MipStatus::Infeasible);
    return status == ql::MipStatus::Infeasible ? Enumerated::Infeasible : Enumerated::Mismatch;
  }
  EXPECT_EQ(status, ql::MipStatus::Optimal);
  EXPECT_NEAR(objective, expected, 1e-9);
  return status == ql::MipStatus::Optimal && std::abs(objective - expected) <= 1e-9
    ? Enumerated::Optimal
    : Enumerated::Mismatch;
}

} // namespace

TEST(CountSearch, CostIsLinearBetweenBreakpoints)
{
  ql::ConvexCount c;
  c.lower = 1;
  c.breaks = { 1, 3, 4 };
  c.values = { 10, 4, 3.5 };
  c.slopeAbove = 2;
  EXPECT_DOUBLE_EQ(c.cost(1), 10);
  EXPECT_DOUBLE_EQ(c.cost(2), 7);
  EXPECT_DOUBLE_EQ(c.cost(3), 4);
  EXPECT_DOUBLE_EQ(c.cost(4), 3.5);
  EXPECT_DOUBLE_EQ(c.cost(6), 7.5);
}

TEST(CountSearch, RandomProgramsReachTheEnumeratedOptimum)
{
  // Programs like the glue's components: chords (wanted counts, cost 1 a segment) equal to sums
  // of pieces (cost 2 a segment off their edge counts, or free), some pieces shared by two
  // rows, some fixed, coefficients 2 where one class appears twice; bounds [1, 6] so that the
  // enumeration is finite. Every status must be proven, the objective the enumerated one.
  std::mt19937 random(20261222);
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    SCOPED_TRACE(trial);
    const int chords = 1 + int(random() % 3), pieces = 2 + int(random() % 4);
    std::vector<ql::ConvexCount> counts;
    for (int c = 0; c < chords; ++c)
      counts.push_back(absolute(1, 6, 1 + static_cast<long long>(random() % 6), 1));
    for (int p = 0; p < pieces; ++p)
    {
      const long long edges = 1 + static_cast<long long>(random() % 5);
      switch (random() % 4)
      {
        case 0:
          counts.push_back(absolute(edges, edges, edges, 0)); // passed through
          break;
        case 1:
          counts.push_back(absolute(1, 6, 1, 0)); // on the boundary: free
          break;
        default:
          counts.push_back(absolute(1, 6, edges, 2));
      }
    }
    std::vector<ql::CountRow> rows;
    for (int c = 0; c < chords; ++c)
      for (int arc = 0; arc < 1 + int(random() % 2); ++arc)
      {
        ql::CountRow row{ { c, 1 } };
        std::vector<long long> times(pieces, 0);
        for (int i = 0; i < 1 + int(random() % 3); ++i)
          ++times[random() % pieces];
        for (int p = 0; p < pieces; ++p)
          if (times[p] > 0)
            row.push_back({ chords + p, -times[p] });
        rows.push_back(row);
      }
    std::vector<long long> values;
    double objective = 0;
    const Enumerated outcome = searchAgainstEnumeration(counts, rows, values, objective);
    if (outcome == Enumerated::Infeasible)
    {
      ++infeasible;
      continue;
    }
    ASSERT_EQ(outcome, Enumerated::Optimal);
    ++optimal;
    ASSERT_EQ(values.size(), counts.size());
    double cost = 0;
    for (size_t k = 0; k < counts.size(); ++k)
    {
      EXPECT_GE(values[k], counts[k].lower);
      EXPECT_LE(values[k], counts[k].upper);
      cost += counts[k].cost(values[k]);
    }
    EXPECT_NEAR(cost, objective, 1e-9);
    for (const ql::CountRow& row : rows)
    {
      long long sum = 0;
      for (const auto& [k, a] : row)
        sum += a * values[size_t(k)];
      EXPECT_EQ(sum, 0);
    }
    // Deterministic: the same counts again.
    std::vector<long long> again;
    double againObjective = 0;
    ql::searchCounts(counts, rows, 100000, again, againObjective);
    EXPECT_EQ(again, values);
  }
  // Both kinds occur, or the test checks less than it says.
  EXPECT_GT(optimal, 100);
  EXPECT_GT(infeasible, 10);
}

TEST(CountSearch, RandomConvexCostsReachTheEnumeratedOptimum)
{
  // Random convex costs (slopes drawn and sorted, real-valued as the skip costs are) on counts
  // in [1, 5], rows of coefficients ±1 and ±2: landscapes where the first counts the search
  // finds are often not the best, so that its bound and its ranges are exercised.
  std::mt19937 random(1222);
  std::uniform_real_distribution<double> slope(-3, 3);
  int optimal = 0, improved = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    SCOPED_TRACE(trial);
    const int n = 4 + int(random() % 3);
    std::vector<ql::ConvexCount> counts(n);
    for (ql::ConvexCount& c : counts)
    {
      c.lower = 1;
      c.upper = 5;
      std::vector<double> slopes(4);
      for (double& s : slopes)
        s = slope(random);
      std::sort(slopes.begin(), slopes.end());
      c.breaks = { 1, 2, 3, 4, 5 };
      c.values = { 0 };
      for (const double s : slopes)
        c.values.push_back(c.values.back() + s);
    }
    std::vector<ql::CountRow> rows;
    for (int r = 0; r < 1 + int(random() % 3); ++r)
    {
      ql::CountRow row;
      for (int k = 0; k < n; ++k)
        if (random() % 2)
          row.push_back({ k, (random() % 2 ? 1 : -1) * (random() % 4 ? 1 : 2) });
      if (row.size() >= 2)
        rows.push_back(row);
    }
    std::vector<long long> values;
    double objective = 0;
    const Enumerated outcome = searchAgainstEnumeration(counts, rows, values, objective);
    if (outcome == Enumerated::Infeasible)
      continue;
    ASSERT_EQ(outcome, Enumerated::Optimal);
    ++optimal;
    // Would the cheapest counts alone (rows ignored) have done? Then the rows did not matter.
    double unconstrained = 0;
    for (const ql::ConvexCount& c : counts)
      unconstrained += *std::min_element(c.values.begin(), c.values.end());
    improved += objective > unconstrained + 1e-9;
  }
  EXPECT_GT(optimal, 100);
  EXPECT_GT(improved, 50);
}

TEST(CountSearch, OpenBoundsFindTheIntegerOptimum)
{
  // GlueClasses' fractional example over classes: chord 0 (wanted 5) = 2 K, K (wanted 2) one
  // class of chord 1 and two free pieces, no upper bounds: the LP's K = 2.5 costs 0.5; the
  // integer optimum K = 2 (cost 1; K = 3 costs 1 + 1 = 2).
  const std::vector<ql::ConvexCount> counts = { absolute(1, ql::ConvexCount::unbounded, 5, 1),
    absolute(1, ql::ConvexCount::unbounded, 2, 1) };
  const std::vector<ql::CountRow> rows = { { { 0, 1 }, { 1, -2 } } };
  std::vector<long long> values;
  double objective = 0;
  ASSERT_EQ(ql::searchCounts(counts, rows, 1000, values, objective), ql::MipStatus::Optimal);
  EXPECT_EQ(values, (std::vector<long long>{ 4, 2 }));
  EXPECT_DOUBLE_EQ(objective, 1);
}

TEST(CountSearch, NodeLimitLeavesNothingProven)
{
  // Open counts whose every value contradicts another row (x0 = x1, x0 = x1 + x2, x2 >= 1): the
  // capped search finds nothing and the open one cannot end within the limit, so no counts may
  // be claimed (a search that proved the infeasibility would be right too). A node limit of 1
  // stops a feasible program with a row.
  const long long open = ql::ConvexCount::unbounded;
  const std::vector<ql::ConvexCount> counts = {
    absolute(1, open, 3, 1), absolute(1, open, 1, 0), absolute(1, open, 1, 0)
  };
  const std::vector<ql::CountRow> rows = { { { 0, 1 }, { 1, -1 } },
    { { 0, 1 }, { 1, -1 }, { 2, -1 } } };
  std::vector<long long> values;
  double objective = 0;
  const ql::MipStatus contradicted = ql::searchCounts(counts, rows, 500, values, objective);
  EXPECT_TRUE(
    contradicted == ql::MipStatus::NoSolution || contradicted == ql::MipStatus::Infeasible);
  const std::vector<ql::CountRow> one = { { { 0, 1 }, { 1, -1 }, { 2, -1 } } };
  EXPECT_EQ(ql::searchCounts(counts, one, 1, values, objective), ql::MipStatus::NoSolution);
  ASSERT_EQ(ql::searchCounts(counts, one, 1000, values, objective), ql::MipStatus::Optimal);
  EXPECT_DOUBLE_EQ(objective, 0);
}

TEST(CountSearch, MalformedCountsFail)
{
  ql::ConvexCount c = absolute(2, 5, 3, 1);
  c.breaks.front() = 1; // not at its lower bound
  std::vector<long long> values;
  double objective = 0;
  EXPECT_EQ(ql::searchCounts({ c }, {}, 100, values, objective), ql::MipStatus::Failed);
  EXPECT_EQ(ql::searchCounts({ absolute(1, 5, 3, 1) }, { { { 1, 1 } } }, 100, values, objective),
    ql::MipStatus::Failed); // a row naming no count
  // Not convex: slopes -1 then -2 (the search's bound would not hold).
  ql::ConvexCount concave;
  concave.lower = 1;
  concave.upper = 3;
  concave.breaks = { 1, 2, 3 };
  concave.values = { 0, -1, -3 };
  EXPECT_EQ(ql::searchCounts({ concave }, {}, 100, values, objective), ql::MipStatus::Failed);
  // Convex to its last breakpoint, then a smaller slope above it.
  ql::ConvexCount bent = absolute(1, 6, 3, 1); // slope -1 to 3, then +1
  bent.slopeAbove = -2;
  EXPECT_EQ(ql::searchCounts({ bent }, {}, 100, values, objective), ql::MipStatus::Failed);
  // The same count convex: solved.
  concave.values = { 0, -1, -1.5 };
  ASSERT_EQ(ql::searchCounts({ concave }, {}, 100, values, objective), ql::MipStatus::Optimal);
  EXPECT_EQ(values, (std::vector<long long>{ 3 }));
}
