// Engine 1 of P1 (DESIGN §5): best-first branch-and-bound whose bound is LEMON's minimum-weight
// perfect matching (MinCostMatching), optionally with Lagrangian multipliers on the conflict
// pairs found so far; branches on a violated conflict (or no-good row) reported by the oracle.

#include "Common/Assert.h"
#include "Matching/CliqueCover.h"
#include "Matching/MatchingCheck.h"
#include "Matching/MatchingEngines.h"
#include "Matching/MinCostMatching.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace ql
{
namespace detail
{
namespace
{

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// x_e = 0 (forbid) or x_e = 1 (force) on the way from the root to a tree node.
struct Decision
{
  int edge;
  bool forced;
};

struct TreeNode
{
  int parent = -1;
  std::vector<Decision> decisions; ///< added relative to the parent
  double bound = -kInfinity;       ///< valid lower bound of the node's region
  int depth = 0;
};

struct QueueEntry
{
  double bound;
  int depth;
  int id;
};

/// Best-first; among equal bounds the deeper node (closer to a leaf), then the older one.
struct PopsLater
{
  bool operator()(const QueueEntry& a, const QueueEntry& b) const
  {
    if (a.bound != b.bound)
    {
      return a.bound > b.bound;
    }
    if (a.depth != b.depth)
    {
      return a.depth < b.depth;
    }
    return a.id > b.id;
  }
};

class BranchAndBound
{
public:
  BranchAndBound(const MatchingProblem& problem,
    const MatchingOptions& options,
    const Deadline& deadline,
    ConflictStore& conflicts,
    SharedIncumbent* shared = nullptr)
    : problem_(problem)
    , options_(options)
    , deadline_(deadline)
    , shared_(shared)
    , matcher_(problem, options.virtualNodeGadget)
    , conflicts_(conflicts)
    , incident_(problem.numberOfNodes)
  {
    const int numberOfEdges = static_cast<int>(problem.edges.size());
    weight_.resize(numberOfEdges);
    integral_ = true;
    for (int e = 0; e < numberOfEdges; ++e)
    {
      const MatchingEdge& edge = problem.edges[e];
      weight_[e] = edge.weight;
      integral_ = integral_ && std::abs(edge.weight - std::round(edge.weight)) <= 1e-9;
      incident_[edge.u].push_back(e);
      incident_[edge.v].push_back(e);
    }
    cost_ = weight_;
    for (const std::vector<int>& row : problem.noGoods)
    {
      std::vector<int> sorted = row;
      std::sort(sorted.begin(), sorted.end());
      noGoods_.push_back(sorted);
    }
    selectedMask_.assign(numberOfEdges, 0);
    rootAllowed_.assign(numberOfEdges, 1);
  }

  /// Out of time, or the search beside this one has finished.
  bool mustStop() const
  {
    return deadline_.expired() || (shared_ != nullptr && shared_->stopRequested()) ||
      (maximumMatchings_ >= 0 && solves_ >= maximumMatchings_);
  }

  /// mustStop, or the node budget (MatchingOptions::maxNodes) is spent.
  bool mustStopAt(int nodesSolved) const
  {
    return mustStop() || (options_.maxNodes > 0 && nodesSolved >= options_.maxNodes);
  }

  /// A work budget: stop after this many matchings (< 0: none).
  void setMaximumMatchings(long long maximum) { maximumMatchings_ = maximum; }

  /// Seeds the incumbent (B, or better).
  void setIncumbent(const Incumbent& incumbent) { best_ = incumbent; }
  const Incumbent& incumbent() const { return best_; }
  long long solves() const { return solves_; }
  int numberOfRows() const { return static_cast<int>(rows_.size()); }

  //----------------------------------------------------------------------------------------------
  /// The root relaxation (λ = 0) and a dive from it. Returns false if the root is infeasible.
  bool root(double& rootBound)
  {
    const std::vector<char> allowed = rootAllowed_;
    std::vector<int> x;
    double value = 0.0;
    if (!relax(allowed, x, value))
    {
      return false;
    }
    rootBound = value;
    rootSelection_ = x;
    dive(allowed, x);
    return true;
  }

  //----------------------------------------------------------------------------------------------
  /// The rows the multipliers live on: clique rows Σ_{e∈K} x_e <= 1 covering the conflict pairs
  /// (DESIGN §5), all of them when the problem lists them (`allConflicts`, which also become
  /// known partners for the tree), else those found so far. A clique row is far tighter than its
  /// pairs: the Lagrangian dual is then the LP over the perfect-matching polytope and the cliques.
  void buildRows()
  {
    if (problem_.allConflicts)
    {
      conflicts_.add(problem_.allConflicts());
      allConflictsKnown_ = true;
    }
    rows_ = coverConflictsByCliques(problem_, conflicts_.pairs());
  }

  //----------------------------------------------------------------------------------------------
  /// Subgradient ascent (Polyak steps towards the incumbent) on the Lagrangian dual of the clique
  /// rows; keeps the best multipliers in cost_ and dives from the Lagrangian solutions now and
  /// then (their costs steer away from conflicts). Returns the best Lagrangian bound.
  double subgradient(double startBound, double timeShare, int maximumIterations)
  {
    const double stopAt = deadline_.elapsed() + timeShare * std::max(0.0, deadline_.remaining());
    const std::vector<char> allowed = rootAllowed_;
    const int numberOfRows = static_cast<int>(rows_.size());
    std::vector<double> lambda(numberOfRows, 0.0);
    std::vector<double> bestLambda = lambda;
    double bestBound = startBound;
    double theta = 2.0;
    int sinceImprovement = 0;
    std::vector<int> x;
    std::vector<double> g(numberOfRows, 0.0);
    for (int iteration = 0; iteration < maximumIterations && theta > 1e-4; ++iteration)
    {
      if (mustStop() || deadline_.elapsed() > stopAt || prunable(bestBound))
      {
        break;
      }
      setCosts(lambda);
      double value = 0.0;
      if (!relax(allowed, x, value))
      {
        break;
      }
      const double bound = value - lambdaSum_;
      if (bound > bestBound + 1e-9 * std::max(1.0, std::abs(bestBound)))
      {
        bestBound = bound;
        bestLambda = lambda;
        sinceImprovement = 0;
      }
      else if (++sinceImprovement >= 10)
      {
        theta *= 0.5;
        sinceImprovement = 0;
      }
      if (iteration % 10 == 9)
      {
        dive(allowed, x);
      }
      // Subgradient g_K = Σ_{e∈K} x_e - 1.
      markSelection(x, true);
      double normSquared = 0.0;
      for (int r = 0; r < numberOfRows; ++r)
      {
        double sum = -1.0;
        for (int e : rows_[r])
        {
          sum += selectedMask_[e];
        }
        g[r] = sum;
        if (sum > 0.0 || lambda[r] > 0.0)
        {
          normSquared += sum * sum;
        }
      }
      markSelection(x, false);
      const double gapToClose = best_.objective - bound;
      if (normSquared == 0.0 || gapToClose <= 0.0)
      {
        break;
      }
      const double step = theta * gapToClose / normSquared;
      for (int r = 0; r < numberOfRows; ++r)
      {
        lambda[r] = std::max(0.0, lambda[r] + step * g[r]);
      }
    }
    setCosts(bestLambda);
    return bestBound;
  }

  //----------------------------------------------------------------------------------------------
  /// Reduced-cost fixing at the root: with the current multipliers, the matching's LP dual gives
  /// every edge e a bound L + rc_e on any solution that selects it (MinCostMatching::solve); an
  /// edge whose bound cannot beat the incumbent is 0 in every better solution and leaves the
  /// problem for the tree (and for CBC beside it). Edges of the incumbent stay. Returns how many
  /// edges were fixed by this call.
  int fixByReducedCosts()
  {
    std::vector<int> x;
    std::vector<double> reducedCost;
    double value = 0.0;
    ++solves_;
    if (!matcher_.solve(cost_, rootAllowed_, x, value, &reducedCost))
    {
      return 0;
    }
    const double bound = value - lambdaSum_;
    // LEMON's duals are floating point: keep a margin far above their error.
    const double tolerance = 1e-6 * std::max(1.0, std::abs(bound));
    markSelection(best_.edges, true);
    int fixed = 0;
    for (int e = 0; e < static_cast<int>(rootAllowed_.size()); ++e)
    {
      const double withEdge = bound + reducedCost[e] - tolerance;
      if (rootAllowed_[e] && !selectedMask_[e] && prunable(withEdge))
      {
        rootAllowed_[e] = 0;
        fixedBound_ = std::min(fixedBound_, withEdge);
        ++fixed;
      }
    }
    markSelection(best_.edges, false);
    fixedCount_ += fixed;
    return fixed;
  }

  /// Edges still allowed after reduced-cost fixing, and a lower bound on every solution that
  /// selects a fixed one (+infinity when none is fixed).
  const std::vector<char>& rootAllowed() const { return rootAllowed_; }
  double fixedBound() const { return fixedBound_; }
  int fixedCount() const { return fixedCount_; }

  //----------------------------------------------------------------------------------------------
  /// The tree search. Returns true when it finished (optimal), false on the time limit; `bound` is
  /// the best lower bound proven.
  bool search(double rootBound, double& bound, int& nodesSolved)
  {
    std::vector<TreeNode> tree(1);
    tree[0].bound = rootBound;
    std::priority_queue<QueueEntry, std::vector<QueueEntry>, PopsLater> open;
    open.push({ rootBound, 0, 0 });
    std::vector<char> allowed;
    std::vector<int> x;
    nodesSolved = 0;
    while (!open.empty())
    {
      if (prunable(open.top().bound))
      {
        open = decltype(open)(); // best-first: every other open node is at least as bad
        break;
      }
      if (shared_ != nullptr)
      {
        shared_->fetchBetter(best_.objective, best_);
        if (prunable(open.top().bound))
        {
          continue; // the loop's first test empties the queue
        }
      }
      if (mustStopAt(nodesSolved))
      {
        bound = std::min(open.top().bound, best_.objective);
        return false;
      }
      const QueueEntry entry = open.top();
      open.pop();
      ++nodesSolved;
      std::vector<std::vector<int>> violated;
      double nodeBound = entry.bound;
      if (!evaluate(tree, entry.id, allowed, x, nodeBound, violated))
      {
        continue; // infeasible, pruned, or solved
      }
      if (nodesSolved % 64 == 0)
      {
        dive(allowed, x);
        if (prunable(nodeBound))
        {
          continue;
        }
      }
      // Branch on the violated set containing the edge in most violated sets: child i forces
      // the set's first i edges and forbids edge i (a partition of the node's region).
      std::vector<int> count(problem_.edges.size(), 0);
      for (const std::vector<int>& set : violated)
      {
        for (int e : set)
        {
          ++count[e];
        }
      }
      int chosen = 0;
      int chosenScore = -1;
      for (int i = 0; i < static_cast<int>(violated.size()); ++i)
      {
        int score = 0;
        for (int e : violated[i])
        {
          score = std::max(score, count[e]);
        }
        if (score > chosenScore)
        {
          chosen = i;
          chosenScore = score;
        }
      }
      std::vector<int> set = violated[chosen];
      std::stable_sort(set.begin(),
        set.end(),
        [&](int a, int b)
        { return count[a] != count[b] ? count[a] > count[b] : weight_[a] > weight_[b]; });
      for (std::size_t i = 0; i < set.size(); ++i)
      {
        TreeNode child;
        child.parent = entry.id;
        child.depth = tree[entry.id].depth + 1;
        child.bound = nodeBound;
        for (std::size_t j = 0; j < i; ++j)
        {
          child.decisions.push_back({ set[j], true });
        }
        child.decisions.push_back({ set[i], false });
        tree.push_back(std::move(child));
        open.push({ nodeBound, tree.back().depth, static_cast<int>(tree.size()) - 1 });
      }
      tree[entry.id].decisions.shrink_to_fit();
    }
    bound = best_.objective;
    return true;
  }

  //----------------------------------------------------------------------------------------------
  /// Prune test: can a region with this lower bound still hold a strictly better solution (by
  /// more than the relative gap, or by at least 1 when every weight is an integer)?
  bool prunable(double bound) const
  {
    const double scale = std::max(1.0, std::abs(best_.objective));
    const double slack =
      std::max(options_.relativeGap * scale, integral_ ? 1.0 - 1e-6 : 1e-9 * scale);
    return bound >= best_.objective - slack;
  }

  bool integral() const { return integral_; }
  const std::vector<int>& rootSelection() const { return rootSelection_; }

private:
  //----------------------------------------------------------------------------------------------
  void setCosts(const std::vector<double>& lambda)
  {
    cost_ = weight_;
    lambdaSum_ = 0.0;
    for (int r = 0; r < static_cast<int>(lambda.size()); ++r)
    {
      if (lambda[r] > 0.0)
      {
        for (int e : rows_[r])
        {
          cost_[e] += lambda[r];
        }
        lambdaSum_ += lambda[r];
      }
    }
  }

  //----------------------------------------------------------------------------------------------
  bool relax(const std::vector<char>& allowed, std::vector<int>& x, double& value)
  {
    ++solves_;
    return matcher_.solve(cost_, allowed, x, value);
  }

  //----------------------------------------------------------------------------------------------
  void markSelection(const std::vector<int>& x, bool on)
  {
    for (int e : x)
    {
      selectedMask_[e] = on ? 1 : 0;
    }
  }

  //----------------------------------------------------------------------------------------------
  /// Conflicting pairs (recorded in the store) and fully selected no-good rows of `x`.
  std::vector<std::vector<int>> violations(const std::vector<int>& x)
  {
    std::vector<std::vector<int>> violated;
    if (allConflictsKnown_)
    {
      // Every pair is in the store: read the violated ones off the partner lists (the oracle's
      // answer, without its geometry).
      markSelection(x, true);
      for (int e : x)
      {
        for (int f : conflicts_.partners(e))
        {
          if (f > e && selectedMask_[f])
          {
            violated.push_back({ e, f });
          }
        }
      }
      markSelection(x, false);
    }
    else
    {
      const ConflictPairs pairs = problem_.conflictsAmong(x);
      conflicts_.add(pairs);
      for (const auto& [e, f] : pairs)
      {
        violated.push_back({ std::min(e, f), std::max(e, f) });
      }
    }
    if (!noGoods_.empty())
    {
      markSelection(x, true);
      for (const std::vector<int>& row : noGoods_)
      {
        if (std::all_of(row.begin(), row.end(), [&](int e) { return selectedMask_[e] != 0; }))
        {
          violated.push_back(row);
        }
      }
      markSelection(x, false);
    }
    std::sort(violated.begin(), violated.end());
    violated.erase(std::unique(violated.begin(), violated.end()), violated.end());
    return violated;
  }

  //----------------------------------------------------------------------------------------------
  void offer(const std::vector<int>& x)
  {
    const double objective = matchingWeight(problem_, x);
    if (objective < best_.objective)
    {
      best_.edges = x;
      best_.objective = objective;
      deadline_.note(objective, -kInfinity);
      if (shared_ != nullptr)
      {
        shared_->offer(best_);
      }
    }
  }

  //----------------------------------------------------------------------------------------------
  /// Dive: in every violated set forbid its heaviest edge outside B, and re-solve, until
  /// conflict-free or unable to beat the incumbent. B is conflict-free, so every violated set has
  /// an edge outside B, B stays allowed, and a dive from the root always ends feasible.
  void dive(std::vector<char> allowed, std::vector<int> x)
  {
    for (int step = 0; step < 1000 && !mustStop(); ++step)
    {
      const std::vector<std::vector<int>> violated = violations(x);
      if (violated.empty())
      {
        offer(x);
        return;
      }
      for (const std::vector<int>& set : violated)
      {
        if (std::all_of(set.begin(), set.end(), [&](int e) { return allowed[e] != 0; }))
        {
          int heaviest = -1;
          for (int e : set)
          {
            const bool better = heaviest < 0 ||
              (problem_.edges[heaviest].inBaseComplex && !problem_.edges[e].inBaseComplex) ||
              (problem_.edges[heaviest].inBaseComplex == problem_.edges[e].inBaseComplex &&
                weight_[e] > weight_[heaviest]);
            heaviest = better ? e : heaviest;
          }
          allowed[heaviest] = 0;
        }
      }
      double value = 0.0;
      if (!relax(allowed, x, value) || prunable(value - lambdaSum_))
      {
        return;
      }
    }
  }

  //----------------------------------------------------------------------------------------------
  /// Allowed edges of a tree node: its decisions, plus what a forced edge excludes (other edges
  /// at its ends, its known conflict partners, the last free edge of a no-good row). Returns
  /// false when the decisions contradict each other.
  bool buildAllowed(const std::vector<TreeNode>& tree, int id, std::vector<char>& allowed)
  {
    allowed = rootAllowed_;
    std::vector<int> forced;
    for (int node = id; node >= 0; node = tree[node].parent)
    {
      for (const Decision& decision : tree[node].decisions)
      {
        if (decision.forced)
        {
          forced.push_back(decision.edge);
        }
        else
        {
          allowed[decision.edge] = 0;
        }
      }
    }
    std::vector<char>& isForced = selectedMask_; // borrowed, reset before returning
    for (int e : forced)
    {
      isForced[e] = 1;
    }
    bool consistent = true;
    auto exclude = [&](int f)
    {
      if (isForced[f])
      {
        consistent = false;
      }
      allowed[f] = 0;
    };
    for (int e : forced)
    {
      if (!allowed[e])
      {
        consistent = false;
      }
      const MatchingEdge& edge = problem_.edges[e];
      for (int end : { edge.u, edge.v })
      {
        for (int f : incident_[end])
        {
          if (f != e)
          {
            exclude(f);
          }
        }
      }
      for (int f : conflicts_.partners(e))
      {
        exclude(f);
      }
    }
    if (!forced.empty())
    {
      for (const std::vector<int>& row : noGoods_)
      {
        int free = -1;
        int freeCount = 0;
        for (int e : row)
        {
          if (!isForced[e])
          {
            free = e;
            ++freeCount;
          }
        }
        if (freeCount == 0)
        {
          consistent = false;
        }
        else if (freeCount == 1)
        {
          allowed[free] = 0;
        }
      }
    }
    for (int e : forced)
    {
      isForced[e] = 0;
    }
    return consistent;
  }

  //----------------------------------------------------------------------------------------------
  /// Solves a node. Returns true when it must be branched, with `violated` non-empty, `x` the
  /// relaxed selection and `bound` its (tightened) lower bound; false when the node is done.
  bool evaluate(const std::vector<TreeNode>& tree,
    int id,
    std::vector<char>& allowed,
    std::vector<int>& x,
    double& bound,
    std::vector<std::vector<int>>& violated)
  {
    if (!buildAllowed(tree, id, allowed))
    {
      return false;
    }
    double value = 0.0;
    if (!relax(allowed, x, value))
    {
      return false;
    }
    bound = std::max(bound, value - lambdaSum_);
    if (prunable(bound))
    {
      return false;
    }
    violated = violations(x);
    if (!violated.empty())
    {
      return true;
    }
    offer(x);
    if (lambdaSum_ == 0.0 || prunable(bound))
    {
      return false; // the relaxation's optimum is feasible (and, with multipliers, tight)
    }
    // Feasible but without complementary slackness: fall back to the plain weights.
    const std::vector<double> lagrangianCost = cost_;
    const double lagrangianSum = lambdaSum_;
    cost_ = weight_;
    lambdaSum_ = 0.0;
    const bool feasible = relax(allowed, x, value);
    cost_ = lagrangianCost;
    lambdaSum_ = lagrangianSum;
    if (!feasible)
    {
      return false;
    }
    bound = std::max(bound, value);
    if (prunable(bound))
    {
      return false;
    }
    violated = violations(x);
    if (violated.empty())
    {
      offer(x);
      return false;
    }
    return true;
  }

  const MatchingProblem& problem_;
  const MatchingOptions& options_;
  const Deadline& deadline_;
  SharedIncumbent* shared_;
  MinCostMatching matcher_;
  ConflictStore& conflicts_;
  std::vector<std::vector<int>> incident_;
  std::vector<std::vector<int>> noGoods_;
  std::vector<double> weight_;
  std::vector<std::vector<int>> rows_; ///< clique rows carrying the multipliers
  std::vector<double> cost_;           ///< weight + Lagrangian multipliers of the rows at each edge
  double lambdaSum_ = 0.0;             ///< Σ multipliers: subtracted from the matching value
  std::vector<char> selectedMask_;
  std::vector<char> rootAllowed_; ///< edges not fixed to 0 by fixByReducedCosts
  double fixedBound_ = kInfinity; ///< lower bound of every solution using a fixed edge
  int fixedCount_ = 0;
  std::vector<int> rootSelection_;
  bool integral_ = true;
  bool allConflictsKnown_ = false; ///< the store holds every pair: no oracle calls needed
  Incumbent best_;
  long long solves_ = 0;
  long long maximumMatchings_ = -1;
};

//------------------------------------------------------------------------------------------------
double roundBound(double bound, bool integral)
{
  return integral ? std::ceil(bound - 1e-6) : bound;
}

} // namespace

//------------------------------------------------------------------------------------------------
Incumbent diveForIncumbent(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  const Incumbent& start,
  ConflictStore& conflicts,
  double& rootBound)
{
  BranchAndBound search(problem, options, deadline, conflicts);
  search.setIncumbent(start);
  rootBound = -kInfinity;
  if (search.root(rootBound))
  {
    rootBound = roundBound(rootBound, search.integral());
    deadline.note(search.incumbent().objective, rootBound);
  }
  return search.incumbent();
}

//------------------------------------------------------------------------------------------------
Incumbent baseComplexIncumbent(const MatchingProblem& problem)
{
  Incumbent base;
  base.edges = baseComplexEdges(problem);
  base.objective = matchingWeight(problem, base.edges);
  return base;
}

namespace
{

/// What the root of solveByBranchAndBound found, for the result's bound and message.
struct RootFigures
{
  double conflictFreeBound = -kInfinity; ///< the matching relaxation's, before multipliers
  double lagrangianBound = -kInfinity;   ///< after the subgradient rounds
  double incumbent = kInfinity;          ///< after the root's dive
  double seconds = 0.0;
  bool hopeless = false; ///< the dive ended far above the bound: CBC takes over at once
};

/// The root: its relaxation and dive, the Lagrangian multipliers and the reduced-cost fixing,
/// and the matching budget the tree keeps after it (none when hopeless, a share when far from
/// a proof). `bound`: the root's lower bound.
RootFigures solveRoot(BranchAndBound& search,
  const MatchingOptions& options,
  const Deadline& deadline,
  SharedIncumbent* shared,
  long long maximumMatchings,
  double& bound)
{
  RootFigures root;
  bound = -kInfinity;
  if (!search.root(bound))
  {
    // B is a perfect matching, so this is a broken invariant of the matching oracle.
    QL_ASSERT(false, "the conflict-free relaxation is infeasible although B is a matching");
  }
  if (shared != nullptr)
  {
    shared->markRootDone(bound);
  }
  root.conflictFreeBound = bound;
  deadline.note(search.incumbent().objective, roundBound(bound, search.integral()));
  root.incumbent = search.incumbent().objective;
  root.hopeless = maximumMatchings >= 0 &&
    root.incumbent - root.conflictFreeBound >
      options.hopelessRootGap * std::max(1.0, std::abs(root.incumbent));
  if (root.hopeless)
  {
    // The root dive ended far above the conflict-free bound: the multipliers and the tree would
    // spend the budget for nothing; CBC takes over at once (MatchingOptions::hopelessRootGap).
    // The clique rows are still built: their count steers CBC's model.
    search.setMaximumMatchings(search.solves());
  }
  if (options.lagrangianBounds && !search.prunable(bound))
  {
    search.buildRows();
    bound = std::max(bound, search.subgradient(bound, 0.2, 300));
  }
  root.lagrangianBound = bound;
  deadline.note(search.incumbent().objective, roundBound(bound, search.integral()));
  if (options.reducedCostFixing && !search.prunable(bound))
  {
    search.fixByReducedCosts();
  }
  root.seconds = deadline.elapsed();
  const double rootGap =
    (search.incumbent().objective - bound) / std::max(1.0, std::abs(search.incumbent().objective));
  if (maximumMatchings >= 0 && !root.hopeless && rootGap > options.poorStartGap)
  {
    // Far from a proof: most of the budget would be spent for nothing (MatchingOptions).
    search.setMaximumMatchings(
      static_cast<long long>(options.poorRootBudgetShare * static_cast<double>(maximumMatchings)));
  }
  return root;
}

/// The lower bound the tree proves: with `finished`, the objective less the pruning's
/// relativeGap (but no less than the conflict-free bound); else the open nodes' `bound` and the
/// bound of the fixed edges' region.
double treeLowerBound(const BranchAndBound& search,
  const MatchingOptions& options,
  const RootFigures& root,
  bool finished,
  double bound)
{
  const Incumbent& best = search.incumbent();
  if (!finished)
  {
    return roundBound(std::min({ bound, search.fixedBound(), best.objective }), search.integral());
  }
  // Pruning allowed `relativeGap`: the bound is then only that close to the objective. A node
  // pruned when the incumbent was o >= objective had bound >= o - gap·max(1, |o|), which is
  // >= objective - gap·max(1, |objective|) whatever the signs.
  const double scale = std::max(1.0, std::abs(best.objective));
  const double proven = std::max(roundBound(root.conflictFreeBound, search.integral()),
    best.objective - options.relativeGap * scale);
  return std::min(proven, best.objective);
}

/// The result's message: why the tree stopped and its figures.
std::string treeMessage(const BranchAndBound& search,
  const MatchingOptions& options,
  const RootFigures& root,
  const ConflictStore& conflicts,
  long long maximumMatchings,
  bool finished,
  int nodes)
{
  std::ostringstream message;
  const bool nodeBudgetSpent = options.maxNodes > 0 && nodes >= options.maxNodes;
  const bool matchingBudgetSpent = maximumMatchings >= 0 && search.solves() >= maximumMatchings;
  message << (finished                 ? "optimal"
                 : nodeBudgetSpent     ? "node limit"
                 : matchingBudgetSpent ? "matching budget spent"
                                       : "time limit")
          << " after " << nodes << " nodes, " << search.solves() << " matchings, "
          << conflicts.size() << " conflict pairs found; conflict-free bound "
          << root.conflictFreeBound << ", Lagrangian bound " << root.lagrangianBound << " on "
          << search.numberOfRows() << " clique rows after " << root.seconds << " s, "
          << search.fixedCount() << " edges fixed by reduced costs; root incumbent "
          << root.incumbent;
  return message.str();
}

} // namespace

//------------------------------------------------------------------------------------------------
MatchingResult solveByBranchAndBound(const MatchingProblem& problem,
  const MatchingOptions& options,
  const Deadline& deadline,
  SharedIncumbent* shared,
  long long maximumMatchings,
  EdgeFixings* fixings)
{
  MatchingResult result;
  ConflictStore conflicts(static_cast<int>(problem.edges.size()));
  BranchAndBound search(problem, options, deadline, conflicts, shared);
  search.setMaximumMatchings(maximumMatchings);
  const Incumbent base = baseComplexIncumbent(problem);
  search.setIncumbent(base);
  result.baseComplexObjective = base.objective;
  deadline.note(base.objective, -kInfinity);

  double bound = -kInfinity;
  const RootFigures root = solveRoot(search, options, deadline, shared, maximumMatchings, bound);
  int nodes = 0;
  const bool finished = search.search(bound, bound, nodes);
  if (fixings != nullptr)
  {
    // For the search that takes over: fix again against the tree's final incumbent.
    if (!finished && options.reducedCostFixing && !deadline.expired())
    {
      search.fixByReducedCosts();
    }
    fixings->allowed = search.rootAllowed();
    fixings->bound = roundBound(search.fixedBound(), search.integral());
  }

  const Incumbent& best = search.incumbent();
  result.selectedEdges = best.edges;
  result.objective = best.objective;
  result.lowerBound = treeLowerBound(search, options, root, finished, bound);
  deadline.note(result.objective, result.lowerBound);
  result.status = finished ? SolveStatus::Optimal : SolveStatus::TimeLimit;
  // The rows that carried multipliers (clique rows), else the pairs the tree branched on.
  result.conflictRowsUsed = search.numberOfRows() > 0 ? search.numberOfRows() : conflicts.size();
  result.conflictPairsFound = conflicts.size();
  result.iterations = nodes;
  result.message = treeMessage(search, options, root, conflicts, maximumMatchings, finished, nodes);
  return result;
}

} // namespace detail
} // namespace ql
