/**
 * @class   vtkQuadMeshValidator
 * @brief   annotates a polygonal surface with everything that keeps it from being a valid quad mesh
 *
 * The first stage of QuadLayout (DESIGN §1–2). It does not fail on bad input: it passes the
 * input through and says what is wrong, so that ParaView can show the faulty faces. Later
 * stages require a valid mesh (pure quads, edge- and vertex-manifold, consistently oriented,
 * finite coordinates, no degenerate face); several connected components are valid.
 *
 * Output (port 0): the input (with the requested repairs) plus
 * - cell array `QuadValidity` (vtkUnsignedIntArray): a bitfield per face, 0 when the face is
 *   fine; bits are ql::FaceValidityBits (1 not a quad, 2 point id out of range, 4 repeated
 *   vertex, 8 degenerate, 16 non-manifold edge, 32 non-manifold vertex, 64 inconsistently
 *   oriented, 128 uses a non-finite point);
 * - field data `IsValidQuadMesh` (vtkIntArray, 0/1), one vtkIntArray per problem kind named
 *   `NumberOf<Kind>` (e.g. `NumberOfNonQuadFaces`), `ConnectedComponents`, `FlippedFaces`,
 *   `DroppedPoints`, and `ValidationMessages` (vtkStringArray, one sentence per problem naming
 *   the face, edge or point id);
 * - when points were dropped, point array `OriginalPointId`.
 * Vertex and line cells are passed through and ignored; an empty input gives an empty output.
 *
 * @sa vtkSingularityExtractor
 */
#ifndef vtkQuadMeshValidator_h
#define vtkQuadMeshValidator_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

#include <string> // for ProblemSummary

class QUADLAYOUTFILTERS_EXPORT vtkQuadMeshValidator : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshValidator* New();
  vtkTypeMacro(vtkQuadMeshValidator, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Flip faces so that every orientable component is consistently oriented (the lowest face id
   * of each component keeps its orientation). Default off.
   */
  vtkSetMacro(RepairOrientation, bool);
  vtkGetMacro(RepairOrientation, bool);
  vtkBooleanMacro(RepairOrientation, bool);
  ///@}

  ///@{
  /**
   * Remove points that no face uses (point data follows, `OriginalPointId` records the input
   * id). Vertex and line cells (a user's feature edges) are renumbered with their cell data; one
   * on a removed point is removed too, with a warning. Default off: unused points are reported
   * but do not make a mesh invalid.
   */
  vtkSetMacro(DropUnusedPoints, bool);
  vtkGetMacro(DropUnusedPoints, bool);
  vtkBooleanMacro(DropUnusedPoints, bool);
  ///@}

  ///@{
  /**
   * Treat zero-area faces as errors. Default off: they are reported (bit 8 of QuadValidity,
   * `NumberOfDegenerateFaces`, a warning) but the method works on connectivity alone.
   */
  vtkSetMacro(RejectDegenerateFaces, bool);
  vtkGetMacro(RejectDegenerateFaces, bool);
  vtkBooleanMacro(RejectDegenerateFaces, bool);
  ///@}

  ///@{
  /**
   * Maximum number of messages listed per problem kind (counts stay exact). Default 100.
   */
  vtkSetClampMacro(MaximumMessagesPerKind, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumMessagesPerKind, int);
  ///@}

  /// Whether the last execution found a valid quad mesh (after repairs).
  vtkGetMacro(IsValid, bool);

  /**
   * When the last execution found the input invalid: one line per problem, indented by two
   * spaces, the ones that make the mesh invalid first, at most 10, then "  ... (N more)"; empty
   * otherwise. The other stages' errors on an invalid input and the quadlayout CLI show the
   * same lines.
   */
  const char* GetProblemSummary() const { return this->ProblemSummary.c_str(); }

protected:
  vtkQuadMeshValidator();
  ~vtkQuadMeshValidator() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool RepairOrientation = false;
  bool DropUnusedPoints = false;
  bool RejectDegenerateFaces = false;
  int MaximumMessagesPerKind = 100;
  bool IsValid = false;
  std::string ProblemSummary;

private:
  vtkQuadMeshValidator(const vtkQuadMeshValidator&) = delete;
  void operator=(const vtkQuadMeshValidator&) = delete;
};

#endif
