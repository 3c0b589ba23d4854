#include "RidgeMesh.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ql::test::ridge
{
double height(double x)
{
  return slope * std::abs(x) - flattening * x * x;
}

Ridge ridge()
{
  Ridge r;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i)
    {
      const double x = -3 + strip * i;
      r.positions.emplace_back(x, strip * j, height(x));
    }
  std::vector<std::array<Vertex, 4>> faces;
  const auto id = [](int i, int j) { return j * (columns + 1) + i; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  r.mesh = QuadMesh(static_cast<int>(r.positions.size()), faces);
  return r;
}

SurfacePoint at(double x, double y)
{
  const int i = std::min(columns - 1, static_cast<int>(std::floor((x + 3) / strip)));
  const int j = std::min(rows - 1, static_cast<int>(std::floor(y / strip)));
  return { j * columns + i, Eigen::Vector2d((x + 3) / strip - i, y / strip - j) };
}
} // namespace ql::test::ridge
