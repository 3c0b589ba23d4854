#ifndef QL_PORT_GRAPH_TEST_MESHES_H
#define QL_PORT_GRAPH_TEST_MESHES_H

// Small meshes for the port graph and conflict tests, made in code.

#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ql
{
namespace test
{

/// The cells of an nx × ny grid minus the given holes (each [x0, x1) × [y0, y1)).
inline PolygonMesh gridWithHoles(int nx, int ny, const std::vector<std::array<int, 4>>& holes)
{
  std::vector<std::pair<int, int>> cells;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      bool inHole = false;
      for (const auto& h : holes)
        inHole = inHole || (i >= h[0] && i < h[1] && j >= h[2] && j < h[3]);
      if (!inHole)
        cells.emplace_back(i, j);
    }
  return makePolyomino(cells);
}

/// The hand-drawn mesh of the σ convention test: a 10×10 grid with the holes [1,3]² and
/// [6,8]×[5,7] (coordinates of points).
inline PolygonMesh twoHoles()
{
  return gridWithHoles(10, 10, { { 1, 3, 1, 3 }, { 6, 8, 5, 7 } });
}

/// An 18×16 grid with scattered small holes: many hole corners (boundary valence 3) whose
/// traces cross, so many candidates, diagonals and conflicts.
inline PolygonMesh manyHoles()
{
  std::vector<std::array<int, 4>> holes;
  for (int row = 0; row < 5; ++row)
    for (int column = 0; column < 5; ++column)
    {
      const int x = 1 + 3 * column + (row * 2) % 3, y = 1 + 3 * row;
      if ((row + 2 * column) % 4 != 3)
        holes.push_back({ x, x + 1 + (row + column) % 2, y, y + 1 });
    }
  return gridWithHoles(18, 16, holes);
}

/// L shape: a 6×2 bar with a 2×4 bar on its left end (one concave corner at (2, 2)).
inline PolygonMesh lShape()
{
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 2; ++j)
      cells.emplace_back(i, j);
  for (int i = 0; i < 2; ++i)
    for (int j = 2; j < 6; ++j)
      cells.emplace_back(i, j);
  return makePolyomino(cells);
}

/// Staircase of three steps, each 2 high, widths 8, 5, 3 (two concave corners), plus a notch
/// on the right so that ports of both orientations exist.
inline PolygonMesh staircase()
{
  std::vector<std::pair<int, int>> cells;
  const int widths[3] = { 8, 5, 3 };
  for (int step = 0; step < 3; ++step)
    for (int j = 2 * step; j < 2 * step + 2; ++j)
      for (int i = 0; i < widths[step]; ++i)
        if (!(step == 0 && i == 7 && j == 0))
          cells.emplace_back(i, j);
  return makePolyomino(cells);
}

/// A twisted torus grid with one pair of neighbouring quads re-split the other way: the
/// hexagon a b c / d e f of quads [a b e d], [b c f e] becomes [a b c d], [c f e d], which
/// gives b and e valence 3 and c and d valence 5. With the twist, traces are helices.
inline PolygonMesh twistedTorusWithSingularities(int nu, int nv, int twist)
{
  PolygonMesh mesh = makeTorusGrid(nu, nv, twist);
  // Quads 0 = [a b e d] and 1 = [b c f e] are neighbours in the first row.
  const std::vector<int> q0 = mesh.polygons[0], q1 = mesh.polygons[1];
  const int a = q0[0], b = q0[1], e = q0[2], d = q0[3], c = q1[1], f = q1[2];
  mesh.polygons[0] = { a, b, c, d };
  mesh.polygons[1] = { c, f, e, d };
  return mesh;
}

/// The generated meshes the brute-force comparisons run on, by name.
inline std::vector<std::pair<std::string, PolygonMesh>> portGraphTestMeshes()
{
  return { { "twoHoles", twoHoles() },
    { "manyHoles", manyHoles() },
    { "lShape", lShape() },
    { "staircase", staircase() },
    { "gridWithSquareHole", makeGridWithSquareHole(8, 2) },
    { "cube3", makeSubdividedCube(3) },
    { "cubeWithSplitFace", makeCubeWithSplitFace(4) },
    { "sectorDisk3", makeSectorDisk(3, 4) },
    { "sectorDisk5", makeSectorDisk(5, 4) },
    { "sectorDisk8", makeSectorDisk(8, 3) },
    { "twistedTorus", twistedTorusWithSingularities(9, 7, 2) },
    { "twistedTorus2", twistedTorusWithSingularities(6, 10, 1) },
    { "shellPlate", makeShellPlateWithHoles(1) } };
}

} // namespace test
} // namespace ql

#endif
