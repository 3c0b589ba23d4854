#include "Mesh/FeatureCurves.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

namespace ql
{

//------------------------------------------------------------------------------
double angleDegrees(const Vec3& a, const Vec3& b)
{
  const double na = a.norm(), nb = b.norm();
  if (na == 0 || nb == 0)
    return 0;
  return degreesPerRadian * std::atan2(a.cross(b).norm(), a.dot(b));
}

//------------------------------------------------------------------------------
Vec3 quadNormal(const std::array<Vertex, 4>& q, const std::vector<Vec3>& points)
{
  return (points[q[2]] - points[q[0]]).cross(points[q[3]] - points[q[1]]);
}

namespace
{
void markEdge(const QuadMesh& mesh, Halfedge h, FeatureCurves& result)
{
  if (result.isFeatureHalfedge[h])
    return;
  result.isFeatureHalfedge[h] = 1;
  result.isFeatureHalfedge[mesh.opposite(h)] = 1;
  ++result.numberOfFeatureEdges;
}

/// Marks the user's point pairs. Every edge is looked up by its sorted point pair.
void markUserEdges(const QuadMesh& mesh, const FeatureOptions& options, FeatureCurves& result)
{
  if (options.userEdges.empty())
    return;
  std::vector<std::pair<std::pair<Vertex, Vertex>, Halfedge>> edges;
  edges.reserve(mesh.numberOfHalfedges());
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
  {
    const Vertex a = mesh.tail(h), b = mesh.tip(h);
    if (mesh.isBoundaryHalfedge(h) || a < b)
      edges.push_back({ { std::min(a, b), std::max(a, b) }, h });
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < options.userEdges.size(); ++i)
  {
    const std::array<Vertex, 2>& e = options.userEdges[i];
    if (std::min(e[0], e[1]) < 0 || std::max(e[0], e[1]) >= mesh.numberOfVertices())
      throw InvalidFeatureEdgeError("feature edge " + std::to_string(i) + " (points " +
          std::to_string(e[0]) + " and " + std::to_string(e[1]) + ") names a point out of range",
        static_cast<int>(i));
    const std::pair<Vertex, Vertex> key{ std::min(e[0], e[1]), std::max(e[0], e[1]) };
    const auto it = std::lower_bound(edges.begin(),
      edges.end(),
      key,
      [](const auto& entry, const std::pair<Vertex, Vertex>& k) { return entry.first < k; });
    if (it == edges.end() || it->first != key)
      throw InvalidFeatureEdgeError("feature edge " + std::to_string(i) + " (points " +
          std::to_string(e[0]) + " and " + std::to_string(e[1]) + ") is not an edge of the mesh",
        static_cast<int>(i));
    if (mesh.isBoundaryHalfedge(it->second))
      ++result.numberOfSkippedUserEdges; // a boundary is already a boundary of the layout
    else
      markEdge(mesh, it->second, result);
  }
}

/// Indices (in outgoing(v)'s CCW order) of the feature halfedges leaving v.
std::vector<int> featureSlots(const std::vector<Halfedge>& around,
  const std::vector<char>& isFeatureHalfedge)
{
  std::vector<int> slots;
  for (size_t k = 0; k < around.size(); ++k)
    if (isFeatureHalfedge[around[k]])
      slots.push_back(static_cast<int>(k));
  return slots;
}

/// DESIGN §8: a vertex is a corner when the cut makes it a layout node (a boundary singularity
/// of the cut mesh, or a dangling end) or the curve bends sharply there.
bool isCornerVertex(const QuadMesh& mesh,
  const std::vector<Vec3>& points,
  Vertex v,
  const std::vector<char>& isFeatureHalfedge,
  double cornerAngleDegrees)
{
  const std::vector<Halfedge> around = mesh.outgoing(v);
  const std::vector<int> slots = featureSlots(around, isFeatureHalfedge);
  if (slots.empty())
    return false;
  if (slots.size() != 2 || mesh.isBoundaryVertex(v))
    return true;
  // Outgoing halfedge k's face lies between k and k + 1 CCW: the curve has slots[1] - slots[0]
  // faces on one side and the rest on the other; both must be 2 for a regular cut vertex.
  const int oneSide = slots[1] - slots[0];
  const int otherSide = static_cast<int>(around.size()) - oneSide;
  if (oneSide != 2 || otherSide != 2)
    return true;
  const Vec3 in = points[v] - points[mesh.tip(around[slots[0]])];
  const Vec3 out = points[mesh.tip(around[slots[1]])] - points[v];
  return cornerAngleDegrees > 0 && angleDegrees(in, out) > cornerAngleDegrees;
}

/// Follows feature edges from the feature halfedge `start` until a corner or back to the start;
/// the halfedges it takes get the new curve's id.
FeatureCurve walkCurve(const QuadMesh& mesh, Halfedge start, FeatureCurves& result)
{
  FeatureCurve curve;
  const int id = static_cast<int>(result.curves.size());
  Halfedge h = start;
  while (true)
  {
    curve.vertices.push_back(mesh.tail(h));
    curve.halfedges.push_back(h);
    result.curveOfHalfedge[h] = id;
    result.curveOfHalfedge[mesh.opposite(h)] = id;
    const Vertex v = mesh.tip(h);
    if (result.isCorner[v])
    {
      curve.vertices.push_back(v);
      return curve;
    }
    // A non-corner curve vertex has exactly two feature edges: leave by the other one.
    Halfedge next = invalidIndex;
    for (Halfedge g : mesh.outgoing(v))
      if (result.isFeatureHalfedge[g] && g != mesh.opposite(h))
        next = g;
    if (next == start)
    {
      curve.closed = true;
      return curve;
    }
    h = next;
  }
}

} // namespace

//------------------------------------------------------------------------------
double dihedralAngleDegrees(const QuadMesh& mesh, const std::vector<Vec3>& points, Halfedge h)
{
  const Halfedge o = mesh.opposite(h);
  if (o == invalidIndex)
    return 0;
  return angleDegrees(
    quadNormal(mesh, points, QuadMesh::faceOf(h)), quadNormal(mesh, points, QuadMesh::faceOf(o)));
}

//------------------------------------------------------------------------------
FeatureCurves findFeatureCurves(const QuadMesh& mesh,
  const std::vector<Vec3>& points,
  const FeatureOptions& options)
{
  FeatureCurves result;
  result.isFeatureHalfedge.assign(mesh.numberOfHalfedges(), 0);
  result.curveOfHalfedge.assign(mesh.numberOfHalfedges(), -1);
  result.isCorner.assign(mesh.numberOfVertices(), 0);
  if (options.featureAngleDegrees > 0)
    for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
      if (!mesh.isBoundaryHalfedge(h) && mesh.opposite(h) > h &&
        dihedralAngleDegrees(mesh, points, h) > options.featureAngleDegrees)
        markEdge(mesh, h, result);
  markUserEdges(mesh, options, result);
  if (!options.excludedEdges.empty())
  {
    std::vector<std::pair<Vertex, Vertex>> excluded;
    for (const auto& e : options.excludedEdges)
      excluded.push_back({ std::min(e[0], e[1]), std::max(e[0], e[1]) });
    std::sort(excluded.begin(), excluded.end());
    for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    {
      const std::pair<Vertex, Vertex> key{ std::min(mesh.tail(h), mesh.tip(h)),
        std::max(mesh.tail(h), mesh.tip(h)) };
      if (result.isFeatureHalfedge[h] && mesh.opposite(h) > h &&
        std::binary_search(excluded.begin(), excluded.end(), key))
      {
        result.isFeatureHalfedge[h] = 0;
        result.isFeatureHalfedge[mesh.opposite(h)] = 0;
        --result.numberOfFeatureEdges;
      }
    }
  }
  if (result.numberOfFeatureEdges == 0)
    return result;

  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    if (isCornerVertex(mesh, points, v, result.isFeatureHalfedge, options.cornerAngleDegrees))
    {
      result.isCorner[v] = 1;
      ++result.numberOfCorners;
    }
  // Open curves first, from each corner in vertex order and CCW around it; what is left are
  // closed loops without corner, started at their lowest halfedge.
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    if (result.isCorner[v])
      for (Halfedge g : mesh.outgoing(v))
        if (result.isFeatureHalfedge[g] && result.curveOfHalfedge[g] < 0)
          result.curves.push_back(walkCurve(mesh, g, result));
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (result.isFeatureHalfedge[h] && result.curveOfHalfedge[h] < 0)
      result.curves.push_back(walkCurve(mesh, h, result));
  return result;
}

} // namespace ql
