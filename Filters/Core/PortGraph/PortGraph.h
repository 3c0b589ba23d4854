#ifndef QL_PORT_GRAPH_H
#define QL_PORT_GRAPH_H

#include "BaseComplex/TraceSeparatrices.h"
#include "Common/MemoryBudget.h"
#include "Common/Progress.h"
#include "Mesh/QuadMesh.h"
#include "PortGraph/SeparatrixPiece.h"

#include <vector>

namespace ql
{

/// Options of the port graph stage (DESIGN §3).
struct PortGraphOptions
{
  /// Reduction tolerance ε on the ratio offset/base (DESIGN §3.7); 0 turns it off. It changes
  /// the optimum, so report it with the result.
  double epsilon = 0.0;
  /// Limit on the memory of the candidates as they are found and realised; past it
  /// buildPortGraph throws MemoryBudgetExceeded. Default: none.
  MemoryBudget memory;
  /// Progress between the steps of buildPortGraph; a false from it stops the build
  /// (OperationAborted).
  ProgressCallback progress;
};

/// One edge of G: a separatrix of B or a candidate separatrix (DESIGN §3).
struct PortGraphEdge
{
  int nodeA = -1, nodeB = -1;    ///< node ids (ports first, then virtual nodes), nodeA != nodeB
  Halfedge portA = invalidIndex; ///< the port the realisation starts from
  Halfedge portB = invalidIndex; ///< the port it arrives by; invalidIndex at a virtual node
  Vertex vertexA = invalidIndex; ///< tail(portA)
  Vertex vertexB = invalidIndex; ///< tail(portB), or the boundary vertex of a virtual node
  int side = 0;   ///< +1: the segment lies left (CCW) of both its ports, -1 right, 0 for B
  int base = 0;   ///< n: steps along portA's trace (for B: the separatrix length)
  int offset = 0; ///< m: steps perpendicular to it, 0 for B; 1 <= m <= n for candidates
  bool inBaseComplex = false; ///< a separatrix of B
  bool isDiagonal = false;    ///< a candidate with base == offset (DESIGN §3.8)
  int trace = -1;             ///< for B: the trace from portA (TraceSet::traces index)
  bool foundFromA = false;    ///< the ratio test at portA discovered it (always true for B)
  bool foundFromB = false;    ///< the ratio test at portB discovered it (true for B)
  /// The realisation: one piece per crossed face in walking order from portA; B pieces come in
  /// pairs (the two faces beside each halfedge).
  std::vector<SeparatrixPiece> pieces;

  /// w(e) = base + α·offset (DESIGN §5).
  double weight(double alpha) const { return base + alpha * offset; }
};

/// What the construction saw (DESIGN §3). Counts are per discovery, i.e. per end that runs the
/// ratio test, unless said otherwise.
struct PortGraphStatistics
{
  int hits = 0;                ///< a trace arrives beside the walked trace with offset <= base
  int ratioRejects = 0;        ///< hits above the bound (not singularity-free)
  int droppedNotAPort = 0;     ///< the port needed at s' is a boundary edge
  int droppedSelfLoops = 0;    ///< the far port is the walked port itself
  int droppedFaceTwice = 0;    ///< the segment visits a face twice
  int droppedOther = 0;        ///< boundary / singular vertex on segment / wrong end (never seen)
  int twinSegments = 0;        ///< port pairs with two segments of equal (n, m), one per side
  int uniqueCandidates = 0;    ///< distinct (port pair, n, m) after the drops
  int helixDrops = 0;          ///< longer repeats of a port pair (DESIGN §3.6)
  int epsilonDrops = 0;        ///< removed by the ε reduction (DESIGN §3.7)
  int foundFromOneEndOnly = 0; ///< final candidates that only one end discovered
  int diagonals = 0;           ///< final candidates with base == offset
};

/// The port graph G (DESIGN §3). Node k < numberOfPorts() is the port of trace k (traces are
/// in port order); node numberOfPorts() + k is the virtual node at the end of trace
/// virtualNodeTrace[k]. Edges: B first (in trace order), then candidates sorted by
/// (nodeA, nodeB, base, offset).
struct PortGraph
{
  std::vector<Halfedge> portOfNode;      ///< per port node: its halfedge
  SparseHalfedgeMap<int> nodeOfHalfedge; ///< per halfedge: its port node, or -1
  std::vector<int> virtualNodeTrace;     ///< per virtual node: the trace that ends there
  std::vector<PortGraphEdge> edges;
  int numberOfBaseEdges = 0; ///< edges[0 .. numberOfBaseEdges) are B
  PortGraphStatistics statistics;
  double epsilon = 0.0; ///< the reduction tolerance used

  int numberOfPorts() const { return static_cast<int>(portOfNode.size()); }
  int numberOfVirtualNodes() const { return static_cast<int>(virtualNodeTrace.size()); }
  int numberOfNodes() const { return numberOfPorts() + numberOfVirtualNodes(); }
  bool isVirtualNode(int node) const { return node >= numberOfPorts(); }
};

/// Builds G from the traces of `mesh` (DESIGN §3): the separatrices of B, then the candidates
/// of the ratio test run at every port on both sides (bound 1 inclusive, then strict, updated
/// by every hit that passes), dropped when the far port is not a port, a self-loop, or its
/// segment visits a face twice; discoveries of both ends are merged by unordered port pair,
/// (n, m) and side (both ends see one segment on the same side; a pair can have one segment
/// per side with equal (n, m)), then the helix rule keeps per port pair the shortest base, then
/// the smallest offset, then the left one (B kept besides; DESIGN leaves ties open), then
/// the ε reduction runs per port and side over both ends of every candidate. Deterministic.
/// Precondition: `traces` = traceSeparatrices(mesh). Cost: O(total trace length + total
/// candidate length + K log K) for K discoveries.
PortGraph buildPortGraph(const QuadMesh& mesh,
  const TraceSet& traces,
  const PortGraphOptions& options = {});

/// The nodes of G and its B edges only (no candidates): the first part of buildPortGraph, with
/// the same node numbering. Cost: O(total trace length).
PortGraph buildBaseComplexGraph(const QuadMesh& mesh, const TraceSet& traces);

/// Same, tracing the separatrices itself.
PortGraph buildPortGraph(const QuadMesh& mesh, const PortGraphOptions& options = {});

/// Checks the invariants of G and throws std::logic_error (QL_ASSERT) on the first broken one:
/// node tables consistent; B a perfect matching of the ports plus one edge per virtual node;
/// every port of degree >= 1; per edge: ports are ports of its vertices, 1 <= offset <= base
/// for candidates, flags consistent, pieces inside their faces, chained continuously across
/// faces from vertexA to vertexB, no face twice for a candidate, first and last faces beside
/// the ports; no port pair twice among candidates. Cost: O(|E| + total pieces).
void checkPortGraph(const QuadMesh& mesh, const PortGraph& graph);

} // namespace ql

#endif
