#ifndef QL_PATCH_PARAMETRISATION_H
#define QL_PATCH_PARAMETRISATION_H

#include "Layout/Layout.h"
#include "Mesh/QuadMesh.h"
#include "Remesh/SurfacePoint.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace ql
{

/// Whether patch p is valid once the removed singular vertices inside it are allowed (DESIGN §9):
/// one boundary cycle of 4 convex corners, no nodeless boundary, every inner singular node one of
/// `removed` (sorted).
bool isValidWithRemovedInside(const Layout& layout, int p, const std::vector<Vertex>& removed);

/// A map of a layout patch that holds removed singularities (no flat chart, DESIGN §9) onto the
/// unit square: the patch's polygons are split into triangles around their centroids, the
/// boundary is fixed by arc length in the integer-grid metric (side s of the patch's boundary
/// cycle runs from corner s to corner s + 1 of the square, so a point at fraction t of a side
/// is where a flat neighbour's chart puts it), and the interior solves Floater's mean-value
/// system (weights from the 3D triangles, Eigen's SparseLU). For a convex boundary the map is a
/// bijection in theory; it is checked (every triangle positively oriented in the square).
struct PatchParametrisation
{
  std::vector<SurfacePoint> point;           ///< per map vertex: where it is on the input
  std::vector<Eigen::Vector2d> uv;           ///< per map vertex: its image in [0, 1]²
  std::vector<std::array<int, 3>> triangles; ///< counter-clockwise in uv when bijective
  std::vector<Face> triangleFace;            ///< per triangle: the face it lies in
  std::vector<std::array<Eigen::Vector2d, 3>> triangleLocal; ///< its corners in that face
  bool bijective = false;
  std::string message; ///< why not, when !bijective

  /// The surface point whose image is `uv` (inside the square up to rounding): the triangle that
  /// contains it best, barycentric interpolation in its face. Cost: O(triangles).
  SurfacePoint locate(const Eigen::Vector2d& uv) const;
};

/// Builds the map of patch p (isValidWithRemovedInside). Cost: one sparse LU of the patch's
/// polygon corners plus centroids.
PatchParametrisation parametrisePatch(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const Layout& layout,
  int p);

} // namespace ql

#endif
