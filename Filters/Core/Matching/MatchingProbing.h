#ifndef QL_MATCHING_PROBING_H
#define QL_MATCHING_PROBING_H

// Probing on the rows of P1 (DESIGN §5) before the engines: which edges lie in no feasible
// solution. Internal to the core.

#include "Matching/MatchingProblem.h"

#include <vector>

namespace ql
{

/// What probing found.
struct MatchingProbing
{
  /// Per edge: 1 when no feasible selection contains it (x_e = 1 propagates to a contradiction,
  /// or another edge is in every feasible selection and excludes it).
  std::vector<char> impossible;
  int impossibleCount = 0;
  /// Per edge: 1 when every feasible selection contains it (x_e = 0 propagates to a
  /// contradiction).
  std::vector<char> necessary;
  int passes = 0; ///< rounds over all edges until nothing new was found (or the cap)
};

/// Unit propagation of x_e = 1 and x_e = 0 for every edge, in rounds until nothing changes: a
/// selected edge excludes the other edges at its nodes, its conflict partners (`pairs`, every
/// pair of the problem) and the last edge of a no-good row; an ordinary node left with one edge
/// takes it, one left with none is a contradiction. This is the probing that CBC's preprocessing
/// runs on the same rows (qm_neptune at ε = 0.05: CglProbing fixes 638 of 2 805 columns, 0.7 of
/// its 1.1 CPU s), done once on the graph in milliseconds. Valid for every feasible selection,
/// so it keeps B and the optimum. Deterministic (edges in id order).
MatchingProbing probeMatchingProblem(const MatchingProblem& problem,
  const ConflictPairs& pairs,
  int maximumPasses = 20);

/// The problem without the edges `keep` marks 0: nodes that keep an edge (renumbered in order),
/// the pairs between kept edges (their oracles answer from that list), no-good rows without a
/// removed edge (a row with one is always satisfied). `keptEdges` maps the new edge ids to the
/// old ones. `pairs`: every pair of the problem (its allConflicts()).
MatchingProblem keepEdges(const MatchingProblem& problem,
  const ConflictPairs& pairs,
  const std::vector<char>& keep,
  std::vector<int>& keptEdges);

} // namespace ql

#endif
