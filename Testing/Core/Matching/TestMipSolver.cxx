// MipSolver (CbcMipSolver.cxx): a program without integer columns is solved as an LP by Clp alone,
// and its fractional optimum comes back as it is; the same program with integer columns goes to
// CBC's search and comes back integral.
#include "Matching/MipSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace
{
/// max x + y (min -x - y) subject to 2x + y <= 2 and x + 2y <= 2, x, y >= 0: the LP optimum is
/// x = y = 2/3 (objective -4/3), the integer optimum -1 (one of them 1, the other 0).
std::unique_ptr<ql::MipSolver> twoRowProgram(bool integer)
{
  std::unique_ptr<ql::MipSolver> solver = ql::makeCbcMipSolver();
  const double infinity = std::numeric_limits<double>::infinity();
  const int x = solver->addColumn(-1, 0, infinity, integer);
  const int y = solver->addColumn(-1, 0, infinity, integer);
  solver->addRow({ x, y }, { 2, 1 }, -infinity, 2);
  solver->addRow({ x, y }, { 1, 2 }, -infinity, 2);
  return solver;
}
} // namespace

TEST(MipSolver, ProgramWithoutIntegerColumnsGivesItsFractionalLpOptimum)
{
  const std::unique_ptr<ql::MipSolver> solver = twoRowProgram(false);
  ASSERT_EQ(solver->solve(), ql::MipStatus::Optimal);
  const std::vector<double> x = solver->solution();
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0], 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(x[1], 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(solver->objective(), -4.0 / 3.0, 1e-9);
  EXPECT_NEAR(solver->bestBound(), -4.0 / 3.0, 1e-9);
}

TEST(MipSolver, SameProgramWithIntegerColumnsGivesTheIntegerOptimum)
{
  const std::unique_ptr<ql::MipSolver> solver = twoRowProgram(true);
  ASSERT_EQ(solver->solve(), ql::MipStatus::Optimal);
  const std::vector<double> x = solver->solution();
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0] + x[1], 1.0, 1e-9);
  EXPECT_NEAR(solver->objective(), -1.0, 1e-9);
}

TEST(MipSolver, InfeasibleLinearProgramIsReportedInfeasible)
{
  std::unique_ptr<ql::MipSolver> solver = ql::makeCbcMipSolver();
  const double infinity = std::numeric_limits<double>::infinity();
  const int x = solver->addColumn(1, 0, 1, false);
  solver->addRow({ x }, { 1 }, 2, infinity); // x >= 2 but x <= 1
  EXPECT_EQ(solver->solve(), ql::MipStatus::Infeasible);
  EXPECT_TRUE(solver->solution().empty());
}

TEST(MipSolver, PlainSearchGivesTheIntegerOptimum)
{
  // CbcModel's branch and bound alone (setPlainSearch): the same integer optimum.
  const std::unique_ptr<ql::MipSolver> solver = twoRowProgram(true);
  solver->setPlainSearch(true);
  ASSERT_EQ(solver->solve(), ql::MipStatus::Optimal);
  const std::vector<double> x = solver->solution();
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0] + x[1], 1.0, 1e-9);
  EXPECT_NEAR(std::abs(x[0] - 0.5), 0.5, 1e-9); // 0 or 1
  EXPECT_NEAR(solver->objective(), -1.0, 1e-9);
}

TEST(MipSolver, PlainSearchReportsInfeasiblePrograms)
{
  // Infeasible by integrality alone (2x = 1), and with an infeasible LP (x >= 2, x <= 1).
  const double infinity = std::numeric_limits<double>::infinity();
  std::unique_ptr<ql::MipSolver> solver = ql::makeCbcMipSolver();
  solver->setPlainSearch(true);
  int x = solver->addColumn(1, 0, 5, true);
  solver->addRow({ x }, { 2 }, 1, 1);
  EXPECT_EQ(solver->solve(), ql::MipStatus::Infeasible);
  solver = ql::makeCbcMipSolver();
  solver->setPlainSearch(true);
  x = solver->addColumn(1, 0, 1, true);
  solver->addRow({ x }, { 1 }, 2, infinity);
  EXPECT_EQ(solver->solve(), ql::MipStatus::Infeasible);
}

namespace
{
/// min y subject to 2 (x_1 + ... + x_n) + y = n + 1 (n even), all binary, as a plain search: the
/// LP's optimum is 0 (y = 0, the x fractional), the integer one 1 (y = 1, n / 2 of the x at 1), and
/// without cuts only a search of many nodes proves that y = 0 has no integer solution. Columns
/// x_1 .. x_n, then y.
std::unique_ptr<ql::MipSolver> oddSumProgram(int n)
{
  std::unique_ptr<ql::MipSolver> solver = ql::makeCbcMipSolver();
  solver->setPlainSearch(true);
  std::vector<int> columns;
  std::vector<double> coefficients;
  for (int i = 0; i < n; ++i)
  {
    columns.push_back(solver->addColumn(0, 0, 1, true));
    coefficients.push_back(2);
  }
  columns.push_back(solver->addColumn(1, 0, 1, true));
  coefficients.push_back(1);
  solver->addRow(columns, coefficients, n + 1, n + 1);
  return solver;
}
} // namespace

TEST(MipSolver, PlainSearchStoppedByItsNodeLimitIsNotOptimal)
{
  // oddSumProgram(20) stopped after one node: the plain search must say so, Feasible or
  // NoSolution, never Optimal.
  std::unique_ptr<ql::MipSolver> solver = oddSumProgram(20);
  solver->setNodeLimit(1);
  const ql::MipStatus status = solver->solve();
  EXPECT_TRUE(status == ql::MipStatus::Feasible || status == ql::MipStatus::NoSolution)
    << static_cast<int>(status);
  if (status == ql::MipStatus::Feasible)
    EXPECT_NEAR(solver->objective(), 1.0, 1e-9);
}

TEST(MipSolver, PlainSearchProvesAnOptimumThatNeedsManyNodes)
{
  // oddSumProgram(10) without a node limit: the plain search (no cuts) must branch until it
  // proves y = 1, its optimum.
  std::unique_ptr<ql::MipSolver> solver = oddSumProgram(10);
  ASSERT_EQ(solver->solve(), ql::MipStatus::Optimal);
  EXPECT_NEAR(solver->objective(), 1.0, 1e-9);
  const std::vector<double> x = solver->solution();
  ASSERT_EQ(x.size(), 11u);
  double sum = 0;
  for (int i = 0; i < 10; ++i)
    sum += x[i];
  EXPECT_NEAR(sum, 5.0, 1e-9);
  EXPECT_NEAR(x[10], 1.0, 1e-9);
}

namespace
{
/// A program shaped as the glue's merged components (GlueClasses.h), drawn from `seed`: counts
/// n_k in [1, 30] (integer or not), each priced |n_k - wanted_k| by a deviation column d_k >= ±(n_k
/// - wanted_k) (wanted fractional, prices 0.25, 1 or graded 2.x as the glue's bands, chords and
/// skips), tied by rows n_a = n_b + n_c as arcs of two pieces. Deterministic (a fixed LCG).
std::unique_ptr<ql::MipSolver> glueLikeProgram(unsigned seed, bool integer, bool plain)
{
  unsigned state = seed * 2654435761u + 12345u;
  const auto next = [&state]()
  {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) % 1000u;
  };
  const double infinity = std::numeric_limits<double>::infinity();
  std::unique_ptr<ql::MipSolver> solver = ql::makeCbcMipSolver();
  solver->setPlainSearch(plain);
  solver->setThreads(1, true);
  const int counts = 12;
  const double prices[] = { 0.25, 1.0, 2.0, 2.37, 3.1 };
  std::vector<int> n(counts);
  for (int k = 0; k < counts; ++k)
  {
    n[k] = solver->addColumn(0, 1, 30, integer);
    const double wanted = 1 + 0.01 * next();
    const int d = solver->addColumn(prices[next() % 5], 0, infinity, false);
    solver->addRow({ n[k], d }, { 1, -1 }, -infinity, wanted);
    solver->addRow({ n[k], d }, { 1, 1 }, wanted, infinity);
  }
  for (int r = 0; r < 5; ++r)
  {
    const int a = static_cast<int>(next() % counts);
    const int b = static_cast<int>((a + 1 + next() % (counts - 1)) % counts);
    int c = static_cast<int>(next() % counts);
    while (c == a || c == b)
      c = (c + 1) % counts;
    solver->addRow({ n[a], n[b], n[c] }, { 1, -1, -1 }, 0, 0);
  }
  return solver;
}
} // namespace

TEST(MipSolver, PlainSearchReachesTheDriversOptimumOnGlueLikePrograms)
{
  // The plain search's branching (MipSolver::setPlainSearch) against CbcMain1 with its cuts and
  // heuristics: the same optimum on every program (ties may pick other counts), its counts
  // integral. Counted: the programs whose LP optimum is below the integer one (a search was
  // needed).
  int searched = 0;
  for (unsigned seed = 0; seed < 40; ++seed)
  {
    const std::unique_ptr<ql::MipSolver> driver = glueLikeProgram(seed, true, false);
    const std::unique_ptr<ql::MipSolver> plain = glueLikeProgram(seed, true, true);
    const std::unique_ptr<ql::MipSolver> lp = glueLikeProgram(seed, false, false);
    const ql::MipStatus expected = driver->solve();
    ASSERT_EQ(plain->solve(), expected) << "seed " << seed;
    if (expected != ql::MipStatus::Optimal)
      continue;
    ASSERT_EQ(lp->solve(), ql::MipStatus::Optimal) << "seed " << seed;
    searched += lp->objective() < driver->objective() - 1e-6 ? 1 : 0;
    EXPECT_NEAR(plain->objective(), driver->objective(), 1e-6) << "seed " << seed;
    const std::vector<double> x = plain->solution();
    for (double v : x)
      EXPECT_GE(v, -1e-9) << "seed " << seed;
    for (size_t k = 0; k < 12; ++k)
      EXPECT_NEAR(x[2 * k], std::round(x[2 * k]), 1e-9) << "seed " << seed;
  }
  EXPECT_GE(searched, 20); // 26 of the 40 draws
}

namespace
{
/// min Σ_k |n_k - wanted_k| over n_0 = n_1 + n_2, n_3 = n_0 + n_4, n_k in [1, 50] (an LP of
/// the glue's shape, deviation columns d_k >= ±(n_k - wanted_k)); the glue's rounds differ so,
/// in the wanted counts alone.
std::unique_ptr<ql::MipSolver> wantedCountsLp(const std::vector<double>& wanted)
{
  const double infinity = std::numeric_limits<double>::infinity();
  std::unique_ptr<ql::MipSolver> solver = ql::makeCbcMipSolver();
  std::vector<int> n;
  for (const double w : wanted)
  {
    n.push_back(solver->addColumn(0, 1, 50, false));
    const int d = solver->addColumn(1, 0, infinity, false);
    solver->addRow({ n.back(), d }, { 1, -1 }, -infinity, w);
    solver->addRow({ n.back(), d }, { 1, 1 }, w, infinity);
  }
  solver->addRow({ n[0], n[1], n[2] }, { 1, -1, -1 }, 0, 0);
  solver->addRow({ n[3], n[0], n[4] }, { 1, -1, -1 }, 0, 0);
  return solver;
}
} // namespace

TEST(MipSolver, LinearStartFromAnotherRoundsBasisReachesTheSameOptimum)
{
  // The basis of the LP at one set of wanted counts starts the LP at others
  // (setLinearStart): the optimum must be that of the second LP solved from scratch, not the
  // first's basis read at the new bounds (most of these move the optimum to another basis).
  const std::unique_ptr<ql::MipSolver> first = wantedCountsLp({ 7.3, 2.2, 3.9, 13.1, 4.6 });
  ASSERT_EQ(first->solve(), ql::MipStatus::Optimal);
  const std::shared_ptr<const ql::LinearBasis> basis = first->linearBasis();
  ASSERT_NE(basis, nullptr);
  const std::vector<std::vector<double>> rounds = { { 7.3, 2.2, 3.9, 13.1, 4.6 },
    { 12.4, 3.7, 6.6, 22.3, 7.8 },
    { 2.0, 9.5, 1.2, 3.0, 20.0 },
    { 30.0, 0.2, 0.5, 4.0, 1.0 },
    { 1.0, 1.0, 1.0, 1.0, 1.0 } };
  for (size_t r = 0; r < rounds.size(); ++r)
  {
    const std::vector<double>& wanted = rounds[r];
    const std::unique_ptr<ql::MipSolver> cold = wantedCountsLp(wanted);
    const std::unique_ptr<ql::MipSolver> warm = wantedCountsLp(wanted);
    warm->setLinearStart(basis);
    ASSERT_EQ(cold->solve(), ql::MipStatus::Optimal);
    ASSERT_EQ(warm->solve(), ql::MipStatus::Optimal) << "round " << r;
    EXPECT_NEAR(warm->objective(), cold->objective(), 1e-9) << "round " << r;
    const std::vector<double> x = warm->solution();
    ASSERT_EQ(x.size(), 10u);
    EXPECT_NEAR(x[0], x[2] + x[4], 1e-9) << "round " << r; // n_0 = n_1 + n_2
    EXPECT_NEAR(x[6], x[0] + x[8], 1e-9) << "round " << r; // n_3 = n_0 + n_4
    double deviation = 0;
    for (int k = 0; k < 5; ++k)
    {
      EXPECT_GE(x[2 * k], 1 - 1e-9) << "round " << r;
      deviation += std::abs(x[2 * k] - wanted[k]);
    }
    EXPECT_NEAR(deviation, warm->objective(), 1e-9) << "round " << r;
    EXPECT_NE(warm->linearBasis(), nullptr);
  }
  // A basis of another shape is ignored: the LP is solved from scratch.
  const std::unique_ptr<ql::MipSolver> other = twoRowProgram(false);
  other->setLinearStart(basis);
  ASSERT_EQ(other->solve(), ql::MipStatus::Optimal);
  EXPECT_NEAR(other->objective(), -4.0 / 3.0, 1e-9);
}
