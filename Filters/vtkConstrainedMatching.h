/**
 * @class   vtkConstrainedMatching
 * @brief   selects the optimal set of separatrices: the minimum-weight conflict-free perfect
 * matching of the port graph
 *
 * Fourth stage of QuadLayout (DESIGN §5–6). Solves the binary program P1 on the port graph with
 * weights w(e) = BaseLength + α·OffsetLength, then builds the layout of the solution and, should
 * a patch come out invalid, forbids the culprits and solves again (the safety net of DESIGN §6;
 * `NoGoodRounds` counts the rounds, 0 on every mesh we have seen).
 *
 * Inputs: port 0 the quad mesh (output 0 of vtkPortGraphBuilder), port 1 the port graph
 * (output 1 of vtkPortGraphBuilder: its polylines and cell arrays). The graph is rebuilt from the
 * arrays (ports are point-id pairs), so the mesh must be the one the graph was built on; a
 * mismatch is an error naming the graph edge.
 *
 * Output port 0: the selected edges as polylines with the graph's cell arrays (`EdgeId`,
 * `PortFrom`, `PortTo`, `BaseLength`, `OffsetLength`, `Side`, `InBaseComplex`, `IsDiagonal`) plus
 * `Weight` (vtkDoubleArray). Field data: `Objective`, `BaseComplexObjective`, `LowerBound`,
 * `Gap`, `SolveSeconds`, `Alpha`, `Epsilon` (vtkDoubleArray); `Status` and `Strategy`
 * (vtkStringArray; Status is "Optimal", "TimeLimit", "Aborted", "Infeasible", "Failed", or
 * "NothingToOptimise" for a mesh without ports: a torus, a cylinder); `ConflictRowsUsed`,
 * `Iterations`, `NoGoodRounds`, `NumberOfLayoutPatches`, `NumberOfBaseComplexPatches`
 * (vtkIntArray). A TimeLimit result is a valid layout at least as good as B: it comes with a
 * warning and its gap. A mesh without singularity passes through with an empty selection.
 *
 * Parameters: Alpha (offset weight α, default 10, range [0, 1e6]); TimeLimit (seconds, default
 * 60); Strategy (0 LEMON branch-and-bound, the default; 1 CBC with lazy clique rows; 2 CBC with
 * every conflict pair up front, for comparison only); Threads (default 1; with 2 or more the
 * LEMON tree and CBC run side by side, the same objective but possibly another optimum);
 * RelativeGap (stop within this relative gap, default 0 = prove the optimum).
 *
 * Singularity-pair removal (DESIGN §9, off by default): with RemoveSingularityPairs on, close
 * valence 3–5 pairs (joined by an edge of the graph of size max(base, offset) <=
 * MaximumPairSize) are candidates, and pairs are removed greedily, closest first, while the
 * program stays feasible, the layout valid and the objective grows by at most PairWeight per
 * pair. The selection then carries `RemovablePairs`, `RemovedSingularityPairs` (vtkIntArray)
 * and `RemovedSingularities` (vtkIntArray of point ids, read by vtkQuadLayoutRemesher); output
 * port 1 holds the candidate pairs as lines (valence 3 to valence 5) with `PairSize`,
 * `PairRemoved`, `BaseLength`, `OffsetLength` cell arrays (empty when removal is off).
 *
 * @sa vtkPortGraphBuilder vtkQuadLayoutRemesher
 */
#ifndef vtkConstrainedMatching_h
#define vtkConstrainedMatching_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"
#include <vtkMath.h> // for the NaN of the progress figures

#include <utility> // for std::pair
#include <vector>  // for std::vector

namespace ql
{
class QuadMesh;
struct PortGraph;
struct OptimalLayoutOptions;
struct OptimalLayoutResult;
struct PairRemovalLayoutResult;
}

class QUADLAYOUTFILTERS_EXPORT vtkConstrainedMatching : public vtkPolyDataAlgorithm
{
public:
  static vtkConstrainedMatching* New();
  vtkTypeMacro(vtkConstrainedMatching, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Strategies
  {
    LemonBranchAndBound = 0,
    CbcLazyCliques = 1,
    CbcAllPairs = 2
  };

  ///@{
  /// Offset weight α in w(e) = |base| + α·|offset| (DESIGN §5). Default 10 (the paper's).
  vtkSetClampMacro(Alpha, double, 0.0, 1.0e6);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /// Wall-clock limit of the solve in seconds; past it the best layout found is returned with
  /// status TimeLimit and its gap. Default 60.
  vtkSetClampMacro(TimeLimit, double, 0.001, 1.0e7);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /// The solver engine (see Strategies). Default LemonBranchAndBound.
  vtkSetClampMacro(Strategy, int, LemonBranchAndBound, CbcAllPairs);
  vtkGetMacro(Strategy, int);
  ///@}

  ///@{
  /// Default 1: the same selection every run. 2 or more: strategy 0 runs its tree and CBC side by
  /// side (first proof wins; the objective is the same whenever Optimal, the selection may be
  /// another optimum); CBC strategies give CBC that many threads (its repeatable mode).
  vtkSetClampMacro(Threads, int, 1, 256);
  vtkGetMacro(Threads, int);
  ///@}

  ///@{
  /// Stop once the relative gap is at most this. Default 0 (prove optimality).
  vtkSetClampMacro(RelativeGap, double, 0.0, 1.0);
  vtkGetMacro(RelativeGap, double);
  ///@}

  ///@{
  /// Remove close valence 3–5 singularity pairs (DESIGN §9). Default off.
  vtkSetMacro(RemoveSingularityPairs, bool);
  vtkGetMacro(RemoveSingularityPairs, bool);
  vtkBooleanMacro(RemoveSingularityPairs, bool);
  ///@}

  ///@{
  /// Largest candidate pair, in grid steps (max(base, offset) of the joining edge). Default 8.
  vtkSetClampMacro(MaximumPairSize, int, 1, 100000);
  vtkGetMacro(MaximumPairSize, int);
  ///@}

  ///@{
  /// Objective increase accepted per removed pair (w = base + α·offset units). Default 100.
  vtkSetClampMacro(PairWeight, double, 0.0, 1.0e12);
  vtkGetMacro(PairWeight, double);
  ///@}

  ///@{
  /// During the solve, for observers of the ProgressEvent (the CLI's progress line): the
  /// objective of the best layout found so far, and a proven lower bound on the optimum, of the
  /// solve running (with pair removal: the current attempt's). NaN while not known (before the
  /// first report; a bound while some component has none yet); NaN again after the update.
  vtkGetMacro(ProgressIncumbent, double);
  vtkGetMacro(ProgressBound, double);
  ///@}

  ///@{
  /// Pairs never removed, by their point ids (valence 3, valence 5) on input port 0: e.g. the
  /// pairs whose remeshed region came out with inverted elements (quadlayout run refuses those
  /// and optimises again). Default none.
  void AddRefusedPair(vtkIdType valence3, vtkIdType valence5);
  void RemoveAllRefusedPairs();
  int GetNumberOfRefusedPairs() const { return static_cast<int>(this->RefusedPairs.size()); }
  /// Point `end` (0: valence 3, 1: valence 5) of refused pair i (0 <= i <
  /// GetNumberOfRefusedPairs()).
  vtkIdType GetRefusedPairPoint(int i, int end) const
  {
    return end == 0 ? this->RefusedPairs[i].first : this->RefusedPairs[i].second;
  }
  ///@}

  /// The candidate pairs (output port 1).
  vtkPolyData* GetPairsOutput() { return this->GetOutput(1); }

  /// Connect the port graph (output port 1 of vtkPortGraphBuilder).
  void SetGraphConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkConstrainedMatching();
  ~vtkConstrainedMatching() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The solver's options from this filter's parameters, with progress and abort wired in.
  ql::OptimalLayoutOptions MakeLayoutOptions();
  /// The optimal layout, removing singularity pairs when asked (the result's graph then holds
  /// the crossing edges the selection may use).
  ql::PairRemovalLayoutResult Optimise(const ql::QuadMesh& mesh,
    const ql::PortGraph& graph,
    ql::OptimalLayoutOptions options);
  /// Warnings for a time limit, an abort or the fallback to B; false (after an error) when the
  /// matching failed.
  bool ReportStatus(const ql::OptimalLayoutResult& result);

  double Alpha = 10.0;
  double TimeLimit = 60.0;
  int Strategy = LemonBranchAndBound;
  int Threads = 1;
  double RelativeGap = 0.0;
  bool RemoveSingularityPairs = false;
  int MaximumPairSize = 8;
  double PairWeight = 100.0;
  double ProgressIncumbent = vtkMath::Nan();
  double ProgressBound = vtkMath::Nan();
  std::vector<std::pair<vtkIdType, vtkIdType>> RefusedPairs;

private:
  vtkConstrainedMatching(const vtkConstrainedMatching&) = delete;
  void operator=(const vtkConstrainedMatching&) = delete;
};

#endif
