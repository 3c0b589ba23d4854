#ifndef QL_MATCHING_PROBLEM_H
#define QL_MATCHING_PROBLEM_H

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ql
{

/// One edge of the graph to match: a candidate separatrix or a separatrix of B (DESIGN §3).
struct MatchingEdge
{
  int u = -1, v = -1;         ///< node ids, u != v
  double weight = 0.0;        ///< w(e) = |base| + α·|offset| (DESIGN §5)
  bool inBaseComplex = false; ///< part of B, the always-feasible start
};

/// Pairs of edge ids that must not both be selected (x_e + x_f <= 1), each pair once, e < f.
using ConflictPairs = std::vector<std::pair<int, int>>;

/// The binary program P1 (DESIGN §5), independent of meshes, so that solvers can be tested on
/// random instances:
///   minimise Σ w_e x_e  s.t.  Σ_{e∋p} x_e = 1 for every ordinary node p,
///                             Σ_{e∋p} x_e <= 1 for every virtual node p,
///                             x_e + x_f <= 1 for every conflicting pair, x binary.
/// Conflicts are not listed up front: `conflictsAmong` answers "which of these selected edges
/// conflict" (the lazy query of the graph stage).
struct MatchingProblem
{
  int numberOfNodes = 0;
  std::vector<char> isVirtualNode; ///< per node: a virtual boundary node (degree <= 1)
  std::vector<MatchingEdge> edges;
  /// Given a sorted list of edge ids, returns every conflicting pair among them.
  std::function<ConflictPairs(const std::vector<int>& selectedEdges)> conflictsAmong;
  /// Every conflicting pair of the instance; optional (only the "all rows up front" comparison
  /// model and tests use it).
  std::function<ConflictPairs()> allConflicts;
  /// Extra "no-good" rows Σ_{e∈S} x_e <= |S| - 1, one per entry, each a set of edge ids
  /// (any order, no duplicates, at least one id): the layout stage's safety net (DESIGN §6).
  /// Optional; B must satisfy every one of them.
  std::vector<std::vector<int>> noGoods;
};

} // namespace ql

#endif
