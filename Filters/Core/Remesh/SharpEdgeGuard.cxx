#include "Remesh/SharpEdgeGuard.h"

#include "Mesh/FeatureCurves.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ql
{

//------------------------------------------------------------------------------
double SharpEdgeGuard::dihedralDegrees(const std::array<int, 4>& f,
  const std::array<int, 4>& g,
  const std::vector<Vec3>& points)
{
  // Not angleDegrees, which is 0 for a zero normal where atan2(0, -0) gives 180°: kept as it
  // was, so that the outputs stay the same.
  const Vec3 a = quadNormal(f, points), b = quadNormal(g, points);
  return std::atan2(a.cross(b).norm(), a.dot(b)) * degreesPerRadian;
}

//------------------------------------------------------------------------------
std::vector<StayingEdge> stayingEdges(const std::vector<std::array<int, 4>>& quads,
  const std::vector<char>& movable)
{
  // (lower point, higher point, face): the faces of one edge end up next to each other.
  std::vector<std::tuple<int, int, int>> sides;
  for (int f = 0; f < static_cast<int>(quads.size()); ++f)
    for (int k = 0; k < 4; ++k)
    {
      const int a = quads[f][k], b = quads[f][(k + 1) & 3];
      if (!movable[a] && !movable[b])
        sides.emplace_back(std::min(a, b), std::max(a, b), f);
    }
  std::sort(sides.begin(), sides.end());
  std::vector<StayingEdge> edges;
  for (size_t i = 0; i < sides.size();)
  {
    size_t end = i + 1;
    while (end < sides.size() && std::get<0>(sides[end]) == std::get<0>(sides[i]) &&
      std::get<1>(sides[end]) == std::get<1>(sides[i]))
      ++end;
    if (end - i == 2)
    {
      StayingEdge edge;
      edge.a = std::get<0>(sides[i]);
      edge.b = std::get<1>(sides[i]);
      edge.faces[0] = std::get<2>(sides[i]);
      edge.faces[1] = std::get<2>(sides[i + 1]);
      edges.push_back(edge);
    }
    i = end;
  }
  return edges;
}

//------------------------------------------------------------------------------
SharpEdgeGuard::SharpEdgeGuard(const std::vector<std::array<int, 4>>& quads,
  const std::vector<Vec3>& points,
  const std::vector<char>& movable,
  double degrees,
  double margin)
{
  const int faces = static_cast<int>(quads.size());
  first_.assign(faces + 1, 0);
  if (!(degrees > 0))
    return;
  for (const StayingEdge& staying : stayingEdges(quads, movable))
  {
    const int f = staying.faces[0], g = staying.faces[1];
    // Faces of staying points only never change.
    bool moves = false;
    for (const int v : quads[f])
      moves = moves || movable[v];
    for (const int v : quads[g])
      moves = moves || movable[v];
    const double angle = dihedralDegrees(quads[f], quads[g], points);
    if (moves && angle > degrees)
    {
      Edge edge;
      edge.faces[0] = f;
      edge.faces[1] = g;
      edge.bound = std::min(angle, degrees + margin);
      edges_.push_back(edge);
      ++first_[f + 1];
      ++first_[g + 1];
    }
  }
  for (int f = 0; f < faces; ++f)
    first_[f + 1] += first_[f];
  edgeOf_.resize(first_[faces]);
  partner_.resize(first_[faces]);
  std::vector<int> fill(first_.begin(), first_.end() - 1);
  for (int e = 0; e < static_cast<int>(edges_.size()); ++e)
    for (int side = 0; side < 2; ++side)
    {
      const int f = edges_[e].faces[side];
      edgeOf_[fill[f]] = e;
      partner_[fill[f]++] = edges_[e].faces[1 - side];
    }
}

//------------------------------------------------------------------------------
bool SharpEdgeGuard::holds(int f,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<Vec3>& points) const
{
  for (int i = first_[f]; i < first_[f + 1]; ++i)
    if (!(dihedralDegrees(quads[f], quads[partner_[i]], points) >= edges_[edgeOf_[i]].bound))
      return false;
  return true;
}

} // namespace ql
