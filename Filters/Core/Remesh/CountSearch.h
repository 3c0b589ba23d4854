#ifndef QL_COUNT_SEARCH_H
#define QL_COUNT_SEARCH_H

#include "Matching/MipSolver.h"

#include <limits>
#include <utility>
#include <vector>

namespace ql
{

/// One integer count n in [lower, upper] with a convex cost, linear between its integer
/// breakpoints: cost(breaks[i]) = values[i] (breaks sorted, breaks.front() == lower), beyond the
/// last breakpoint values.back() + slopeAbove × (n - breaks.back()).
struct ConvexCount
{
  static constexpr long long unbounded = std::numeric_limits<int>::max();
  long long lower = 1, upper = unbounded;
  std::vector<long long> breaks;
  std::vector<double> values;
  double slopeAbove = 0;
  /// The cost at n (lower <= n <= upper). Cost: O(log breaks).
  double cost(long long n) const;
};

/// Σ coefficient × n_count = 0.
using CountRow = std::vector<std::pair<int, long long>>;

/// The exact integer optimum of min Σ cost_k(n_k) subject to `rows`, by depth-first search (first
/// on the costs as given within 100 nodes; where that does not settle, again on the costs
/// shifted by multipliers of the rows, from a subgradient ascent on the Lagrangian dual, which
/// leaves the objective of counts that satisfy the rows unchanged): the bounds of every count
/// narrowed through the rows at each node (interval propagation), a node cut off when Σ_k (least
/// shifted cost of n_k within its bounds), the Lagrangian bound, cannot beat the best counts
/// found. It branches on the count whose cost rises most off its cheapest value: that value,
/// then the ranges below and above it. Open upper bounds are capped (32 beyond the last
/// breakpoint) in a first search whose best counts then bound the search over the true bounds.
/// The search is deterministic; among tied optima it keeps the first found (a new best only when
/// better by 1e-9). The node limit is the unshifted pass's 100 and then the shifted pass's
/// `nodeLimit`, each shared by its capped and open searches (so a program whose capped search
/// needs more than half a pass's nodes may not settle). Recursion depth grows with the nodes
/// (about one level per two nodes on an open range): keep `nodeLimit` to thousands. Meant
/// for the glue's small merged components (GlueClasses.h), where one CBC search costs
/// milliseconds of setup: qex_duck_miq28's 12 classes in 8 rows in 0.04 ms. Status Optimal with
/// `values` and `objective` (the unshifted costs'), Infeasible when no counts satisfy the rows
/// and bounds (both proven: the search ran to its end), NoSolution when it would need more than
/// `nodeLimit` nodes (nothing is proven; the caller solves the program otherwise), Failed for
/// malformed counts or rows (breakpoints not increasing or beyond the upper bound, a cost that
/// is not convex, a zero coefficient, a count index out of range). Cost: O(300 × (terms +
/// breakpoints) + nodes × (counts + terms)).
MipStatus searchCounts(const std::vector<ConvexCount>& counts,
  const std::vector<CountRow>& rows,
  long long nodeLimit,
  std::vector<long long>& values,
  double& objective);

} // namespace ql

#endif
