#ifndef QL_TEST_SURFACE_DISTANCE_H
#define QL_TEST_SURFACE_DISTANCE_H

#include "Mesh/PolygonMesh.h"

#include <vector>

namespace ql
{
namespace test
{

/// Largest distance from `points` to the surface of `quads` (each quad taken as the bilinear
/// patch through its corners, the surface the remesher interpolates on). Candidates come from a
/// uniform grid over the quads' bounding boxes; each is projected by Newton iterations on
/// (u, v) ∈ [0, 1]². Independent of the remesher's own point location. Cost: O(points ×
/// candidates per cell).
double maximumDistanceToBilinearSurface(const PolygonMesh& quads, const std::vector<Vec3>& points);

} // namespace test
} // namespace ql

#endif
