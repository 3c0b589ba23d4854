// The only translation unit that sees CBC (STYLE §3).

#include "Assert.h"
#include "MipSolver.h"

#include <Cbc_C_Interface.h>

#include <cmath>
#include <limits>
#include <string>

namespace ql
{
namespace
{

class CbcMipSolver final : public MipSolver
{
public:
  CbcMipSolver()
    : model_(Cbc_newModel())
  {
    QL_ASSERT(model_ != nullptr, "Cbc_newModel failed");
    Cbc_setLogLevel(model_, 0);
    Cbc_setParameter(model_, "timeMode", "elapsed"); // the limit is wall clock, as ours
  }
  ~CbcMipSolver() override { Cbc_deleteModel(model_); }
  CbcMipSolver(const CbcMipSolver&) = delete;
  CbcMipSolver& operator=(const CbcMipSolver&) = delete;

  //----------------------------------------------------------------------------------------------
  int addColumn(double cost, double lower, double upper, bool integer) override
  {
    Cbc_addCol(model_, "", lower, upper, cost, integer ? 1 : 0, 0, nullptr, nullptr);
    return numberOfColumns_++;
  }

  //----------------------------------------------------------------------------------------------
  void addRow(const std::vector<int>& columns, const std::vector<double>& coefficients,
    double lower, double upper) override
  {
    QL_ASSERT(columns.size() == coefficients.size(), "row with " << columns.size()
                << " columns and " << coefficients.size() << " coefficients");
    const int nz = static_cast<int>(columns.size());
    if (std::isinf(lower) && std::isinf(upper))
    {
      return;
    }
    if (lower == upper)
    {
      Cbc_addRow(model_, "", nz, columns.data(), coefficients.data(), 'E', upper);
    }
    else if (std::isinf(lower))
    {
      Cbc_addRow(model_, "", nz, columns.data(), coefficients.data(), 'L', upper);
    }
    else if (std::isinf(upper))
    {
      Cbc_addRow(model_, "", nz, columns.data(), coefficients.data(), 'G', lower);
    }
    else
    {
      Cbc_addRow(model_, "", nz, columns.data(), coefficients.data(), 'L', upper);
      Cbc_addRow(model_, "", nz, columns.data(), coefficients.data(), 'G', lower);
    }
  }

  //----------------------------------------------------------------------------------------------
  void setMipStart(const std::vector<double>& values) override
  {
    QL_ASSERT(static_cast<int>(values.size()) == numberOfColumns_, "MIP start has "
                << values.size() << " values for " << numberOfColumns_ << " columns");
    std::vector<int> indices(values.size());
    for (int i = 0; i < numberOfColumns_; ++i)
    {
      indices[i] = i;
    }
    Cbc_setMIPStartI(model_, numberOfColumns_, indices.data(), values.data());
  }

  void setTimeLimit(double seconds) override { Cbc_setMaximumSeconds(model_, std::max(0.01, seconds)); }
  void setRelativeGap(double gap) override { Cbc_setAllowableFractionGap(model_, gap); }

  //----------------------------------------------------------------------------------------------
  void setThreads(int threads, bool deterministic) override
  {
    if (threads > 1)
    {
      // CBC's "threads" parameter: 100 + n is n threads with a repeatable search.
      Cbc_setParameter(model_, "threads", std::to_string(threads + (deterministic ? 100 : 0)).c_str());
    }
  }

  //----------------------------------------------------------------------------------------------
  MipStatus solve() override
  {
    Cbc_solve(model_);
    const double* best = Cbc_bestSolution(model_);
    if (best != nullptr)
    {
      solution_.assign(best, best + numberOfColumns_);
      objective_ = Cbc_getObjValue(model_);
    }
    bound_ = Cbc_getBestPossibleObjValue(model_);
    if (Cbc_isProvenOptimal(model_))
    {
      return best != nullptr ? MipStatus::Optimal : MipStatus::Failed;
    }
    if (Cbc_isProvenInfeasible(model_))
    {
      return MipStatus::Infeasible;
    }
    if (Cbc_isAbandoned(model_))
    {
      return MipStatus::Failed;
    }
    return best != nullptr ? MipStatus::Feasible : MipStatus::NoSolution;
  }

  std::vector<double> solution() const override { return solution_; }
  double objective() const override { return objective_; }
  double bestBound() const override { return bound_; }

private:
  Cbc_Model* model_;
  int numberOfColumns_ = 0;
  std::vector<double> solution_;
  double objective_ = std::numeric_limits<double>::infinity();
  double bound_ = -std::numeric_limits<double>::infinity();
};

} // namespace

//------------------------------------------------------------------------------------------------
std::unique_ptr<MipSolver> makeCbcMipSolver()
{
  return std::make_unique<CbcMipSolver>();
}

} // namespace ql
