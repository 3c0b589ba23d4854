#ifndef QL_RASTERISE_SEPARATRIX_H
#define QL_RASTERISE_SEPARATRIX_H

#include "Mesh/QuadMesh.h"
#include "PortGraph/SeparatrixPiece.h"

#include <vector>

namespace ql
{

/// Why a candidate segment could not be realised (DESIGN §3.4). Only FaceTwice is expected on
/// valid input; the others would mean a triangle that passed the ratio test is not flat.
enum class RasterOutcome
{
  Realised,          ///< every crossed face visited once, ends at the expected vertex
  FaceTwice,         ///< the segment visits one mesh face twice (thin handle, helix)
  Boundary,          ///< the chart walk left the mesh
  SingularOnSegment, ///< the segment passes through a vertex that is not regular interior
  WrongEnd           ///< the segment ends at another vertex than expected
};

/// Scratch space reused across calls, so that the face-visited test costs O(1) per face.
struct RasterScratch
{
  std::vector<int> lastVisit; ///< per face: id of the last walk that visited it
  int walk = 0;
};

/// Result of rasteriseCandidate.
struct RasterResult
{
  RasterOutcome outcome = RasterOutcome::Realised;
  std::vector<SeparatrixPiece> pieces; ///< in order from the port; complete only if Realised
  Face lastFace = invalidIndex;        ///< face of the last piece
};

/// Grid walk of the straight segment (0,0) -> (base, side·offset) in the integer chart of
/// `port` (DESIGN §3): the chart has tail(port) at the origin and `port` along +x; side +1 is
/// its left (counter-clockwise) side, -1 its right. One piece per crossed face, in that face's
/// coordinates with denominator base·offset. Preconditions: base >= offset >= 1, side = ±1.
/// Cost: O(base + offset).
RasterResult rasteriseCandidate(const QuadMesh& mesh,
  Halfedge port,
  int side,
  int base,
  int offset,
  Vertex expectedEnd,
  RasterScratch& scratch);

/// Pieces of a separatrix of B given by its halfedges: each halfedge is a side of two faces,
/// and the piece is stored in both, with family = side index mod 2 and denominator 1 (DESIGN
/// §3). Precondition: every halfedge is interior. Cost: O(length).
std::vector<SeparatrixPiece> baseSeparatrixPieces(const QuadMesh& mesh,
  const std::vector<Halfedge>& halfedges);

} // namespace ql

#endif
