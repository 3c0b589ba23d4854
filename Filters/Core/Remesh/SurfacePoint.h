#ifndef QL_SURFACE_POINT_H
#define QL_SURFACE_POINT_H

#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace ql
{

/// A point of the input surface: a face and local coordinates in its unit square (corner i of
/// the face at (0,0), (1,0), (1,1), (0,1)). The surface is the bilinear patch of every quad,
/// the surface the remesher interpolates on (DESIGN §6), so a point stored this way lies on it
/// exactly.
struct SurfacePoint
{
  Face face = invalidIndex;
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
};

/// A remesh lying on the input surface, as the passes after its placement change it (feature
/// snapping, crease sharpening): its points and polygons, each point's surface point (the two
/// change together) and which points may move (the others stay as placed).
struct SurfaceRemesh
{
  PolygonMesh& mesh;
  std::vector<SurfacePoint>& where;
  const std::vector<char>& movable;
};

/// The position of `p` on the bilinear surface of `mesh` with vertex `positions`.
Vec3 evaluateSurface(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const SurfacePoint& p);

/// projectOntoSurface's default tolerance: where a Gauss-Newton step is shorter than this (in a
/// face's uv units) the walk stops. The target is off the surface (a smoothing goal), so
/// Gauss-Newton converges only linearly there: asking for 1e-14 in uv cost ~30 % of a whole run in
/// steps that move nothing a mesh can see.
constexpr double defaultProjectionTolerance = 1e-10;

/// A surface point near `target`, found by Gauss-Newton steps on |B_f(u, v) - target|² that
/// walk from `start` across interior edges into neighbouring faces (never across the boundary).
/// Local, so it finds the closest point of the surface region around `start`, not a far sheet
/// of the surface that happens to be closer. Halfedges marked in `barrier` (per halfedge; both
/// halves of an edge should be marked, e.g. feature edges) are walls like the boundary: the walk
/// slides along them and never crosses. The walk stops once a step is shorter than `tolerance`
/// (in the face's uv units); the point returned lies on the surface whatever the tolerance (it is
/// its (face, uv)), only its distance to the closest point depends on it. Cost: O(faces
/// crossed), at most `maximumSteps`.
SurfacePoint projectOntoSurface(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const SurfacePoint& start,
  const Vec3& target,
  int maximumSteps = 64,
  const std::vector<char>* barrier = nullptr,
  double tolerance = defaultProjectionTolerance);

/// A point of a boundary loop (or of any line of halfedges, see slideAlongLine): the halfedge and
/// parameter t ∈ [0, 1] from its tail.
struct BoundaryPoint
{
  Halfedge halfedge = invalidIndex;
  double t = 0;
};

/// `p` as a boundary point when it lies on a boundary side of its face (within `tolerance` in
/// local coordinates); halfedge invalidIndex otherwise.
BoundaryPoint boundaryPointOf(const QuadMesh& mesh, const SurfacePoint& p, double tolerance = 1e-9);

/// The surface point of a boundary point.
SurfacePoint surfacePointOf(const BoundaryPoint& b);

/// The boundary point nearest `target` reached by sliding from `start` along its boundary loop,
/// edge by edge, stopping at singular boundary vertices (corners of the surface stay corners).
BoundaryPoint projectOntoBoundary(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const BoundaryPoint& start,
  const Vec3& target,
  int maximumSteps = 64);

/// A line of halfedges to slide along: `following(h)` is the halfedge that continues h beyond
/// its tip, `preceding(h)` the one that leads into its tail; invalidIndex where the line stops
/// (a corner that must stay a corner).
struct LineWalk
{
  std::function<Halfedge(Halfedge)> following, preceding;
};

/// The point of the line nearest `target` reached by sliding from `start`, edge by edge, until
/// the distance stops decreasing or the line stops. projectOntoBoundary is this on the boundary
/// loops; feature curves (SlidingLines.h) use it too.
BoundaryPoint slideAlongLine(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const LineWalk& line,
  const BoundaryPoint& start,
  const Vec3& target,
  int maximumSteps = 64);

} // namespace ql

#endif
