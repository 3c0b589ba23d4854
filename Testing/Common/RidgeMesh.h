#ifndef QL_TEST_RIDGE_MESH_H
#define QL_TEST_RIDGE_MESH_H

// The ridge of the crease tests (SharpEdgeGuard, CreaseSharpening): a grid of planar strips
// across x in [-3, 3], y in [0, 4], at height s |x| - c x², whose two sides flatten away from a
// 40° crease at x = 0 (one strip from it).

#include "Mesh/QuadMesh.h"
#include "Remesh/SurfacePoint.h"

#include <vector>

namespace ql::test::ridge
{
constexpr double strip = 0.25; // input column width
constexpr int columns = 24, rows = 16;
constexpr double slope = 0.389, flattening = 0.1;

struct Ridge
{
  std::vector<Vec3> positions;
  QuadMesh mesh;
};

/// The surface's height at x.
double height(double x);
/// The input mesh.
Ridge ridge();
/// The point (x, y) of the ridge as a surface point of its input face.
SurfacePoint at(double x, double y);
} // namespace ql::test::ridge

#endif
