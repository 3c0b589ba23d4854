#include "PortGraph/RasteriseSeparatrix.h"

#include "Common/Assert.h"

namespace ql
{

namespace
{
// Face-local corner positions (DESIGN §2: halfedge 4f+i runs from corner i to corner i+1).
constexpr int cornerX[4] = { 0, 1, 1, 0 };
constexpr int cornerY[4] = { 0, 0, 1, 1 };

/// Face point of the chart offset (a, c) (scaled by d) inside the square whose +x halfedge is
/// corner k of its face: corner k + a·(corner k+1 − corner k) + c·(corner k−1 − corner k).
FacePoint toFace(int k, std::int64_t a, std::int64_t c, std::int64_t d)
{
  const int k1 = (k + 1) & 3, k3 = (k + 3) & 3;
  return { cornerX[k] * d + a * (cornerX[k1] - cornerX[k]) + c * (cornerX[k3] - cornerX[k]),
    cornerY[k] * d + a * (cornerY[k1] - cornerY[k]) + c * (cornerY[k3] - cornerY[k]) };
}

/// Chart squares are known by their bottom halfedge b (running +x along the square's lower
/// side). These step to the neighbouring square, or return invalidIndex at the boundary.
Halfedge rightOf(const QuadMesh& mesh, Halfedge b)
{
  const Halfedge o = mesh.opposite(QuadMesh::next(b));
  return o == invalidIndex ? invalidIndex : QuadMesh::next(o);
}
Halfedge above(const QuadMesh& mesh, Halfedge b)
{
  return mesh.opposite(QuadMesh::next(QuadMesh::next(b)));
}
Halfedge below(const QuadMesh& mesh, Halfedge b)
{
  const Halfedge o = mesh.opposite(b);
  return o == invalidIndex ? invalidIndex : QuadMesh::next(QuadMesh::next(o));
}

/// Where the segment y' = m x / n leaves chart square (i, j): through its right side, its top
/// side (in y') or its top-right corner, with the exit point scaled by d = n·m.
struct SquareExit
{
  enum Side
  {
    Right,
    Top,
    Corner
  };
  std::int64_t x, y;
  Side through;
};

SquareExit exitOfSquare(std::int64_t n, std::int64_t m, std::int64_t i, std::int64_t j)
{
  const std::int64_t d = n * m, lhs = m * (i + 1), rhs = n * (j + 1);
  if (lhs < rhs)
    return { (i + 1) * d, m * m * (i + 1), SquareExit::Right };
  if (lhs > rhs)
    return { n * n * (j + 1), (j + 1) * d, SquareExit::Top };
  return { (i + 1) * d, (j + 1) * d, SquareExit::Corner };
}

/// The square the walk enters after leaving square `b` through `through` (for side -1 the
/// chart's "up" is the mesh's "below"), or invalidIndex at the boundary.
Halfedge nextSquare(const QuadMesh& mesh, Halfedge b, int side, SquareExit::Side through)
{
  const auto up = [&](Halfedge h) { return side > 0 ? above(mesh, h) : below(mesh, h); };
  if (through == SquareExit::Top)
    return up(b);
  b = rightOf(mesh, b);
  if (through == SquareExit::Right || b == invalidIndex)
    return b;
  return up(b);
}
} // namespace

//------------------------------------------------------------------------------
RasterResult rasteriseCandidate(const QuadMesh& mesh,
  Halfedge port,
  int side,
  int base,
  int offset,
  Vertex expectedEnd,
  RasterScratch& scratch)
{
  QL_ASSERT(base >= offset && offset >= 1 && (side == 1 || side == -1),
    "bad candidate (" << base << ", " << offset << ", side " << side << ")");
  if (static_cast<int>(scratch.lastVisit.size()) < mesh.numberOfFaces())
    scratch.lastVisit.assign(mesh.numberOfFaces(), 0);
  const int walk = ++scratch.walk;
  RasterResult result;
  // The segment from (0, 0) to (n, m) crosses n + m - gcd(n, m) squares, one piece each: reserved,
  // the pieces are not copied as they grow, and a realised edge keeps no spare capacity (the
  // graph's pieces were 75 MB at the matching's peak at 1 M quads, a third of it spare; issue 12).
  result.pieces.reserve(static_cast<size_t>(base) + static_cast<size_t>(offset));

  // Work in the reflected chart (x, y') with y' = side·y >= 0: the segment runs from (0,0) to
  // (n, m) through squares (i, j'), which are chart squares (i, j') for side +1 and (i, -1-j')
  // for side -1. Points are scaled by d = n·m, so every crossing is an integer.
  const std::int64_t n = base, m = offset, d = n * m;
  Halfedge b = side > 0 ? port : below(mesh, port);
  if (b == invalidIndex)
  {
    result.outcome = RasterOutcome::Boundary;
    return result;
  }
  std::int64_t i = 0, j = 0, entryX = 0, entryY = 0;
  while (true)
  {
    const Face f = QuadMesh::faceOf(b);
    if (scratch.lastVisit[f] == walk)
    {
      result.outcome = RasterOutcome::FaceTwice;
      return result;
    }
    scratch.lastVisit[f] = walk;

    const SquareExit exit = exitOfSquare(n, m, i, j);
    const auto local = [&](std::int64_t x, std::int64_t y)
    {
      const std::int64_t a = x - i * d, c = y - j * d;
      return toFace(QuadMesh::cornerOf(b), a, side > 0 ? c : d - c, d);
    };
    result.pieces.push_back(
      { f, QuadMesh::cornerOf(b) & 1, d, local(entryX, entryY), local(exit.x, exit.y) });
    result.lastFace = f;
    entryX = exit.x;
    entryY = exit.y;

    if (exit.through == SquareExit::Corner)
    {
      // Through a grid vertex: the chart corner (i+1, j'+1).
      const Vertex v = side > 0 ? mesh.tip(QuadMesh::next(b)) : mesh.tip(b);
      if (i + 1 == n && j + 1 == m)
      {
        if (v != expectedEnd)
          result.outcome = RasterOutcome::WrongEnd;
        return result;
      }
      if (!mesh.isRegularInterior(v))
      {
        result.outcome = RasterOutcome::SingularOnSegment;
        return result;
      }
    }
    b = nextSquare(mesh, b, side, exit.through);
    if (exit.through != SquareExit::Top)
      ++i;
    if (exit.through != SquareExit::Right)
      ++j;
    if (b == invalidIndex)
    {
      result.outcome = RasterOutcome::Boundary;
      return result;
    }
    if (i >= n || j >= m)
    {
      result.outcome = RasterOutcome::WrongEnd;
      return result;
    }
  }
}

//------------------------------------------------------------------------------
std::vector<SeparatrixPiece> baseSeparatrixPieces(const QuadMesh& mesh,
  const std::vector<Halfedge>& halfedges)
{
  std::vector<SeparatrixPiece> pieces;
  pieces.reserve(2 * halfedges.size());
  for (const Halfedge h : halfedges)
  {
    const Halfedge o = mesh.opposite(h);
    QL_ASSERT(o != invalidIndex, "separatrix halfedge " << h << " on the boundary");
    for (const Halfedge g : { h, o })
    {
      const int k = QuadMesh::cornerOf(g), k1 = (k + 1) & 3;
      const FacePoint a{ cornerX[k], cornerY[k] }, b{ cornerX[k1], cornerY[k1] };
      // Both pieces run in the separatrix's direction.
      pieces.push_back({ QuadMesh::faceOf(g), k & 1, 1, g == h ? a : b, g == h ? b : a });
    }
  }
  return pieces;
}

} // namespace ql
