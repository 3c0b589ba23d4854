// The only translation unit that sees CBC (STYLE §3). CBC's C++ driver (CbcMain1, what the cbc
// program and its C interface run) rather than the C interface: only the C++ side lets a
// search running beside it stop CBC and trade solutions with it (CbcEventHandler).

#include "Common/Assert.h"
#include "Matching/MipSolver.h"

#include <CbcEventHandler.hpp>
#include <CbcModel.hpp>
#include <CbcSolver.hpp>
#include <ClpSimplex.hpp>
#include <ClpSolve.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

namespace ql
{
namespace
{

/// CBC's "no bound" (COIN_DBL_MAX); IEEE infinity upsets its preprocessing.
constexpr double kCoinInfinity = std::numeric_limits<double>::max();

/// Between nodes: stop when the monitor asks, publish CBC's new incumbents, adopt better ones
/// found elsewhere (CbcModel::setBestSolution checks them against the rows first).
class MonitorEvents final : public CbcEventHandler
{
public:
  explicit MonitorEvents(MipMonitor* monitor)
    : monitor_(monitor)
  {
  }
  CbcEventHandler* clone() const override { return new MonitorEvents(*this); }

  CbcAction event(CbcEvent whichEvent) override
  {
    if (monitor_ == nullptr || model_ == nullptr)
    {
      return noAction;
    }
    const int columns = model_->getNumCols();
    const double* best = model_->bestSolution();
    if (best != nullptr && model_->getObjValue() < published_ - 1e-9)
    {
      published_ = model_->getObjValue();
      monitor_->solutionFound(std::vector<double>(best, best + columns), published_);
    }
    const bool betweenSteps = whichEvent == node || whichEvent == treeStatus;
    if ((betweenSteps || whichEvent == generatedCuts || whichEvent == heuristicPass) &&
      monitor_->stopRequested())
    {
      return stop;
    }
    if (betweenSteps)
    {
      const double bound = model_->getBestPossibleObjValue();
      if (std::abs(bound) < 1e300) // CBC's "none yet" is ±COIN_DBL_MAX
      {
        monitor_->boundFound(bound);
      }
      std::vector<double> values;
      double found = 0.0;
      // Each solution is offered once: CBC may decline one (then its objective stays put).
      const double current =
        std::min(best != nullptr ? model_->getObjValue() : kCoinInfinity, adopted_);
      if (monitor_->betterSolution(current, values, found) &&
        static_cast<int>(values.size()) == columns)
      {
        adopted_ = found;
        published_ = std::min(published_, found); // it came from the monitor: not sent back
        model_->setBestSolution(CBC_ROUNDING, found, values.data(), 0);
      }
    }
    return noAction;
  }

private:
  MipMonitor* monitor_;
  double published_ = kCoinInfinity;
  double adopted_ = kCoinInfinity;
};

/// CbcMain1's hook runs with the model that really searches (a copy of ours): the event
/// handler goes there. CbcMain1 takes a plain function, hence the thread-local hand-over.
thread_local MipMonitor* currentMonitor = nullptr;

int attachMonitor(CbcModel* model, int whereFrom)
{
  if (whereFrom == 3 && currentMonitor != nullptr) // 3: just before branch-and-bound
  {
    MonitorEvents events(currentMonitor);
    model->passInEventHandler(&events);
  }
  return 0;
}

/// Columns and rows are buffered and loaded at once (one column-major matrix).
class CbcMipSolver final : public MipSolver
{
public:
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
  void setMonitor(MipMonitor* monitor) override { monitor_ = monitor; }
  void setCliqueModelTuning(bool on) override { cliqueTuning_ = on; }
  void setPreprocessing(bool on) override { preprocess_ = on; }
  void setRootOnly(int cutPasses) override { rootCutPasses_ = cutPasses; }
  void setPlainSearch(bool on) override { plain_ = on; }
  void setLinearStart(std::shared_ptr<const LinearBasis> basis) override
  {
    linearStart_ = std::move(basis);
  }
  std::shared_ptr<const LinearBasis> linearBasis() const override { return linearBasis_; }

  //----------------------------------------------------------------------------------------------
  MipStatus solve() override
  {
    if (monitor_ != nullptr && monitor_->stopRequested())
    {
      return MipStatus::NoSolution; // the search beside finished while the model was built
    }
    if (std::find(integer_.begin(), integer_.end(), 1) == integer_.end())
    {
      return solveLinearProgram();
    }
    if (plain_)
    {
      return solvePlain();
    }
    OsiClpSolverInterface solver;
    load(solver);
    CbcModel model(solver);
    CbcSolverUsefulData data;
    data.noPrinting_ = true;
    data.useSignalHandler_ = false;
    CbcMain0(model, data);
    model.setLogLevel(0);
    if (!mipStart_.empty())
    {
      // CbcMain1 finds the start's columns by name (what CBC's C interface does too).
      std::vector<std::pair<std::string, double>> start;
      start.reserve(mipStart_.size());
      for (int c = 0; c < static_cast<int>(mipStart_.size()); ++c)
      {
        start.emplace_back(model.solver()->getColName(c), mipStart_[c]);
      }
      model.setMIPStart(start);
    }
    const bool preprocess = preprocess_ && monitor_ != nullptr;
    // Preprocessed: no limit of CBC's own (setPreprocessing); the monitor stops it.
    const std::string seconds = std::to_string(preprocess ? 1e9 : timeLimit_);
    const std::string gap = std::to_string(gap_);
    const std::string threads = std::to_string(threads_ + (deterministic_ ? 100 : 0));
    // Preprocessing only on request (MipSolver::setPreprocessing: CBC's own limit must then be
    // off). Clique tuning: CglProbing trips Clp's assertion lowerValue <= upperValue in
    // ClpNonLinearCost (an abort from CbcModel::branchAndBound's computeLargestAway) on the clique
    // model of fandisk_like_f8000 at ε = 0; Gomory cuts and the heuristics cost more than they
    // give once the tree's incumbent is the start.
    // "threads" 100 + n is n threads with a repeatable search. The limit is wall clock, as ours.
    std::vector<const char*> arguments = { "quadlayout",
      "-log",
      "0",
      "-preprocess",
      preprocess ? "on" : "off",
      "-timeMode",
      "elapsed",
      "-seconds",
      seconds.c_str(),
      "-ratioGap",
      gap.c_str() };
    if (cliqueTuning_)
    {
      arguments.insert(
        arguments.end(), { "-probing", "off", "-gomory", "off", "-heuristics", "off" });
    }
    // CglZeroHalf keeps a cut list of ~76 MB at 1 M quads (the matching stage's largest
    // allocation, issue 12).
    arguments.insert(arguments.end(), { "-zeroHalfCuts", "off" });
    if (threads_ > 1)
    {
      arguments.insert(arguments.end(), { "-threads", threads.c_str() });
    }
    const std::string nodes =
      std::to_string(std::min<long long>(nodeLimit_, std::numeric_limits<int>::max()));
    const std::string passes = std::to_string(rootCutPasses_);
    if (rootCutPasses_ > 0)
    {
      arguments.insert(arguments.end(), { "-passCuts", passes.c_str(), "-maxNodes", "0" });
    }
    else if (nodeLimit_ > 0)
    {
      arguments.insert(arguments.end(), { "-maxNodes", nodes.c_str() });
    }
    arguments.insert(arguments.end(), { "-solve", "-quit" });
    currentMonitor = monitor_;
    CbcMain1(static_cast<int>(arguments.size()), arguments.data(), model, attachMonitor, data);
    currentMonitor = nullptr;

    return readModel(model);
  }

  std::vector<double> solution() const override { return solution_; }
  double objective() const override { return objective_; }
  double bestBound() const override { return bound_; }

private:
  //----------------------------------------------------------------------------------------------
  /// setPlainSearch: CbcModel's own branch and bound from the LP's optimum, nothing added (on
  /// the glue's merged components 1.5-3x less than CbcMain1 with its cut generators: suzanne_
  /// subdiv_f2000_s0 29 -> 9 ms, qex_botijo_miq 11 -> 3 ms, loaded; the same optima).
  MipStatus solvePlain()
  {
    OsiClpSolverInterface solver;
    load(solver);
    solver.messageHandler()->setLogLevel(0);
    solver.initialSolve();
    if (solver.isProvenPrimalInfeasible())
    {
      return MipStatus::Infeasible;
    }
    if (!solver.isProvenOptimal())
    {
      return MipStatus::Failed;
    }
    CbcModel model(solver);
    model.setLogLevel(0);
    model.messageHandler()->setLogLevel(0);
    model.solver()->messageHandler()->setLogLevel(0);
    model.setUseElapsedTime(true); // wall clock, as CbcMain1's "-timeMode elapsed" above
    model.setMaximumSeconds(timeLimit_);
    if (nodeLimit_ > 0)
    {
      model.setMaximumNodes(
        static_cast<int>(std::min<long long>(nodeLimit_, std::numeric_limits<int>::max())));
    }
    model.setAllowableFractionGap(gap_);
    // Strong branching as CBC's default (5 candidates at a node), but each variable's pseudo-costs
    // trusted after its first strong branch rather than its 10th: fandisk_like_f8000_s0's
    // component 48 -> 19 ms (20 -> 10 nodes), the others unchanged, the same counts on all 28
    // default-path meshes (remeshed.obj byte-identical). Strong branching off altogether halved
    // suzanne_subdiv_f2000_s0's (16 -> 8 ms) but took qex_botijo_miq's from 0 nodes to 30 (7 ->
    // 33 ms) and gave qex_botijo_quadcover other counts of the same cost.
    model.setNumberBeforeTrust(1);
    model.branchAndBound();
    return readModel(model);
  }

  /// The status and solution of a finished search.
  MipStatus readModel(CbcModel& model)
  {
    const int numberOfColumns = static_cast<int>(cost_.size());
    const double* best = model.bestSolution();
    if (best != nullptr)
    {
      solution_.assign(best, best + numberOfColumns);
      objective_ = model.getObjValue();
    }
    bound_ = model.getBestPossibleObjValue();
    if (model.isProvenOptimal())
    {
      return best != nullptr ? MipStatus::Optimal : MipStatus::Failed;
    }
    if (model.isProvenInfeasible())
    {
      return MipStatus::Infeasible;
    }
    if (model.isAbandoned())
    {
      return MipStatus::Failed;
    }
    return best != nullptr ? MipStatus::Feasible : MipStatus::NoSolution;
  }

  //----------------------------------------------------------------------------------------------
  /// No integer column: the LP alone, by Clp's dual simplex after its presolve, as CbcMain1
  /// runs it too (OsiClpSolverInterface::initialSolve), without CBC's copies of the model and
  /// its driver around it (the glue's LP relaxation of qm_hedgehog_spikes, 44 584
  /// columns: 0.106 -> 0.097 thread CPU s, min of 3; the same solution on every shared mesh).
  MipStatus solveLinearProgram()
  {
    ClpSimplex model;
    model.setLogLevel(0);
    loadInto(model);
    model.setMaximumWallSeconds(timeLimit_);
    const int size = model.numberColumns() + model.numberRows();
    if (linearStart_ && linearStart_->columns == model.numberColumns() &&
      linearStart_->rows == model.numberRows() &&
      static_cast<int>(linearStart_->status.size()) == size)
    {
      // The dual simplex from the given basis (a basis optimal for other row bounds stays dual
      // feasible, so only the rows it leaves infeasible are pivoted): the glue's second round
      // on qm_hedgehog_spikes (55 640 rows, its chords' wanted counts changed) takes 0 pivots
      // from the first round's basis: 24-26 ms in the remesh instead of ~34 from scratch, and
      // the same solution. Only a clean optimum (status 0, secondary status 0: optimal unscaled
      // too) is taken from the warm start; an infeasibility or anything else (numerical
      // trouble, a limit) is solved again from scratch below, so that a basis from another
      // program can never decide that a program has no counts.
      model.copyinStatus(linearStart_->status.data());
      model.dual();
      if (model.status() == 0 && model.secondaryStatus() == 0)
      {
        return readLinearProgram(model);
      }
      model.allSlackBasis(true);
    }
    ClpSolve options;
    options.setSolveType(ClpSolve::useDual);
    // One presolve pass without the duplicate-row and duplicate-column searches (their sorts
    // cost more than they save on the glue's programs): the glue's LP of hedgehog 0.091 -> 0.075
    // thread CPU s, scorpion 0.029 -> 0.021 (min of 4, loaded), the same counts on every shared
    // mesh.
    options.setPresolveType(ClpSolve::presolveNumber, 1);
    options.setDoDuprow(false);
    options.setDoDupcol(false);
    model.initialSolve(options);
    return readLinearProgram(model);
  }

  /// A solved LP's status, solution and final basis.
  MipStatus readLinearProgram(ClpSimplex& model)
  {
    if (model.isProvenOptimal())
    {
      const double* x = model.primalColumnSolution();
      solution_.assign(x, x + model.numberColumns());
      objective_ = bound_ = model.objectiveValue();
      auto basis = std::make_shared<LinearBasis>();
      basis->columns = model.numberColumns();
      basis->rows = model.numberRows();
      const unsigned char* status = model.statusArray();
      basis->status.assign(status, status + basis->columns + basis->rows);
      linearBasis_ = std::move(basis);
      return MipStatus::Optimal;
    }
    return model.isProvenPrimalInfeasible() ? MipStatus::Infeasible : MipStatus::Failed;
  }

  /// The buffered rows as one column-major matrix, into an OsiClpSolverInterface or a
  /// ClpSimplex (the same loadProblem).
  template<class Solver>
  void loadInto(Solver& solver)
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
    solver.messageHandler()->setLogLevel(0);
    solver.loadProblem(numberOfColumns,
      numberOfRows,
      start.data(),
      index.data(),
      value.data(),
      columnLower_.data(),
      columnUpper_.data(),
      cost_.data(),
      rowLower_.data(),
      rowUpper_.data());
  }

  /// The buffered program into an OsiClpSolverInterface, with its integer columns.
  void load(OsiClpSolverInterface& solver)
  {
    loadInto(solver);
    for (int c = 0; c < static_cast<int>(cost_.size()); ++c)
    {
      if (integer_[c])
      {
        solver.setInteger(c);
      }
    }
  }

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
  MipMonitor* monitor_ = nullptr;
  bool cliqueTuning_ = false;
  bool preprocess_ = false;
  int rootCutPasses_ = 0;
  bool plain_ = false;
  std::shared_ptr<const LinearBasis> linearStart_, linearBasis_;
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
