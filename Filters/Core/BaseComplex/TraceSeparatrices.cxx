#include "BaseComplex/TraceSeparatrices.h"

#include "Common/Assert.h"

namespace ql
{

//------------------------------------------------------------------------------
TraceSet traceSeparatrices(const QuadMesh& mesh)
{
  TraceSet result;
  // Dense while tracing (each step checks its halfedge), kept sparse.
  std::vector<int> traceOfPort(mesh.numberOfHalfedges(), -1);
  std::vector<TraceStep> onHalfedge(mesh.numberOfHalfedges(), TraceStep{});
  const int maximumLength = mesh.numberOfHalfedges();

  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (!mesh.isSingular(v))
      continue;
    for (Halfedge port : mesh.outgoing(v))
    {
      if (!mesh.isPort(port))
        continue;
      const int id = static_cast<int>(result.traces.size());
      Trace trace;
      trace.port = port;
      trace.startVertex = v;
      Halfedge h = port;
      while (true)
      {
        TraceStep& slot = onHalfedge[h];
        QL_ASSERT(slot.trace < 0,
          "two traces run along halfedge " << h << " (traces " << slot.trace << " and " << id
                                           << ")");
        trace.halfedges.push_back(h);
        slot = { id, trace.length() };
        const Vertex tip = mesh.tip(h);
        if (mesh.isSingular(tip) || mesh.isBoundaryVertex(tip))
          break;
        QL_ASSERT(trace.length() <= maximumLength, "trace from port " << port << " does not end");
        h = mesh.straightStep(h);
      }
      trace.endVertex = mesh.tip(trace.halfedges.back());
      if (mesh.isSingular(trace.endVertex))
      {
        trace.end = SeparatrixEnd::Singular;
        trace.arrivalPort = mesh.opposite(trace.halfedges.back());
      }
      else
        trace.end = SeparatrixEnd::VirtualBoundary;
      traceOfPort[port] = id;
      result.traces.push_back(std::move(trace));
    }
  }
  for (Trace& trace : result.traces)
    if (trace.end == SeparatrixEnd::Singular)
    {
      trace.reverseTrace = traceOfPort[trace.arrivalPort];
      QL_ASSERT(trace.reverseTrace >= 0,
        "arrival halfedge " << trace.arrivalPort << " of a trace is not a port");
    }
  result.traceOfPort = SparseHalfedgeMap<int>(traceOfPort, -1);
  result.onHalfedge = SparseHalfedgeMap<TraceStep>(onHalfedge, TraceStep{});
  return result;
}

//------------------------------------------------------------------------------
std::vector<int> TraceSet::uniqueSeparatrices() const
{
  std::vector<int> result;
  for (int t = 0; t < static_cast<int>(traces.size()); ++t)
    if (traces[t].end == SeparatrixEnd::VirtualBoundary || traces[t].reverseTrace >= t)
      result.push_back(t);
  return result;
}

//------------------------------------------------------------------------------
std::vector<char> baseComplexEdges(const QuadMesh& mesh, const TraceSet& traces)
{
  std::vector<char> inB(mesh.numberOfHalfedges(), 0);
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (mesh.isBoundaryHalfedge(h))
      inB[h] = 1;
  for (const auto& [h, step] : traces.onHalfedge.entries())
    if (!mesh.isBoundaryHalfedge(h))
      inB[h] = inB[mesh.opposite(h)] = 1;
  return inB;
}

} // namespace ql
