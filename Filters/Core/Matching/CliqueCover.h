#ifndef QL_CLIQUE_COVER_H
#define QL_CLIQUE_COVER_H

#include "Matching/MatchingProblem.h"

#include <vector>

namespace ql
{

/// Greedy clique cover of conflict pairs (DESIGN §5: "merged into clique rows Σ x <= 1").
/// Two edges of `problem` are compatible in a clique when they are a listed pair or share a node
/// (then the degree rows already forbid both). Every listed pair lies in at least one returned
/// clique; each clique has >= 2 edge ids, sorted, and holds at least one listed pair. Pairs are
/// taken in the given order, each uncovered one grown greedily from its first edge's partners
/// and neighbours. Deterministic. Cost about O(Σ_pairs clique size × candidate count).
std::vector<std::vector<int>> coverConflictsByCliques(const MatchingProblem& problem,
  const ConflictPairs& pairs);

} // namespace ql

#endif
