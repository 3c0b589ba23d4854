#ifndef QL_SEPARATRIX_PIECE_H
#define QL_SEPARATRIX_PIECE_H

#include "Mesh/QuadMesh.h"

#include <cstdint>

namespace ql
{

/// A point of a face's unit square in exact scaled integers: (x / denominator, y / denominator)
/// with 0 <= x, y <= denominator. Corner i of the face sits at (0,0), (1,0), (1,1), (0,1) for
/// i = 0, 1, 2, 3, so halfedge 4f + i runs along side i (DESIGN §2–3).
struct FacePoint
{
  std::int64_t x = 0, y = 0;
  bool operator==(const FacePoint& o) const { return x == o.x && y == o.y; }
  bool operator!=(const FacePoint& o) const { return !(*this == o); }
};

/// The part of one port-graph edge inside one mesh face: a straight segment in that face's
/// local coordinates, exact (DESIGN §3 "realisation").
struct SeparatrixPiece
{
  Face face = invalidIndex;
  /// Corner index mod 2 of the face halfedge that plays "+x" in the edge's chart (for a B
  /// piece: its side index mod 2). Pieces of one family in one face must not meet (DESIGN §4).
  int family = 0;
  /// Common denominator of both end points: 1 for B pieces, base·offset for candidates (the
  /// segment meets vertical grid lines at multiples of 1/base and horizontal ones at multiples
  /// of 1/offset).
  std::int64_t denominator = 1;
  FacePoint from, to; ///< in the edge's direction (from its first port to its second end)
};

/// Corner index (0..3) of the face corner at `p`, or -1 when `p` is not a corner.
inline int cornerAt(const FacePoint& p, std::int64_t denominator)
{
  const bool x0 = p.x == 0, x1 = p.x == denominator, y0 = p.y == 0, y1 = p.y == denominator;
  if (x0 && y0)
    return 0;
  if (x1 && y0)
    return 1;
  if (x1 && y1)
    return 2;
  if (x0 && y1)
    return 3;
  return -1;
}

} // namespace ql

#endif
