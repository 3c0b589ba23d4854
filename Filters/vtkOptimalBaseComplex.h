/**
 * @class   vtkOptimalBaseComplex
 * @brief   the whole QuadLayout chain in one filter: quad mesh in, optimal layout and remeshed mesh
 * out
 *
 * Runs vtkPortGraphBuilder → vtkConstrainedMatching → vtkQuadLayoutRemesher inside (DESIGN §1),
 * exposing every parameter of the three stages. The stages are kept between executions, so
 * changing Alpha re-runs the matching and the remesh but not the graph, and changing
 * GridResolution re-runs only the remesh. Input: a valid quad mesh (vtkQuadMeshValidator);
 * errors of a stage are reported as this filter's error.
 *
 * Output port 0: the remeshed quad mesh (`PatchId`, `PatchUV`, and the remesher's field data)
 * plus the field data of the graph and matching stages (`NumberOfGraphEdges`, `Objective`,
 * `BaseComplexObjective`, `LowerBound`, `Gap`, `Status`, `SolveSeconds`, ...).
 * Output port 1: the layout arcs (`ArcId`, `FromNode`, `ToNode`, `LineId`, `IsBoundary`).
 * Output port 2: the selected separatrices (vtkConstrainedMatching's output).
 *
 * Parameters (defaults): Epsilon 0, Alpha 10, TimeLimit 60 s, Strategy 0 (LEMON), Threads 1,
 * RelativeGap 0, SizingMode 1 (TargetEdgeLength), TargetEdgeLength 0 (the input's mean edge
 * length), TargetFaces 10000, GridResolution 9 (SizingMode 0, UniformGrid), as documented on the
 * stages.
 *
 * @sa vtkPortGraphBuilder vtkConstrainedMatching vtkQuadLayoutRemesher
 */
#ifndef vtkOptimalBaseComplex_h
#define vtkOptimalBaseComplex_h

#include "vtkConstrainedMatching.h" // for Strategies
#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"
#include "vtkSmartPointer.h" // for the stage members

class vtkPortGraphBuilder;
class vtkQuadLayoutRemesher;

class QUADLAYOUTFILTERS_EXPORT vtkOptimalBaseComplex : public vtkPolyDataAlgorithm
{
public:
  static vtkOptimalBaseComplex* New();
  vtkTypeMacro(vtkOptimalBaseComplex, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Reduction tolerance ε of the port graph (vtkPortGraphBuilder). Default 0.
  vtkSetClampMacro(Epsilon, double, 0.0, 1.0);
  vtkGetMacro(Epsilon, double);
  ///@}

  ///@{
  /// Offset weight α of the matching (vtkConstrainedMatching). Default 10.
  vtkSetClampMacro(Alpha, double, 0.0, 1.0e6);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /// Time limit of the matching in seconds. Default 60.
  vtkSetClampMacro(TimeLimit, double, 0.001, 1.0e7);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /// Solver engine (vtkConstrainedMatching::Strategies): 0 LEMON branch-and-bound, 1 CBC lazy
  /// cliques, 2 CBC all pairs. Default LemonBranchAndBound.
  vtkSetClampMacro(Strategy,
    int,
    vtkConstrainedMatching::LemonBranchAndBound,
    vtkConstrainedMatching::CbcAllPairs);
  vtkGetMacro(Strategy, int);
  ///@}

  ///@{
  /// CBC threads. Default 1.
  vtkSetClampMacro(Threads, int, 1, 256);
  vtkGetMacro(Threads, int);
  ///@}

  ///@{
  /// Accepted relative gap of the matching. Default 0.
  vtkSetClampMacro(RelativeGap, double, 0.0, 1.0);
  vtkGetMacro(RelativeGap, double);
  ///@}

  ///@{
  /// Quads per patch side K of the remesh's UniformGrid mode. Default 9.
  vtkSetClampMacro(GridResolution, int, 1, 256);
  vtkGetMacro(GridResolution, int);
  ///@}

  ///@{
  /// Remesh sizing (vtkQuadLayoutRemesher::SizingModes): 0 UniformGrid, 1 TargetEdgeLength
  /// (default), 2 TargetFaces; its element size h (0 = the input's mean edge length) and face
  /// count N (default 10000).
  vtkSetClampMacro(SizingMode, int, 0, 2);
  vtkGetMacro(SizingMode, int);
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  vtkSetClampMacro(TargetFaces, int, 1, VTK_INT_MAX);
  vtkGetMacro(TargetFaces, int);
  ///@}

  ///@{
  /// Dihedral angle in degrees above which an input edge is a feature edge that the remesh's
  /// smoothing keeps (vtkQuadLayoutRemesher::FeatureAngle). Default 35, range 0-180; 0 off.
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  /// The layout arcs (output port 1).
  vtkPolyData* GetLayoutOutput();
  /// The selected separatrices (output port 2).
  vtkPolyData* GetSelectionOutput();

protected:
  vtkOptimalBaseComplex();
  ~vtkOptimalBaseComplex() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Epsilon = 0.0;
  double Alpha = 10.0;
  double TimeLimit = 60.0;
  int Strategy = vtkConstrainedMatching::LemonBranchAndBound;
  int Threads = 1;
  double RelativeGap = 0.0;
  int GridResolution = 9;
  int SizingMode = 1;
  double TargetEdgeLength = 0.0;
  int TargetFaces = 10000;
  double FeatureAngle = 35.0;

private:
  vtkOptimalBaseComplex(const vtkOptimalBaseComplex&) = delete;
  void operator=(const vtkOptimalBaseComplex&) = delete;

  vtkSmartPointer<vtkPolyData> InputCopy;
  vtkMTimeType InputCopyTime = 0;
  vtkSmartPointer<vtkPortGraphBuilder> Builder;
  vtkSmartPointer<vtkConstrainedMatching> Matching;
  vtkSmartPointer<vtkQuadLayoutRemesher> Remesher;
};

#endif
