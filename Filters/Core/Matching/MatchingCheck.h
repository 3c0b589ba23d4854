#ifndef QL_MATCHING_CHECK_H
#define QL_MATCHING_CHECK_H

#include "Matching/ConstrainedMatching.h"
#include "Matching/MatchingProblem.h"

#include <string>
#include <vector>

namespace ql
{

/// Sum of the weights of `edges` (edge ids of `problem`).
double matchingWeight(const MatchingProblem& problem, const std::vector<int>& edges);

/// The edge ids of B (`inBaseComplex`), sorted.
std::vector<int> baseComplexEdges(const MatchingProblem& problem);

/// Checks the structure of a problem: node ids in range, no self-loop, isVirtualNode sized,
/// no-good ids in range and without duplicates, `conflictsAmong` set. Returns "" when fine,
/// else the first problem found. O(|E| + Σ|no-good|).
std::string checkMatchingProblem(const MatchingProblem& problem);

/// Certificate of a solution of P1 (DESIGN §5): ids valid and distinct, every ordinary node of
/// degree 1, every virtual node of degree <= 1, `conflictsAmong` returns nothing, no no-good
/// row fully selected. Returns "" when all hold, else the first violation found.
std::string checkMatching(const MatchingProblem& problem, const std::vector<int>& edges);

/// Certificate of a whole result (DESIGN §5): checkMatching of its selection, then `objective` is
/// the selection's weight and `baseComplexObjective` B's, objective <= B's, lowerBound <=
/// objective and gap = (objective - lowerBound) / max(1, |objective|), each within 1e-9
/// (relative). For a result that is not Failed. Returns "" when all hold, else the first
/// violation found.
std::string checkMatchingResult(const MatchingProblem& problem, const MatchingResult& result);

} // namespace ql

#endif
