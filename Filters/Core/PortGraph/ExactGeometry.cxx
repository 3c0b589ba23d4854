#include "PortGraph/ExactGeometry.h"

#include "Common/Assert.h"

#include <limits>

namespace ql
{

namespace
{
Int128 absolute(Int128 v)
{
  return v < 0 ? -v : v;
}

Int128 gcd128(Int128 a, Int128 b)
{
  a = absolute(a);
  b = absolute(b);
  while (b != 0)
  {
    const Int128 r = a % b;
    a = b;
    b = r;
  }
  return a;
}

std::int64_t narrow(Int128 v)
{
  QL_ASSERT(
    v <= std::numeric_limits<std::int64_t>::max() && v >= std::numeric_limits<std::int64_t>::min(),
    "exact coordinate overflows 64 bits (denominators too large)");
  return static_cast<std::int64_t>(v);
}

int sign(Int128 v)
{
  return (v > 0) - (v < 0);
}
} // namespace

//------------------------------------------------------------------------------
ExactPoint makeExactPoint(Int128 x, Int128 y, Int128 denominator)
{
  QL_ASSERT(denominator != 0, "zero denominator");
  if (denominator < 0)
  {
    x = -x;
    y = -y;
    denominator = -denominator;
  }
  const Int128 g = gcd128(gcd128(x, y), denominator);
  return { narrow(x / g), narrow(y / g), narrow(denominator / g) };
}

//------------------------------------------------------------------------------
ExactLine lineThrough(const ExactPoint& p, const ExactPoint& q)
{
  const Int128 a =
    static_cast<Int128>(p.y) * q.denominator - static_cast<Int128>(p.denominator) * q.y;
  const Int128 b =
    static_cast<Int128>(p.denominator) * q.x - static_cast<Int128>(p.x) * q.denominator;
  const Int128 c = static_cast<Int128>(p.x) * q.y - static_cast<Int128>(p.y) * q.x;
  QL_ASSERT(a != 0 || b != 0, "line through two equal points");
  Int128 g = gcd128(gcd128(a, b), c);
  return { narrow(a / g), narrow(b / g), narrow(c / g) };
}

//------------------------------------------------------------------------------
int sideOfLine(const ExactLine& line, const ExactPoint& p)
{
  return sign(static_cast<Int128>(line.a) * p.x + static_cast<Int128>(line.b) * p.y +
    static_cast<Int128>(line.c) * p.denominator);
}

//------------------------------------------------------------------------------
ExactPoint intersectLines(const ExactLine& l, const ExactLine& m)
{
  const Int128 x = static_cast<Int128>(l.b) * m.c - static_cast<Int128>(l.c) * m.b;
  const Int128 y = static_cast<Int128>(l.c) * m.a - static_cast<Int128>(l.a) * m.c;
  const Int128 w = static_cast<Int128>(l.a) * m.b - static_cast<Int128>(l.b) * m.a;
  QL_ASSERT(w != 0, "intersection of parallel lines");
  return makeExactPoint(x, y, w);
}

//------------------------------------------------------------------------------
int compareFractions(std::int64_t x1, std::int64_t d1, std::int64_t x2, std::int64_t d2)
{
  return sign(static_cast<Int128>(x1) * d2 - static_cast<Int128>(x2) * d1);
}

//------------------------------------------------------------------------------
int orientation(const WidePoint& a, const WidePoint& b, const WidePoint& c)
{
  return sign((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

//------------------------------------------------------------------------------
Direction directionAlong(const ExactLine& line, const ExactPoint& p, const ExactPoint& q)
{
  Direction d{ -line.b, line.a };
  // The sign of the dominant component of q - p decides the orientation.
  const int dx = compareFractions(q.x, q.denominator, p.x, p.denominator);
  const int dy = compareFractions(q.y, q.denominator, p.y, p.denominator);
  const int s = d.x != 0 ? dx * (d.x > 0 ? 1 : -1) : dy * (d.y > 0 ? 1 : -1);
  QL_ASSERT(s != 0, "direction between equal points");
  if (s < 0)
  {
    d.x = -d.x;
    d.y = -d.y;
  }
  return d;
}

//------------------------------------------------------------------------------
Direction rotateQuarterTurns(Direction d, int quarterTurns)
{
  for (int k = ((quarterTurns % 4) + 4) % 4; k > 0; --k)
    d = { -d.y, d.x };
  return d;
}

} // namespace ql
