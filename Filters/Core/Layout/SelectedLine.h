#ifndef QL_SELECTED_LINE_H
#define QL_SELECTED_LINE_H

#include "BaseComplex/TraceSeparatrices.h"
#include "Mesh/QuadMesh.h"
#include "PortGraph/ExactGeometry.h"
#include "PortGraph/SeparatrixPiece.h"

#include <vector>

namespace ql
{

/// One straight piece of a selected line inside one face, in that face's local unit square
/// (corner i of the face at (0,0), (1,0), (1,1), (0,1) for i = 0..3; DESIGN §3). A piece either
/// runs along a whole face side (a separatrix of B: list it in both adjacent faces) or crosses
/// the face from one point of its square's boundary to another (a chord).
struct LinePiece
{
  Face face = invalidIndex;
  ExactPoint from; ///< normalised (makeExactPoint)
  ExactPoint to;   ///< normalised, != from
};

/// A selected line: a B separatrix or a candidate separatrix, as its pieces in order along it
/// (DESIGN §3, §6). A line ends only at singular vertices or on the boundary.
struct SelectedLine
{
  std::vector<LinePiece> pieces;
};

/// The lines of the base complex B in the format of buildLayout: one per separatrix
/// (TraceSet::uniqueSeparatrices order), each edge as a side piece in both adjacent faces.
std::vector<SelectedLine> layoutLinesOfBaseComplex(const QuadMesh& mesh, const TraceSet& traces);

/// A port-graph edge's realisation (PortGraphEdge::pieces, DESIGN §3) as a selected line:
/// each piece's scaled integers over its common denominator, normalised.
SelectedLine selectedLineOfPieces(const std::vector<SeparatrixPiece>& pieces);

} // namespace ql

#endif
