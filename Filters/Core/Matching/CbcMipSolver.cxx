// The only translation unit that sees CBC (STYLE §3).

#include "Common/Assert.h"
#include "Matching/MipSolver.h"

#include <Cbc_C_Interface.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ql
{
namespace
{

/// CBC's "no bound" (COIN_DBL_MAX); IEEE infinity upsets its preprocessing.
constexpr double kCoinInfinity = std::numeric_limits<double>::max();

/// Columns and rows are buffered and loaded at once (Cbc_loadProblem): Cbc_addRow appends to a
/// packed matrix that is copied on every call, quadratic at 300k rows.
class CbcMipSolver final : public MipSolver
{
public:
  CbcMipSolver()
    : model_(Cbc_newModel())
  {
    QL_ASSERT(model_ != nullptr, "Cbc_newModel failed");
  }
  ~CbcMipSolver() override { Cbc_deleteModel(model_); }
  CbcMipSolver(const CbcMipSolver&) = delete;
  CbcMipSolver& operator=(const CbcMipSolver&) = delete;

  //----------------------------------------------------------------------------------------------
  int addColumn(double cost, double lower, double upper, bool integer) override
  {
    cost_.push_back(cost);
    columnLower_.push_back(std::isinf(lower) ? -kCoinInfinity : lower);
    columnUpper_.push_back(std::isinf(upper) ? kCoinInfinity : upper);
    integer_.push_back(integer ? 1 : 0);
    return static_cast<int>(cost_.size()) - 1;
  }

  //----------------------------------------------------------------------------------------------
  void addRow(const std::vector<int>& columns,
    const std::vector<double>& coefficients,
    double lower,
    double upper) override
  {
    QL_ASSERT(columns.size() == coefficients.size(),
      "row with " << columns.size() << " columns and " << coefficients.size() << " coefficients");
    if (std::isinf(lower) && std::isinf(upper))
    {
      return;
    }
    std::vector<int> sorted = columns;
    std::sort(sorted.begin(), sorted.end());
    QL_ASSERT(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() &&
        (sorted.empty() || (sorted.front() >= 0 && sorted.back() < static_cast<int>(cost_.size()))),
      "row with a repeated or unknown column");
    rowStart_.push_back(static_cast<int>(rowColumns_.size()));
    rowColumns_.insert(rowColumns_.end(), columns.begin(), columns.end());
    rowValues_.insert(rowValues_.end(), coefficients.begin(), coefficients.end());
    rowLower_.push_back(std::isinf(lower) ? -kCoinInfinity : lower);
    rowUpper_.push_back(std::isinf(upper) ? kCoinInfinity : upper);
  }

  void setMipStart(const std::vector<double>& values) override
  {
    QL_ASSERT(values.size() == cost_.size(),
      "MIP start has " << values.size() << " values for " << cost_.size() << " columns");
    mipStart_ = values;
  }
  void setTimeLimit(double seconds) override { timeLimit_ = std::max(0.01, seconds); }
  void setNodeLimit(long long nodes) override { nodeLimit_ = nodes; }
  void setRelativeGap(double gap) override { gap_ = gap; }
  void setThreads(int threads, bool deterministic) override
  {
    threads_ = threads;
    deterministic_ = deterministic;
  }

  //----------------------------------------------------------------------------------------------
  MipStatus solve() override
  {
    load();
    Cbc_solve(model_);
    const int numberOfColumns = static_cast<int>(cost_.size());
    const double* best = Cbc_bestSolution(model_);
    if (best != nullptr)
    {
      solution_.assign(best, best + numberOfColumns);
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
  //----------------------------------------------------------------------------------------------
  /// Column-major matrix from the buffered rows, then the parameters and the MIP start.
  void load()
  {
    const int numberOfColumns = static_cast<int>(cost_.size());
    const int numberOfRows = static_cast<int>(rowLower_.size());
    rowStart_.push_back(static_cast<int>(rowColumns_.size()));
    std::vector<CoinBigIndex> start(numberOfColumns + 1, 0);
    for (int column : rowColumns_)
    {
      ++start[column + 1];
    }
    for (int c = 0; c < numberOfColumns; ++c)
    {
      start[c + 1] += start[c];
    }
    std::vector<CoinBigIndex> next(start.begin(), start.end() - 1);
    std::vector<int> index(rowColumns_.size());
    std::vector<double> value(rowColumns_.size());
    for (int r = 0; r < numberOfRows; ++r)
    {
      for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k)
      {
        const CoinBigIndex at = next[rowColumns_[k]]++;
        index[at] = r;
        value[at] = rowValues_[k];
      }
    }
    Cbc_setLogLevel(model_, 0);
    Cbc_setParameter(model_, "timeMode", "elapsed"); // the limit is wall clock, as ours
    Cbc_setMaximumSeconds(model_, timeLimit_);
    if (nodeLimit_ > 0)
    {
      Cbc_setMaximumNodes(
        model_, static_cast<int>(std::min<long long>(nodeLimit_, std::numeric_limits<int>::max())));
    }
    // CBC 2.10.8 crashes in CglPreProcess::postProcess when the limit strikes inside a
    // preprocessed search (seen with loaded clique models); our rows need no preprocessing.
    Cbc_setParameter(model_, "preprocess", "off");
    Cbc_setAllowableFractionGap(model_, gap_);
    if (threads_ > 1)
    {
      // CBC's "threads" parameter: 100 + n is n threads with a repeatable search.
      Cbc_setParameter(
        model_, "threads", std::to_string(threads_ + (deterministic_ ? 100 : 0)).c_str());
    }
    Cbc_loadProblem(model_,
      numberOfColumns,
      numberOfRows,
      start.data(),
      index.data(),
      value.data(),
      columnLower_.data(),
      columnUpper_.data(),
      cost_.data(),
      rowLower_.data(),
      rowUpper_.data());
    for (int c = 0; c < numberOfColumns; ++c)
    {
      if (integer_[c])
      {
        Cbc_setInteger(model_, c);
      }
    }
    if (!mipStart_.empty())
    {
      std::vector<int> indices(numberOfColumns);
      for (int c = 0; c < numberOfColumns; ++c)
      {
        indices[c] = c;
      }
      Cbc_setMIPStartI(model_, numberOfColumns, indices.data(), mipStart_.data());
    }
  }

  Cbc_Model* model_;
  std::vector<double> cost_, columnLower_, columnUpper_;
  std::vector<char> integer_;
  std::vector<int> rowStart_, rowColumns_;
  std::vector<double> rowValues_, rowLower_, rowUpper_;
  std::vector<double> mipStart_;
  double timeLimit_ = 1e9;
  long long nodeLimit_ = 0;
  double gap_ = 0.0;
  int threads_ = 1;
  bool deterministic_ = true;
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
