/**
 * @class   vtkPortGraphBuilder
 * @brief   builds the port graph G: every candidate separatrix of a quad mesh and their conflicts
 *
 * Third stage of QuadLayout (DESIGN §3–4). Input: a valid quad mesh (vtkQuadMeshValidator);
 * an invalid one is an error naming the first problem. An empty input gives empty outputs.
 *
 * Output port 0: the input mesh passed through, with field data (vtkIntArray unless said)
 * `NumberOfSingularities`, `NumberOfGraphNodes` (ports + virtual nodes), `NumberOfGraphEdges`,
 * `NumberOfBaseComplexEdges`, `NumberOfDisjointConflicts` (C_disj), `NumberOfDiagonalConflicts`
 * (C_diag), `NumberOfFlatConflicts` (C_flat), `Epsilon` (vtkDoubleArray), `GraphSeconds`
 * and `ConflictSeconds` (vtkDoubleArray, wall time), and, when OutputConflictPairs is on,
 * `ConflictPairs` (vtkIdTypeArray, 2 components: the two edge ids of each conflicting pair).
 *
 * Output port 1: one polyline per edge of G, drawn on the surface (its realisation; B edges run
 * along mesh edges), in edge order (B first), so that cell id = edge id. Cell arrays:
 * `EdgeId` (vtkIntArray); `PortFrom` and `PortTo` (vtkIdTypeArray, 2 components: component 0
 * the start port, component 1 the far port, each as its (from point id, to point id) pair; at a
 * virtual boundary node the far port is (boundary point id, -1)); `BaseLength` and
 * `OffsetLength` (vtkIntArray, n and m in edges); `Side` (vtkIntArray: +1 left, -1 right, 0 B);
 * `InBaseComplex`, `IsDiagonal` (vtkUnsignedCharArray 0/1); field data `Epsilon`.
 *
 * Parameters: Epsilon (ratio tolerance of the reduction, DESIGN §3.7; default 0 = off, range
 * [0, 1]; it changes the optimum, so it is reported), OutputConflictPairs (default off: the
 * pair list can be large), ComputeConflictCounts (default on: enumerates every conflict),
 * MaximumMemory (MiB for the candidates and conflict pairs, default 0 = no limit; past it an
 * error saying how much was needed).
 *
 * @sa vtkSingularityExtractor vtkConstrainedMatching
 */
#ifndef vtkPortGraphBuilder_h
#define vtkPortGraphBuilder_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

class QUADLAYOUTFILTERS_EXPORT vtkPortGraphBuilder : public vtkPolyDataAlgorithm
{
public:
  static vtkPortGraphBuilder* New();
  vtkTypeMacro(vtkPortGraphBuilder, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Reduction tolerance ε on the ratio offset/base (DESIGN §3.7). Default 0 (off).
  vtkSetClampMacro(Epsilon, double, 0.0, 1.0);
  vtkGetMacro(Epsilon, double);
  ///@}

  ///@{
  /// Add the conflicting pairs as field data `ConflictPairs`. Default off.
  vtkSetMacro(OutputConflictPairs, bool);
  vtkGetMacro(OutputConflictPairs, bool);
  vtkBooleanMacro(OutputConflictPairs, bool);
  ///@}

  ///@{
  /// Enumerate all conflicts for the counts (C_disj, C_diag, C_flat). Default on.
  vtkSetMacro(ComputeConflictCounts, bool);
  vtkGetMacro(ComputeConflictCounts, bool);
  vtkBooleanMacro(ComputeConflictCounts, bool);
  ///@}

  ///@{
  /// Memory budget in MiB for the candidates and the conflict pairs, whose size the mesh does
  /// not bound (DESIGN §3–4); past it RequestData fails with a message saying how much was
  /// needed, instead of the process being killed by the system. Default 0 (no limit).
  vtkSetClampMacro(MaximumMemory, double, 0.0, 1.0e9);
  vtkGetMacro(MaximumMemory, double);
  ///@}

  /// The graph's edges as polylines (output port 1).
  vtkPolyData* GetGraphOutput();

protected:
  vtkPortGraphBuilder();
  ~vtkPortGraphBuilder() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Epsilon = 0.0;
  bool OutputConflictPairs = false;
  bool ComputeConflictCounts = true;
  double MaximumMemory = 0.0;

private:
  vtkPortGraphBuilder(const vtkPortGraphBuilder&) = delete;
  void operator=(const vtkPortGraphBuilder&) = delete;
};

#endif
