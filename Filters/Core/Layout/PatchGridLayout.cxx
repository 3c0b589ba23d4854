#include "Layout/PatchGridLayout.h"

#include <algorithm>
#include <exception>

namespace ql
{

namespace
{
/// Corner i of the unit square (DESIGN §3).
const int unitCorner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };

/// R^r (x, y), R the quarter turn counter-clockwise.
template<typename T>
void rotate(int r, T& x, T& y)
{
  for (int k = 0; k < (r & 3); ++k)
  {
    const T t = x;
    x = -y;
    y = t;
  }
}

/// Corner k of face f's unit square in its patch's grid.
std::array<int, 2> placedCorner(const FacePlacement& p, int k)
{
  int x = unitCorner[k & 3][0], y = unitCorner[k & 3][1];
  rotate(p.rotation, x, y);
  return { x + p.x, y + p.y };
}

/// The side (0..3) of the unit square both points lie on, or -1.
int commonSide(const FacePoint& a, const FacePoint& b, std::int64_t d)
{
  if (a.y == 0 && b.y == 0)
    return 0;
  if (a.x == d && b.x == d)
    return 1;
  if (a.y == d && b.y == d)
    return 2;
  if (a.x == 0 && b.x == 0)
    return 3;
  return -1;
}

PatchGrids unavailable(const std::string& why)
{
  PatchGrids grids;
  grids.why = why;
  return grids;
}

/// Why a step of makePatchGrids finds B no conforming layout of grids; nullptr when it does not.
using WhyNot = const char*;

/// Marks both halfedges of every face side a piece of B runs along.
WhyNot markBaseComplexSides(const QuadMesh& mesh, const PortGraph& graph, std::vector<char>& cut)
{
  const int F = mesh.numberOfFaces();
  cut.assign(mesh.numberOfHalfedges(), 0);
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
    for (const SeparatrixPiece& piece : graph.edges[e].pieces)
    {
      const int side = commonSide(piece.from, piece.to, piece.denominator);
      if (side < 0 || piece.face < 0 || piece.face >= F)
        return "a piece of B is not on a face side";
      const Halfedge h = QuadMesh::halfedge(piece.face, side);
      cut[h] = 1;
      if (mesh.opposite(h) != invalidIndex)
        cut[mesh.opposite(h)] = 1;
    }
  return nullptr;
}

/// The grid cells a patch's faces cover before they are moved to the origin.
struct GridBox
{
  int minX = 0, minY = 0, maxX = 1, maxY = 1;

  void add(const std::array<int, 2>& c)
  {
    minX = std::min(minX, c[0]);
    minY = std::min(minY, c[1]);
    maxX = std::max(maxX, c[0]);
    maxY = std::max(maxY, c[1]);
  }
};

/// Labels patch `patch` from `root` (its placement the identity) and places each of its faces
/// from its neighbour, walking across uncut edges: side i of f glued to side j of g turns g by
/// i + 2 - j quarter turns (as the layout's wedge angles). `faces`: the patch's faces in the
/// order reached.
WhyNot placePatchFaces(const QuadMesh& mesh,
  const std::vector<char>& cut,
  Face root,
  int patch,
  PatchGrids& grids,
  std::vector<Face>& faces,
  GridBox& box)
{
  faces.assign(1, root);
  grids.patchOfFace[root] = patch;
  box = GridBox{};
  for (size_t k = 0; k < faces.size(); ++k)
  {
    const Face f = faces[k];
    const FacePlacement& pf = grids.placement[f];
    for (int i = 0; i < 4; ++i)
    {
      box.add(placedCorner(pf, i));
      const Halfedge h = QuadMesh::halfedge(f, i);
      const Halfedge o = mesh.opposite(h);
      if (o == invalidIndex)
        continue;
      const Face g = QuadMesh::faceOf(o);
      if (cut[h])
        continue;
      const int j = QuadMesh::cornerOf(o);
      FacePlacement pg;
      pg.rotation = (pf.rotation + i + 2 - j + 8) & 3;
      const std::array<int, 2> target = placedCorner(pf, i + 1);
      int cx = unitCorner[j][0], cy = unitCorner[j][1];
      rotate(pg.rotation, cx, cy);
      pg.x = target[0] - cx;
      pg.y = target[1] - cy;
      if (grids.patchOfFace[g] < 0)
      {
        grids.patchOfFace[g] = patch;
        grids.placement[g] = pg;
        faces.push_back(g);
      }
      else if (grids.patchOfFace[g] != patch)
        return "a patch of B meets another across an uncut edge";
      else
      {
        const FacePlacement& q = grids.placement[g];
        if (q.rotation != pg.rotation || q.x != pg.x || q.y != pg.y)
          return "a patch of B is no planar grid";
      }
    }
  }
  return nullptr;
}

/// Brings the patch's faces to [0, W] × [0, H] (W × H: `size`), checks that they tile that
/// rectangle once and finds the mesh vertex at each of its four corners (counter-clockwise from
/// the origin).
WhyNot tileRectangle(const QuadMesh& mesh,
  const std::vector<Face>& faces,
  const GridBox& box,
  PatchGrids& grids,
  std::array<int, 2>& size,
  std::array<Vertex, 4>& corners)
{
  const long W = box.maxX - box.minX, H = box.maxY - box.minY;
  if (W * H != static_cast<long>(faces.size()))
    return "a patch of B is no rectangle";
  std::vector<char> cell(static_cast<size_t>(W * H), 0);
  corners = { invalidIndex, invalidIndex, invalidIndex, invalidIndex };
  const std::array<int, 2> rectangle[4] = {
    { 0, 0 }, { int(W), 0 }, { int(W), int(H) }, { 0, int(H) }
  };
  for (const Face f : faces)
  {
    FacePlacement& p = grids.placement[f];
    p.x -= box.minX;
    p.y -= box.minY;
    int lowX = int(W), lowY = int(H);
    for (int k = 0; k < 4; ++k)
    {
      const std::array<int, 2> c = placedCorner(p, k);
      lowX = std::min(lowX, c[0]);
      lowY = std::min(lowY, c[1]);
      for (int r = 0; r < 4; ++r)
        if (c == rectangle[r])
        {
          if (corners[r] != invalidIndex && corners[r] != mesh.face(f)[k])
            return "a patch of B has two vertices at one corner";
          corners[r] = mesh.face(f)[k];
        }
    }
    char& used = cell[static_cast<size_t>(lowY) * W + lowX];
    if (used)
      return "a patch of B overlaps itself";
    used = 1;
  }
  for (const Vertex v : corners)
    if (v == invalidIndex)
      return "a patch of B lacks a corner";
  size = { int(W), int(H) };
  return nullptr;
}

/// Every patch of B as a grid rectangle: patchOfFace, placement and faceSize of `grids`, and
/// each patch's corner vertices.
WhyNot placePatches(const QuadMesh& mesh,
  const std::vector<char>& cut,
  PatchGrids& grids,
  std::vector<std::array<Vertex, 4>>& patchCorners)
{
  const int F = mesh.numberOfFaces();
  grids.patchOfFace.assign(F, -1);
  grids.placement.assign(F, FacePlacement{});
  std::vector<Face> faces;
  for (Face root = 0; root < F; ++root)
  {
    if (grids.patchOfFace[root] >= 0)
      continue;
    const int patch = static_cast<int>(grids.faceSize.size());
    GridBox box;
    if (const WhyNot why = placePatchFaces(mesh, cut, root, patch, grids, faces, box))
      return why;
    std::array<int, 2> size{};
    std::array<Vertex, 4> corners{};
    if (const WhyNot why = tileRectangle(mesh, faces, box, grids, size, corners))
      return why;
    patchCorners.push_back(corners);
    grids.faceSize.push_back(size);
  }
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (cut[h] && mesh.opposite(h) != invalidIndex &&
      grids.patchOfFace[QuadMesh::faceOf(h)] ==
        grids.patchOfFace[QuadMesh::faceOf(mesh.opposite(h))])
      return "a separatrix of B has the same patch on both sides";
  return nullptr;
}

/// The coarse mesh on B's corners, renumbered in order of appearance; `fineOf`: each coarse
/// vertex's mesh vertex.
WhyNot buildCoarseMesh(const QuadMesh& mesh,
  std::vector<std::array<Vertex, 4>> faces,
  PatchGrids& grids,
  std::vector<Vertex>& fineOf)
{
  std::vector<int> coarseOf(mesh.numberOfVertices(), -1);
  for (auto& face : faces)
    for (Vertex& v : face)
    {
      if (coarseOf[v] < 0)
      {
        coarseOf[v] = static_cast<int>(fineOf.size());
        fineOf.push_back(v);
      }
      v = coarseOf[v];
    }
  try
  {
    grids.mesh = QuadMesh(static_cast<int>(fineOf.size()), std::move(faces));
  }
  catch (const std::exception&)
  {
    return "B's patches do not form a quad mesh (two patch sides on one pair of corners, or a "
           "patch with a repeated corner)";
  }
  return nullptr;
}

/// The coarse mesh must see the same singularities and the same sides as the fine one, and its
/// glued patch sides must have one length.
WhyNot checkCoarseAgainstFine(const QuadMesh& mesh,
  const std::vector<Vertex>& fineOf,
  const PatchGrids& grids)
{
  int fineSingular = 0, coarseSingular = 0;
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    fineSingular += mesh.isSingular(v) ? 1 : 0;
  for (Vertex c = 0; c < grids.mesh.numberOfVertices(); ++c)
  {
    const Vertex v = fineOf[c];
    if (grids.mesh.isSingular(c) != mesh.isSingular(v) ||
      grids.mesh.isBoundaryVertex(c) != mesh.isBoundaryVertex(v))
      return "a corner of B's patches differs from its vertex";
    coarseSingular += grids.mesh.isSingular(c) ? 1 : 0;
  }
  if (fineSingular != coarseSingular)
    return "a singular vertex is no corner of B's patches";
  if (grids.mesh.eulerCharacteristic() != mesh.eulerCharacteristic())
    return "B's patches have another Euler characteristic";
  for (Halfedge H = 0; H < grids.mesh.numberOfHalfedges(); ++H)
  {
    const Halfedge O = grids.mesh.opposite(H);
    const int P = QuadMesh::faceOf(H), s = QuadMesh::cornerOf(H);
    const int length = grids.faceSize[P][s & 1];
    if (O != invalidIndex &&
      grids.faceSize[QuadMesh::faceOf(O)][QuadMesh::cornerOf(O) & 1] != length)
      return "two glued patch sides of B differ in length";
  }
  return nullptr;
}
} // namespace

//------------------------------------------------------------------------------
PatchGrids makePatchGrids(const QuadMesh& mesh, const PortGraph& graph)
{
  std::vector<char> cut;
  if (const WhyNot why = markBaseComplexSides(mesh, graph, cut))
    return unavailable(why);
  PatchGrids grids;
  std::vector<std::array<Vertex, 4>> patchCorners;
  if (const WhyNot why = placePatches(mesh, cut, grids, patchCorners))
    return unavailable(why);
  std::vector<Vertex> fineOf;
  if (const WhyNot why = buildCoarseMesh(mesh, std::move(patchCorners), grids, fineOf))
    return unavailable(why);
  if (const WhyNot why = checkCoarseAgainstFine(mesh, fineOf, grids))
    return unavailable(why);
  grids.available = true;
  return grids;
}

//------------------------------------------------------------------------------
bool patchGridLines(const PatchGrids& grids,
  const PortGraph& graph,
  const std::vector<int>& edges,
  std::vector<SelectedLine>& lines)
{
  lines.clear();
  lines.reserve(edges.size());
  // A point of face f's unit square (x / d, y / d) in its patch's grid.
  const auto place = [&](Face f, const FacePoint& p, std::int64_t d)
  {
    const FacePlacement& q = grids.placement[f];
    std::int64_t x = p.x, y = p.y;
    rotate(q.rotation, x, y);
    return makeExactPoint(x + q.x * Int128(d), y + q.y * Int128(d), d);
  };
  // The side of patch P's rectangle both points lie on, or -1.
  const auto patchSide = [&](int P, const ExactPoint& a, const ExactPoint& b)
  {
    const std::int64_t W = grids.faceSize[P][0], H = grids.faceSize[P][1];
    if (a.y == 0 && b.y == 0)
      return 0;
    if (a.x == W * a.denominator && b.x == W * b.denominator)
      return 1;
    if (a.y == H * a.denominator && b.y == H * b.denominator)
      return 2;
    if (a.x == 0 && b.x == 0)
      return 3;
    return -1;
  };
  const auto corner = [&](int P, int i) -> ExactPoint
  { return rectangleCorner(i, grids.faceSize[P][0], grids.faceSize[P][1]); };
  std::vector<Halfedge> sides;
  for (const int e : edges)
  {
    const PortGraphEdge& edge = graph.edges[e];
    SelectedLine line;
    if (edge.inBaseComplex)
    {
      // Whole patch sides, once each from each side (as layoutLinesOfBaseComplex per face).
      sides.clear();
      for (const SeparatrixPiece& piece : edge.pieces)
      {
        const int P = grids.patchOfFace[piece.face];
        const int s = patchSide(P,
          place(piece.face, piece.from, piece.denominator),
          place(piece.face, piece.to, piece.denominator));
        if (s < 0)
          return false;
        sides.push_back(QuadMesh::halfedge(P, s));
      }
      std::sort(sides.begin(), sides.end());
      sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
      for (const Halfedge H : sides)
      {
        const int P = QuadMesh::faceOf(H), s = QuadMesh::cornerOf(H);
        line.pieces.push_back({ P, corner(P, s), corner(P, s + 1) });
      }
      lines.push_back(std::move(line));
      continue;
    }
    // A candidate: its pieces through one patch form one straight chord across it.
    const auto& pieces = edge.pieces;
    for (size_t a = 0; a < pieces.size();)
    {
      const int P = grids.patchOfFace[pieces[a].face];
      size_t b = a + 1;
      while (b < pieces.size() && grids.patchOfFace[pieces[b].face] == P)
        ++b;
      const ExactPoint from = place(pieces[a].face, pieces[a].from, pieces[a].denominator);
      const ExactPoint to = place(pieces[b - 1].face, pieces[b - 1].to, pieces[b - 1].denominator);
      if (from == to || patchSide(P, from, to) >= 0)
        return false;
      const ExactLine support = lineThrough(from, to);
      for (size_t k = a; k < b; ++k)
      {
        const SeparatrixPiece& piece = pieces[k];
        if (commonSide(piece.from, piece.to, piece.denominator) >= 0 ||
          sideOfLine(support, place(piece.face, piece.from, piece.denominator)) != 0 ||
          sideOfLine(support, place(piece.face, piece.to, piece.denominator)) != 0)
          return false;
      }
      line.pieces.push_back({ P, from, to });
      a = b;
    }
    lines.push_back(std::move(line));
  }
  return true;
}

} // namespace ql
