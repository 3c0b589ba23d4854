#ifndef QL_POLYGON_MESH_H
#define QL_POLYGON_MESH_H

#include <Eigen/Core>

#include <vector>

namespace ql
{

using Vec3 = Eigen::Vector3d;

/// A surface as it comes from a file: points and polygons of any size, nothing checked.
/// It is the input of validateQuadMesh (ValidateQuadMesh.h); only a mesh that passes becomes a
/// QuadMesh.
struct PolygonMesh
{
  std::vector<Vec3> points;               ///< point coordinates, indexed by point id
  std::vector<std::vector<int>> polygons; ///< point ids per polygon, counter-clockwise
};

} // namespace ql

#endif
