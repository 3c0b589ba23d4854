#ifndef QL_PATCH_GRID_LAYOUT_H
#define QL_PATCH_GRID_LAYOUT_H

#include "Layout/Layout.h"
#include "Mesh/QuadMesh.h"
#include "PortGraph/PortGraph.h"

#include <array>
#include <string>
#include <vector>

namespace ql
{

/// Where a mesh face sits in its patch of B: a point p of the face's unit square is at
/// R^rotation · p + (x, y) in the patch's grid, R the quarter turn counter-clockwise.
struct FacePlacement
{
  int rotation = 0;
  int x = 0, y = 0;
};

/// B's patches as a coarse quad mesh (DESIGN §10): one face per patch, the a×b rectangle of its
/// grid, so that the layout of a selection can be checked on a mesh whose size does not grow
/// with subdivision. Only when B is a conforming layout of grids (every patch a rectangle glued
/// side to side, every singular vertex a patch corner); `why` says otherwise.
struct PatchGrids
{
  bool available = false;
  std::string why;
  QuadMesh mesh;                            ///< one face per patch of B
  std::vector<std::array<int, 2>> faceSize; ///< per patch: (width, height) of its grid
  std::vector<int> patchOfFace;             ///< per mesh face
  std::vector<FacePlacement> placement;     ///< per mesh face
};

/// Labels B's patches (the first graph.numberOfBaseEdges edges of `graph`, DESIGN §3), places
/// every face in its patch's grid and builds the coarse mesh. Cost: O(F).
PatchGrids makePatchGrids(const QuadMesh& mesh, const PortGraph& graph);

/// The lines of the given graph edges on the patch grids: B edges as whole patch sides, each
/// candidate as one chord per patch it crosses (its pieces are one straight segment there,
/// DESIGN §3). Cost: O(pieces of the edges). False (and `lines` unspecified) when a piece does
/// not fit that picture, so that the caller checks per face instead.
bool patchGridLines(const PatchGrids& grids,
  const PortGraph& graph,
  const std::vector<int>& edges,
  std::vector<SelectedLine>& lines);

} // namespace ql

#endif
