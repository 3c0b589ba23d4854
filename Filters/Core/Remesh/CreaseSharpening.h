#ifndef QL_CREASE_SHARPENING_H
#define QL_CREASE_SHARPENING_H

#include "Mesh/FeatureCurves.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"
#include "Remesh/SurfacePoint.h"

#include <vector>

namespace ql
{

/// What sharpenCreases did.
struct CreaseSharpening
{
  int creaseEdges = 0; ///< output edges on an input crease sharper than the angle
  int blunt = 0;       ///< of those, below their bound before
  int sharpened = 0;   ///< of those, at or above it after
  int moves = 0;       ///< accepted point moves
};

/// After the glued smoothing (DESIGN §8): an output edge that lies on an input feature edge (both
/// ends pinned at its two input vertices, or at one of them or inside it where the glue splits
/// it: qex_botijo_quadcover 99.3 -> 99.4 % kept) whose dihedral angle is above `degrees` should be
/// sharp too, at or above min(the input's angle, degrees + margin) between the normals of its two
/// quads (each the cross product of its diagonals, as sharp_edges_kept.py measures). Where the
/// output's quads beside it are shaped otherwise than the input's, its angle can fall below
/// (qex_bunny's 36.2° edge: 30.8°; suzanne_subdiv_f2000_s0's 37.3°: 27.6°), though the edge lies
/// exactly on the crease. The movable points of the quads beside such an edge move on the
/// surface (never across a feature edge), each to the best of a few trial positions towards its
/// neighbours, while that reduces the edges' total shortfall below their bounds, lifts no other
/// crease edge below its bound and keeps every quad it touches valid against its figures before
/// the pass: scaled Jacobian at least min(its value, `minimumJacobian`), longest over shortest
/// edge at most max(`aspectGrowth` × its value, `maximumAspect`), area within a factor
/// `areaFactor` of its area. Where edges are still blunt after that, the points of their quads
/// move again, each move then held instead to the mesh's spread as it is at that time: every quad
/// it touches stays on its side of the area's p5 and p95 and of Verdict's aspect ratio's p95, at
/// a scaled Jacobian of at least min(its own, 0.2), so that issue 10's figures (area p99 / p1,
/// aspect p99, poor elements) stay as they were (crane_blub_quad's 36.0° and 43.1° crease edges:
/// 98.9 -> 99.7 % of the sharp-edge samples kept). Only the points of faces beside a blunt
/// crease edge move: a mesh whose creases are all sharp is left as it is.
/// Cost: O(output edges log) plus a few trials per blunt edge.
CreaseSharpening sharpenCreases(const QuadMesh& input,
  const std::vector<Vec3>& inputPositions,
  const FeatureCurves& features,
  const SurfaceRemesh& remesh,
  double degrees,
  double margin = 1.0,
  double minimumJacobian = 0.5,
  double maximumAspect = 2.0,
  double aspectGrowth = 1.25,
  double areaFactor = 1.5);

} // namespace ql

#endif
