#ifndef QL_PATCH_REMESHER_H
#define QL_PATCH_REMESHER_H

#include "Layout/LayoutCheck.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ql
{

/// Options of remeshLayout (DESIGN §6).
struct RemeshOptions
{
  int resolution = 9; ///< K: every patch becomes a K×K grid of quads; K >= 1
};

/// What remeshLayout did.
enum class RemeshStatus
{
  Remeshed,      ///< every patch of a component with singular vertices became a K×K grid
  PassedThrough, ///< the mesh has no singular vertex: nothing to optimise, output = input
  InvalidLayout  ///< a patch to remesh is not valid (see checkLayout); output left empty
};

/// The remeshed surface. Faces of components without singular vertex are passed through.
struct RemeshResult
{
  RemeshStatus status = RemeshStatus::InvalidLayout;
  PolygonMesh mesh;                     ///< quads, counter-clockwise like the input
  std::vector<int> patchOfFace;         ///< per output face: layout patch, -1 if passed through
  std::vector<Eigen::Vector2d> patchUv; ///< per output point: (i/K, j/K) in the patch that made it
  int remeshedPatches = 0;
  int passedThroughFaces = 0;
  std::string message; ///< why, when status != Remeshed
};

/// Remeshes every valid patch of `layout` with a K×K grid (DESIGN §6): develops the patch into
/// its flat integer-grid chart (a rigid transform per polygon: a quarter-turn rotation plus an
/// integer translation), maps the unit square's K×K grid bilinearly onto the chart
/// quadrilateral of its 4 corners, and each chart point back onto the surface by bilinear
/// interpolation of `positions` inside the mesh quad containing it. Nodes are shared by all
/// patches around them and arcs are sampled once and shared by both patches beside them, so
/// the output is conforming and watertight where the input is; it has patches × K² quads,
/// keeps every singular vertex with its valence, χ and the boundary loops.
/// Preconditions: `layout` was built on `mesh`; positions has one entry per vertex.
/// Cost: O(F + patches × K²) with a hash-free cell lookup per patch.
RemeshResult remeshLayout(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const Layout& layout,
  const RemeshOptions& options = {});

} // namespace ql

#endif
