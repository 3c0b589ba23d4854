#include "PortGraph/PortGraphAssembly.h"

#include "PortGraph/RasteriseSeparatrix.h"

#include <algorithm>
#include <map>
#include <string>

namespace ql
{

namespace
{
/// The halfedge from `from` to `to`, or invalidIndex.
Halfedge findHalfedge(const QuadMesh& mesh, Vertex from, Vertex to)
{
  if (from < 0 || from >= mesh.numberOfVertices())
    return invalidIndex;
  for (const Halfedge h : mesh.outgoing(from))
    if (mesh.tip(h) == to)
      return h;
  return invalidIndex;
}

std::string recordName(size_t index, const PortGraphEdgeRecord& r)
{
  return "graph edge " + std::to_string(index) + " (port " + std::to_string(r.fromA) + "->" +
    std::to_string(r.toA) + ")";
}

/// The start port of record `k`, or PortGraphRecordError.
Halfedge startPort(const QuadMesh& mesh, size_t k, const PortGraphEdgeRecord& r)
{
  const Halfedge port = findHalfedge(mesh, r.fromA, r.toA);
  if (port == invalidIndex || !mesh.isPort(port))
    throw PortGraphRecordError(recordName(k, r) + ": its start is not a port of the mesh");
  return port;
}

/// The straight segment of candidate record `k` from `portA`, or PortGraphRecordError.
std::vector<SeparatrixPiece> rasteriseRecord(const QuadMesh& mesh,
  size_t k,
  const PortGraphEdgeRecord& r,
  Halfedge portA,
  RasterScratch& scratch)
{
  if ((r.side != 1 && r.side != -1) || r.offset < 1 || r.offset > r.base)
    throw PortGraphRecordError(recordName(k, r) + ": needs side ±1 and 1 <= offset <= base");
  RasterResult raster = rasteriseCandidate(mesh, portA, r.side, r.base, r.offset, r.fromB, scratch);
  if (raster.outcome != RasterOutcome::Realised)
    throw PortGraphRecordError(recordName(k, r) + ": its straight segment cannot be realised");
  return std::move(raster.pieces);
}
} // namespace

//------------------------------------------------------------------------------
std::vector<PortGraphEdgeRecord> portGraphRecords(const QuadMesh& mesh, const PortGraph& graph)
{
  std::vector<PortGraphEdgeRecord> records;
  records.reserve(graph.edges.size());
  for (const PortGraphEdge& e : graph.edges)
  {
    PortGraphEdgeRecord r;
    r.fromA = mesh.tail(e.portA);
    r.toA = mesh.tip(e.portA);
    if (e.portB != invalidIndex)
    {
      r.fromB = mesh.tail(e.portB);
      r.toB = mesh.tip(e.portB);
    }
    else
      r.fromB = e.vertexB;
    r.side = e.side;
    r.base = e.base;
    r.offset = e.offset;
    r.inBaseComplex = e.inBaseComplex;
    records.push_back(r);
  }
  return records;
}

//------------------------------------------------------------------------------
PortGraph assemblePortGraph(const QuadMesh& mesh,
  const TraceSet& traces,
  const std::vector<PortGraphEdgeRecord>& records,
  double epsilon)
{
  // B is determined by the mesh: build it as buildPortGraph does, then check that the records
  // list the same separatrices.
  PortGraph graph = buildBaseComplexGraph(mesh, traces);
  graph.epsilon = epsilon;
  std::map<Halfedge, int> baseEdgeOfPort;
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
    baseEdgeOfPort[graph.edges[e].portA] = e;

  std::vector<char> baseSeen(graph.numberOfBaseEdges, 0);
  RasterScratch scratch;
  for (size_t k = 0; k < records.size(); ++k)
  {
    const PortGraphEdgeRecord& r = records[k];
    const Halfedge portA = startPort(mesh, k, r);
    if (r.inBaseComplex)
    {
      const auto it = baseEdgeOfPort.find(portA);
      if (it == baseEdgeOfPort.end() || baseSeen[it->second])
        throw PortGraphRecordError(recordName(k, r) + ": not a separatrix of B, or listed twice");
      baseSeen[it->second] = 1;
      continue;
    }
    const Halfedge portB = findHalfedge(mesh, r.fromB, r.toB);
    if (portB == invalidIndex || !mesh.isPort(portB))
      throw PortGraphRecordError(recordName(k, r) + ": its far end is not a port of the mesh");
    PortGraphEdge e;
    e.portA = portA;
    e.portB = portB;
    e.nodeA = graph.nodeOfHalfedge[portA];
    e.nodeB = graph.nodeOfHalfedge[portB];
    e.vertexA = r.fromA;
    e.vertexB = r.fromB;
    e.side = r.side;
    e.base = r.base;
    e.offset = r.offset;
    e.isDiagonal = r.base == r.offset;
    e.foundFromA = true;
    e.pieces = rasteriseRecord(mesh, k, r, portA, scratch);
    graph.edges.push_back(std::move(e));
  }
  if (std::count(baseSeen.begin(), baseSeen.end(), 1) != graph.numberOfBaseEdges)
    throw PortGraphRecordError("the graph lists " +
      std::to_string(std::count(baseSeen.begin(), baseSeen.end(), 1)) + " of the " +
      std::to_string(graph.numberOfBaseEdges) + " separatrices of B");
  return graph;
}

//------------------------------------------------------------------------------
std::vector<std::vector<SeparatrixPiece>> realiseRecords(const QuadMesh& mesh,
  const TraceSet& traces,
  const std::vector<PortGraphEdgeRecord>& records)
{
  std::vector<std::vector<SeparatrixPiece>> realisations;
  realisations.reserve(records.size());
  RasterScratch scratch;
  for (size_t k = 0; k < records.size(); ++k)
  {
    const PortGraphEdgeRecord& r = records[k];
    const Halfedge portA = startPort(mesh, k, r);
    if (r.inBaseComplex)
    {
      realisations.push_back(
        baseSeparatrixPieces(mesh, traces.traces[traces.traceOfPort[portA]].halfedges));
      continue;
    }
    realisations.push_back(rasteriseRecord(mesh, k, r, portA, scratch));
  }
  return realisations;
}

} // namespace ql
