#ifndef QL_FEATURE_SNAPPING_H
#define QL_FEATURE_SNAPPING_H

#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"
#include "Remesh/SlidingLines.h"
#include "Remesh/SurfacePoint.h"

#include <vector>

namespace ql
{

/// Puts remeshed points that the placement left near a feature curve onto it (DESIGN §8): an
/// interior, movable point off the curves whose nearest curve point (on the curve edges of the
/// input faces around its face) is closer than `reach` × its shortest output edge moves there,
/// when that leaves every quad around it at a scaled Jacobian of at least min(its worst before,
/// `acceptedQuality`) and above 0. The smoothing then slides it along the curve. Points in the
/// order of their ids; returns how many moved. reach 0.5: a point closer to the curve than half
/// its shortest edge is in the row of the remesh nearest the crease (measured on the shared CAD
/// meshes: sharp-edge samples kept 18 → 51 % on qm_rockerarm, 52 → 74 % on quadwild_joint_fine,
/// 0.35 gave 41 and 68 %). `remesh.mesh.points` and `remesh.where` change together.
int snapToFeatureCurves(const QuadMesh& input,
  const std::vector<Vec3>& positions,
  const SlidingLines& lines,
  const SurfaceRemesh& remesh,
  double reach = 0.5,
  double acceptedQuality = 0.5);

} // namespace ql

#endif
