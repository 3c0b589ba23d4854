#ifndef QL_TEST_POLYOMINO_CELLS_H
#define QL_TEST_POLYOMINO_CELLS_H

#include "Mesh/PolygonMesh.h"
#include "PortGraph/ExactGeometry.h"

#include <cstdint>

namespace ql
{
namespace test
{

/// The exact chart point (x/d, y/d): short to write in hand-made layouts.
inline ExactPoint P(std::int64_t x, std::int64_t y, std::int64_t d = 1)
{
  return makeExactPoint(x, y, d);
}

/// The face of a polyomino at cell (i, j), -1 when there is none: its corner 0 is at (i, j)
/// and its local axes are the global ones (makePolyomino keeps that orientation).
inline int cellFace(const PolygonMesh& polygons, int i, int j)
{
  for (int f = 0; f < static_cast<int>(polygons.polygons.size()); ++f)
  {
    const Vec3& p = polygons.points[polygons.polygons[f][0]];
    if (p.x() == i && p.y() == j)
      return f;
  }
  return -1;
}

} // namespace test
} // namespace ql

#endif
