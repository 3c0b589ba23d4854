#include "PortGraph/PortGraph.h"

#include "Common/Assert.h"
#include "PortGraph/RasteriseSeparatrix.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ql
{

namespace
{
/// One end's finding of the ratio test (DESIGN §3.2–3.3).
struct Discovery
{
  int nodeLow, nodeHigh; ///< the unordered port pair
  int base, offset, side;
  int fromNode; ///< the end that ran the ratio test
  int toNode;
  /// Both ends of one segment see it on the same side with the same (n, m), so this names a
  /// segment; a port pair can have two segments with equal (n, m), one on each side.
  auto key() const { return std::make_tuple(nodeLow, nodeHigh, base, offset, -side); }
};

//------------------------------------------------------------------------------
void addBaseEdges(const QuadMesh& mesh, const TraceSet& traces, PortGraph& graph)
{
  for (const int t : traces.uniqueSeparatrices())
  {
    const Trace& trace = traces.traces[t];
    PortGraphEdge e;
    e.nodeA = t;
    e.portA = trace.port;
    e.vertexA = trace.startVertex;
    e.vertexB = trace.endVertex;
    if (trace.end == SeparatrixEnd::Singular)
    {
      e.portB = trace.arrivalPort;
      e.nodeB = trace.reverseTrace;
    }
    else
    {
      e.nodeB = graph.numberOfPorts() + graph.numberOfVirtualNodes();
      graph.virtualNodeTrace.push_back(t);
    }
    e.base = trace.length();
    e.inBaseComplex = true;
    e.trace = t;
    e.foundFromA = e.foundFromB = true;
    e.pieces = baseSeparatrixPieces(mesh, trace.halfedges);
    graph.edges.push_back(std::move(e));
  }
  graph.numberOfBaseEdges = static_cast<int>(graph.edges.size());
}

//------------------------------------------------------------------------------
/// Ratio test along every trace, both sides (DESIGN §3.2–3.4 up to the raster drop).
std::vector<Discovery> discover(const QuadMesh& mesh,
  const TraceSet& traces,
  PortGraphStatistics& stats)
{
  std::vector<Discovery> found;
  for (int t = 0; t < static_cast<int>(traces.traces.size()); ++t)
  {
    const Trace& trace = traces.traces[t];
    for (const int side : { 1, -1 })
    {
      // Smallest ratio seen so far as boundOffset / boundBase; 1 inclusive at first.
      std::int64_t boundOffset = 1, boundBase = 1;
      bool first = true;
      // The n-th halfedge must arrive at a regular vertex: the trace goes on after it.
      for (int n = 1; n < trace.length(); ++n)
      {
        const Halfedge h = trace.halfedges[n - 1];
        const Halfedge arriving =
          side > 0 ? mesh.opposite(QuadMesh::next(h)) : QuadMesh::prev(mesh.opposite(h));
        const TraceStep step = traces.onHalfedge[arriving];
        if (step.trace < 0 || step.step > n)
          continue;
        const int m = step.step;
        ++stats.hits;
        const std::int64_t lhs = m * boundBase, rhs = boundOffset * n;
        if (first ? lhs > rhs : lhs >= rhs)
        {
          ++stats.ratioRejects;
          continue;
        }
        // s' blocks everything behind it, whatever becomes of this candidate.
        boundOffset = m;
        boundBase = n;
        first = false;
        const Halfedge q = traces.traces[step.trace].port;
        const Halfedge far = side > 0 ? mesh.nextOutgoingCw(q) : mesh.nextOutgoingCcw(q);
        if (!mesh.isPort(far))
        {
          ++stats.droppedNotAPort;
          continue;
        }
        const int farNode = traces.traceOfPort[far];
        QL_ASSERT(farNode >= 0, "port " << far << " has no trace");
        if (farNode == t)
        {
          ++stats.droppedSelfLoops;
          continue;
        }
        found.push_back({ std::min(t, farNode), std::max(t, farNode), n, m, side, t, farNode });
      }
    }
  }
  return found;
}

//------------------------------------------------------------------------------
/// |m1/n1 − m2/n2| < epsilon, decided exactly against the binary value of `epsilon` (so the
/// result never depends on rounding; the double 0.05 is slightly above 1/20).
bool ratiosWithin(std::int64_t m1,
  std::int64_t n1,
  std::int64_t m2,
  std::int64_t n2,
  double epsilon)
{
  __extension__ typedef __int128 Wide;
  const Wide difference = m1 * n2 - m2 * n1;
  const Wide l = difference < 0 ? -difference : difference, d = Wide(n1) * n2;
  int exponent = 0;
  const double fraction = std::frexp(epsilon, &exponent); // epsilon = fraction · 2^exponent
  const Wide mantissa = static_cast<Wide>(std::ldexp(fraction, 53));
  const int shift = 53 - exponent; // epsilon = mantissa · 2^-shift
  if (shift <= 0)
    return true;  // epsilon >= 2^53 > any ratio difference
  if (shift > 80) // tiny epsilon: l · 2^shift would overflow
    return l == 0 || static_cast<long double>(l) / static_cast<long double>(d) < epsilon;
  return (l << shift) < mantissa * d;
}

//------------------------------------------------------------------------------
/// ε reduction (DESIGN §3.7) per (port, side) over both ends of every candidate: in each group,
/// by increasing (base, offset), a candidate whose ratio is within ε of one kept before it is
/// dropped. Groups are processed independently and a candidate dropped by either of its ends'
/// groups is removed, so the result does not depend on which end found it first.
std::vector<char> epsilonDrops(const std::vector<PortGraphEdge>& candidates,
  int numberOfPorts,
  double epsilon)
{
  std::vector<char> drop(candidates.size(), 0);
  if (epsilon <= 0.0)
    return drop;
  std::vector<std::vector<int>> groups(2 * static_cast<size_t>(numberOfPorts));
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c)
  {
    const PortGraphEdge& e = candidates[c];
    const int s = e.side > 0 ? 0 : 1;
    groups[2 * e.nodeA + s].push_back(c);
    groups[2 * e.nodeB + s].push_back(c);
  }
  for (std::vector<int>& group : groups)
  {
    std::sort(group.begin(),
      group.end(),
      [&](int a, int b)
      {
        const PortGraphEdge &x = candidates[a], &y = candidates[b];
        return std::tie(x.base, x.offset, a) < std::tie(y.base, y.offset, b);
      });
    std::vector<int> kept;
    for (const int c : group)
    {
      const PortGraphEdge& e = candidates[c];
      bool close = false;
      for (const int k : kept)
        close = close ||
          ratiosWithin(e.offset, e.base, candidates[k].offset, candidates[k].base, epsilon);
      if (close)
        drop[c] = 1;
      else
        kept.push_back(c);
    }
  }
  return drop;
}

/// The candidate edge of a discovery, its pieces not yet realised.
PortGraphEdge candidateOf(const QuadMesh& mesh, const PortGraph& graph, const Discovery& d)
{
  PortGraphEdge e;
  e.nodeA = d.fromNode;
  e.nodeB = d.toNode;
  e.portA = graph.portOfNode[e.nodeA];
  e.portB = graph.portOfNode[e.nodeB];
  e.vertexA = mesh.tail(e.portA);
  e.vertexB = mesh.tail(e.portB);
  e.side = d.side;
  e.base = d.base;
  e.offset = d.offset;
  e.isDiagonal = d.base == d.offset;
  return e;
}

/// Realises each distinct candidate of `found` (sorted by key) once, from its smaller
/// discovering end; the segment is the same from the other end, so the raster drop applies to
/// both discoveries. Charges `memory` for what it holds (MemoryBudgetExceeded past it).
std::vector<PortGraphEdge> realiseCandidates(const QuadMesh& mesh,
  const PortGraph& graph,
  const std::vector<Discovery>& found,
  const MemoryBudget& memory,
  PortGraphStatistics& stats)
{
  RasterScratch scratch;
  std::vector<PortGraphEdge> realised;
  // Each edge is held up to three times (realised, candidates, graph.edges; pieces move).
  std::size_t realisedBytes = found.size() * sizeof(Discovery);
  for (size_t k = 0; k < found.size();)
  {
    size_t end = k + 1;
    while (end < found.size() && found[end].key() == found[k].key())
      ++end;
    PortGraphEdge e = candidateOf(mesh, graph, found[k]);
    for (size_t g = k; g < end; ++g)
      (found[g].fromNode == e.nodeA ? e.foundFromA : e.foundFromB) = true;
    const int discoveries = static_cast<int>(end - k);
    k = end;

    RasterResult raster =
      rasteriseCandidate(mesh, e.portA, e.side, e.base, e.offset, e.vertexB, scratch);
    if (raster.outcome == RasterOutcome::FaceTwice)
    {
      stats.droppedFaceTwice += discoveries;
      continue;
    }
    if (raster.outcome != RasterOutcome::Realised)
    {
      stats.droppedOther += discoveries;
      continue;
    }
    // DESIGN §3.2: the last face at s' lies between its two ports on the candidate's side. The
    // trace from s' arriving beside portA's trace is the one perpendicular to portB.
    const Halfedge q = e.side > 0 ? mesh.nextOutgoingCcw(e.portB) : mesh.nextOutgoingCw(e.portB);
    QL_ASSERT(q != invalidIndex &&
        raster.lastFace == (e.side > 0 ? QuadMesh::faceOf(mesh.opposite(q)) : QuadMesh::faceOf(q)),
      "candidate from port " << e.portA << " ends in face " << raster.lastFace
                             << ", not beside port " << q << " (σ convention)");
    e.pieces = std::move(raster.pieces);
    realisedBytes += 3 * sizeof(PortGraphEdge) + e.pieces.size() * sizeof(SeparatrixPiece);
    if (realised.size() % 1024 == 0)
      memory.charge(realisedBytes,
        "the port graph (" + std::to_string(realised.size()) + " candidates realised so far)");
    realised.push_back(std::move(e));
  }
  memory.charge(
    realisedBytes, "the port graph (" + std::to_string(realised.size()) + " candidates)");
  stats.uniqueCandidates = static_cast<int>(realised.size());
  return realised;
}

/// Helix rule (§3.6): per unordered port pair keep the shortest base, then the smallest offset
/// (the lighter one), then the left one. `realised` is sorted that way, so the first of each
/// pair is the one to keep.
std::vector<PortGraphEdge> applyHelixRule(std::vector<PortGraphEdge> realised,
  PortGraphStatistics& stats)
{
  std::vector<PortGraphEdge> candidates;
  for (size_t k = 0; k < realised.size(); ++k)
  {
    const auto pair = [&](size_t i) { return std::minmax(realised[i].nodeA, realised[i].nodeB); };
    if (k > 0 && pair(k) == pair(k - 1))
    {
      const PortGraphEdge& kept = candidates.back();
      if (kept.base == realised[k].base && kept.offset == realised[k].offset)
        ++stats.twinSegments;
      else
        ++stats.helixDrops;
      continue;
    }
    candidates.push_back(std::move(realised[k]));
  }
  return candidates;
}
} // namespace

//------------------------------------------------------------------------------
PortGraph buildBaseComplexGraph(const QuadMesh& mesh, const TraceSet& traces)
{
  PortGraph graph;
  graph.nodeOfHalfedge = traces.traceOfPort;
  for (const Trace& trace : traces.traces)
    graph.portOfNode.push_back(trace.port);
  addBaseEdges(mesh, traces, graph);
  return graph;
}

//------------------------------------------------------------------------------
PortGraph buildPortGraph(const QuadMesh& mesh,
  const TraceSet& traces,
  const PortGraphOptions& options)
{
  // Progress between the steps (each well under 0.5 s at 1 M quads).
  reportProgress(options.progress, 0.0);
  PortGraph graph = buildBaseComplexGraph(mesh, traces);
  graph.epsilon = options.epsilon;
  PortGraphStatistics& stats = graph.statistics;
  reportProgress(options.progress, 0.1);

  // Discoveries of both ends, merged by (port pair, n, m, side) before the helix rule (§3.5).
  std::vector<Discovery> found = discover(mesh, traces, stats);
  options.memory.charge(found.size() * sizeof(Discovery),
    "the port graph (" + std::to_string(found.size()) + " candidate discoveries)");
  reportProgress(options.progress, 0.4);
  std::sort(found.begin(),
    found.end(),
    [](const Discovery& a, const Discovery& b)
    { return std::make_tuple(a.key(), a.fromNode) < std::make_tuple(b.key(), b.fromNode); });
  reportProgress(options.progress, 0.5);

  std::vector<PortGraphEdge> realised =
    realiseCandidates(mesh, graph, found, options.memory, stats);
  reportProgress(options.progress, 0.9);
  std::vector<PortGraphEdge> candidates = applyHelixRule(std::move(realised), stats);
  const std::vector<char> drop = epsilonDrops(candidates, graph.numberOfPorts(), options.epsilon);
  for (size_t c = 0; c < candidates.size(); ++c)
  {
    if (drop[c])
    {
      ++stats.epsilonDrops;
      continue;
    }
    stats.foundFromOneEndOnly += candidates[c].foundFromA != candidates[c].foundFromB;
    stats.diagonals += candidates[c].isDiagonal;
    graph.edges.push_back(std::move(candidates[c]));
  }
  std::sort(graph.edges.begin() + graph.numberOfBaseEdges,
    graph.edges.end(),
    [](const PortGraphEdge& a, const PortGraphEdge& b)
    {
      return std::tie(a.nodeA, a.nodeB, a.base, a.offset) <
        std::tie(b.nodeA, b.nodeB, b.base, b.offset);
    });
  return graph;
}

//------------------------------------------------------------------------------
PortGraph buildPortGraph(const QuadMesh& mesh, const PortGraphOptions& options)
{
  return buildPortGraph(mesh, traceSeparatrices(mesh), options);
}

} // namespace ql
