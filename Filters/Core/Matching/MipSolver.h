#ifndef QL_MIP_SOLVER_H
#define QL_MIP_SOLVER_H

#include <memory>
#include <vector>

namespace ql
{

/// How a MIP solve ended.
enum class MipStatus
{
  Optimal,    ///< proven optimal (within the allowed gap)
  Feasible,   ///< stopped (time or node limit) with a solution
  NoSolution, ///< stopped (time or node limit) without a solution
  Infeasible, ///< proven infeasible
  Failed,     ///< numerical trouble or a solver error
};

/// What a MIP solve shares with a search running beside it (the two-thread portfolio of the
/// matching stage). The solver calls it from its own thread between nodes; implementations are
/// thread-safe.
class MipMonitor
{
public:
  virtual ~MipMonitor() = default;
  /// True once the other search has finished: the solver stops at its next node.
  virtual bool stopRequested() = 0;
  /// The solver found a solution (one value per column) of this objective.
  virtual void solutionFound(const std::vector<double>& values, double objective) = 0;
  /// A solution of objective < `objective` found elsewhere, for the solver to adopt (its
  /// values in `values`, its objective in `found`); false when there is none.
  virtual bool betterSolution(double objective, std::vector<double>& values, double& found) = 0;
  /// The solver's proven lower bound so far (for progress reports; by default ignored).
  virtual void boundFound(double /*bound*/) {}
};

/// A solved LP's final basis (each column's and row's simplex status), opaque: what
/// MipSolver::setLinearStart starts another LP of the same shape from.
struct LinearBasis
{
  int columns = 0, rows = 0;
  std::vector<unsigned char> status; ///< Clp's, columns then rows
};

/// A small mixed-integer programming interface (STYLE §3), minimisation only: columns, rows
/// lower <= a·x <= upper, a MIP start, one solve. Only CbcMipSolver.cxx includes CBC, as
/// LEMON's lemon/cbc.h hides it. An object is used for one solve.
class MipSolver
{
public:
  virtual ~MipSolver() = default;
  /// Adds a column with its objective coefficient and bounds; returns its index (0, 1, ...).
  virtual int addColumn(double cost, double lower, double upper, bool integer) = 0;
  /// Adds lower <= Σ coefficients[i]·x[columns[i]] <= upper; ±infinity for a one-sided row.
  virtual void addRow(const std::vector<int>& columns,
    const std::vector<double>& coefficients,
    double lower,
    double upper) = 0;
  /// A feasible solution to start from (one value per column).
  virtual void setMipStart(const std::vector<double>& values) = 0;
  virtual void setTimeLimit(double seconds) = 0;
  /// At most this many branch-and-bound nodes (0 = no limit); stopping there is Feasible.
  virtual void setNodeLimit(long long nodes) = 0;
  /// Stop when (objective - bound) <= gap · |objective|.
  virtual void setRelativeGap(double gap) = 0;
  virtual void setThreads(int threads, bool deterministic) = 0;
  /// Tuned for the clique-row model of P1 with a good MIP start: no Gomory cuts and no primal
  /// heuristics (measured on quadriflow_gargoyle at ε = 0.05: 2.5× less CPU to the proof).
  virtual void setCliqueModelTuning(bool on) = 0;
  /// CBC's preprocessing (probing fixes columns and merges pair rows into cliques) before the
  /// search. Then the time limit is not passed to CBC: CBC 2.10.8 crashes in
  /// CglPreProcess::postProcess when its own limit strikes inside a preprocessed search
  /// (reproduced on qm_neptune at ε = 0.05 with 3-4 s limits); the monitor's stop ends the
  /// search instead, at its next node, cut pass or heuristic pass. Needs a monitor that stops at
  /// the deadline; the preprocessing itself is not interruptible.
  virtual void setPreprocessing(bool on) = 0;
  /// CBC's branch and bound alone (CbcModel::branchAndBound on the LP's optimum: no CbcMain1
  /// driver, no cut generators, no heuristics; CBC's strong branching, its pseudo-costs trusted
  /// after one strong branch of a column), for small
  /// programs where the driver's setup and its cut passes cost more than the search (the glue's
  /// merged components, GlueClasses.h). The MIP start, the monitor, the preprocessing, the
  /// threads and setRootOnly do not apply to it; the time and node limits and the gap do.
  virtual void setPlainSearch(bool on) = 0;
  /// > 0: the root only, its cut loop capped at this many passes, then the root's heuristics and
  /// no branching (Feasible or NoSolution unless the root closes the gap); 0: the whole search.
  virtual void setRootOnly(int cutPasses) = 0;
  /// Programs without integer columns only: start the LP from `basis` (linearBasis() of an LP
  /// with as many columns and rows, say the same program with other bounds) by the dual simplex,
  /// without presolve; a basis of another shape is ignored. The optimum's objective is the same
  /// as from scratch; where the optimum is not unique the solution may be another of them. Null:
  /// from scratch (the default).
  virtual void setLinearStart(std::shared_ptr<const LinearBasis> basis) = 0;
  /// After an Optimal solve of a program without integer columns, its final basis; else null.
  virtual std::shared_ptr<const LinearBasis> linearBasis() const = 0;
  /// Polled during the search (not owned; may be null).
  virtual void setMonitor(MipMonitor* monitor) = 0;
  virtual MipStatus solve() = 0;
  /// The best solution found (one value per column); empty if none.
  virtual std::vector<double> solution() const = 0;
  /// Objective of solution().
  virtual double objective() const = 0;
  /// Proven lower bound on the optimum.
  virtual double bestBound() const = 0;
};

/// CBC 2.10 (its solver driver CbcMain1, as the cbc program runs it), silent (log level 0). A
/// program without integer columns (an LP relaxation) is solved by Clp alone (dual simplex after
/// one light presolve pass), without CBC around it; the monitor, the MIP start and the node limit
/// do not apply to it.
std::unique_ptr<MipSolver> makeCbcMipSolver();

} // namespace ql

#endif
