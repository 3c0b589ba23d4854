#include "PortGraph/PortGraphProblem.h"

#include "Common/Assert.h"

namespace ql
{

//------------------------------------------------------------------------------
MatchingProblem makeMatchingProblem(const PortGraph& graph,
  double alpha,
  std::shared_ptr<const ConflictIndex> conflicts)
{
  QL_ASSERT(conflicts && conflicts->numberOfEdges() == static_cast<int>(graph.edges.size()),
    "the conflict index was not built from this graph");
  MatchingProblem problem;
  problem.numberOfNodes = graph.numberOfNodes();
  problem.isVirtualNode.assign(graph.numberOfNodes(), 0);
  for (int node = graph.numberOfPorts(); node < graph.numberOfNodes(); ++node)
    problem.isVirtualNode[node] = 1;
  problem.edges.reserve(graph.edges.size());
  for (const PortGraphEdge& e : graph.edges)
    problem.edges.push_back({ e.nodeA, e.nodeB, e.weight(alpha), e.inBaseComplex });
  problem.conflictsAmong = [conflicts](const std::vector<int>& selected)
  { return conflicts->conflictsAmong(selected); };
  problem.allConflicts = [conflicts]() { return conflicts->allConflicts(); };
  return problem;
}

//------------------------------------------------------------------------------
MatchingProblem makeMatchingProblem(const QuadMesh& mesh,
  const PortGraph& graph,
  double alpha,
  PieceStorage storage)
{
  return makeMatchingProblem(
    graph, alpha, std::make_shared<const ConflictIndex>(mesh, graph, storage));
}

} // namespace ql
