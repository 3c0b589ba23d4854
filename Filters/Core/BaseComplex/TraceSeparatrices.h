#ifndef QL_TRACE_SEPARATRICES_H
#define QL_TRACE_SEPARATRICES_H

#include "Common/SparseHalfedgeMap.h"
#include "Mesh/QuadMesh.h"

#include <vector>

namespace ql
{

/// How a separatrix ends (DESIGN §2).
enum class SeparatrixEnd
{
  Singular,       ///< at a singular vertex, arriving through a port of it
  VirtualBoundary ///< at a regular boundary vertex: a virtual node
};

/// The trace from one port: halfedges[0] is the port, each next one is straightStep of the
/// previous, and the last one arrives at a singular or boundary vertex (DESIGN §2).
struct Trace
{
  Halfedge port = invalidIndex;
  std::vector<Halfedge> halfedges;
  SeparatrixEnd end = SeparatrixEnd::Singular;
  Vertex startVertex = invalidIndex;
  Vertex endVertex = invalidIndex;
  /// For a Singular end: the port by which the trace arrives, opposite(halfedges.back()).
  Halfedge arrivalPort = invalidIndex;
  /// For a Singular end: the trace starting at arrivalPort (the same edges reversed).
  int reverseTrace = -1;

  int length() const { return static_cast<int>(halfedges.size()); }
};

/// Position of a halfedge on the trace that runs along it in its own direction.
struct TraceStep
{
  int trace = -1; ///< index into TraceSet::traces, -1 when no trace runs along the halfedge
  int step = 0;   ///< 1-based: the port itself is step 1
  bool operator==(const TraceStep& o) const { return trace == o.trace && step == o.step; }
};

/// Every trace from every port, and per halfedge the trace that runs along it.
struct TraceSet
{
  std::vector<Trace> traces; ///< one per port, in port order (vertex, then CCW)
  /// Per halfedge: the trace it is the port of, or -1. Sparse, as onHalfedge: the traces use few
  /// of a fine mesh's halfedges.
  SparseHalfedgeMap<int> traceOfPort;
  SparseHalfedgeMap<TraceStep> onHalfedge; ///< per halfedge (DESIGN §2: at most one trace each)

  /// Traces that are separatrices of B counted once: every trace ending at a virtual node, and
  /// of each pair of mutually reverse traces the one with the smaller index.
  std::vector<int> uniqueSeparatrices() const;
};

/// Traces a separatrix from every port of `mesh` (DESIGN §2). Every trace ends (tracing is
/// reversible); a trace that runs into itself or another trace in its own direction is a
/// broken invariant and throws std::logic_error. Cost: O(total trace length).
TraceSet traceSeparatrices(const QuadMesh& mesh);

/// Per halfedge: 1 when the edge belongs to the base complex B (a separatrix edge or a
/// boundary edge), so that both halfedges of an interior B edge are marked.
std::vector<char> baseComplexEdges(const QuadMesh& mesh, const TraceSet& traces);

} // namespace ql

#endif
