#include "Pairs/PairRemovalLayout.h"

#include "Matching/MatchingCheck.h"
#include "Matching/MinCostMatching.h"
#include "Pairs/PairCrossings.h"
#include "Pairs/PairGroups.h"
#include "Pairs/PairRemovalProblem.h"
#include "PortGraph/PortGraphProblem.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <iterator>
#include <set>

namespace ql
{

namespace
{
/// The layout patch holding vertex v's first incident face.
int patchOfVertex(const QuadMesh& mesh, const Layout& layout, Vertex v)
{
  return layout.patchOfFace[QuadMesh::faceOf(mesh.outgoing(v).front())];
}

/// One solve of a program whose edges map to edges of G, with the layout safety net.
struct Step
{
  OptimalLayoutResult optimal;
  std::vector<int> programSelection;
  std::vector<int> realEdges; ///< edges of G
  bool valid = false;         ///< a layout without candidate-made defects
};

/// How a program's edges relate to G: `toGraph` maps a selection to edges of G; `removalEdges`
/// gives the program edges that choose the removal of the pairs inside a patch (joint choice),
/// empty when the removal is fixed.
struct ProgramMap
{
  std::function<std::vector<int>(const std::vector<int>&)> toGraph;
  std::function<std::vector<int>(const Layout&, int patch)> removalEdges;
  std::function<int(int graphEdge)> programEdge; ///< -1 when the edge is not in the program
  /// A selection that no layout fix can make acceptable (a penalty edge): stop at once.
  std::function<bool(const std::vector<int>&)> hopeless = [](const std::vector<int>&)
  { return false; };
};

/// Solves `problem`, builds and checks the layout of its solution with `removed` inside, adds
/// no-good rows (program ids) for the invalid patches a candidate or a removal helps make, and
/// repeats (DESIGN §6). `valid` is false when the solve failed or the rounds ran out, or when
/// an invalid patch remains that only B lines (and fixed removals) make.
Step solveWithSafetyNet(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options,
  MatchingProblem& problem,
  const ProgramMap& map,
  const std::function<std::vector<std::pair<Vertex, Vertex>>(const std::vector<int>&)>& removed)
{
  Step step;
  OptimalLayoutResult& optimal = step.optimal;
  for (int round = 0;; ++round)
  {
    optimal.matching = solveConstrainedMatching(problem, options.matching);
    if (optimal.matching.status == SolveStatus::Failed ||
      optimal.matching.status == SolveStatus::Infeasible)
    {
      optimal.message = "the matching failed (" + optimal.matching.message + ")";
      return step;
    }
    step.programSelection = optimal.matching.selectedEdges;
    if (map.hopeless(step.programSelection))
      return step;
    step.realEdges = map.toGraph(step.programSelection);
    optimal.lines = linesOfEdges(graph, step.realEdges);
    optimal.layout = buildLayout(mesh, optimal.lines);
    optimal.check = checkLayout(mesh, optimal.layout, removed(step.programSelection));
    if (optimal.check.isValid())
    {
      step.valid = true;
      return step;
    }
    std::set<std::vector<int>> rows;
    for (const LayoutProblem& p : optimal.check.problems)
    {
      if (p.kind == LayoutProblemKind::EulerCharacteristic)
        continue; // global: the patch problems carry the culprits
      std::vector<int> row;
      bool optional = false;
      for (const int line : p.lines)
      {
        const int g = step.realEdges[line];
        row.push_back(map.programEdge(g));
        optional = optional || !graph.edges[g].inBaseComplex;
      }
      for (const int e : map.removalEdges(optimal.layout, p.patch))
      {
        row.push_back(e);
        optional = true;
      }
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
      if (optional)
        rows.insert(row);
    }
    if (rows.empty())
    {
      // B's own defects: acceptable only when nothing is removed (then B has them too).
      step.valid = removed(step.programSelection).empty();
      return step;
    }
    if (round == options.maximumNoGoodRounds)
      return step;
    problem.noGoods.insert(problem.noGoods.end(), rows.begin(), rows.end());
    optimal.noGoodRows += static_cast<int>(rows.size());
    ++optimal.noGoodRounds;
  }
}

/// What a removal attempt gave.
struct Attempt
{
  bool accepted = false;         ///< feasible without penalty edges and valid
  std::vector<int> penaltyNodes; ///< the nodes a penalty edge covers (their partners are gone)
};

/// The greedy choice (DESIGN §9). A pair often cannot go alone: the ports whose separatrices
/// ended at it may have no other partner (PairNeighbourhood). So the attempts work on groups:
/// first every disjoint candidate at once, shrunk by the pairs that leave a port alone; then,
/// closest first, each remaining candidate grown by the pairs at the ports it leaves alone
/// (chains of pairs along a chord). A group is kept when its Proposition 1 program (with the
/// pairs kept so far) is feasible without penalty edges, valid, and dearer by at most the pair
/// weight per pair of the group. Ports left without any edge are found before a solve (cheap);
/// the solve's penalty edges find the others.
void chooseGreedily(const QuadMesh& mesh,
  const PortGraph& graph,
  const std::vector<int>& pairOfEdge,
  const OptimalLayoutOptions& options,
  const PairRemovalOptions& removal,
  PairRemovalLayoutResult& result)
{
  const auto start = std::chrono::steady_clock::now();
  const MatchingProblem original = makeMatchingProblem(mesh, graph, options.alpha);
  const PairNeighbourhood neighbourhood(mesh, graph, original, result.candidates, pairOfEdge);
  std::vector<char> crossing;
  for (const int p : pairOfEdge)
    crossing.push_back(p >= 0 ? 1 : 0);
  std::vector<std::vector<int>> noGoods; // in G ids, gathered over all solves
  // The instance's size without the crossing edges, so that they do not cut the budget.
  const long long edgesOfG =
    static_cast<long long>(original.edges.size()) - std::count(crossing.begin(), crossing.end(), 1);
  result.nodeBudget = std::min(removal.maximumTotalNodes,
    std::max(removal.attemptMaximumNodes,
      removal.maximumTotalWork /
        std::max<long long>(1, static_cast<long long>(original.numberOfNodes) * edgesOfG)));
  // A removal attempt is a heuristic step: a work budget (the same on every machine) and at most
  // the time limit keep hopeless attempts, whose penalty edges make the gap huge, short.
  OptimalLayoutOptions attemptOptions = options;
  attemptOptions.matching.maxNodes = removal.attemptMaximumNodes;
  attemptOptions.matching.cbcFallback = false; // CBC would take the rest of the time limit
  // Only the node budget ends an attempt; the clock is the whole choice's safety cap (a solve
  // that reaches it leaves the cap passed, so outOfAttempts reports it).
  attemptOptions.matching.timeLimitSeconds = removal.safetyCapSeconds;
  attemptOptions.matching.branchAndBoundMaximumMatchings =
    std::min(options.matching.branchAndBoundMaximumMatchings, removal.attemptMaximumNodes);
  const auto attempt = [&](const std::vector<int>& pairs, Step& step, MatchingProblem& program)
  {
    std::vector<SingularityPair> chosen;
    std::vector<std::pair<Vertex, Vertex>> vertices;
    for (const int p : pairs)
    {
      chosen.push_back(result.candidates[p]);
      vertices.emplace_back(result.candidates[p].valence3, result.candidates[p].valence5);
    }
    MatchingProblem withNoGoods = original;
    withNoGoods.noGoods = noGoods;
    FixedRemovalProblem fixed = makeFixedRemovalProblem(withNoGoods, chosen, crossing);
    const size_t keptRows = fixed.problem.noGoods.size();
    Attempt outcome;
    program = fixed.problem;
    if (!pairs.empty())
    {
      // The conflict-free relaxation first, one matching: when even it needs a penalty edge the
      // removal is infeasible, and its penalty nodes are the ports to grow the group by. Spares
      // the full solve (up to attemptMaximumNodes matchings) of most hopeless groups.
      const MinCostMatching relaxation(fixed.problem, options.matching.virtualNodeGadget);
      std::vector<double> cost;
      for (const MatchingEdge& edge : fixed.problem.edges)
        cost.push_back(edge.weight);
      std::vector<int> selected;
      double value = 0;
      if (relaxation.solve(cost, std::vector<char>(cost.size(), 1), selected, value))
        for (const int e : selected)
          if (fixed.originalOfEdge[e] < 0)
            outcome.penaltyNodes.push_back(fixed.problem.edges[e].u);
      if (!outcome.penaltyNodes.empty())
        return outcome;
    }
    ProgramMap map;
    map.toGraph = [&](const std::vector<int>& s) { return originalEdges(fixed, s); };
    map.removalEdges = [](const Layout&, int) { return std::vector<int>{}; };
    map.programEdge = [&](int g) { return fixed.edgeOfOriginal[g]; };
    map.hopeless = [&](const std::vector<int>& s) { return usesPenaltyEdge(fixed, s); };
    const auto removedVertices = [&](const std::vector<int>&) { return vertices; };
    step = solveWithSafetyNet(
      mesh, graph, pairs.empty() ? options : attemptOptions, fixed.problem, map, removedVertices);
    ++result.solves;
    if (!pairs.empty())
      result.attemptNodes += std::max(1, step.optimal.matching.iterations);
    for (size_t r = keptRows; r < fixed.problem.noGoods.size(); ++r)
      noGoods.push_back(originalEdges(fixed, fixed.problem.noGoods[r]));
    program = fixed.problem;
    for (const int e : step.programSelection)
      if (fixed.originalOfEdge[e] < 0)
        outcome.penaltyNodes.push_back(fixed.problem.edges[e].u);
    outcome.accepted = step.valid && outcome.penaltyNodes.empty();
    return outcome;
  };
  Step best;
  MatchingProblem bestProgram;
  if (!attempt({}, best, bestProgram).accepted)
  {
    result.optimal = best.optimal; // as optimiseLayout: B's layout when nothing better is valid
    result.optimal.fellBackToBaseComplex = true;
    result.optimal.message = "no valid layout found; returning B";
    return;
  }
  const auto elapsed = [&]
  { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  int& attempts = result.attempts;
  const auto outOfAttempts = [&]
  {
    if (attempts >= removal.maximumAttempts || result.attemptNodes >= result.nodeBudget)
    {
      result.stoppedEarly = true;
      return true;
    }
    if (elapsed() > removal.safetyCapSeconds)
    {
      result.stoppedEarly = result.safetyCapStruck = true;
      return true;
    }
    return false;
  };
  const auto merged = [](std::vector<int> a, const std::vector<int>& b)
  {
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    return a;
  };
  // Tries result.removed + group; keeps it when accepted and cheap enough. Returns the attempt.
  const auto tryGroup = [&](const std::vector<int>& group)
  {
    ++attempts;
    Step step;
    MatchingProblem program;
    const std::vector<int> tried = merged(result.removed, group);
    Attempt outcome = attempt(tried, step, program);
    if (outcome.accepted &&
      step.optimal.matching.objective >
        best.optimal.matching.objective + removal.pairWeight * group.size())
    {
      outcome.accepted = false;
      ++result.refusedTooDear;
    }
    else if (!outcome.accepted)
      ++(outcome.penaltyNodes.empty() ? result.refusedInvalid : result.refusedUnmatched);
    if (outcome.accepted)
    {
      best = std::move(step);
      bestProgram = std::move(program);
      result.removed = tried;
    }
    return outcome;
  };

  // 1. Every disjoint candidate at once, closest first; the pairs that leave a port alone are
  // dropped (before the solve for ports without any edge, after it for penalty edges).
  std::vector<int> group;
  {
    std::vector<char> used(mesh.numberOfVertices(), 0);
    for (int p = 0; p < static_cast<int>(result.candidates.size()); ++p)
    {
      const SingularityPair& pair = result.candidates[p];
      if (!used[pair.valence3] && !used[pair.valence5])
      {
        group.push_back(p);
        used[pair.valence3] = used[pair.valence5] = 1;
      }
    }
  }
  const auto drop = [&](std::vector<int>& pairs, const std::vector<int>& lonely)
  {
    std::vector<int> culprits;
    for (const int node : lonely)
    {
      const int p = neighbourhood.pairTakingBaseEdge(node, pairs);
      if (p >= 0)
        culprits.push_back(p);
    }
    if (culprits.empty())
      return false;
    std::sort(culprits.begin(), culprits.end());
    std::vector<int> kept;
    std::set_difference(
      pairs.begin(), pairs.end(), culprits.begin(), culprits.end(), std::back_inserter(kept));
    pairs = kept;
    return true;
  };
  std::sort(group.begin(), group.end());
  while (!group.empty() && !outOfAttempts())
  {
    while (!group.empty())
    {
      const std::vector<int> orphans = neighbourhood.orphanedPorts(group);
      if (orphans.empty() || !drop(group, orphans))
        break;
    }
    if (group.empty())
      break;
    const Attempt outcome = tryGroup(group);
    if (outcome.accepted || outcome.penaltyNodes.empty() || !drop(group, outcome.penaltyNodes))
      break;
  }

  // 2. Closest first, each candidate not yet taken, grown by the pairs at the ports it leaves
  // alone until no port is left alone, no pair is there to add, or the group is too large.
  // Passes repeat while one keeps a group: a kept group changes which ports are left alone.
  // Measured: growth 12 and 6 passes remove no more pairs (suzanne_subdiv_f500/f2000,
  // fandisk_like_f2000); the groups end at ports whose singularity has no free candidate.
  constexpr int maximumGrowth = 6, maximumPasses = 3;
  std::set<std::vector<int>> triedGroups; // removed ∪ group, as tried
  for (int pass = 0, kept = 1; pass < maximumPasses && kept > 0 && !outOfAttempts(); ++pass)
  {
    kept = 0;
    for (int p = 0; p < static_cast<int>(result.candidates.size()) && !outOfAttempts(); ++p)
    {
      const SingularityPair& candidate = result.candidates[p];
      bool free = true;
      for (const int q : result.removed)
        free = free && candidate.valence3 != result.candidates[q].valence3 &&
          candidate.valence5 != result.candidates[q].valence5;
      if (!free)
        continue;
      group = { p };
      for (int growth = 0; growth <= maximumGrowth && !outOfAttempts(); ++growth)
      {
        const std::vector<int> all = merged(result.removed, group);
        std::vector<int> lonely = neighbourhood.orphanedPorts(all);
        if (lonely.empty())
        {
          if (!triedGroups.insert(all).second)
            break;
          const Attempt outcome = tryGroup(group);
          if (outcome.accepted)
          {
            ++kept;
            break;
          }
          lonely = outcome.penaltyNodes;
        }
        if (lonely.empty())
          break; // invalid layout or too dear: growing does not help
        std::vector<int> added;
        for (const int node : lonely)
        {
          const int q = neighbourhood.pairAtPort(node, merged(all, added));
          if (q >= 0)
            added.push_back(q);
        }
        if (added.empty())
          break;
        group = merged(group, added);
      }
    }
  }
  std::sort(result.removed.begin(), result.removed.end());
  result.optimal = std::move(best.optimal);
  result.programMatching = result.optimal.matching;
  result.optimal.matching.selectedEdges = best.realEdges;
  result.program = std::move(bestProgram);
}

/// The joint choice: one program with selection variables for every candidate.
void chooseJointly(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options,
  const PairRemovalOptions& removal,
  PairRemovalLayoutResult& result)
{
  PairRemovalProblem wrapped = makePairRemovalProblem(
    makeMatchingProblem(mesh, graph, options.alpha), result.candidates, removal.pairWeight);
  ProgramMap map;
  map.toGraph = [&](const std::vector<int>& s) { return originalEdges(wrapped, s); };
  map.programEdge = [](int g) { return g; };
  const auto removedVertices = [&](const std::vector<int>& s)
  {
    std::vector<std::pair<Vertex, Vertex>> vertices;
    for (const int p : removedPairs(wrapped, s))
      vertices.emplace_back(wrapped.pairs[p].valence3, wrapped.pairs[p].valence5);
    return vertices;
  };
  std::vector<int> selection;
  map.removalEdges = [&](const Layout& layout, int patch)
  {
    std::vector<int> edges;
    for (const int p : removedPairs(wrapped, selection))
    {
      const SingularityPair& pair = wrapped.pairs[p];
      if (patch < 0 || patchOfVertex(mesh, layout, pair.valence3) == patch ||
        patchOfVertex(mesh, layout, pair.valence5) == patch)
        for (const int e : removalEdgesOfPair(wrapped, p))
          edges.push_back(e);
    }
    return edges;
  };
  const auto removedOf = [&](const std::vector<int>& s)
  {
    selection = s;
    return removedVertices(s);
  };
  Step step = solveWithSafetyNet(mesh, graph, options, wrapped.problem, map, removedOf);
  result.solves = 1;
  result.optimal = std::move(step.optimal);
  if (!step.valid)
  {
    std::vector<int> base(graph.numberOfBaseEdges);
    for (int e = 0; e < graph.numberOfBaseEdges; ++e)
      base[e] = e;
    result.optimal.fellBackToBaseComplex = true;
    result.optimal.message += "; no valid layout found, returning B";
    result.optimal.matching.selectedEdges = base;
    result.optimal.matching.objective = result.optimal.matching.baseComplexObjective;
    result.optimal.lines = linesOfEdges(graph, base);
    result.optimal.layout = buildLayout(mesh, result.optimal.lines);
    result.optimal.check = checkLayout(mesh, result.optimal.layout);
    return;
  }
  result.removed = removedPairs(wrapped, step.programSelection);
  result.programMatching = result.optimal.matching;
  result.optimal.matching.selectedEdges = step.realEdges;
  result.program = wrapped.problem;
}
} // namespace

//------------------------------------------------------------------------------
std::vector<std::pair<Vertex, Vertex>> PairRemovalLayoutResult::removedPairs() const
{
  std::vector<std::pair<Vertex, Vertex>> pairs;
  for (const int p : removed)
    pairs.emplace_back(candidates[p].valence3, candidates[p].valence5);
  return pairs;
}

//------------------------------------------------------------------------------
PairRemovalLayoutResult optimiseLayoutRemovingPairs(const QuadMesh& mesh,
  const PortGraph& graph,
  const OptimalLayoutOptions& options,
  const PairRemovalOptions& removal)
{
  PairRemovalLayoutResult result;
  std::vector<int> base(graph.numberOfBaseEdges);
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
    base[e] = e;
  const Layout baseLayout = buildLayout(mesh, linesOfEdges(graph, base));
  result.candidates = findSingularityPairs(mesh, graph, removal.pairs);
  const auto isRefused = [&](const SingularityPair& p)
  {
    return std::find(removal.refused.begin(),
             removal.refused.end(),
             std::make_pair(p.valence3, p.valence5)) != removal.refused.end();
  };
  result.candidates.erase(
    std::remove_if(result.candidates.begin(), result.candidates.end(), isRefused),
    result.candidates.end());
  result.graph = graph;
  if (graph.numberOfPorts() == 0 || result.candidates.empty())
  {
    result.optimal = optimiseLayout(mesh, graph, options); // nothing to remove
    result.programMatching = result.optimal.matching;
    result.program = makeMatchingProblem(mesh, graph, options.alpha);
    return result;
  }
  if (removal.choice == PairChoice::Joint)
    chooseJointly(mesh, graph, options, removal, result);
  else
  {
    std::vector<int> pairOfEdge;
    if (removal.crossingEdges)
    {
      PairCrossingGraph crossing = addPairCrossings(mesh, graph, result.candidates);
      result.graph = std::move(crossing.graph);
      result.crossingEdges =
        static_cast<int>(result.graph.edges.size()) - crossing.numberOfOriginalEdges;
      pairOfEdge = std::move(crossing.pairOfEdge);
    }
    chooseGreedily(mesh, result.graph, pairOfEdge, options, removal, result);
    for (const int e : result.optimal.matching.selectedEdges)
      result.crossingEdgesSelected += !pairOfEdge.empty() && pairOfEdge[e] >= 0;
  }
  result.optimal.baseComplexPatches = static_cast<int>(baseLayout.patches.size());
  MatchingResult& m = result.optimal.matching;
  m.objective = m.baseComplexObjective = 0;
  for (const int e : m.selectedEdges)
    m.objective += result.graph.edges[e].weight(options.alpha);
  for (const int e : base)
    m.baseComplexObjective += graph.edges[e].weight(options.alpha);
  return result;
}

} // namespace ql
