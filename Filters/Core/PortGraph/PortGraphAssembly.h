#ifndef QL_PORT_GRAPH_ASSEMBLY_H
#define QL_PORT_GRAPH_ASSEMBLY_H

#include "PortGraph/PortGraph.h"

#include <stdexcept>
#include <vector>

namespace ql
{

/// One edge of G as the filters pass it between stages: ports by their point-id pairs, never by
/// halfedge index (DESIGN §1), plus what the realisation needs.
struct PortGraphEdgeRecord
{
  Vertex fromA = invalidIndex, toA = invalidIndex; ///< the start port (tail, tip)
  /// The arrival port (tail, tip); for a separatrix ending at a virtual node: (boundary vertex,
  /// invalidIndex).
  Vertex fromB = invalidIndex, toB = invalidIndex;
  int side = 0;   ///< +1 left, -1 right, 0 for B
  int base = 0;   ///< n
  int offset = 0; ///< m
  bool inBaseComplex = false;
};

/// Thrown when records do not describe a port graph of the mesh; the message names the record.
class PortGraphRecordError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The records of every edge of `graph` (for the filters' output arrays).
std::vector<PortGraphEdgeRecord> portGraphRecords(const QuadMesh& mesh, const PortGraph& graph);

/// Rebuilds the port graph that `records` describe: same node numbering as buildPortGraph (the
/// ports in trace order, then the virtual nodes), B from the traces (the records must list
/// exactly the separatrices of B), candidates re-rasterised from (port, side, base, offset) and
/// kept in record order. So portGraphRecords → assemblePortGraph reproduces the graph, and a
/// downstream filter can rebuild what an upstream one computed. Throws PortGraphRecordError
/// naming the record when a port is not a port of the mesh or a segment cannot be realised.
/// Cost: O(total realisation length).
PortGraph assemblePortGraph(const QuadMesh& mesh,
  const TraceSet& traces,
  const std::vector<PortGraphEdgeRecord>& records,
  double epsilon);

/// The realisation of each record on its own (B records from their traces, candidates
/// re-rasterised), without requiring the records to form a whole graph: for a selection of
/// edges, such as the matching's output. Throws PortGraphRecordError naming the record.
/// Cost: O(total realisation length).
std::vector<std::vector<SeparatrixPiece>> realiseRecords(const QuadMesh& mesh,
  const TraceSet& traces,
  const std::vector<PortGraphEdgeRecord>& records);

} // namespace ql

#endif
