#ifndef QL_MESH_GENERATORS_H
#define QL_MESH_GENERATORS_H

#include "Mesh/PolygonMesh.h"

#include <utility>
#include <vector>

namespace ql
{

/// Small quad meshes made in code, for tests, examples and the CLI's default input. All are
/// counter-clockwise seen from outside (from +z for planar ones).

/// nx × ny grid of unit squares in the plane z = 0.
PolygonMesh makeGrid(int nx, int ny);

/// The union of unit squares (i, j) given as cells: an L shape or a staircase gives concave
/// boundary corners (boundary valence 3). Shared corners are merged.
PolygonMesh makePolyomino(const std::vector<std::pair<int, int>>& cells);

/// The surface of the cube [0, k]^3 as 6 k×k grids: 8 valence-3 corners, 6 base-complex patches.
PolygonMesh makeSubdividedCube(int k);

/// A torus grid of nu × nv quads (major radius 1, minor 0.35): no singularity, B empty.
/// `twist` shifts the grid by that many columns when closing the v loop, so that the straight
/// lines become helices.
PolygonMesh makeTorusGrid(int nu, int nv, int twist = 0);

/// An n×n grid with the centre (hole×hole) cells removed (n - hole even).
PolygonMesh makeGridWithSquareHole(int n, int hole);

/// `valence` quad sectors of size×size around one centre vertex: valence 3 and 5 give
/// the usual singularities, 2 a valence-2 vertex, 8 a high-valence one. Planar embedding
/// with the sectors fanned around the centre (a cone for valence != 4).
PolygonMesh makeSectorDisk(int valence, int size);

/// The subdivided cube with one face's grid split differently: the k×k grid on the top face is
/// replaced by a 4-sector pattern around a valence-4 centre... (see .cxx): produces valence-3
/// and valence-5 vertices on that face.
PolygonMesh makeCubeWithSplitFace(int k);

/// An nx × ny grid of unit squares folded along the grid line x = foldColumn: the part with
/// x > foldColumn is turned up about that line so that the two faces of each fold edge make a
/// dihedral angle of foldDegrees (a bent sheet-metal plate: one crease of ny edges).
PolygonMesh makeFoldedPlate(int nx, int ny, int foldColumn, double foldDegrees);

/// An nx × ny grid (makeGrid) in which the interior edge between cells (i, j) and (i + 1, j) is
/// rotated: the two cells become the quads (A, B, C, D) and (A, D, E, F) of their hexagon A..F
/// (A = (i, j) counter-clockwise). B = (i + 1, j) and E = (i + 1, j + 1) get valence 3, A and
/// D = (i + 2, j + 1) valence 5: two 3–5 pairs, each on one grid edge (A–B, D–E). B and E are
/// moved 1/4 away from the hexagon's centre so that no quad is flat. Precondition:
/// 1 <= i, i + 2 < nx, 1 <= j, j + 1 < ny (the hexagon is interior).
PolygonMesh makeGridWithRotatedEdge(int nx, int ny, int i, int j);

/// A closed cylinder of radius 1 and height `height` with flat caps: each cap a k×k grid of the
/// square [-1, 1]² pressed onto the unit disk (its boundary on the circle, 4k vertices), the side
/// a 4k × rows grid joining the caps' boundaries. The rims are 90° creases, so cut along its
/// feature curves the side is a regular annulus (a band without singular vertex) and each cap a
/// disk with its four valence-1 corners. Preconditions: k >= 1, rows >= 1, height > 0.
PolygonMesh makeCappedCylinder(int k, int rows, double height);

/// The CLI's default input: a bent rectangular shell plate (like an FEM shell part) with
/// two rows of staggered rectangular holes whose concave corners create near-miss separatrix
/// strips. `resolution` scales the number of quads per unit length.
PolygonMesh makeShellPlateWithHoles(int resolution = 2);

} // namespace ql

#endif
