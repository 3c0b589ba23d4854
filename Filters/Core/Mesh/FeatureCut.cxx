#include "Mesh/FeatureCut.h"

namespace ql
{

//------------------------------------------------------------------------------
FeatureCut cutAlongFeatureCurves(const QuadMesh& mesh, const FeatureCurves& features)
{
  FeatureCut cut;
  cut.faces = mesh.faces();
  cut.inputVertex.resize(mesh.numberOfVertices());
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    cut.inputVertex[v] = v;
  if (features.numberOfFeatureEdges == 0)
    return cut;
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
  {
    // Outgoing halfedge k's face lies CCW after it: a new fan starts at every feature halfedge.
    // On the boundary the CCW order starts at the boundary halfedge, which starts the first fan;
    // in the interior the first fan starts at the first feature halfedge.
    const std::vector<Halfedge> around = mesh.outgoing(v);
    int first = -1, featuresAtV = 0;
    for (size_t k = 0; k < around.size(); ++k)
      if (features.isFeatureHalfedge[around[k]])
      {
        if (first < 0)
          first = static_cast<int>(k);
        ++featuresAtV;
      }
    const bool boundary = mesh.isBoundaryVertex(v);
    if (featuresAtV == 0 || (!boundary && featuresAtV == 1))
      continue; // one fan: a dangling end stays one vertex
    const int start = boundary ? 0 : first;
    Vertex copy = v;
    for (size_t i = 0; i < around.size(); ++i)
    {
      const Halfedge g = around[(start + i) % around.size()];
      if (i > 0 && features.isFeatureHalfedge[g])
      {
        copy = static_cast<Vertex>(cut.inputVertex.size());
        cut.inputVertex.push_back(v);
        ++cut.numberOfAddedVertices;
      }
      cut.faces[QuadMesh::faceOf(g)][QuadMesh::cornerOf(g)] = copy;
    }
  }
  // An edge is opened when its two faces got different copies of one of its ends.
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
  {
    const Halfedge o = mesh.opposite(h);
    if (features.isFeatureHalfedge[h] && h < o &&
      cut.faces[QuadMesh::faceOf(h)][QuadMesh::cornerOf(h)] ==
        cut.faces[QuadMesh::faceOf(QuadMesh::next(o))][QuadMesh::cornerOf(QuadMesh::next(o))] &&
      cut.faces[QuadMesh::faceOf(o)][QuadMesh::cornerOf(o)] ==
        cut.faces[QuadMesh::faceOf(QuadMesh::next(h))][QuadMesh::cornerOf(QuadMesh::next(h))])
      ++cut.numberOfUncutFeatureEdges;
  }
  return cut;
}

//------------------------------------------------------------------------------
std::vector<std::array<Vertex, 2>> danglingEndExtensions(const QuadMesh& mesh,
  const FeatureCurves& features)
{
  std::vector<std::array<Vertex, 2>> edges;
  if (features.numberOfFeatureEdges == 0)
    return edges;
  std::vector<int> featureEdgesAt(mesh.numberOfVertices(), 0);
  std::vector<Halfedge> arriving(mesh.numberOfVertices(), invalidIndex);
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (features.isFeatureHalfedge[h])
    {
      ++featureEdgesAt[mesh.tip(h)]; // each edge once per end: its halfedge arriving there
      arriving[mesh.tip(h)] = h;
    }
  std::vector<char> taken(mesh.numberOfVertices(), 0); // on a curve or an extension
  std::vector<char> reached(mesh.numberOfVertices(), 0);
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    taken[v] = featureEdgesAt[v] > 0;
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (featureEdgesAt[v] != 1 || !mesh.isRegularInterior(v) || reached[v])
      continue;
    // From the curve's last edge into v, straight on through regular vertices.
    Halfedge h = arriving[v];
    while (true)
    {
      const Halfedge g = mesh.straightStep(h);
      const Vertex u = mesh.tip(g);
      edges.push_back({ mesh.tail(g), u });
      if (taken[u] || !mesh.isRegularInterior(u))
      {
        reached[u] = 1; // a dangling end met by an extension dangles no more
        break;
      }
      taken[u] = 1;
      h = g;
    }
  }
  return edges;
}

//------------------------------------------------------------------------------
FeatureCurves withDanglingEndsExtended(const QuadMesh& mesh,
  const std::vector<Vec3>& points,
  const FeatureCurves& features,
  double cornerAngleDegrees)
{
  const std::vector<std::array<Vertex, 2>> extensions = danglingEndExtensions(mesh, features);
  if (extensions.empty())
    return features;
  FeatureOptions options;
  options.featureAngleDegrees = 0; // exactly the given edges and the extensions
  options.cornerAngleDegrees = cornerAngleDegrees;
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (features.isFeatureHalfedge[h] && h < mesh.opposite(h))
      options.userEdges.push_back({ mesh.tail(h), mesh.tip(h) });
  options.userEdges.insert(options.userEdges.end(), extensions.begin(), extensions.end());
  return findFeatureCurves(mesh, points, options);
}

} // namespace ql
