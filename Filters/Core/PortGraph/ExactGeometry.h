#ifndef QL_EXACT_GEOMETRY_H
#define QL_EXACT_GEOMETRY_H

#include <cstdint>

namespace ql
{

/// 128-bit intermediates of the exact predicates (GCC/Clang extension).
__extension__ typedef __int128 Int128;

/// An exact point of a face's local unit square (DESIGN §3, §6): (x / denominator,
/// y / denominator). Corner i of a face sits at (0,0), (1,0), (1,1), (0,1) for i = 0..3.
/// Normalised by makeExactPoint: denominator > 0 and gcd(x, y, denominator) = 1, so that equal
/// points have equal fields.
struct ExactPoint
{
  std::int64_t x = 0;
  std::int64_t y = 0;
  std::int64_t denominator = 1;
};

/// The normalised point (x / denominator, y / denominator). Precondition: denominator != 0.
ExactPoint makeExactPoint(Int128 x, Int128 y, Int128 denominator);

inline bool operator==(const ExactPoint& a, const ExactPoint& b)
{
  return a.x == b.x && a.y == b.y && a.denominator == b.denominator;
}
inline bool operator!=(const ExactPoint& a, const ExactPoint& b)
{
  return !(a == b);
}

/// Corner i (mod 4) of the rectangle [0, w] × [0, h]: (0,0), (w,0), (w,h), (0,h) — a face's unit
/// square for w = h = 1, a patch's a×b grid in the layout on B's patch grids (DESIGN §10).
inline ExactPoint rectangleCorner(int i, std::int64_t w, std::int64_t h)
{
  switch (i & 3)
  {
    case 0:
      return { 0, 0, 1 };
    case 1:
      return { w, 0, 1 };
    case 2:
      return { w, h, 1 };
    default:
      return { 0, h, 1 };
  }
}

/// The line a·X + b·Y + c·W = 0 in homogeneous coordinates (X, Y, W) = (x, y, denominator),
/// normalised by the gcd of (a, b, c). Lines through points of denominator ≤ n have
/// coefficients ≤ 2n².
struct ExactLine
{
  std::int64_t a = 0;
  std::int64_t b = 0;
  std::int64_t c = 0;
};

/// The line through two distinct points.
ExactLine lineThrough(const ExactPoint& p, const ExactPoint& q);

/// Sign (-1, 0, +1) of a·X + b·Y + c·W: which side of `line` the point `p` lies on.
int sideOfLine(const ExactLine& line, const ExactPoint& p);

/// The intersection of two non-parallel lines (asserted).
ExactPoint intersectLines(const ExactLine& l, const ExactLine& m);

/// A point with 128-bit integer coordinates: the end points of two separatrix pieces brought to
/// their common denominator (the product of theirs).
struct WidePoint
{
  Int128 x = 0;
  Int128 y = 0;
};

/// Sign (-1, 0, +1) of the turn a -> b -> c, +1 when counter-clockwise. Exact while every
/// coordinate is below 2^62 in magnitude.
int orientation(const WidePoint& a, const WidePoint& b, const WidePoint& c);

/// Sign of x1/d1 - x2/d2 for positive denominators.
int compareFractions(std::int64_t x1, std::int64_t d1, std::int64_t x2, std::int64_t d2);

/// An integer direction vector (small: a line's (-b, a), never a difference of points).
struct Direction
{
  std::int64_t x = 0;
  std::int64_t y = 0;
};

/// The direction of `line` oriented from p towards q (both on the line, distinct).
Direction directionAlong(const ExactLine& line, const ExactPoint& p, const ExactPoint& q);

/// `d` rotated counter-clockwise by quarterTurns × 90°.
Direction rotateQuarterTurns(Direction d, int quarterTurns);

inline Int128 cross(const Direction& u, const Direction& v)
{
  return static_cast<Int128>(u.x) * v.y - static_cast<Int128>(u.y) * v.x;
}
inline Int128 dot(const Direction& u, const Direction& v)
{
  return static_cast<Int128>(u.x) * v.x + static_cast<Int128>(u.y) * v.y;
}

} // namespace ql

#endif
