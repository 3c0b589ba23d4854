#include "Matching/ConstrainedMatching.h"

#include "Common/Assert.h"
#include "Common/UnionFind.h"
#include "Matching/MatchingCheck.h"
#include "Matching/MatchingEngines.h"
#include "Matching/MatchingProbing.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

namespace ql
{

//------------------------------------------------------------------------------------------------
const char* toString(SolveStatus status)
{
  switch (status)
  {
    case SolveStatus::Optimal:
      return "Optimal";
    case SolveStatus::TimeLimit:
      return "TimeLimit";
    case SolveStatus::Aborted:
      return "Aborted";
    case SolveStatus::Infeasible:
      return "Infeasible";
    case SolveStatus::Failed:
      return "Failed";
  }
  return "Unknown";
}

//------------------------------------------------------------------------------------------------
const char* toString(SolverStrategy strategy)
{
  switch (strategy)
  {
    case SolverStrategy::LemonBranchAndBound:
      return "LemonBranchAndBound";
    case SolverStrategy::CbcLazyCliques:
      return "CbcLazyCliques";
    case SolverStrategy::CbcAllPairs:
      return "CbcAllPairs";
  }
  return "Unknown";
}

namespace detail
{

//------------------------------------------------------------------------------------------------
std::vector<std::vector<int>> partnerLists(const ConflictPairs& pairs, std::size_t numberOfEdges)
{
  std::vector<std::vector<int>> partners(numberOfEdges);
  for (const auto& [e, f] : pairs)
  {
    partners[e].push_back(f);
    partners[f].push_back(e);
  }
  return partners;
}

//------------------------------------------------------------------------------------------------
void attachPairOracles(const std::shared_ptr<ConflictPairs>& pairs, MatchingProblem& sub)
{
  auto partners =
    std::make_shared<std::vector<std::vector<int>>>(partnerLists(*pairs, sub.edges.size()));
  sub.conflictsAmong = [partners](const std::vector<int>& selected)
  {
    std::vector<char> isSelected(partners->size(), 0);
    for (int e : selected)
    {
      isSelected[e] = 1;
    }
    ConflictPairs found;
    for (int e : selected)
    {
      for (int f : (*partners)[e])
      {
        if (f > e && isSelected[f])
        {
          found.emplace_back(e, f);
        }
      }
    }
    std::sort(found.begin(), found.end());
    return found;
  };
  const std::shared_ptr<const ConflictPairs> all = pairs;
  sub.allConflicts = [all]() { return *all; };
}

} // namespace detail

namespace
{

/// One connected component of the union of the matching graph and the conflict graph (two
/// conflicting edges join their nodes; a no-good row joins all its edges' nodes): P1 separates
/// into one independent program per component, whose optima add up.
struct Component
{
  std::vector<int> edges; ///< global edge ids, increasing: local edge i is edges[i]
  MatchingProblem problem;
};

//------------------------------------------------------------------------------------------------
/// The edges of each component (joined by shared nodes, conflicts and no-good rows), in order of
/// their first edge; the components' problems are still empty.
std::vector<Component> groupEdgesByComponent(const MatchingProblem& problem,
  const ConflictPairs& pairs)
{
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  UnionFind nodes(problem.numberOfNodes);
  for (const MatchingEdge& edge : problem.edges)
  {
    nodes.unite(edge.u, edge.v);
  }
  for (const auto& [e, f] : pairs)
  {
    nodes.unite(problem.edges[e].u, problem.edges[f].u);
  }
  for (const std::vector<int>& row : problem.noGoods)
  {
    for (int e : row)
    {
      nodes.unite(problem.edges[row.front()].u, problem.edges[e].u);
    }
  }
  std::vector<int> label;
  const int numberOfLabels = nodes.label(label);
  std::vector<int> componentOfLabel(numberOfLabels, -1);
  std::vector<Component> components;
  for (int e = 0; e < numberOfEdges; ++e)
  {
    int& c = componentOfLabel[label[problem.edges[e].u]];
    if (c < 0)
    {
      c = static_cast<int>(components.size());
      components.emplace_back();
    }
    components[c].edges.push_back(e);
  }
  return components;
}

//------------------------------------------------------------------------------------------------
/// Each component's oracles (every pair of a component is known).
void attachOracles(const std::vector<std::shared_ptr<ConflictPairs>>& localPairs,
  std::vector<Component>& components)
{
  for (int c = 0; c < static_cast<int>(components.size()); ++c)
  {
    detail::attachPairOracles(localPairs[c], components[c].problem);
  }
}

//------------------------------------------------------------------------------------------------
/// The components with at least one edge, smallest first (ties: by their first edge id), or an
/// empty list when the problem does not separate. Needs `allConflicts`.
std::vector<Component> splitIntoComponents(const MatchingProblem& problem)
{
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  const ConflictPairs pairs = problem.allConflicts();
  std::vector<Component> components = groupEdgesByComponent(problem, pairs);
  if (components.size() <= 1)
  {
    return {};
  }
  // Local ids: edges by position in Component::edges, nodes in order of first appearance.
  std::vector<int> componentOfEdge(numberOfEdges), localEdge(numberOfEdges);
  std::vector<int> localNode(problem.numberOfNodes, -1);
  std::vector<std::shared_ptr<ConflictPairs>> localPairs(components.size());
  for (int c = 0; c < static_cast<int>(components.size()); ++c)
  {
    Component& component = components[c];
    MatchingProblem& sub = component.problem;
    localPairs[c] = std::make_shared<ConflictPairs>();
    for (int i = 0; i < static_cast<int>(component.edges.size()); ++i)
    {
      const int e = component.edges[i];
      componentOfEdge[e] = c;
      localEdge[e] = i;
      MatchingEdge edge = problem.edges[e];
      for (int* end : { &edge.u, &edge.v })
      {
        if (localNode[*end] < 0)
        {
          localNode[*end] = sub.numberOfNodes++;
          sub.isVirtualNode.push_back(problem.isVirtualNode[*end]);
        }
        *end = localNode[*end];
      }
      sub.edges.push_back(edge);
    }
  }
  for (const auto& [e, f] : pairs)
  {
    const int a = localEdge[e], b = localEdge[f];
    localPairs[componentOfEdge[e]]->emplace_back(std::min(a, b), std::max(a, b));
  }
  for (const std::vector<int>& row : problem.noGoods)
  {
    std::vector<int> local;
    for (int e : row)
    {
      local.push_back(localEdge[e]);
    }
    components[componentOfEdge[row.front()]].problem.noGoods.push_back(local);
  }
  attachOracles(localPairs, components);
  std::stable_sort(components.begin(),
    components.end(),
    [](const Component& a, const Component& b) { return a.edges.size() < b.edges.size(); });
  return components;
}

//------------------------------------------------------------------------------------------------
/// The caller's progress callback for an inner solve with its own deadline: it still reports
/// the fraction of the whole solve's time limit, so that the display does not jump back, and the
/// whole problem's figures: the inner solve's plus `offsetIncumbent`/`offsetBound` (the other
/// components', Deadline::setOffset).
std::function<bool(const MatchingProgress&)> overallProgress(const MatchingOptions& options,
  const detail::Deadline& deadline,
  double offsetIncumbent,
  double offsetBound)
{
  if (!options.progress)
  {
    return {};
  }
  return [&options, &deadline, offsetIncumbent, offsetBound](const MatchingProgress& inner)
  {
    MatchingProgress whole;
    whole.timeUsed = std::min(1.0, deadline.elapsed() / std::max(1e-9, options.timeLimitSeconds));
    whole.incumbent = offsetIncumbent + inner.incumbent;
    whole.bound = offsetBound + inner.bound;
    return options.progress(whole);
  };
}

/// B's objective of each component.
std::vector<double> baseObjectives(const std::vector<Component>& components)
{
  std::vector<double> objectives;
  for (const Component& component : components)
  {
    objectives.push_back(matchingWeight(component.problem, baseComplexEdges(component.problem)));
  }
  return objectives;
}

/// Deadline::setOffset's figures for component `c` while the others are solved apart: the
/// results of those before it, B (`base`, and no bound yet) for those after it.
void offsetsOf(const std::vector<double>& base,
  const std::vector<MatchingResult>& parts,
  int c,
  double& incumbent,
  double& bound)
{
  incumbent = 0.0;
  bound = 0.0;
  for (int j = 0; j < static_cast<int>(base.size()); ++j)
  {
    if (j < c)
    {
      incumbent += parts[j].objective;
      bound += parts[j].lowerBound;
    }
    else if (j > c)
    {
      incumbent += base[j];
      bound = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

//------------------------------------------------------------------------------------------------
/// Adds the figures of `part` (objectives, bound, counters) to `total`; the selected edges are
/// the caller's, as their ids differ (a component's local ids, or a merged model's offsets).
void addFigures(const MatchingResult& part, MatchingResult& total)
{
  total.objective += part.objective;
  total.baseComplexObjective += part.baseComplexObjective;
  total.lowerBound += part.lowerBound;
  total.conflictRowsUsed += part.conflictRowsUsed;
  total.conflictPairsFound += part.conflictPairsFound;
  total.iterations += part.iterations;
}

/// Adds `part` (a component's result, in its local edge ids) to `total` (global ids).
void addPart(const Component& component, const MatchingResult& part, MatchingResult& total)
{
  for (int i : part.selectedEdges)
  {
    total.selectedEdges.push_back(component.edges[i]);
  }
  addFigures(part, total);
}

//------------------------------------------------------------------------------------------------
/// Solves each component with what is left of the time limit and adds the results up.
MatchingResult solveByComponents(std::vector<Component>& components,
  const MatchingOptions& options,
  const detail::Deadline& deadline)
{
  MatchingResult result;
  result.status = SolveStatus::Optimal;
  int optimal = 0;
  std::vector<MatchingResult> parts;
  const std::vector<double> base =
    options.progress ? baseObjectives(components) : std::vector<double>();
  for (Component& component : components)
  {
    MatchingOptions sub = options;
    sub.timeLimitSeconds = std::max(0.0, deadline.remaining());
    sub.probing = false; // the whole problem was probed
    if (options.progress)
    {
      double incumbent = 0.0, bound = 0.0;
      offsetsOf(base, parts, static_cast<int>(parts.size()), incumbent, bound);
      sub.progress = overallProgress(options, deadline, incumbent, bound);
    }
    const MatchingResult part = solveConstrainedMatching(component.problem, sub);
    if (options.progress)
    {
      parts.push_back(part);
    }
    addPart(component, part, result);
    optimal += part.status == SolveStatus::Optimal ? 1 : 0;
    if (part.status == SolveStatus::Failed ||
      ((part.status == SolveStatus::TimeLimit || part.status == SolveStatus::Aborted) &&
        result.status == SolveStatus::Optimal))
    {
      result.status = part.status;
      result.message = part.message;
    }
  }
  std::ostringstream message;
  message << components.size() << " independent components, " << optimal << " proven optimal";
  if (!result.message.empty())
  {
    message << "; first one not: " << result.message;
  }
  result.message = message.str();
  return result;
}

//------------------------------------------------------------------------------------------------
/// Components side by side as one program (their node and edge ids shifted by `edgeOffset`,
/// filled here): the model CBC gets for the components the trees left open.
MatchingProblem mergeComponents(const std::vector<Component>& components,
  const std::vector<int>& which,
  std::vector<int>& edgeOffset)
{
  MatchingProblem merged;
  auto pairs = std::make_shared<ConflictPairs>();
  edgeOffset.clear();
  for (int c : which)
  {
    const MatchingProblem& part = components[c].problem;
    const int nodeOffset = merged.numberOfNodes;
    const int offset = static_cast<int>(merged.edges.size());
    edgeOffset.push_back(offset);
    merged.numberOfNodes += part.numberOfNodes;
    merged.isVirtualNode.insert(
      merged.isVirtualNode.end(), part.isVirtualNode.begin(), part.isVirtualNode.end());
    for (MatchingEdge edge : part.edges)
    {
      edge.u += nodeOffset;
      edge.v += nodeOffset;
      merged.edges.push_back(edge);
    }
    for (const auto& [e, f] : part.allConflicts())
    {
      pairs->emplace_back(e + offset, f + offset);
    }
    for (std::vector<int> row : part.noGoods)
    {
      for (int& e : row)
      {
        e += offset;
      }
      merged.noGoods.push_back(std::move(row));
    }
  }
  detail::attachPairOracles(pairs, merged);
  return merged;
}

//------------------------------------------------------------------------------------------------
/// The trees' round of solveComponentsTreeFirst: every component's tree result and its
/// reduced-cost fixings, and the components whose tree stopped at its work budget (open).
struct TreeRound
{
  std::vector<MatchingResult> parts;
  std::vector<detail::EdgeFixings> fixings;
  std::vector<int> open;   ///< increasing component ids
  long long openPairs = 0; ///< conflict pairs of the open components: the merged model's size

  bool isOpen(int c) const { return std::find(open.begin(), open.end(), c) != open.end(); }
};

/// Each component's tree within its work budget (treeMatchingBudget), in order.
TreeRound solveTreesWithinBudgets(const std::vector<Component>& components,
  const MatchingOptions& options,
  const detail::Deadline& deadline)
{
  const int count = static_cast<int>(components.size());
  TreeRound round;
  round.parts.resize(count);
  round.fixings.resize(count);
  const std::vector<double> base =
    options.progress ? baseObjectives(components) : std::vector<double>();
  for (int c = 0; c < count; ++c)
  {
    // Past the limit, each tree still solves its root and returns B or better with a bound.
    const MatchingProblem& sub = components[c].problem;
    if (options.progress)
    {
      double incumbent = 0.0, bound = 0.0;
      offsetsOf(base, round.parts, c, incumbent, bound);
      deadline.setOffset(incumbent, bound);
    }
    round.parts[c] = detail::solveByBranchAndBound(
      sub, options, deadline, nullptr, detail::treeMatchingBudget(sub, options), &round.fixings[c]);
    if (round.parts[c].status == SolveStatus::TimeLimit)
    {
      round.open.push_back(c);
      round.openPairs += static_cast<long long>(sub.allConflicts().size());
    }
  }
  return round;
}

/// The end of open component k's edge ids in the merged model (they start at offset[k]).
int endOfOpenPart(const std::vector<int>& offset, int k, int numberOfMergedEdges)
{
  return k + 1 < static_cast<int>(offset.size()) ? offset[k + 1] : numberOfMergedEdges;
}

/// The trees' results on the open components side by side in the merged model's edge ids (CBC's
/// start; the trees' bounds are applied by boundFixedRegions), and their fixings in
/// `mergedFixings`.
MatchingResult treesInMergedIds(const TreeRound& round,
  const std::vector<int>& offset,
  int numberOfMergedEdges,
  detail::EdgeFixings& mergedFixings)
{
  MatchingResult tree;
  tree.status = SolveStatus::TimeLimit;
  mergedFixings.allowed.assign(numberOfMergedEdges, 1);
  for (int k = 0; k < static_cast<int>(round.open.size()); ++k)
  {
    const MatchingResult& part = round.parts[round.open[k]];
    for (int i : part.selectedEdges)
    {
      tree.selectedEdges.push_back(i + offset[k]);
    }
    addFigures(part, tree);
    const detail::EdgeFixings& fixed = round.fixings[round.open[k]];
    if (!fixed.allowed.empty())
    {
      std::copy(
        fixed.allowed.begin(), fixed.allowed.end(), mergedFixings.allowed.begin() + offset[k]);
    }
  }
  tree.message = std::to_string(round.open.size()) + " components left open by their trees";
  return tree;
}

/// Deadline::setOffset's figures while CBC solves the merged model: the closed components'
/// results beside the merged model's.
void offsetByClosedComponents(const TreeRound& round, const detail::Deadline& deadline)
{
  double incumbent = 0.0, bound = 0.0;
  for (int c = 0; c < static_cast<int>(round.parts.size()); ++c)
  {
    if (!round.isOpen(c))
    {
      incumbent += round.parts[c].objective;
      bound += round.parts[c].lowerBound;
    }
  }
  deadline.setOffset(incumbent, bound);
}

/// CBC's proof covers the edges left allowed only. A solution with a fixed edge in component
/// k costs at least k's fixing bound plus, for every other open component j, a lower bound on
/// j: j's share of a proven merged optimum (the program separates, so each share is optimal
/// among j's allowed edges) or j's fixing bound, whichever is lower; without a proof, j's
/// tree bound. Lowers `mip`'s bound to that and takes back its proof when a fixed region could
/// hold a better solution.
void boundFixedRegions(const TreeRound& round,
  const MatchingProblem& merged,
  const std::vector<int>& offset,
  const MatchingOptions& options,
  MatchingResult& mip)
{
  const int numberOfOpen = static_cast<int>(round.open.size());
  const int numberOfMergedEdges = static_cast<int>(merged.edges.size());
  std::vector<double> share(numberOfOpen, 0.0), fixedBound(numberOfOpen);
  for (int k = 0; k < numberOfOpen; ++k)
  {
    const int end = endOfOpenPart(offset, k, numberOfMergedEdges);
    for (int i : mip.selectedEdges)
    {
      share[k] += i >= offset[k] && i < end ? merged.edges[i].weight : 0.0;
    }
    fixedBound[k] = round.fixings[round.open[k]].bound;
  }
  const bool proven = mip.status == SolveStatus::Optimal;
  double regionBound = std::numeric_limits<double>::infinity();
  for (int k = 0; k < numberOfOpen; ++k)
  {
    if (!std::isfinite(fixedBound[k]))
    {
      continue;
    }
    double others = 0.0;
    for (int j = 0; j < numberOfOpen; ++j)
    {
      others += j == k ? 0.0
        : proven       ? std::min(share[j], fixedBound[j])
                       : round.parts[round.open[j]].lowerBound;
    }
    regionBound = std::min(regionBound, fixedBound[k] + others);
  }
  mip.lowerBound = std::min(mip.lowerBound, regionBound);
  if (proven &&
    regionBound <
      mip.objective - std::max(options.relativeGap, 1e-9) * std::max(1.0, std::abs(mip.objective)))
  {
    mip.status = SolveStatus::TimeLimit;
    mip.message = "a region fixed by reduced costs is not covered by the proof; " + mip.message;
  }
}

/// The whole problem's result from the trees' closed components and CBC's merged solve of the
/// open ones: each open component gets its share of the merged selection and of the bound.
MatchingResult backToComponents(const std::vector<Component>& components,
  const TreeRound& round,
  const MatchingProblem& merged,
  const std::vector<int>& offset,
  const MatchingResult& mip)
{
  const int count = static_cast<int>(components.size());
  MatchingResult total;
  total.status = SolveStatus::Optimal;
  int optimal = 0;
  for (int c = 0; c < count; ++c)
  {
    if (!round.isOpen(c))
    {
      addPart(components[c], round.parts[c], total);
      optimal += round.parts[c].status == SolveStatus::Optimal ? 1 : 0;
      if (round.parts[c].status != SolveStatus::Optimal)
      {
        total.status = round.parts[c].status;
      }
    }
  }
  for (int k = 0; k < static_cast<int>(round.open.size()); ++k)
  {
    const int end = endOfOpenPart(offset, k, static_cast<int>(merged.edges.size()));
    for (int i : mip.selectedEdges)
    {
      if (i >= offset[k] && i < end)
      {
        total.selectedEdges.push_back(components[round.open[k]].edges[i - offset[k]]);
      }
    }
  }
  addFigures(mip, total);
  if (mip.status != SolveStatus::Optimal)
  {
    total.status = mip.status == SolveStatus::Failed ? SolveStatus::TimeLimit : mip.status;
  }
  std::ostringstream message;
  message << count << " independent components, " << optimal << " proven optimal by their trees, "
          << round.open.size() << " then by one CBC model: " << mip.message;
  total.message = message.str();
  return total;
}

/// The whole problem's result when every component's tree result stands (none left open, or
/// the open ones too large or too late for CBC): their sum, and the first one not optimal.
MatchingResult addUpTrees(const std::vector<Component>& components, const TreeRound& round)
{
  const int count = static_cast<int>(components.size());
  MatchingResult total;
  total.status = SolveStatus::Optimal;
  int optimal = 0;
  for (int c = 0; c < count; ++c)
  {
    const MatchingResult& part = round.parts[c];
    addPart(components[c], part, total);
    optimal += part.status == SolveStatus::Optimal ? 1 : 0;
    if (part.status != SolveStatus::Optimal && total.status == SolveStatus::Optimal)
    {
      total.status = part.status;
      total.message = part.message;
    }
  }
  std::ostringstream message;
  message << count << " independent components, " << optimal << " proven optimal";
  if (!total.message.empty())
  {
    message << "; first one not: " << total.message;
  }
  total.message = message.str();
  return total;
}

//------------------------------------------------------------------------------------------------
/// The default engine on one thread over many components: each component's tree within its work
/// budget (treeMatchingBudget), then one CBC solve of every component the trees left open,
/// merged into one model. One CBC per open component costs its start-up and cut rounds each
/// time (qm_neptune at ε = 0.05: 31 components, CBC on the whole pair model 3.6× faster), and
/// one component could eat the time of all that follow; the trees' work budgets make the split
/// between tree and CBC the same on every run.
MatchingResult solveComponentsTreeFirst(std::vector<Component>& components,
  const MatchingOptions& options,
  const detail::Deadline& deadline)
{
  const TreeRound round = solveTreesWithinBudgets(components, options, deadline);
  const bool cbcForTheOpen = !round.open.empty() &&
    round.openPairs <= options.fallbackMaximumPairs &&
    deadline.remaining() >= options.fallbackMinimumSeconds;
  if (!cbcForTheOpen)
  {
    return addUpTrees(components, round);
  }
  std::vector<int> offset;
  const MatchingProblem merged = mergeComponents(components, round.open, offset);
  detail::EdgeFixings mergedFixings;
  const MatchingResult tree =
    treesInMergedIds(round, offset, static_cast<int>(merged.edges.size()), mergedFixings);
  if (options.progress)
  {
    offsetByClosedComponents(round, deadline);
  }
  MatchingResult mip = detail::continueWithCbc(merged, options, deadline, tree, mergedFixings);
  boundFixedRegions(round, merged, offset, options, mip);
  return backToComponents(components, round, merged, offset, mip);
}

//------------------------------------------------------------------------------------------------
/// The engine of `options.strategy` on a checked problem: by components when it separates.
MatchingResult solveWithEngines(const MatchingProblem& problem,
  const MatchingOptions& options,
  const detail::Deadline& deadline)
{
  // Separate components are independent programs (not for CbcAllPairs, the one-model
  // comparison formulation).
  MatchingResult result;
  std::vector<Component> components;
  if (options.decomposeComponents && problem.allConflicts &&
    options.strategy != SolverStrategy::CbcAllPairs)
  {
    components = splitIntoComponents(problem);
  }
  // Several components go tree-first on any number of threads: side by side, each component's
  // tree would race its own CBC, the tree burning the second core and each CBC paying its start-up
  // (qm_neptune at ε = 0.05, 31 components, two threads: 4.0 CPU s / 12.9 s wall side by side
  // against 1.6 / 5.5 tree-first; MatchingOptions::threads).
  const bool treeThenCbc =
    options.strategy == SolverStrategy::LemonBranchAndBound && options.cbcFallback;
  if (!components.empty() && treeThenCbc)
  {
    result = solveComponentsTreeFirst(components, options, deadline);
  }
  else if (!components.empty())
  {
    result = solveByComponents(components, options, deadline);
  }
  else
  {
    result = options.strategy == SolverStrategy::LemonBranchAndBound
      ? detail::solveByPortfolio(problem, options, deadline)
      : detail::solveByMip(problem, options, deadline);
  }

  return result;
}

} // namespace

//------------------------------------------------------------------------------------------------
MatchingResult solveConstrainedMatching(const MatchingProblem& input,
  const MatchingOptions& options)
{
  const detail::Deadline deadline(
    detail::Deadline::Clock::now(), options.timeLimitSeconds, options.progress);
  MatchingResult result;
  // Every engine below may list the pairs; the graph's enumeration runs once.
  MatchingProblem problem = input;
  if (input.allConflicts)
  {
    auto pairs = std::make_shared<const ConflictPairs>(input.allConflicts());
    problem.allConflicts = [pairs]() { return *pairs; };
  }
  // Preconditions: a well-formed problem whose B is feasible (DESIGN §3: B is always a perfect,
  // conflict-free matching of the port graph).
  std::string why = checkMatchingProblem(problem);
  if (why.empty() && options.strategy == SolverStrategy::CbcAllPairs && !problem.allConflicts)
  {
    why = "CbcAllPairs needs allConflicts";
  }
  const std::vector<int> base = why.empty() ? baseComplexEdges(problem) : std::vector<int>();
  if (why.empty())
  {
    const std::string baseWhy = checkMatching(problem, base);
    if (!baseWhy.empty())
    {
      why = "B is not a feasible solution: " + baseWhy;
    }
  }
  if (!why.empty())
  {
    result.status = SolveStatus::Failed;
    result.message = why;
    return result;
  }

  // Probing (MatchingOptions::probing): the edges in no feasible selection leave the problem.
  MatchingProblem probed;
  std::vector<int> keptEdges;
  int removed = 0;
  if (options.probing && options.strategy == SolverStrategy::LemonBranchAndBound &&
    problem.allConflicts)
  {
    const ConflictPairs pairs = problem.allConflicts();
    const MatchingProbing probing = probeMatchingProblem(problem, pairs);
    removed = probing.impossibleCount;
    if (removed > 0)
    {
      std::vector<char> keep(probing.impossible.size());
      for (std::size_t e = 0; e < keep.size(); ++e)
      {
        keep[e] = probing.impossible[e] ? 0 : 1;
      }
      probed = keepEdges(problem, pairs, keep, keptEdges);
    }
  }
  result = solveWithEngines(removed > 0 ? probed : problem, options, deadline);
  if (removed > 0)
  {
    for (int& e : result.selectedEdges)
    {
      e = keptEdges[e];
    }
    result.message += "; probing removed " + std::to_string(removed) + " of " +
      std::to_string(problem.edges.size()) + " edges";
  }

  // Certificate of what is returned (DESIGN §5: never worse than B).
  if (result.status != SolveStatus::Failed || !result.selectedEdges.empty())
  {
    std::sort(result.selectedEdges.begin(), result.selectedEdges.end());
    QL_ASSERT(checkMatching(problem, result.selectedEdges).empty(),
      "solver returned an infeasible selection: " << checkMatching(problem, result.selectedEdges));
    QL_ASSERT(result.objective <=
        result.baseComplexObjective + 1e-9 * std::max(1.0, std::abs(result.baseComplexObjective)),
      "solver returned " << result.objective << ", worse than B's " << result.baseComplexObjective);
  }
  if (result.status == SolveStatus::Failed && result.selectedEdges.empty())
  {
    result.selectedEdges = base; // a failed engine still leaves the user B
    result.objective = matchingWeight(problem, base);
  }
  if (result.status == SolveStatus::TimeLimit && deadline.aborted())
  {
    result.status = SolveStatus::Aborted;
  }
  result.lowerBound = std::min(result.lowerBound, result.objective);
  result.gap = (result.objective - result.lowerBound) / std::max(1.0, std::abs(result.objective));
  result.solveSeconds = deadline.elapsed();
  return result;
}

} // namespace ql
