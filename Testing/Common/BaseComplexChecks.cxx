#include "BaseComplexChecks.h"

#include <set>
#include <vector>

namespace ql
{
namespace test
{

//------------------------------------------------------------------------------
int eulerCharacteristicOfBaseComplexGraph(const QuadMesh& mesh, const BaseComplex& bc)
{
  // Undirected B edges, each once (the halfedge with an opposite of larger index, or alone).
  std::vector<int> degree(mesh.numberOfVertices(), 0);
  std::vector<Halfedge> edges;
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (bc.edgeInB[h] && (mesh.isBoundaryHalfedge(h) || h < mesh.opposite(h)))
    {
      edges.push_back(h);
      ++degree[mesh.tail(h)];
      ++degree[mesh.tip(h)];
    }
  std::vector<char> isNode(mesh.numberOfVertices(), 0);
  int nodes = 0;
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    if (degree[v] > 0 && (mesh.isSingular(v) || degree[v] != 2))
    {
      isNode[v] = 1;
      ++nodes;
    }
  // Arcs: each B edge belongs to one chain; a chain has 2 node ends, or none (a closed loop).
  // Count edge-ends at nodes: every arc has two of them; closed loops have none.
  int endsAtNodes = 0;
  for (Halfedge h : edges)
    endsAtNodes += isNode[mesh.tail(h)] + isNode[mesh.tip(h)];
  const int arcs = endsAtNodes / 2;
  // Closed node-free loops contribute one node and one arc each: nothing to V - E.
  return nodes - arcs + static_cast<int>(bc.patches.size());
}

//------------------------------------------------------------------------------
std::map<int, int> singularValenceHistogram(const QuadMesh& mesh)
{
  std::map<int, int> histogram;
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    if (mesh.isSingular(v))
      ++histogram[mesh.valence(v) * (mesh.isBoundaryVertex(v) ? -1 : 1)];
  return histogram;
}

//------------------------------------------------------------------------------
std::string checkReverseTraces(const QuadMesh& mesh, const TraceSet& traces)
{
  for (size_t t = 0; t < traces.traces.size(); ++t)
  {
    const Trace& trace = traces.traces[t];
    if (trace.end != SeparatrixEnd::Singular)
      continue;
    // Trace again by hand from the arrival port, with β, and compare edge by edge.
    Halfedge h = trace.arrivalPort;
    const int n = trace.length();
    for (int k = 0; k < n; ++k)
    {
      const Halfedge expected = mesh.opposite(trace.halfedges[n - 1 - k]);
      if (h != expected)
        return "trace " + std::to_string(t) + ": step " + std::to_string(k) +
          " of the reverse is "
          "halfedge " +
          std::to_string(h) + ", expected " + std::to_string(expected);
      if (k + 1 < n)
      {
        if (!mesh.isRegularInterior(mesh.tip(h)))
          return "trace " + std::to_string(t) + ": reverse stops early at step " +
            std::to_string(k);
        h = mesh.straightStep(h);
      }
    }
    if (!mesh.isSingular(mesh.tip(h)) || mesh.tip(h) != trace.startVertex)
      return "trace " + std::to_string(t) + ": reverse does not end at the start vertex";
    const Trace& reverse = traces.traces[trace.reverseTrace];
    if (reverse.arrivalPort != trace.port)
      return "trace " + std::to_string(t) + ": reverse trace's arrival port is not this port";
  }
  return {};
}

} // namespace test
} // namespace ql
