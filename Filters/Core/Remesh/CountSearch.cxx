#include "Remesh/CountSearch.h"

#include <algorithm>
#include <cmath>

namespace ql
{

double ConvexCount::cost(long long n) const
{
  if (n >= breaks.back())
    return values.back() + slopeAbove * double(n - breaks.back());
  // breaks[i - 1] <= n < breaks[i]: linear between them.
  const size_t i = size_t(std::upper_bound(breaks.begin(), breaks.end(), n) - breaks.begin());
  const double t = double(n - breaks[i - 1]) / double(breaks[i] - breaks[i - 1]);
  return values[i - 1] + t * (values[i] - values[i - 1]);
}

namespace
{

/// An open upper bound in the search (far beyond any count, and far from overflowing a sum of
/// a row's terms).
constexpr long long infinite = 1LL << 52;
/// Two objectives this close are equal: a new best must be better by more.
constexpr double tie = 1e-9;
/// Passes of the bounds' propagation at a node.
constexpr int propagationPasses = 8;
/// The subgradient ascent of shiftedCosts: its iterations and first step (the row multipliers
/// are in cost per segment, a chord's 1 to a skip's 12). 300 from 2: qm_aquadom_quad's component
/// of 21 classes and qm_olympic's of 54 proven in 0.3-1 ms, each beyond 2 000 nodes unshifted.
constexpr int shiftIterations = 300;
constexpr double shiftStep = 2;
/// How far the capped first search lets an open count rise beyond its last breakpoint.
constexpr long long openCap = 32;
/// Nodes of the first search, on the costs unshifted.
constexpr long long unshiftedNodes = 100;

long long floorDivision(long long a, long long b)
{
  long long q = a / b;
  if (a % b != 0 && ((a < 0) != (b < 0)))
    --q;
  return q;
}

long long ceilDivision(long long a, long long b)
{
  return -floorDivision(-a, b);
}

/// Breakpoints strictly increasing and slopes that do not decrease (the last piece's included):
/// the bound of the search (each count's least cost within its bounds) holds for convex costs
/// only.
bool isConvex(const ConvexCount& c)
{
  double slope = -std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < c.breaks.size(); ++i)
  {
    if (c.breaks[i] <= c.breaks[i - 1])
      return false;
    const double next = (c.values[i] - c.values[i - 1]) / double(c.breaks[i] - c.breaks[i - 1]);
    if (next < slope - tie * std::max(1.0, std::abs(slope)))
      return false;
    slope = next;
  }
  return c.upper <= c.breaks.back() || c.slopeAbove >= slope - tie * std::max(1.0, std::abs(slope));
}

class Search
{
public:
  Search(const std::vector<ConvexCount>& counts, const std::vector<CountRow>& rows, long long limit)
    : original_(counts)
    , rows_(rows)
    , limit_(limit)
  {
  }

  MipStatus run(std::vector<long long>& values, double& objective)
  {
    const size_t n = original_.size();
    for (const ConvexCount& c : original_)
      if (c.breaks.empty() || c.breaks.size() != c.values.size() || c.breaks.front() != c.lower ||
        c.lower > c.upper || c.breaks.back() > c.upper || !isConvex(c))
        return MipStatus::Failed;
    for (const CountRow& row : rows_)
      for (const auto& [k, a] : row)
        if (k < 0 || size_t(k) >= n || a == 0)
          return MipStatus::Failed;
    // The costs as given first, within a few nodes (most small components settle so: the shift's
    // subgradient ascent would be most of their time, qex_duck_miq28's 12 classes); else shifted.
    const long long limit = limit_;
    limit_ = std::min(limit, unshiftedNodes);
    counts_ = original_;
    MipStatus status = attempt(values, objective);
    if (status != MipStatus::NoSolution || limit <= unshiftedNodes)
      return status;
    limit_ = limit;
    counts_ = shiftedCosts();
    return attempt(values, objective);
  }

private:
  /// The search (both passes) on counts_ within limit_ nodes.
  MipStatus attempt(std::vector<long long>& values, double& objective)
  {
    const size_t n = original_.size();
    nodes_ = 0;
    aborted_ = false;
    best_.clear();
    std::vector<long long> lo(n), hi(n);
    cheapest_.resize(n);
    for (size_t k = 0; k < n; ++k)
    {
      const ConvexCount& c = counts_[k];
      lo[k] = c.lower;
      hi[k] = c.upper >= ConvexCount::unbounded ? infinite : c.upper;
      if (hi[k] >= infinite && c.slopeAbove < 0)
        return MipStatus::Failed; // unbounded below: not a count program
      // A convex cost is least at a breakpoint, or at a finite upper bound past the last.
      cheapest_[k] = c.lower;
      for (const long long b : c.breaks)
        if (b <= hi[k] && c.cost(b) < c.cost(cheapest_[k]) - tie)
          cheapest_[k] = b;
      if (hi[k] < infinite && c.cost(hi[k]) < c.cost(cheapest_[k]) - tie)
        cheapest_[k] = hi[k];
    }
    // First within capped bounds (an open bound at its last breakpoint + openCap): counts
    // found there satisfy the program, and the best of them bounds the open counts' costs in the
    // search over the true bounds that follows (without it, a count whose every value leads to
    // a contradiction elsewhere is tried upwards without end: qex_fandisk's component of 36
    // classes, no counts in 10^6 nodes; 160 nodes so). Both share the node limit.
    std::vector<long long> capped = hi;
    for (size_t k = 0; k < n; ++k)
      if (capped[k] >= infinite)
        capped[k] = std::max(lo[k], counts_[k].breaks.back()) + openCap;
    node(lo, capped);
    aborted_ = false;
    node(std::move(lo), std::move(hi));
    if (aborted_)
      return MipStatus::NoSolution;
    if (best_.empty())
      return MipStatus::Infeasible;
    values = best_;
    objective = 0;
    for (size_t k = 0; k < n; ++k)
      objective += original_[k].cost(values[k]);
    return MipStatus::Optimal;
  }

  /// The costs plus s_k n_k with s = Aᵀλ for multipliers λ of the rows: on counts that satisfy
  /// the rows the objective is the same, so the optimum is, but Σ_k (least cost within bounds),
  /// the search's bound, becomes the Lagrangian bound at λ (the LP's bound at the LP's duals).
  /// λ by subgradient ascent (steps shiftStep / sqrt(t); each count at its least-cost point, an
  /// open bound capped far beyond its breakpoints for the step only), the best λ kept whose
  /// shifted costs still rise beyond every open bound (λ = 0 when none). Cost:
  /// O(shiftIterations × (terms + breakpoints)).
  std::vector<ConvexCount> shiftedCosts() const
  {
    const size_t n = original_.size();
    std::vector<std::vector<std::pair<size_t, long long>>> rowsOf(n);
    for (size_t r = 0; r < rows_.size(); ++r)
      for (const auto& [k, a] : rows_[r])
        rowsOf[size_t(k)].push_back({ r, a });
    std::vector<double> lambda(rows_.size(), 0.0), best = lambda, residual(rows_.size());
    double bestBound = -std::numeric_limits<double>::infinity();
    std::vector<long long> at(n);
    for (int t = 0; t < shiftIterations; ++t)
    {
      double bound = 0;
      bool valid = true;
      for (size_t k = 0; k < n; ++k)
      {
        const ConvexCount& c = original_[k];
        double shift = 0;
        for (const auto& [r, a] : rowsOf[k])
          shift += lambda[r] * double(a);
        const bool open = c.upper >= ConvexCount::unbounded;
        if (open && c.slopeAbove + shift < 0) // as attempt() refuses it
          valid = false;
        const long long top = open ? c.breaks.back() + 100 : c.upper;
        long long arg = c.lower;
        double least = c.cost(arg) + shift * double(arg);
        const auto consider = [&](long long m)
        {
          const double v = c.cost(m) + shift * double(m);
          if (v < least - tie)
          {
            least = v;
            arg = m;
          }
        };
        for (const long long b : c.breaks)
          if (b <= top)
            consider(b);
        consider(top);
        at[k] = arg;
        bound += least;
      }
      if (valid && bound > bestBound)
      {
        bestBound = bound;
        best = lambda;
      }
      double norm = 0;
      for (size_t r = 0; r < rows_.size(); ++r)
      {
        residual[r] = 0;
        for (const auto& [k, a] : rows_[r])
          residual[r] += double(a * at[size_t(k)]);
        norm += residual[r] * residual[r];
      }
      if (norm == 0)
        break; // the least-cost points satisfy the rows: λ is optimal
      const double step = shiftStep / std::sqrt(double(t + 1)) / std::sqrt(norm);
      for (size_t r = 0; r < rows_.size(); ++r)
        lambda[r] += step * residual[r];
    }
    std::vector<ConvexCount> shifted = original_;
    for (size_t k = 0; k < n; ++k)
    {
      double shift = 0;
      for (const auto& [r, a] : rowsOf[k])
        shift += best[r] * double(a);
      ConvexCount& c = shifted[k];
      for (size_t i = 0; i < c.breaks.size(); ++i)
        c.values[i] += shift * double(c.breaks[i]);
      c.slopeAbove += shift;
    }
    return shifted;
  }

  /// The least cost of count k within [lo, hi]: at its cheapest count clamped (convex).
  double least(size_t k, long long lo, long long hi) const
  {
    return counts_[k].cost(std::clamp(cheapest_[k], lo, hi));
  }

  /// Narrows the bounds through the rows (a x_k = -Σ_{j != k} a_j x_j); false when some bounds
  /// cross. A row's sums are taken once per row and pass, so a bound narrowed within it tightens
  /// the others of its row only at the next pass: looser, still valid. A few passes only:
  /// bounds can creep by one a pass along a cycle of rows (x = y + z, y = x + w) all the way to
  /// the open bound; branching does the rest.
  bool propagate(std::vector<long long>& lo, std::vector<long long>& hi) const
  {
    for (int pass = 0, changed = 1; changed && pass < propagationPasses; ++pass)
    {
      changed = 0;
      for (const CountRow& row : rows_)
      {
        // The row's least and greatest sums, their open (infinite) terms counted apart.
        long long least = 0, greatest = 0;
        int openBelow = 0, openAbove = 0;
        for (const auto& [k, a] : row)
        {
          const bool open = hi[k] >= infinite;
          if (a > 0)
          {
            least += a * lo[k];
            if (open)
              ++openAbove;
            else
              greatest += a * hi[k];
          }
          else
          {
            greatest += a * lo[k];
            if (open)
              ++openBelow;
            else
              least += a * hi[k];
          }
        }
        for (const auto& [k, a] : row)
        {
          const bool open = hi[k] >= infinite;
          // The rest's sum (the row without term k): [restLeast, restGreatest], a side open
          // when an open term other than k is in it.
          long long restLeast = least, restGreatest = greatest;
          bool leastOpen = openBelow > 0, greatestOpen = openAbove > 0;
          if (a > 0)
          {
            restLeast -= a * lo[k];
            if (open)
              greatestOpen = openAbove > 1;
            else
              restGreatest -= a * hi[k];
          }
          else
          {
            restGreatest -= a * lo[k];
            if (open)
              leastOpen = openBelow > 1;
            else
              restLeast -= a * hi[k];
          }
          // a x_k in [-restGreatest, -restLeast].
          long long newLo = lo[k], newHi = hi[k];
          if (a > 0)
          {
            if (!greatestOpen)
              newLo = std::max(newLo, ceilDivision(-restGreatest, a));
            if (!leastOpen)
              newHi = std::min(newHi, floorDivision(-restLeast, a));
          }
          else
          {
            if (!leastOpen)
              newLo = std::max(newLo, ceilDivision(-restLeast, a));
            if (!greatestOpen)
              newHi = std::min(newHi, floorDivision(-restGreatest, a));
          }
          if (newLo > newHi)
            return false;
          if (newLo != lo[k] || newHi != hi[k])
          {
            lo[k] = newLo;
            hi[k] = newHi;
            changed = 1;
          }
        }
      }
    }
    return true;
  }

  void node(std::vector<long long> lo, std::vector<long long> hi)
  {
    if (++nodes_ > limit_)
    {
      aborted_ = true;
      return;
    }
    if (!propagate(lo, hi))
      return;
    double bound = 0;
    for (size_t k = 0; k < counts_.size(); ++k)
      bound += least(k, lo[k], hi[k]);
    if (!best_.empty() && bound >= bestObjective_ - tie)
      return;
    // Branch on the count whose cost rises most from its cheapest value to the next within its
    // bounds (the first on ties): fixing it first decides most of the bound.
    size_t branch = counts_.size();
    double steepest = -1;
    for (size_t k = 0; k < counts_.size(); ++k)
      if (lo[k] < hi[k])
      {
        const long long c = std::clamp(cheapest_[k], lo[k], hi[k]);
        const double base = counts_[k].cost(c);
        double rise = std::numeric_limits<double>::infinity();
        if (c > lo[k])
          rise = std::min(rise, counts_[k].cost(c - 1) - base);
        if (c < hi[k])
          rise = std::min(rise, counts_[k].cost(c + 1) - base);
        if (rise > steepest + tie)
        {
          steepest = rise;
          branch = k;
        }
      }
    if (branch == counts_.size())
    {
      // Every count fixed: kept if the rows hold (the propagation's last pass may have fixed
      // counts after their rows were passed).
      for (const CountRow& row : rows_)
      {
        long long sum = 0;
        for (const auto& [j, a] : row)
          sum += a * lo[j];
        if (sum != 0)
          return;
      }
      best_ = lo;
      bestObjective_ = bound;
      return;
    }
    // Three children: the count at its cheapest value c within its bounds, then the ranges below
    // and above c (the cheaper first, below on ties), so that propagation cuts a whole range.
    const size_t k = branch;
    const long long c = std::clamp(cheapest_[k], lo[k], hi[k]);
    const ConvexCount& count = counts_[k];
    const auto child = [&](long long from, long long to)
    {
      if (from > to || aborted_)
        return;
      std::vector<long long> childLo = lo, childHi = hi;
      childLo[k] = from;
      childHi[k] = to;
      node(std::move(childLo), std::move(childHi));
    };
    child(c, c);
    const bool belowFirst =
      c > lo[k] && (c == hi[k] || count.cost(c - 1) <= count.cost(c + 1) + tie);
    if (belowFirst)
    {
      child(lo[k], c - 1);
      child(c + 1, hi[k]);
    }
    else
    {
      child(c + 1, hi[k]);
      child(lo[k], c - 1);
    }
  }

  const std::vector<ConvexCount>& original_;
  std::vector<ConvexCount> counts_; ///< the costs the search minimises (shiftedCosts)
  const std::vector<CountRow>& rows_;
  long long limit_;
  std::vector<long long> cheapest_;
  long long nodes_ = 0;
  bool aborted_ = false;
  std::vector<long long> best_;
  double bestObjective_ = 0;
};

} // namespace

//------------------------------------------------------------------------------
MipStatus searchCounts(const std::vector<ConvexCount>& counts,
  const std::vector<CountRow>& rows,
  long long nodeLimit,
  std::vector<long long>& values,
  double& objective)
{
  return Search(counts, rows, nodeLimit).run(values, objective);
}

} // namespace ql
