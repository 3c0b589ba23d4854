#include "Remesh/SlidingLines.h"

#include <algorithm>
#include <cmath>

namespace ql
{

namespace
{
Halfedge nextBoundaryHalfedge(const QuadMesh& mesh, Halfedge h)
{
  Halfedge g = QuadMesh::next(h);
  while (!mesh.isBoundaryHalfedge(g))
    g = QuadMesh::next(mesh.opposite(g));
  return g;
}

/// Corner c of a face's unit square: (0,0), (1,0), (1,1), (0,1).
bool nearCorner(const SurfacePoint& p, int c, double tolerance)
{
  static const double x[4] = { 0, 1, 1, 0 }, y[4] = { 0, 0, 1, 1 };
  return std::abs(p.uv.x() - x[c]) <= tolerance && std::abs(p.uv.y() - y[c]) <= tolerance;
}

/// The feature curves' halfedges chained in both directions: curve.halfedges[i] is followed by
/// [i + 1], and its opposite (the other side of the curve, running backwards) by the opposite of
/// [i - 1]; open curves stop at their corner ends.
void chainCurves(const QuadMesh& mesh, const FeatureCurves& features, SlidingLines& lines)
{
  for (const FeatureCurve& curve : features.curves)
  {
    const int n = static_cast<int>(curve.halfedges.size());
    for (int i = 0; i < n; ++i)
    {
      const Halfedge h = curve.halfedges[i], o = mesh.opposite(h);
      const bool last = i + 1 == n, first = i == 0;
      const Halfedge after =
        last ? (curve.closed ? curve.halfedges[0] : invalidIndex) : curve.halfedges[i + 1];
      const Halfedge before =
        first ? (curve.closed ? curve.halfedges[n - 1] : invalidIndex) : curve.halfedges[i - 1];
      lines.following[h] = after;
      lines.preceding[h] = before;
      lines.following[o] = before == invalidIndex ? invalidIndex : mesh.opposite(before);
      lines.preceding[o] = after == invalidIndex ? invalidIndex : mesh.opposite(after);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
LineWalk SlidingLines::walk() const
{
  LineWalk w;
  w.following = [this](Halfedge h) { return following[h]; };
  w.preceding = [this](Halfedge h) { return preceding[h]; };
  return w;
}

//------------------------------------------------------------------------------
SlidingLines buildSlidingLines(const QuadMesh& mesh, const FeatureCurves* features)
{
  SlidingLines lines;
  const int halfedges = mesh.numberOfHalfedges();
  lines.following.assign(halfedges, invalidIndex);
  lines.preceding.assign(halfedges, invalidIndex);
  lines.isFeatureHalfedge.assign(halfedges, 0);
  lines.curveOfHalfedge.assign(halfedges, -1);
  lines.isCorner.assign(mesh.numberOfVertices(), 0);
  if (features && features->numberOfFeatureEdges > 0)
  {
    lines.hasFeatures = true;
    lines.isFeatureHalfedge = features->isFeatureHalfedge;
    lines.curveOfHalfedge = features->curveOfHalfedge;
    lines.isCorner = features->isCorner;
    chainCurves(mesh, *features, lines);
  }
  // The boundary loops, as projectOntoBoundary walks them, plus the feature corners as stops.
  const auto stop = [&](Vertex v) { return mesh.isSingular(v) || lines.isCorner[v]; };
  for (Halfedge h = 0; h < halfedges; ++h)
    if (mesh.isBoundaryHalfedge(h) && !stop(mesh.tip(h)))
    {
      const Halfedge g = nextBoundaryHalfedge(mesh, h);
      lines.following[h] = g;
      lines.preceding[g] = h;
    }
  return lines;
}

//------------------------------------------------------------------------------
FeatureCurves withoutShortCurves(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const FeatureCurves& features,
  double minimumLength)
{
  FeatureCurves kept;
  kept.isFeatureHalfedge.assign(features.isFeatureHalfedge.size(), 0);
  kept.curveOfHalfedge.assign(features.curveOfHalfedge.size(), -1);
  kept.isCorner.assign(features.isCorner.size(), 0);
  kept.numberOfSkippedUserEdges = features.numberOfSkippedUserEdges;
  for (const FeatureCurve& curve : features.curves)
  {
    double length = 0;
    for (const Halfedge h : curve.halfedges)
      length += (positions[mesh.tip(h)] - positions[mesh.tail(h)]).norm();
    if (length < minimumLength)
      continue;
    const int id = static_cast<int>(kept.curves.size());
    for (const Halfedge h : curve.halfedges)
      for (const Halfedge g : { h, mesh.opposite(h) })
      {
        kept.isFeatureHalfedge[g] = 1;
        kept.curveOfHalfedge[g] = id;
      }
    kept.numberOfFeatureEdges += static_cast<int>(curve.halfedges.size());
    if (!curve.closed)
      for (const Vertex v : { curve.vertices.front(), curve.vertices.back() })
        if (!kept.isCorner[v])
        {
          kept.isCorner[v] = 1;
          ++kept.numberOfCorners;
        }
    kept.curves.push_back(curve);
  }
  return kept;
}

//------------------------------------------------------------------------------
Vertex featureVertexAt(const QuadMesh& mesh,
  const SlidingLines& lines,
  const SurfacePoint& p,
  double tolerance)
{
  if (!lines.hasFeatures)
    return invalidIndex;
  for (int c = 0; c < 4; ++c)
    if (nearCorner(p, c, tolerance))
    {
      const Vertex v = mesh.face(p.face)[c];
      if (lines.isCorner[v])
        return v;
      for (const Halfedge g : mesh.outgoing(v))
        if (lines.isFeatureHalfedge[g])
          return v;
    }
  return invalidIndex;
}

//------------------------------------------------------------------------------
BoundaryPoint featurePointOf(const QuadMesh& mesh,
  const SlidingLines& lines,
  const SurfacePoint& p,
  double tolerance)
{
  BoundaryPoint best;
  if (!lines.hasFeatures)
    return best;
  // Side s runs from corner s to corner s + 1; its local parameter and distance to the point.
  const double along[4] = { p.uv.x(), p.uv.y(), 1 - p.uv.x(), 1 - p.uv.y() };
  const double off[4] = {
    std::abs(p.uv.y()), std::abs(1 - p.uv.x()), std::abs(1 - p.uv.y()), std::abs(p.uv.x())
  };
  double nearest = tolerance;
  for (int s = 0; s < 4; ++s)
  {
    const Halfedge h = QuadMesh::halfedge(p.face, s);
    if (!lines.isFeatureHalfedge[h] || off[s] > nearest)
      continue;
    nearest = off[s];
    best.halfedge = h;
    best.t = std::min(1.0, std::max(0.0, along[s]));
  }
  if (best.halfedge != invalidIndex)
    return best;
  // A curve vertex touched by a face with no feature side: start from a curve halfedge there.
  const Vertex v = featureVertexAt(mesh, lines, p, tolerance);
  if (v != invalidIndex)
    for (const Halfedge g : mesh.outgoing(v))
      if (lines.isFeatureHalfedge[g])
        return { g, 0.0 };
  return best;
}

} // namespace ql
