#ifndef QL_SLIDING_LINES_H
#define QL_SLIDING_LINES_H

#include "Mesh/FeatureCurves.h"
#include "Mesh/QuadMesh.h"
#include "Remesh/SurfacePoint.h"

#include <vector>

namespace ql
{

/// The lines of the input surface that remeshed points slide along during smoothing (DESIGN §7,
/// §8): the boundary loops and the feature curves. A point on one moves along it only, a point at
/// a stop (a singular boundary vertex, a feature corner) does not move, and a point off the lines
/// never crosses a feature edge (a barrier like the boundary).
struct SlidingLines
{
  /// Per halfedge: the halfedge continuing its line beyond its tip / leading into its tail, or
  /// invalidIndex where the line stops or the halfedge is on no line. Both halves of a feature
  /// edge are lines (one for the faces on each side of the curve).
  std::vector<Halfedge> following, preceding;
  std::vector<char> isFeatureHalfedge; ///< per halfedge: a barrier for projectOntoSurface
  std::vector<int> curveOfHalfedge;    ///< per halfedge: its feature curve or -1
  std::vector<char> isCorner;          ///< per vertex: a feature corner (never moves)
  bool hasFeatures = false;            ///< any feature edge at all

  /// The walk along these lines for slideAlongLine.
  LineWalk walk() const;
};

/// The boundary loops of `mesh` (stopping at singular boundary vertices) plus the curves of
/// `features` (findFeatureCurves on the same mesh; null: none), which stop at feature corners;
/// a boundary loop stops at a feature corner as well, so a crease's end on the boundary stays.
SlidingLines buildSlidingLines(const QuadMesh& mesh, const FeatureCurves* features);

/// `features` without the curves shorter than `minimumLength` (sum of their edge lengths): a
/// remesh with elements of size h cannot follow a crease much shorter than a few elements, and
/// the many one- or two-edge "curves" of a coarse organic mesh (edges just above the angle on a
/// bumpy surface) are no crease at all; keeping them would pin corners all over the surface.
/// Curves are renumbered; corners are the ends of the kept open curves.
FeatureCurves withoutShortCurves(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const FeatureCurves& features,
  double minimumLength);

/// The feature vertex at `p` when `p` lies at a face corner (within `tolerance` in local
/// coordinates) whose vertex is on a feature curve or a corner; invalidIndex otherwise.
Vertex featureVertexAt(const QuadMesh& mesh,
  const SlidingLines& lines,
  const SurfacePoint& p,
  double tolerance = 1e-9);

/// `p` as a point of a feature curve when it lies on a feature side of its face, or on a curve
/// vertex (within `tolerance` in local coordinates); halfedge invalidIndex otherwise.
BoundaryPoint featurePointOf(const QuadMesh& mesh,
  const SlidingLines& lines,
  const SurfacePoint& p,
  double tolerance = 1e-9);

} // namespace ql

#endif
