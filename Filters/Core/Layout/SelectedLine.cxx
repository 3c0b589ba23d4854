#include "Layout/SelectedLine.h"

namespace ql
{

//------------------------------------------------------------------------------
std::vector<SelectedLine> layoutLinesOfBaseComplex(const QuadMesh& mesh, const TraceSet& traces)
{
  static const ExactPoint corner[4] = { { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  std::vector<SelectedLine> lines;
  for (int t : traces.uniqueSeparatrices())
  {
    SelectedLine line;
    for (Halfedge h : traces.traces[t].halfedges)
    {
      const int i = QuadMesh::cornerOf(h);
      line.pieces.push_back({ QuadMesh::faceOf(h), corner[i], corner[(i + 1) & 3] });
      const Halfedge o = mesh.opposite(h);
      if (o != invalidIndex)
      {
        const int j = QuadMesh::cornerOf(o);
        line.pieces.push_back({ QuadMesh::faceOf(o), corner[(j + 1) & 3], corner[j] });
      }
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

//------------------------------------------------------------------------------
SelectedLine selectedLineOfPieces(const std::vector<SeparatrixPiece>& pieces)
{
  SelectedLine line;
  line.pieces.reserve(pieces.size());
  for (const SeparatrixPiece& piece : pieces)
    line.pieces.push_back({ piece.face,
      makeExactPoint(piece.from.x, piece.from.y, piece.denominator),
      makeExactPoint(piece.to.x, piece.to.y, piece.denominator) });
  return line;
}

} // namespace ql
