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

TEST(MipSolver, PlainSearchStoppedByItsNodeLimitIsNotOptimal)
{
  // min y subject to 2 (x_1 + ... + x_20) + y = 21, all binary: the LP's optimum is 0 (y = 0,
  // the x fractional), the integer one 1 (y = 1, ten x at 1), and without cuts only a search of
  // many nodes proves that y = 0 has no integer solution. Stopped after one node the plain
  // search must say so: Feasible or NoSolution, never Optimal.
  std::unique_ptr<ql::MipSolver> solver = ql::makeCbcMipSolver();
  solver->setPlainSearch(true);
  solver->setNodeLimit(1);
  std::vector<int> columns;
  std::vector<double> coefficients;
  for (int i = 0; i < 20; ++i)
  {
    columns.push_back(solver->addColumn(0, 0, 1, true));
    coefficients.push_back(2);
  }
  columns.push_back(solver->addColumn(1, 0, 1, true));
  coefficients.push_back(1);
  solver->addRow(columns, coefficients, 21, 21);
  const ql::MipStatus status = solver->solve();
  EXPECT_TRUE(status == ql::MipStatus::Feasible || status == ql::MipStatus::NoSolution)
    << static_cast<int>(status);
  if (status == ql::MipStatus::Feasible)
    EXPECT_NEAR(solver->objective(), 1.0, 1e-9);
}
