#ifndef QL_VALIDATE_QUAD_MESH_H
#define QL_VALIDATE_QUAD_MESH_H

#include "Common/Progress.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ql
{

/// What can be wrong with an input surface (DESIGN §2 lists what a valid one is).
enum class ProblemKind
{
  EmptyMesh,               ///< no points or no polygons
  NonQuadFace,             ///< polygon with a number of corners other than 4
  PointIdOutOfRange,       ///< polygon refers to a point that does not exist
  RepeatedVertex,          ///< polygon lists the same point twice
  DegenerateFace,          ///< polygon of zero area
  NonManifoldEdge,         ///< edge shared by three or more polygons
  NonManifoldVertex,       ///< the polygons around a point form more than one fan
  InconsistentOrientation, ///< two polygons traverse their common edge in the same direction
  NonOrientable,           ///< a component cannot be oriented consistently (Möbius-like)
  UnusedPoint,             ///< point that no polygon uses
  NonFiniteCoordinate      ///< point with a NaN or infinite coordinate
};

/// Which element a problem is attached to.
enum class ElementKind
{
  Mesh,
  Face,
  Edge,
  Point
};

/// One problem found by validateQuadMesh, with where it is.
struct ValidationProblem
{
  ProblemKind kind;
  ElementKind element;
  int id = -1;         ///< face or point id; for an edge, its first point
  int otherId = -1;    ///< for an edge, its second point; for a face, a related value (size)
  std::string message; ///< full human-readable sentence naming the element
};

/// Bits of the per-face validity field (vtkQuadMeshValidator's QuadValidity array).
enum FaceValidityBits : std::uint32_t
{
  FaceIsNotQuad = 1u << 0,
  FaceHasPointOutOfRange = 1u << 1,
  FaceRepeatsVertex = 1u << 2,
  FaceIsDegenerate = 1u << 3,
  FaceHasNonManifoldEdge = 1u << 4,
  FaceHasNonManifoldVertex = 1u << 5,
  FaceIsInconsistentlyOriented = 1u << 6,
  FaceHasNonFinitePoint = 1u << 7
};

/// Options of validateQuadMesh.
struct ValidationOptions
{
  bool repairOrientation = false; ///< flip faces so that each orientable component is consistent
  bool dropUnusedPoints = false;  ///< remove points no face uses (renumbering the rest)
  /// A face is degenerate when its vector area is below this times the squared bounding-box
  /// diagonal.
  double degenerateAreaTolerance = 1e-14;
  /// Zero-area faces are always reported; by default they do not make the mesh invalid, as the
  /// method works on connectivity alone (integer metric, DESIGN §2) and field-aligned remeshers
  /// (QuadriFlow) leave such faces with coincident points. Set to reject them.
  bool degenerateFacesAreErrors = false;
  /// Stop listing problems of one kind after this many (the counts stay exact).
  int maximumProblemsPerKind = 100;
  /// Progress between the checks; a false from it stops the validation (OperationAborted).
  ProgressCallback progress;
};

/// Everything validateQuadMesh found, and the repaired mesh when repairs were asked for.
struct ValidationReport
{
  std::vector<ValidationProblem> problems; ///< at most maximumProblemsPerKind of each kind
  std::vector<int> problemCounts;          ///< exact count per ProblemKind (indexed by its value)
  std::vector<std::uint32_t> faceValidity; ///< FaceValidityBits per input face
  int connectedComponents = 0;             ///< components of faces joined by edges
  int flippedFaces = 0;                    ///< faces flipped by repairOrientation
  int droppedPoints = 0;                   ///< points removed by dropUnusedPoints
  bool degenerateFacesAreErrors = false;   ///< copied from the options
  /// The input with the requested repairs applied; empty when no repair was asked for
  /// (repairOrientation and dropUnusedPoints off): the input is then the mesh as validated.
  PolygonMesh repaired;
  /// Maps repaired point ids to input point ids (identity unless points were dropped).
  std::vector<int> repairedToInputPoint;

  /// True when `repaired` is a valid quad mesh. Unused points and (unless asked otherwise)
  /// degenerate faces are reported but harmless: they do not make a mesh invalid.
  bool isValid() const;
  int count(ProblemKind kind) const { return problemCounts[static_cast<int>(kind)]; }
  /// The text of every invalid-mesh message (filters, CLI, Python): one line per problem,
  /// indented by two spaces, those that make the mesh invalid first; at most maximumLines,
  /// then "  ... (N more)" with the exact number of problems left out.
  std::string summary(int maximumLines = 10) const;
};

/// Human-readable name of a problem kind ("non-quad face").
const char* problemKindName(ProblemKind kind);

/// Checks every condition of DESIGN §2 and lists every violation with its element id. Repairs
/// apply to `repaired`, and problems they fix are still listed (so the report says what was
/// wrong) but no longer make isValid() false. Cost: O(P log P) for P polygon corners.
ValidationReport validateQuadMesh(const PolygonMesh& mesh, const ValidationOptions& options = {});

/// Builds the QuadMesh of a mesh that validateQuadMesh accepts. Throws InvalidMeshError with
/// the report's summary() otherwise.
QuadMesh toQuadMesh(const PolygonMesh& mesh);

} // namespace ql

#endif
