#include "PortGraph/PortGraph.h"

#include "Common/Assert.h"

#include <algorithm>
#include <set>
#include <utility>

namespace ql
{

namespace
{
/// Where a face point lies on the surface, comparable across the faces that share it.
struct SurfacePoint
{
  enum Kind
  {
    AtVertex,
    OnEdge,
    InFace
  } kind;
  int element;              ///< vertex, canonical halfedge (the smaller of the pair), or face
  std::int64_t u, v, scale; ///< parameter(s) as u/scale (along the halfedge), v/scale
};

SurfacePoint locate(const QuadMesh& mesh, Face f, const FacePoint& p, std::int64_t d)
{
  const int corner = cornerAt(p, d);
  if (corner >= 0)
    return { SurfacePoint::AtVertex, mesh.face(f)[corner], 0, 0, 1 };
  int sideIndex = -1;
  std::int64_t t = 0;
  if (p.y == 0)
    sideIndex = 0, t = p.x;
  else if (p.x == d)
    sideIndex = 1, t = p.y;
  else if (p.y == d)
    sideIndex = 2, t = d - p.x;
  else if (p.x == 0)
    sideIndex = 3, t = d - p.y;
  if (sideIndex < 0)
    return { SurfacePoint::InFace, f, p.x, p.y, d };
  Halfedge h = QuadMesh::halfedge(f, sideIndex);
  const Halfedge o = mesh.opposite(h);
  if (o != invalidIndex && o < h)
  {
    h = o;
    t = d - t;
  }
  return { SurfacePoint::OnEdge, h, t, 0, d };
}

bool same(const SurfacePoint& a, const SurfacePoint& b)
{
  return a.kind == b.kind && a.element == b.element && a.u * b.scale == b.u * a.scale &&
    a.v * b.scale == b.v * a.scale;
}

bool inside(const SeparatrixPiece& p)
{
  const auto ok = [&](const FacePoint& q)
  { return q.x >= 0 && q.y >= 0 && q.x <= p.denominator && q.y <= p.denominator; };
  return p.denominator >= 1 && ok(p.from) && ok(p.to) && p.from != p.to &&
    (p.family == 0 || p.family == 1);
}

void checkEdge(const QuadMesh& mesh, const PortGraph& graph, int id)
{
  const PortGraphEdge& e = graph.edges[id];
  QL_ASSERT(e.nodeA >= 0 && e.nodeA < graph.numberOfPorts() && e.nodeB >= 0 &&
      e.nodeB < graph.numberOfNodes() && e.nodeA != e.nodeB,
    "edge " << id << " has bad nodes " << e.nodeA << ", " << e.nodeB);
  QL_ASSERT(
    graph.portOfNode[e.nodeA] == e.portA && mesh.isPort(e.portA) && mesh.tail(e.portA) == e.vertexA,
    "edge " << id << ": portA " << e.portA << " inconsistent");
  if (graph.isVirtualNode(e.nodeB))
    QL_ASSERT(e.inBaseComplex && e.portB == invalidIndex && mesh.isBoundaryVertex(e.vertexB) &&
        !mesh.isSingular(e.vertexB),
      "edge " << id << " ends at a virtual node but is not a B separatrix to the boundary");
  else
    QL_ASSERT(graph.portOfNode[e.nodeB] == e.portB && mesh.isPort(e.portB) &&
        mesh.tail(e.portB) == e.vertexB,
      "edge " << id << ": portB " << e.portB << " inconsistent");
  QL_ASSERT(e.inBaseComplex == (id < graph.numberOfBaseEdges), "edge " << id << " misplaced");
  if (e.inBaseComplex)
    QL_ASSERT(e.side == 0 && e.offset == 0 && e.base >= 1 && !e.isDiagonal && e.trace == e.nodeA &&
        e.pieces.size() == 2 * static_cast<size_t>(e.base),
      "B edge " << id << " has bad fields");
  else
    QL_ASSERT((e.side == 1 || e.side == -1) && e.offset >= 1 && e.offset <= e.base &&
        e.isDiagonal == (e.base == e.offset) && (e.foundFromA || e.foundFromB) && !e.pieces.empty(),
      "candidate " << id << " has bad fields (n " << e.base << ", m " << e.offset << ")");
  QL_ASSERT(!e.pieces.empty(), "edge " << id << " has no piece");

  // Pieces: inside their faces, chained from vertexA to vertexB.
  std::set<Face> faces;
  SurfacePoint previous{ SurfacePoint::AtVertex, e.vertexA, 0, 0, 1 };
  for (size_t k = 0; k < e.pieces.size(); ++k)
  {
    const SeparatrixPiece& p = e.pieces[k];
    QL_ASSERT(p.face >= 0 && p.face < mesh.numberOfFaces() && inside(p),
      "edge " << id << " piece " << k << " is not a segment of its face");
    const SurfacePoint from = locate(mesh, p.face, p.from, p.denominator);
    const SurfacePoint to = locate(mesh, p.face, p.to, p.denominator);
    if (e.inBaseComplex && k % 2 == 1)
    { // the same halfedge seen from the other face
      const SeparatrixPiece& twin = e.pieces[k - 1];
      QL_ASSERT(same(from, locate(mesh, twin.face, twin.from, 1)) &&
          same(to, locate(mesh, twin.face, twin.to, 1)) && twin.face != p.face,
        "B edge " << id << " piece " << k << " is not on both sides of one edge");
      continue;
    }
    QL_ASSERT(same(from, previous), "edge " << id << " breaks before piece " << k);
    previous = to;
    if (!e.inBaseComplex)
      QL_ASSERT(
        faces.insert(p.face).second, "candidate " << id << " visits face " << p.face << " twice");
  }
  QL_ASSERT(previous.kind == SurfacePoint::AtVertex && previous.element == e.vertexB,
    "edge " << id << " does not end at vertex " << e.vertexB);
  if (!e.inBaseComplex)
  {
    // The segment leaves portA and reaches portB on the same side of both (DESIGN §3.5).
    const Face first =
      e.side > 0 ? QuadMesh::faceOf(e.portA) : QuadMesh::faceOf(mesh.opposite(e.portA));
    const Face last =
      e.side > 0 ? QuadMesh::faceOf(e.portB) : QuadMesh::faceOf(mesh.opposite(e.portB));
    QL_ASSERT(e.pieces.front().face == first && e.pieces.back().face == last,
      "candidate " << id << " does not leave and arrive beside its ports");
  }
}
} // namespace

//------------------------------------------------------------------------------
void checkPortGraph(const QuadMesh& mesh, const PortGraph& graph)
{
  QL_ASSERT(static_cast<int>(graph.nodeOfHalfedge.size()) == mesh.numberOfHalfedges(),
    "node table has the wrong size");
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    QL_ASSERT(mesh.isPort(h) == (graph.nodeOfHalfedge[h] >= 0),
      "halfedge " << h << ": port flag and node table disagree");
  for (int node = 0; node < graph.numberOfPorts(); ++node)
    QL_ASSERT(
      graph.nodeOfHalfedge[graph.portOfNode[node]] == node, "node " << node << " not indexed");

  std::vector<int> degree(graph.numberOfNodes(), 0), baseDegree(graph.numberOfNodes(), 0);
  std::set<std::pair<int, int>> candidatePairs;
  for (int id = 0; id < static_cast<int>(graph.edges.size()); ++id)
  {
    checkEdge(mesh, graph, id);
    const PortGraphEdge& e = graph.edges[id];
    ++degree[e.nodeA];
    ++degree[e.nodeB];
    if (e.inBaseComplex)
    {
      ++baseDegree[e.nodeA];
      ++baseDegree[e.nodeB];
    }
    else
      QL_ASSERT(candidatePairs.insert(std::minmax(e.nodeA, e.nodeB)).second,
        "two candidates join nodes " << e.nodeA << " and " << e.nodeB << " (helix rule)");
  }
  for (int node = 0; node < graph.numberOfNodes(); ++node)
  {
    QL_ASSERT(baseDegree[node] == 1,
      "node " << node << " is in " << baseDegree[node] << " B edges: B is not a perfect matching");
    if (graph.isVirtualNode(node))
      QL_ASSERT(degree[node] == 1, "virtual node " << node << " has degree " << degree[node]);
    QL_ASSERT(degree[node] >= 1, "node " << node << " is isolated");
  }
}

} // namespace ql
