#include "Layout/Layout.h"

#include "Common/Assert.h"
#include "Common/UnionFind.h"

#include <algorithm>
#include <unordered_map>

namespace ql
{

namespace
{
/// A face's rectangle [0, w] × [0, h] in the grid metric: the unit square (w = h = 1) for a
/// mesh face, a patch's grid for a layout on B's patch grids. Corner i of the face sits at
/// (0,0), (w,0), (w,h), (0,h); side i runs from corner i to corner i + 1 (DESIGN §3).
struct Rectangle
{
  std::int64_t w = 1, h = 1;

  ExactPoint corner(int i) const { return rectangleCorner(i, w, h); }
  ExactLine side(int i) const
  {
    switch (i & 3)
    {
      case 0:
        return { 0, 1, 0 };
      case 1:
        return { 1, 0, -w };
      case 2:
        return { 0, 1, -h };
      default:
        return { 1, 0, 0 };
    }
  }
  bool onSide(const ExactPoint& p, int side) const
  {
    switch (side)
    {
      case 0:
        return p.y == 0;
      case 1:
        return p.x == w * p.denominator;
      case 2:
        return p.y == h * p.denominator;
      default:
        return p.x == 0;
    }
  }
  int cornerIndex(const ExactPoint& p) const
  {
    for (int i = 0; i < 4; ++i)
      if (p == corner(i))
        return i;
    return -1;
  }
  int sideIndex(const ExactPoint& p) const
  {
    for (int s = 0; s < 4; ++s)
      if (onSide(p, s))
        return s;
    return -1;
  }
  bool contains(const ExactPoint& p) const
  {
    return p.denominator > 0 && p.x >= 0 && p.y >= 0 && p.x <= w * p.denominator &&
      p.y <= h * p.denominator;
  }
  /// Distance from corner `side` along that side to p (on it), times p.denominator.
  std::int64_t alongSide(const ExactPoint& p, int side) const
  {
    const std::int64_t d = p.denominator;
    switch (side)
    {
      case 0:
        return p.x;
      case 1:
        return p.y;
      case 2:
        return w * d - p.x;
      default:
        return h * d - p.y;
    }
  }
  std::int64_t sideLength(int side) const { return (side & 1) ? h : w; }
};

Rectangle rectangleOf(const std::vector<std::array<int, 2>>& faceSize, Face f)
{
  if (faceSize.empty())
    return Rectangle{};
  return Rectangle{ faceSize[f][0], faceSize[f][1] };
}

struct Chord
{
  int line;
  ExactLine support;
};

struct WorkEdge
{
  ExactLine support;
  int side;       ///< square side, -1 on a chord
  int line;       ///< chord's line, -1 on a side
  int chord = -1; ///< the chord's index (Layout::chordSupports), -1 on a side
};

struct WorkPolygon
{
  std::vector<ExactPoint> points;
  std::vector<WorkEdge> edges; ///< edges[i] runs from points[i] to points[i + 1]
};

/// Cuts `polygon` by the chord's line; appends one or two convex pieces to `out`.
void splitPolygon(const WorkPolygon& polygon,
  const Chord& chord,
  int chordIndex,
  std::vector<WorkPolygon>& out,
  std::vector<std::pair<int, int>>& overlaps)
{
  const int n = static_cast<int>(polygon.points.size());
  std::vector<int> s(n);
  bool positive = false, negative = false;
  for (int i = 0; i < n; ++i)
  {
    s[i] = sideOfLine(chord.support, polygon.points[i]);
    positive = positive || s[i] > 0;
    negative = negative || s[i] < 0;
  }
  if (!positive || !negative)
  {
    for (int i = 0; i < n; ++i)
    {
      const WorkEdge& e = polygon.edges[i];
      if (s[i] == 0 && s[(i + 1) % n] == 0 && e.line >= 0 && e.line != chord.line)
        overlaps.emplace_back(std::min(e.line, chord.line), std::max(e.line, chord.line));
    }
    out.push_back(polygon);
    return;
  }
  const WorkEdge chordEdge{ chord.support, -1, chord.line, chordIndex };
  for (const int keep : { 1, -1 })
  {
    WorkPolygon piece;
    for (int i = 0; i < n; ++i)
    {
      const int j = (i + 1) % n;
      const int sp = keep * s[i], sq = keep * s[j];
      const WorkEdge& e = polygon.edges[i];
      if (sp >= 0)
      {
        piece.points.push_back(polygon.points[i]);
        piece.edges.push_back(sp == 0 && sq < 0 ? chordEdge : e);
        if (sp > 0 && sq < 0)
        {
          piece.points.push_back(intersectLines(chord.support, e.support));
          piece.edges.push_back(chordEdge);
        }
      }
      else if (sq > 0)
      {
        piece.points.push_back(intersectLines(chord.support, e.support));
        piece.edges.push_back(e);
      }
    }
    QL_ASSERT(piece.points.size() >= 3, "degenerate polygon after a cut");
    out.push_back(std::move(piece));
  }
}

/// Key of an arrangement point that is not a mesh vertex.
struct PointKey
{
  std::int64_t index; ///< 2 × canonical halfedge for edge points, 2 × face + 1 for face points
  std::int64_t x, y, denominator;
  bool operator==(const PointKey& o) const
  {
    return index == o.index && x == o.x && y == o.y && denominator == o.denominator;
  }
};

struct PointKeyHash
{
  size_t operator()(const PointKey& k) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : { k.index, k.x, k.y, k.denominator })
      h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

/// Assigns arrangement point ids: mesh vertices keep their index, other points are numbered
/// in order of first appearance.
class PointTable
{
public:
  PointTable(const QuadMesh& mesh, Layout& layout)
    : mesh_(mesh)
    , layout_(layout)
  {
    layout_.pointFace.assign(mesh.numberOfVertices(), invalidIndex);
    layout_.pointPosition.assign(mesh.numberOfVertices(), ExactPoint{});
  }

  /// The id of corner `corner` of face f, at p: its mesh vertex.
  int cornerId(Face f, int corner, const ExactPoint& p)
  {
    const Vertex v = mesh_.face(f)[corner];
    if (layout_.pointFace[v] == invalidIndex)
    {
      layout_.pointFace[v] = f;
      layout_.pointPosition.set(v, p);
    }
    return v;
  }

  int id(Face f, const ExactPoint& p)
  {
    const Rectangle rectangle = rectangleOf(layout_.faceSize, f);
    const int corner = rectangle.cornerIndex(p);
    if (corner >= 0)
      return cornerId(f, corner, p);
    PointKey key{ 2 * std::int64_t(f) + 1, p.x, p.y, p.denominator };
    const int side = rectangle.sideIndex(p);
    if (side >= 0)
    {
      const Halfedge h = QuadMesh::halfedge(f, side);
      const Halfedge o = mesh_.opposite(h);
      const std::int64_t d = p.denominator;
      const std::int64_t t = rectangle.alongSide(p, side); // from tail(h), times d
      const bool flip = o != invalidIndex && o < h;
      key = { 2 * std::int64_t(flip ? o : h), flip ? rectangle.sideLength(side) * d - t : t, 0, d };
    }
    const auto [it, inserted] = ids_.emplace(key, static_cast<int>(layout_.pointFace.size()));
    if (inserted)
    {
      layout_.pointFace.push_back(f);
      layout_.pointPosition.push_back(p);
    }
    return it->second;
  }

private:
  const QuadMesh& mesh_;
  Layout& layout_;
  std::unordered_map<PointKey, int, PointKeyHash> ids_;
};

/// Whether p lies in the closed convex polygon (exact: each edge line against a corner off it).
bool polygonContains(const Layout& layout, const LayoutPolygon& polygon, const ExactPoint& p)
{
  for (int a = 0; a < polygon.numberOfCorners; ++a)
  {
    const ExactLine line = layout.support(polygon.firstCorner + a);
    const int s = sideOfLine(line, p);
    if (s == 0)
      continue;
    for (int b = 0; b < polygon.numberOfCorners; ++b)
    {
      const int r = sideOfLine(line, layout.corners[polygon.firstCorner + b].position);
      if (r != 0)
      {
        if (r != s)
          return false;
        break;
      }
    }
  }
  return true;
}

/// The arrangement under construction, with the per-corner chains around points.
class LayoutBuilder
{
public:
  LayoutBuilder(const QuadMesh& mesh,
    const std::vector<SelectedLine>& lines,
    const std::vector<std::array<int, 2>>& faceSize,
    const ProgressCallback& progress)
    : mesh_(mesh)
    , lines_(lines)
    , progress_(progress)
    , points_(mesh, layout_)
  {
    QL_ASSERT(faceSize.empty() || faceSize.size() == static_cast<size_t>(mesh.numberOfFaces()),
      "face sizes for " << faceSize.size() << " of " << mesh.numberOfFaces() << " faces");
    layout_.faceSize = faceSize;
    layout_.numberOfLines = static_cast<int>(lines.size());
  }

  Layout build()
  {
    collectPieces();
    reportProgress(progress_, 0.1);
    cutFaces();
    reportProgress(progress_, 0.4);
    matchEdges();
    std::vector<int>().swap(cutLine_); // done with: lower the peak
    reportProgress(progress_, 0.6);
    labelPatches();
    findNodes();
    reportProgress(progress_, 0.7);
    buildChains();
    buildArcs();
    reportProgress(progress_, 0.8);
    buildPatchBoundaries();
    findPatchOfFace();
    reportProgress(progress_, 1.0);
    return std::move(layout_);
  }

private:
  // -- Phase 1: side pieces mark mesh edges as cut, chords are listed per face.
  void collectPieces()
  {
    cutLine_.assign(mesh_.numberOfHalfedges(), -1);
    std::vector<std::pair<Face, Chord>> chords;
    for (int l = 0; l < static_cast<int>(lines_.size()); ++l)
      for (const LinePiece& piece : lines_[l].pieces)
      {
        QL_ASSERT(piece.face >= 0 && piece.face < mesh_.numberOfFaces(),
          "line " << l << " has a piece in face " << piece.face << ", out of range");
        const Rectangle rectangle = rectangleOf(layout_.faceSize, piece.face);
        QL_ASSERT(
          rectangle.contains(piece.from) && rectangle.contains(piece.to) && piece.from != piece.to,
          "line " << l << " has a piece outside face " << piece.face << "'s square");
        int side = -1;
        for (int s = 0; s < 4 && side < 0; ++s)
          if (rectangle.onSide(piece.from, s) && rectangle.onSide(piece.to, s))
            side = s;
        if (side >= 0)
        {
          const ExactPoint a = rectangle.corner(side), b = rectangle.corner(side + 1);
          const bool whole =
            (piece.from == a && piece.to == b) || (piece.to == a && piece.from == b);
          QL_ASSERT(whole,
            "line " << l << " covers only part of side " << side << " of face " << piece.face);
          const Halfedge h = QuadMesh::halfedge(piece.face, side);
          const Halfedge o = mesh_.opposite(h);
          if (cutLine_[h] < 0)
            cutLine_[h] = l;
          if (o != invalidIndex && cutLine_[o] < 0)
            cutLine_[o] = l;
          continue;
        }
        QL_ASSERT(rectangle.sideIndex(piece.from) >= 0 && rectangle.sideIndex(piece.to) >= 0,
          "line " << l << " has a piece ending inside face " << piece.face);
        chords.push_back({ piece.face, Chord{ l, lineThrough(piece.from, piece.to) } });
      }
    std::stable_sort(
      chords.begin(), chords.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    chordStart_.assign(mesh_.numberOfFaces() + 1, 0);
    for (const auto& [f, chord] : chords)
    {
      ++chordStart_[f + 1];
      chords_.push_back(chord);
    }
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
      chordStart_[f + 1] += chordStart_[f];
    layout_.chordSupports.reserve(chords_.size());
    for (const Chord& chord : chords_)
      layout_.chordSupports.push_back(chord.support);
  }

  // -- Phase 2: every face's square cut into convex polygons.
  void cutFaces()
  {
    // A chord usually cuts one polygon of its face in two (two crossing chords make four): the
    // reserve covers that, sparing the final reallocation that copied every corner (exact
    // positions and lines) at 1 M quads (memmove and page faults in the profile). More chords
    // in a face only reallocate, as before.
    const size_t faces = static_cast<size_t>(mesh_.numberOfFaces());
    const size_t polygons = faces + 2 * chords_.size();
    layout_.polygons.reserve(polygons);
    layout_.corners.reserve(4 * polygons);
    layout_.polygonOfCorner.reserve(4 * polygons);
    // Points other than mesh vertices: at most two chord ends on the sides of a face per chord
    // and a crossing per pair of its chords. Reserved, the per-point tables do not double past
    // the vertices (29 MB of spare capacity at 1 M quads, issue 12).
    size_t extraPoints = 0;
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
    {
      const size_t k = static_cast<size_t>(chordStart_[f + 1] - chordStart_[f]);
      extraPoints += 2 * k + k * (k - 1) / 2;
    }
    layout_.pointFace.reserve(layout_.pointFace.size() + extraPoints);
    layout_.pointPosition.reserve(layout_.pointPosition.size() + extraPoints);
    std::vector<WorkPolygon> current, next;
    const ProgressTicker ticker(progress_, mesh_.numberOfFaces(), 0.1, 0.4);
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
    {
      ticker.tick(f);
      const Rectangle rectangle = rectangleOf(layout_.faceSize, f);
      if (chordStart_[f] == chordStart_[f + 1])
      {
        // Most faces (all but those a chord crosses): the square itself, whose corners are the
        // face's vertices, without looking them up (a third of the build at 1 M quads).
        beginPolygon(f);
        for (int i = 0; i < 4; ++i)
        {
          const ExactPoint p = rectangle.corner(i);
          pushCorner(f, points_.cornerId(f, i, p), p, i, -1, -1);
        }
        continue;
      }
      current.assign(1, WorkPolygon{});
      for (int i = 0; i < 4; ++i)
      {
        current[0].points.push_back(rectangle.corner(i));
        current[0].edges.push_back({ rectangle.side(i), i, -1 });
      }
      for (int k = chordStart_[f]; k < chordStart_[f + 1]; ++k)
      {
        next.clear();
        for (const WorkPolygon& polygon : current)
          splitPolygon(polygon, chords_[k], k, next, layout_.overlappingLines);
        current.swap(next);
      }
      for (const WorkPolygon& polygon : current)
      {
        beginPolygon(f);
        for (size_t i = 0; i < polygon.points.size(); ++i)
          addCorner(f,
            polygon.points[i],
            polygon.edges[i].side,
            polygon.edges[i].line,
            polygon.edges[i].chord);
      }
    }
    std::sort(layout_.overlappingLines.begin(), layout_.overlappingLines.end());
    layout_.overlappingLines.erase(
      std::unique(layout_.overlappingLines.begin(), layout_.overlappingLines.end()),
      layout_.overlappingLines.end());
  }

  void beginPolygon(Face f)
  {
    LayoutPolygon polygon;
    polygon.face = f;
    polygon.firstCorner = static_cast<int>(layout_.corners.size());
    layout_.polygons.push_back(polygon);
  }

  void addCorner(Face f, const ExactPoint& p, int side, int chordLine, int chord)
  {
    pushCorner(f, points_.id(f, p), p, side, chordLine, chord);
  }

  void pushCorner(Face f, int point, const ExactPoint& p, int side, int chordLine, int chord)
  {
    LayoutCorner corner;
    corner.point = point;
    corner.position = p;
    corner.side = side;
    corner.line = side >= 0 ? cutLine_[QuadMesh::halfedge(f, side)] : chordLine;
    corner.chord = side >= 0 ? -1 : chord;
    layout_.corners.push_back(corner);
    layout_.polygonOfCorner.push_back(static_cast<int>(layout_.polygons.size()) - 1);
    ++layout_.polygons.back().numberOfCorners;
  }

  // -- Phase 3: glued edges across uncut mesh edges, across-twins across lines.
  void matchEdges()
  {
    auto& corners = layout_.corners;
    // The polygons of a face are consecutive (cutFaces makes them face by face), so the edges on
    // a halfedge are found among its face's corners, in corner order: no per-halfedge grouping
    // (three arrays of a corner or a halfedge each, 51 MB at 1 M quads, issue 12).
    std::vector<int> firstPolygon(mesh_.numberOfFaces() + 1, 0);
    for (const LayoutPolygon& polygon : layout_.polygons)
      ++firstPolygon[polygon.face + 1];
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
      firstPolygon[f + 1] += firstPolygon[f];
    std::vector<int> onH, onO;
    const auto edgesOn = [&](Halfedge h, std::vector<int>& edges)
    {
      edges.clear();
      const Face f = QuadMesh::faceOf(h);
      const int side = QuadMesh::cornerOf(h);
      const int first = layout_.polygons[firstPolygon[f]].firstCorner;
      const LayoutPolygon& lastPolygon = layout_.polygons[firstPolygon[f + 1] - 1];
      for (int c = first; c < lastPolygon.firstCorner + lastPolygon.numberOfCorners; ++c)
        if (corners[c].side == side)
          edges.push_back(c);
    };

    for (Halfedge h = 0; h < mesh_.numberOfHalfedges(); ++h)
    {
      const Halfedge o = mesh_.opposite(h);
      if (o == invalidIndex || o < h)
        continue;
      const bool cut = cutLine_[h] >= 0;
      edgesOn(h, onH);
      edgesOn(o, onO);
      for (const int e : onH)
      {
        int twin = -1;
        for (size_t b = 0; b < onO.size() && twin < 0; ++b)
          if (isReverse(e, onO[b]))
            twin = onO[b];
        QL_ASSERT(twin >= 0,
          "the cuts of the two faces of edge ("
            << mesh_.tail(h) << ", " << mesh_.tip(h)
            << ") do not match: a selected line ends inside the mesh or is discontinuous");
        if (cut)
        {
          corners.setAcross(e, twin);
          corners.setAcross(twin, e);
        }
        else
        {
          corners.setGlued(e, twin);
          corners.setGlued(twin, e);
        }
      }
      QL_ASSERT(onH.size() == onO.size(),
        "unmatched cut of edge (" << mesh_.tail(h) << ", " << mesh_.tip(h) << ")");
    }
    // Chord edges pair up inside their face.
    for (size_t p = 0; p < layout_.polygons.size();)
    {
      size_t q = p;
      while (q < layout_.polygons.size() && layout_.polygons[q].face == layout_.polygons[p].face)
        ++q;
      if (q - p > 1)
      {
        const int first = layout_.polygons[p].firstCorner;
        const int last =
          layout_.polygons[q - 1].firstCorner + layout_.polygons[q - 1].numberOfCorners;
        for (int e = first; e < last; ++e)
        {
          if (corners[e].side >= 0 || corners[e].across >= 0)
            continue;
          for (int g = e + 1; g < last && corners[e].across < 0; ++g)
            if (corners[g].side < 0 && corners[g].across < 0 && isReverse(e, g))
            {
              corners.setAcross(e, g);
              corners.setAcross(g, e);
            }
          QL_ASSERT(corners[e].across >= 0,
            "chord edge without other side in face " << layout_.polygons[p].face);
        }
      }
      p = q;
    }
  }

  Halfedge halfedgeOf(int c) const
  {
    return QuadMesh::halfedge(
      layout_.polygons[layout_.polygonOfCorner[c]].face, layout_.corners[c].side);
  }

  bool isReverse(int e, int g) const
  {
    const auto& corners = layout_.corners;
    return corners[e].point == corners[layout_.nextCorner(g)].point &&
      corners[g].point == corners[layout_.nextCorner(e)].point;
  }

  // -- Phase 4: patches are the components of polygons glued together.
  void labelPatches()
  {
    UnionFind components(static_cast<int>(layout_.polygons.size()));
    for (size_t c = 0; c < layout_.corners.size(); ++c)
      if (layout_.corners[c].glued >= 0)
        components.unite(
          layout_.polygonOfCorner[c], layout_.polygonOfCorner[layout_.corners[c].glued]);
    std::vector<int> labels;
    layout_.patches.resize(components.label(labels));
    for (size_t p = 0; p < layout_.polygons.size(); ++p)
    {
      layout_.polygons[p].patch = labels[p];
      layout_.patches[labels[p]].polygons.push_back(static_cast<int>(p));
    }
  }

  // -- Phase 5: nodes, from the arcs incident to each point.
  void findNodes()
  {
    const int numberOfPoints = static_cast<int>(layout_.pointFace.size());
    std::vector<int> lineEnds(numberOfPoints, 0);
    std::vector<char> onBoundary(numberOfPoints, 0);
    const auto& corners = layout_.corners;
    for (size_t e = 0; e < corners.size(); ++e)
    {
      const LayoutCorner& c = corners[e];
      if (c.glued >= 0)
        continue;
      const int tip = corners[layout_.nextCorner(static_cast<int>(e))].point;
      if (c.across < 0)
      {
        QL_ASSERT(c.side >= 0 && mesh_.isBoundaryHalfedge(halfedgeOf(static_cast<int>(e))),
          "unmatched polygon edge off the boundary");
        onBoundary[c.point] = onBoundary[tip] = 1;
      }
      if (c.across < 0 || static_cast<int>(e) < c.across)
      {
        ++lineEnds[c.point];
        ++lineEnds[tip];
      }
    }
    layout_.nodeOfPoint.assign(numberOfPoints, -1);
    for (int p = 0; p < numberOfPoints; ++p)
    {
      const bool singular = p < mesh_.numberOfVertices() && mesh_.isSingular(p);
      if (!singular && (lineEnds[p] == 0 || lineEnds[p] == 2))
        continue;
      if (p < mesh_.numberOfVertices() && layout_.pointFace[p] == invalidIndex)
        continue; // unused vertex
      LayoutNode node;
      node.point = p;
      node.vertex = p < mesh_.numberOfVertices() ? p : invalidIndex;
      node.singular = singular;
      node.onBoundary = onBoundary[p];
      node.lineEnds = lineEnds[p];
      layout_.nodeOfPoint[p] = static_cast<int>(layout_.nodes.size());
      layout_.nodes.push_back(node);
    }
  }

  // -- Phase 6: chains of corners around each point, glued edge to glued edge (CCW). At a
  // node a chain is a wedge; a closed chain surrounds its point inside one patch.
  void buildChains()
  {
    const auto& corners = layout_.corners;
    const int numberOfCorners = static_cast<int>(corners.size());
    // The successor is injective (glued is an involution), so a chain is a path, starting at a
    // corner whose edge is not glued (first loop), or a cycle (second loop). Only the paths are
    // kept, with the cycles at a node: a cycle per mesh vertex and a chain id per corner were
    // 39 MB at 1 M quads (issue 12). Paths are numbered first and in the same order as before.
    std::vector<char> visited(numberOfCorners, 0);
    const auto successor = [&](int c) { return corners[layout_.previousCorner(c)].glued; };
    const auto walk = [&](int c0)
    {
      int c = c0, last = c0, steps = 0;
      while (true)
      {
        visited[c] = 1;
        last = c;
        const int s = successor(c);
        if (s < 0 || s == c0)
          break;
        QL_ASSERT(!visited[s] && ++steps <= numberOfCorners, "corner chains overlap");
        c = s;
      }
      return last;
    };
    for (int c0 = 0; c0 < numberOfCorners; ++c0)
      if (!visited[c0] && corners[c0].glued < 0)
      {
        chainFirst_.push_back(c0);
        chainLast_.push_back(walk(c0));
      }
    std::vector<int> cyclesAtNodes; // a corner of each
    for (int c0 = 0; c0 < numberOfCorners; ++c0)
      if (!visited[c0])
      {
        walk(c0);
        if (layout_.nodeOfPoint[corners[c0].point] >= 0)
          cyclesAtNodes.push_back(c0);
      }
    std::vector<char>().swap(visited);
    pathEndingAt_.reserve(chainLast_.size());
    for (size_t k = 0; k < chainLast_.size(); ++k)
      pathEndingAt_.emplace_back(chainLast_[k], static_cast<int>(k));
    std::sort(pathEndingAt_.begin(), pathEndingAt_.end());
    wedgeOfChain_.assign(chainFirst_.size(), -1);
    for (size_t k = 0; k < chainFirst_.size(); ++k)
    {
      const int point = corners[chainFirst_[k]].point;
      const int node = layout_.nodeOfPoint[point];
      if (node < 0)
        continue;
      const int patch = layout_.polygons[layout_.polygonOfCorner[chainFirst_[k]]].patch;
      LayoutWedge wedge;
      wedge.node = node;
      wedge.patch = patch;
      wedge.firstCorner = chainFirst_[k];
      wedge.lastCorner = chainLast_[k];
      wedge.lineAtStart = corners[wedge.firstCorner].line;
      wedge.lineAtEnd = corners[layout_.previousCorner(wedge.lastCorner)].line;
      wedge.angle = wedgeAngle(wedge.firstCorner, wedge.lastCorner);
      wedgeOfChain_[k] = static_cast<int>(layout_.wedges.size());
      layout_.nodes[node].wedges.push_back(wedgeOfChain_[k]);
      layout_.wedges.push_back(wedge);
    }
    for (const int c : cyclesAtNodes)
      layout_.patches[layout_.polygons[layout_.polygonOfCorner[c]].patch]
        .innerSingularNodes.push_back(layout_.nodeOfPoint[corners[c].point]);
  }

  /// The path (chain that is no cycle) whose last corner is c, or -1.
  int pathEndingAt(int c) const
  {
    const auto it =
      std::lower_bound(pathEndingAt_.begin(), pathEndingAt_.end(), std::make_pair(c, -1));
    return it != pathEndingAt_.end() && it->first == c ? it->second : -1;
  }

  /// The index of the unglued edge e in boundaryEdges_ (asserted to be one).
  size_t boundaryIndex(int e) const
  {
    const auto it = std::lower_bound(boundaryEdges_.begin(), boundaryEdges_.end(), e);
    QL_ASSERT(it != boundaryEdges_.end() && *it == e, "corner " << e << " is glued");
    return static_cast<size_t>(it - boundaryEdges_.begin());
  }
  int halfArcOfEdge(int e) const { return halfArcOfEdge_[boundaryIndex(e)]; }

  /// Develops the wedge's corners into the first corner's face and counts the half turns
  /// swept from its first to its last direction (each corner sweeps less than 180°).
  CornerAngle wedgeAngle(int first, int last) const
  {
    const auto& corners = layout_.corners;
    const auto outgoing = [&](int c)
    {
      return directionAlong(
        layout_.support(c), corners[c].position, corners[layout_.nextCorner(c)].position);
    };
    const auto backwards = [&](int c)
    {
      const int p = layout_.previousCorner(c);
      return directionAlong(layout_.support(p), corners[c].position, corners[p].position);
    };
    const Direction start = outgoing(first);
    const auto upper = [&](const Direction& d)
    {
      const Int128 x = cross(start, d);
      return x > 0 || (x == 0 && dot(start, d) > 0);
    };
    Direction current = start;
    int halfTurns = 0, rotation = 0;
    for (int c = first;;)
    {
      const Direction u = rotateQuarterTurns(backwards(c), rotation);
      if (upper(u) != upper(current))
        ++halfTurns;
      current = u;
      if (c == last)
        break;
      const int in = layout_.previousCorner(c);
      const int s = corners[in].glued;
      rotation += corners[in].side + 2 - corners[s].side;
      const Direction w = rotateQuarterTurns(outgoing(s), rotation);
      QL_ASSERT(cross(w, current) == 0 && dot(w, current) > 0, "wedge development is not rigid");
      c = s;
    }
    if (halfTurns == 0)
      return CornerAngle::Convex;
    if (halfTurns == 1 && cross(start, current) == 0)
      return CornerAngle::Flat;
    return CornerAngle::Reflex;
  }

  // -- Phase 7: half-arcs along patch boundaries from node to node, paired into arcs.
  void buildArcs()
  {
    auto& corners = layout_.corners;
    const int numberOfCorners = static_cast<int>(corners.size());
    // Only the unglued edges (lines and boundary, a few percent of the corners) are on patch
    // boundaries: their tables are indexed through the sorted list of them, not per corner (two
    // arrays of a corner each were 34 MB at 1 M quads, issue 12).
    for (int e = 0; e < numberOfCorners; ++e)
      if (corners[e].glued < 0)
        boundaryEdges_.push_back(e);
    nextBoundary_.assign(boundaryEdges_.size(), -1);
    halfArcOfEdge_.assign(boundaryEdges_.size(), -1);
    for (size_t i = 0; i < boundaryEdges_.size(); ++i)
    {
      const int chain = pathEndingAt(layout_.nextCorner(boundaryEdges_[i]));
      QL_ASSERT(chain >= 0, "boundary chain broken");
      nextBoundary_[i] = chainFirst_[chain];
    }
    const auto isNodeAt = [&](int c) { return layout_.nodeOfPoint[corners[c].point] >= 0; };
    for (int pass = 0; pass < 2; ++pass)
      for (size_t i0 = 0; i0 < boundaryEdges_.size(); ++i0)
      {
        const int e0 = boundaryEdges_[i0];
        if (halfArcOfEdge_[i0] >= 0 || (pass == 0 && !isNodeAt(e0)))
          continue;
        LayoutHalfArc half;
        half.patch = layout_.polygons[layout_.polygonOfCorner[e0]].patch;
        const int id = static_cast<int>(layout_.halfArcs.size());
        for (int e = e0;;)
        {
          const size_t i = boundaryIndex(e);
          QL_ASSERT(halfArcOfEdge_[i] < 0, "half-arcs overlap");
          halfArcOfEdge_[i] = id;
          half.edges.push_back(e);
          if (isNodeAt(layout_.nextCorner(e)))
            break;
          e = nextBoundary_[i];
          if (e == e0)
            break; // a closed boundary cycle without node
        }
        layout_.halfArcs.push_back(std::move(half));
      }
    for (int k = 0; k < static_cast<int>(layout_.halfArcs.size()); ++k)
    {
      LayoutHalfArc& half = layout_.halfArcs[k];
      if (half.arc >= 0)
        continue;
      LayoutArc arc;
      const int first = half.edges.front(), last = half.edges.back();
      arc.fromNode = layout_.nodeOfPoint[corners[first].point];
      arc.toNode = layout_.nodeOfPoint[corners[layout_.nextCorner(last)].point];
      arc.line = corners[first].line;
      arc.leftHalfArc = k;
      half.arc = static_cast<int>(layout_.arcs.size());
      half.forward = true;
      if (corners[first].across >= 0)
      {
        const int other = halfArcOfEdge(corners[first].across);
        LayoutHalfArc& back = layout_.halfArcs[other];
        QL_ASSERT(back.arc < 0 && back.edges.back() == corners[first].across &&
            back.edges.size() == half.edges.size(),
          "the two sides of an arc do not match");
        back.arc = half.arc;
        back.forward = false;
        arc.rightHalfArc = other;
      }
      layout_.arcs.push_back(arc);
    }
  }

  // -- Phase 8: boundary cycles and visits of every patch, corner counts.
  void buildPatchBoundaries()
  {
    const auto& corners = layout_.corners;
    std::vector<char> done(layout_.halfArcs.size(), 0);
    for (int k0 = 0; k0 < static_cast<int>(layout_.halfArcs.size()); ++k0)
    {
      if (done[k0])
        continue;
      LayoutPatch& patch = layout_.patches[layout_.halfArcs[k0].patch];
      std::vector<int> cycle;
      for (int k = k0; !done[k];)
      {
        done[k] = 1;
        cycle.push_back(k);
        const int last = layout_.halfArcs[k].edges.back();
        const size_t i = boundaryIndex(last);
        const int next = nextBoundary_[i];
        k = halfArcOfEdge(next);
        if (layout_.nodeOfPoint[corners[next].point] < 0)
          patch.hasNodelessBoundary = true;
      }
      // Rotate so that the visits list starts at the wedge where cycle[0] starts.
      const int n = static_cast<int>(cycle.size());
      for (int i = 0; i < n; ++i)
      {
        const int previous = cycle[(i + n - 1) % n];
        const int last = layout_.halfArcs[previous].edges.back();
        const int wedge = wedgeOfChain_[pathEndingAt(layout_.nextCorner(last))];
        if (wedge >= 0)
          patch.visits.push_back(wedge);
      }
      patch.boundaryCycles.push_back(std::move(cycle));
    }
    for (LayoutPatch& patch : layout_.patches)
      for (int w : patch.visits)
      {
        const CornerAngle a = layout_.wedges[w].angle;
        patch.convexCorners += a == CornerAngle::Convex;
        patch.flatVisits += a == CornerAngle::Flat;
        patch.reflexVisits += a == CornerAngle::Reflex;
      }
  }

  // -- Phase 9: the patch of each face's centre.
  void findPatchOfFace()
  {
    layout_.patchOfFace.assign(mesh_.numberOfFaces(), -1);
    for (const LayoutPolygon& polygon : layout_.polygons)
    {
      if (layout_.patchOfFace[polygon.face] >= 0)
        continue;
      const Rectangle rectangle = rectangleOf(layout_.faceSize, polygon.face);
      if (polygonContains(layout_, polygon, makeExactPoint(rectangle.w, rectangle.h, 2)))
        layout_.patchOfFace[polygon.face] = polygon.patch;
    }
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
      QL_ASSERT(layout_.patchOfFace[f] >= 0, "no polygon of face " << f << " holds its centre");
  }

  const QuadMesh& mesh_;
  const std::vector<SelectedLine>& lines_;
  const ProgressCallback& progress_;
  Layout layout_;
  PointTable points_;
  std::vector<int> cutLine_;    ///< per halfedge: the selected line along it, or -1
  std::vector<Chord> chords_;   ///< grouped by face
  std::vector<int> chordStart_; ///< per face + 1
  std::vector<int> chainFirst_, chainLast_, wedgeOfChain_; ///< per path (chain that is no cycle)
  std::vector<std::pair<int, int>> pathEndingAt_;          ///< (last corner, path), sorted
  std::vector<int> boundaryEdges_;                         ///< the unglued polygon edges, ascending
  std::vector<int> nextBoundary_, halfArcOfEdge_; ///< per unglued edge (boundaryEdges_ order)
};
} // namespace

//------------------------------------------------------------------------------
ExactLine Layout::support(int c) const
{
  const LayoutCorner& corner = corners[c];
  if (corner.side < 0)
    return chordSupports[corner.chord];
  return rectangleOf(faceSize, polygons[polygonOfCorner[c]].face).side(corner.side);
}

//------------------------------------------------------------------------------
Layout buildLayout(const QuadMesh& mesh,
  const std::vector<SelectedLine>& lines,
  const ProgressCallback& progress)
{
  return LayoutBuilder(mesh, lines, {}, progress).build();
}

//------------------------------------------------------------------------------
Layout buildLayout(const QuadMesh& mesh,
  const std::vector<SelectedLine>& lines,
  const std::vector<std::array<int, 2>>& faceSize,
  const ProgressCallback& progress)
{
  return LayoutBuilder(mesh, lines, faceSize, progress).build();
}

} // namespace ql
