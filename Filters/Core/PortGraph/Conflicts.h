#ifndef QL_CONFLICTS_H
#define QL_CONFLICTS_H

#include "Common/MemoryBudget.h"
#include "Common/Progress.h"
#include "Matching/MatchingProblem.h"
#include "Mesh/QuadMesh.h"
#include "PortGraph/PortGraph.h"
#include "PortGraph/SeparatrixPiece.h"

#include <vector>

namespace ql
{

/// The corners of a piece that a conflict may share: per end, the vertex there when that end is
/// a face corner at a singular vertex that ends the piece's edge, else invalidIndex (DESIGN §4).
struct PieceExemptions
{
  Vertex from = invalidIndex, to = invalidIndex;
};

/// Exemptions of piece `piece` of `graph.edges[edge]`.
PieceExemptions pieceExemptions(const QuadMesh& mesh, const PortGraph& graph, int edge, int piece);

/// The C_disj test of two pieces of different edges (DESIGN §4): true when they lie in the same
/// face, have the same family, and meet (cross, touch or overlap) anywhere except when their
/// only common point is an end that both exempt (a shared singular endpoint at a face corner).
/// Exact: integer arithmetic on the scaled coordinates (128-bit products).
bool piecesConflict(const SeparatrixPiece& a,
  const PieceExemptions& exemptA,
  const SeparatrixPiece& b,
  const PieceExemptions& exemptB);

/// A candidate passing straight through a regular vertex at a corner of its pieces' faces: the
/// vertex and the candidate's axis there (0 or 1: the parity, around the vertex, of the edge it
/// runs within 45° of, i.e. its family transported to the vertex).
struct VertexPassage
{
  Vertex vertex = invalidIndex;
  int axis = 0;
  bool operator<(const VertexPassage& o) const
  {
    return vertex != o.vertex ? vertex < o.vertex : axis < o.axis;
  }
  bool operator==(const VertexPassage& o) const { return vertex == o.vertex && axis == o.axis; }
};

/// The passages of candidate `edge` (none for a B separatrix), sorted, each once.
std::vector<VertexPassage> vertexPassages(const QuadMesh& mesh, const PortGraph& graph, int edge);

/// The three conflict sets of DESIGN §4, each a sorted list of edge pairs (e < f).
struct ConflictSets
{
  /// C_disj: same-family pieces that meet in a face, minus C_diag pairs; and same-family
  /// candidates crossing exactly at a regular vertex (through opposite quadrants they share no
  /// face, yet they cross as if inside one: the same 4-valent node, the same invalid patches).
  ConflictPairs disjoint;
  ConflictPairs diagonal; ///< C_diag: two edges with identical realisations (one diagonal)
  ConflictPairs flat;     ///< C_flat: diagonals leaving a singular vertex 180° apart
  /// Sorted union of the three (a pair may be in more than one set).
  ConflictPairs all() const;
};

/// C_diag: pairs of diagonal candidates whose piece sets are identical (as unordered segments
/// per face). Cost: O(D log D) for D diagonal pieces.
ConflictPairs diagonalConflicts(const PortGraph& graph);

/// C_flat (DESIGN §4): at a singular vertex, for each port p whose σ(p) = nextOutgoingCcw(p)
/// is a port, every diagonal attached to p on its right (σ⁻¹) side paired with every diagonal
/// attached to σ(p) on its left (σ) side; both ends of every diagonal are indexed.
ConflictPairs flatConflicts(const QuadMesh& mesh, const PortGraph& graph);

/// Full enumeration of C_disj, C_diag and C_flat, for statistics and tests: every pair of
/// pieces in every face. Cost: O(Σ_faces k_f²) for k_f pieces in face f. Throws
/// MemoryBudgetExceeded when the pairs would need more than `memory`; reports every 65 536
/// faces to `progress` (OperationAborted when it says stop).
ConflictSets enumerateConflicts(const QuadMesh& mesh,
  const PortGraph& graph,
  const MemoryBudget& memory = {},
  const ProgressCallback& progress = ProgressCallback());

/// How a ConflictIndex holds the graph's pieces (SeparatrixPiece, 48 bytes each).
enum class PieceStorage
{
  Copy,          ///< its own copy: the index may outlive the graph
  ReferenceGraph ///< the graph's own: the graph must outlive the index, unchanged
};

/// The lazy query the solver needs (DESIGN §4–5). Built once from a graph; never refers to the
/// mesh; keeps its own copy of the graph's pieces (PieceStorage::Copy, so it can outlive both)
/// or reads them from the graph (ReferenceGraph: at 1 M quads the copy is ~70 MB of the
/// matching stage's peak, issue 12).
class ConflictIndex
{
public:
  /// Cost: O(total pieces + C_diag + C_flat), plus the C_diag and C_flat enumerations.
  ConflictIndex(const QuadMesh& mesh,
    const PortGraph& graph,
    PieceStorage storage = PieceStorage::Copy);
  /// Not copyable: piecesOfEdge_ may point into ownedPieces_.
  ConflictIndex(const ConflictIndex&) = delete;
  ConflictIndex& operator=(const ConflictIndex&) = delete;

  int numberOfEdges() const { return static_cast<int>(firstPiece_.size()) - 1; }

  /// Every conflicting pair (C_disj ∪ C_diag ∪ C_flat) among `sortedSelectedEdges` (sorted,
  /// distinct edge ids), sorted, e < f. The selected pieces are bucketed by face (the spatial
  /// key) and tested pairwise per face and family, so the cost is O(P log P + overlaps) for P
  /// selected pieces, independent of |E|.
  ConflictPairs conflictsAmong(const std::vector<int>& sortedSelectedEdges) const;

  /// Every conflicting pair of the graph: conflictsAmong(all edges).
  ConflictPairs allConflicts() const;

private:
  std::vector<SeparatrixPiece> ownedPieces_;         ///< PieceStorage::Copy: every piece
  std::vector<const SeparatrixPiece*> piecesOfEdge_; ///< per edge: its first piece
  std::vector<PieceExemptions> exemptions_;          ///< per piece (numbered by firstPiece_)
  std::vector<int> firstPiece_; ///< per edge, the number of its first piece, plus the total
  std::vector<std::vector<int>> diagonalAndFlatPartners_; ///< per edge, sorted
  std::vector<std::vector<VertexPassage>> passages_;      ///< per edge (vertexPassages)
};

} // namespace ql

#endif
