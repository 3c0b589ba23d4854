#include "Layout/PatchCount.h"

#include "Common/UnionFind.h"

namespace ql
{

namespace
{
/// Corner i of a face's unit square (the convention of SeparatrixPiece), normalised.
const ExactPoint squareCorner[4] = { { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };

/// The side (0..3) that `piece` covers whole, or -1.
int wholeSideOf(const LinePiece& piece)
{
  for (int s = 0; s < 4; ++s)
  {
    const ExactPoint& a = squareCorner[s];
    const ExactPoint& b = squareCorner[(s + 1) & 3];
    if ((piece.from == a && piece.to == b) || (piece.from == b && piece.to == a))
      return s;
  }
  return -1;
}
} // namespace

//------------------------------------------------------------------------------
int countPatchesOfSideLines(const QuadMesh& mesh, const std::vector<SelectedLine>& lines)
{
  std::vector<char> cut(mesh.numberOfHalfedges(), 0);
  for (const SelectedLine& line : lines)
    for (const LinePiece& piece : line.pieces)
    {
      const int side = wholeSideOf(piece);
      if (side < 0 || piece.face < 0 || piece.face >= mesh.numberOfFaces())
        return -1;
      const Halfedge h = QuadMesh::halfedge(piece.face, side);
      cut[h] = 1;
      const Halfedge o = mesh.opposite(h);
      if (o != invalidIndex)
        cut[o] = 1;
    }
  UnionFind faces(mesh.numberOfFaces());
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
  {
    const Halfedge o = mesh.opposite(h);
    if (!cut[h] && o != invalidIndex)
      faces.unite(QuadMesh::faceOf(h), QuadMesh::faceOf(o));
  }
  std::vector<int> labels;
  return faces.label(labels);
}

} // namespace ql
