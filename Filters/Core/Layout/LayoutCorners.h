#ifndef QL_LAYOUT_CORNERS_H
#define QL_LAYOUT_CORNERS_H

#include "Common/Assert.h"
#include "PortGraph/ExactGeometry.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ql
{

/// A corner of a polygon, and the polygon edge from it to the next corner.
struct LayoutCorner
{
  int point = -1;      ///< arrangement point id (mesh vertices first: point v is vertex v)
  ExactPoint position; ///< in the face's unit square
  int side = -1;       ///< face side (0..3) the outgoing edge lies on, -1 for a chord
  int line = -1;       ///< selected line the outgoing edge lies on, -1 if none or boundary
  int glued = -1;      ///< the same edge reversed in the polygon it is glued to, or -1
  int across = -1;     ///< the edge reversed on the other side of its line, or -1
  /// For a chord edge (side -1): its line in Layout::chordSupports; -1 on a face side, whose
  /// line is that side's. Not the line itself in every corner: 24 bytes per corner were a fifth
  /// of the layout at 1 M quads (issue 12), and nearly every corner is on a side.
  int chord = -1;
};

/// Exact points stored as one int each when they are a corner of the unit square (nearly all
/// the points of a per-face layout: 4 bytes instead of 24), others kept apart.
class CompactExactPoints
{
public:
  /// The code of p: -1 - i for the unit square's corner i, else an index of a kept point.
  int add(const ExactPoint& p)
  {
    const int squareCorner = unitSquareCorner(p);
    if (squareCorner >= 0)
      return -1 - squareCorner;
    others_.push_back(p);
    return static_cast<int>(others_.size()) - 1;
  }
  ExactPoint get(int code) const
  {
    return code < 0 ? rectangleCorner(-1 - code, 1, 1) : others_[code];
  }

private:
  /// Index 0..3 of p among the unit square's corners, -1 if it is none of them.
  static int unitSquareCorner(const ExactPoint& p)
  {
    if (p.denominator != 1 || (p.x != 0 && p.x != 1) || (p.y != 0 && p.y != 1))
      return -1;
    return p.y == 0 ? static_cast<int>(p.x) : 3 - static_cast<int>(p.x);
  }

  std::vector<ExactPoint> others_;
};

/// Per arrangement point, its position in Layout::pointFace (read as ExactPoint values).
class LayoutPointPositions
{
public:
  std::size_t size() const { return codes_.size(); }
  ExactPoint operator[](std::size_t p) const { return points_.get(codes_[p]); }
  void reserve(std::size_t n) { codes_.reserve(n); }
  void assign(std::size_t n, const ExactPoint& p) { codes_.assign(n, points_.add(p)); }
  void push_back(const ExactPoint& p) { codes_.push_back(points_.add(p)); }
  void set(std::size_t p, const ExactPoint& position) { codes_[p] = points_.add(position); }

private:
  std::vector<int> codes_;
  CompactExactPoints points_;
};

/// An append-only sequence of bits with an O(1) rank: one bit an entry and a count per 64
/// entries, for a per-corner property that is a flag (issue 12: an int per corner was 17 MB at
/// 1 M quads). PolygonOfCorner and LayoutCornerTable's lines use it.
class RankedBits
{
public:
  std::size_t size() const { return size_; }
  /// The number of bits set.
  int count() const { return ones_; }

  bool operator[](std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1; }

  /// The number of bits set at i and before.
  int rankThrough(std::size_t i) const
  {
    const std::uint64_t upToI = words_[i >> 6] & (~std::uint64_t(0) >> (63 - (i & 63)));
    return onesBefore_[i >> 6] + __builtin_popcountll(upToI);
  }

  void reserve(std::size_t n)
  {
    words_.reserve(n / 64 + 1);
    onesBefore_.reserve(n / 64 + 1);
  }

  void push_back(bool bit)
  {
    if ((size_ & 63) == 0)
    {
      words_.push_back(0);
      onesBefore_.push_back(ones_);
    }
    if (bit)
    {
      words_.back() |= std::uint64_t(1) << (size_ & 63);
      ++ones_;
    }
    ++size_;
  }

private:
  std::vector<std::uint64_t> words_; ///< bit i % 64 of word i / 64 is entry i
  std::vector<int> onesBefore_;      ///< per word: the bits set before its first entry
  std::size_t size_ = 0;
  int ones_ = 0;
};

/// The corners of a layout's polygons, read as LayoutCorner values. Stored in 12 bytes and a
/// bit a corner instead of 56 (issue 12: 4.2 M corners were 249 MB of the layout at 1 M quads,
/// then 101 MB at 24 bytes, then 67 MB at 16, the largest block of the layout stage's peak):
/// - glued and across share one twin: an edge on a line (line >= 0: a cut mesh edge or a
///   chord) has only an across-twin, any other edge only a glued one (buildLayout's matchEdges);
/// - the line is kept only for the edges on one (a few percent of the corners), indexed by a
///   bit a corner and its rank;
/// - a side edge's side and position share one int, and a position that is a corner of the
///   unit square (the four corners of every face no chord crosses, nearly all corners) is a
///   code instead of three 64-bit integers; other positions are kept apart;
/// - a chord edge (a few per chord, rare) keeps its chord and position in a side table.
class LayoutCornerTable
{
public:
  std::size_t size() const { return stored_.size(); }
  bool empty() const { return stored_.empty(); }

  LayoutCorner operator[](std::size_t c) const
  {
    const Stored& s = stored_[c];
    LayoutCorner corner;
    corner.point = s.point;
    if (s.where >= 0)
    {
      corner.side = s.where & 3;
      corner.position = positions_.get((s.where >> 2) - squareCodes);
    }
    else
    {
      const std::array<int, 2>& chordCorner = chordCorners_[-1 - s.where];
      corner.chord = chordCorner[0];
      corner.position = positions_.get(chordCorner[1]);
    }
    const bool onLine = onLine_[c];
    corner.line = onLine ? lines_[onLine_.rankThrough(c) - 1] : -1;
    corner.glued = onLine ? -1 : s.twin;
    corner.across = onLine ? s.twin : -1;
    return corner;
  }

  /// Room for n corners (the lines, a few percent of them, grow as they come).
  void reserve(std::size_t n)
  {
    stored_.reserve(n);
    onLine_.reserve(n);
  }

  /// Appends a corner. Preconditions: a corner on a side (side 0..3) has no chord, a chord
  /// corner (side -1) has a chord >= 0, and only an edge on a line (line >= 0) has an
  /// across-twin, only one on none a glued twin.
  void push_back(const LayoutCorner& corner)
  {
    QL_ASSERT(corner.side < 4 && (corner.side < 0 ? corner.chord >= 0 : corner.chord == -1),
      "a corner needs a side 0..3 or a chord, not both: side " << corner.side << ", chord "
                                                               << corner.chord);
    QL_ASSERT(corner.line >= 0 ? corner.glued < 0 : corner.across < 0,
      "a glued edge on a line or an across-twin off any line");
    Stored s;
    s.point = corner.point;
    s.twin = corner.line >= 0 ? corner.across : corner.glued;
    const int position = positions_.add(corner.position);
    if (corner.side >= 0)
    {
      QL_ASSERT(position < (1 << 29) - squareCodes, "too many corner positions off the square");
      s.where = corner.side | ((position + squareCodes) << 2);
    }
    else
    {
      s.where = -1 - static_cast<int>(chordCorners_.size());
      chordCorners_.push_back({ corner.chord, position });
    }
    stored_.push_back(s);
    onLine_.push_back(corner.line >= 0);
    if (corner.line >= 0)
      lines_.push_back(corner.line);
  }

  void setGlued(std::size_t c, int twin)
  {
    QL_ASSERT(!onLine_[c], "corner " << c << " on a line glued");
    stored_[c].twin = twin;
  }
  void setAcross(std::size_t c, int twin)
  {
    QL_ASSERT(onLine_[c], "corner " << c << " off any line with an across-twin");
    stored_[c].twin = twin;
  }

private:
  /// Position codes start at -squareCodes (CompactExactPoints: -1 - square corner).
  static constexpr int squareCodes = 4;
  struct Stored
  {
    int point;
    int twin;  ///< the glued twin if the edge is on no line, else the across-twin; -1 for none
    int where; ///< >= 0: side | (position code + squareCodes) << 2; else -1 - chordCorners_ index
  };
  static_assert(sizeof(Stored) == 12, "a corner is 12 bytes and a bit (issue 12)");
  std::vector<Stored> stored_;
  RankedBits onLine_;      ///< per corner: its edge is on a selected line
  std::vector<int> lines_; ///< the line of each corner on one, in corner order
  std::vector<std::array<int, 2>> chordCorners_; ///< (chord, position code) of chord corners
  CompactExactPoints positions_;
};

/// Per corner, the index of its polygon (Layout::polygonOfCorner), as one bit a corner instead
/// of an int (issue 12: 17 MB at 1 M quads). The polygons' corners are consecutive and the
/// polygons in order, so a corner's polygon is the number of polygon starts up to it, less one:
/// a bit marks each polygon's first corner.
class PolygonOfCorner
{
public:
  std::size_t size() const { return starts_.size(); }

  /// The polygon of corner c.
  int operator[](std::size_t c) const { return starts_.rankThrough(c) - 1; }

  void reserve(std::size_t corners) { starts_.reserve(corners); }

  /// Appends the next corner, of `polygon`: the last corner's polygon or the one after it (a
  /// polygon has at least one corner; the first corner starts polygon 0).
  void push_back(int polygon)
  {
    const int polygons = starts_.count();
    QL_ASSERT(polygon == polygons - 1 || polygon == polygons,
      "corner " << starts_.size() << " of polygon " << polygon << " after polygon "
                << polygons - 1);
    starts_.push_back(polygon == polygons);
  }

private:
  RankedBits starts_; ///< per corner: it starts a polygon
};

} // namespace ql

#endif
