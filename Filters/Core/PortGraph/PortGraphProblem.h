#ifndef QL_PORT_GRAPH_PROBLEM_H
#define QL_PORT_GRAPH_PROBLEM_H

#include "Matching/MatchingProblem.h"
#include "PortGraph/Conflicts.h"
#include "PortGraph/PortGraph.h"

#include <memory>

namespace ql
{

/// The binary program P1 of `graph` (DESIGN §5): node ids are those of the graph (ports, then
/// virtual nodes, which are marked virtual), edge e of the problem is graph.edges[e] with
/// weight base + α·offset, and both conflict callbacks answer from `conflicts` (which they
/// share ownership of, so the problem may outlive the caller's pointer).
MatchingProblem makeMatchingProblem(const PortGraph& graph,
  double alpha,
  std::shared_ptr<const ConflictIndex> conflicts);

/// Convenience: builds the ConflictIndex of `graph` too. Cost: that of ConflictIndex. With
/// PieceStorage::ReferenceGraph the problem's conflict callbacks read `graph`, which must then
/// outlive them.
MatchingProblem makeMatchingProblem(const QuadMesh& mesh,
  const PortGraph& graph,
  double alpha,
  PieceStorage storage = PieceStorage::Copy);

} // namespace ql

#endif
