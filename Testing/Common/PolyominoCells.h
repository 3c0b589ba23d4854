#ifndef QL_TEST_POLYOMINO_CELLS_H
#define QL_TEST_POLYOMINO_CELLS_H

#include "Mesh/MeshGenerators.h"
#include "Mesh/PolygonMesh.h"
#include "PortGraph/ExactGeometry.h"

#include <cstdint>
#include <utility>
#include <vector>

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

/// The Z shape, a polyomino with two concave corners: a bottom bar [0,4]×[0,2], a middle square
/// [2,4]×[2,4], a top bar [2,6]×[4,6].
///
///   6       +-------+-------+         A = (2,2) and B = (4,4) are concave corners (valence 3).
///           |       |       |         B: the separatrices x = 2 (y 0..2), y = 2 (x 2..4),
///   4       +-------B-------+            y = 4 (x 2..4), x = 4 (y 4..6): 5 rectangles.
///           |     / |                 The diagonal A-B replaces y = 2 and y = 4; with x = 2
///   2 +-----A   /   |                 and x = 4 it leaves 4 patches:
///     |     | /     |                   [0,2]², (2,0)(4,0)(4,4)(2,2), (2,2)(4,4)(4,6)(2,6),
///   0 +-----+-------+                   [4,6]×[4,6]; every one has 4 convex corners
///     0     2       4       6           (at A: 90°, 135°, 45°; at B: 45°, 135°, 90°).
inline PolygonMesh makeZShape()
{
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j)
      cells.emplace_back(i, j);
  for (int i = 2; i < 4; ++i)
    for (int j = 2; j < 4; ++j)
      cells.emplace_back(i, j);
  for (int i = 2; i < 6; ++i)
    for (int j = 4; j < 6; ++j)
      cells.emplace_back(i, j);
  return makePolyomino(cells);
}

} // namespace test
} // namespace ql

#endif
