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

/// `a` ∪ `b`, sorted (candidate indices; the groups are disjoint, so no duplicates arise).
std::vector<int> merged(std::vector<int> a, const std::vector<int>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  return a;
}

/// One flag per edge of G: 1 for a crossing edge (addPairCrossings), which exists only while its
/// pair is removed; empty when the graph has no crossing edges.
std::vector<char> crossingFlags(const std::vector<int>& pairOfEdge)
{
  std::vector<char> crossing;
  for (const int p : pairOfEdge)
    crossing.push_back(p >= 0 ? 1 : 0);
  return crossing;
}

/// The total node budget of the attempts: the work budget divided by the instance's size, kept
/// between one attempt's nodes and the total cap. The size leaves out the crossing edges, so that
/// adding them does not cut the budget.
long long attemptNodeBudget(const MatchingProblem& original,
  const std::vector<char>& crossing,
  const PairRemovalOptions& removal)
{
  const long long edgesOfG =
    static_cast<long long>(original.edges.size()) - std::count(crossing.begin(), crossing.end(), 1);
  return std::min(removal.maximumTotalNodes,
    std::max(removal.attemptMaximumNodes,
      removal.maximumTotalWork /
        std::max<long long>(1, static_cast<long long>(original.numberOfNodes) * edgesOfG)));
}

/// The solver options of a removal attempt. An attempt is a heuristic step: a work budget (the
/// same on every machine) and at most the time limit keep hopeless attempts, whose penalty edges
/// make the gap huge, short.
OptimalLayoutOptions attemptOptionsOf(const OptimalLayoutOptions& options,
  const PairRemovalOptions& removal)
{
  OptimalLayoutOptions attemptOptions = options;
  attemptOptions.matching.maxNodes = removal.attemptMaximumNodes;
  attemptOptions.matching.cbcFallback = false; // CBC would take the rest of the time limit
  // Only the node budget ends an attempt; the clock is the whole choice's safety cap (a solve
  // that reaches it leaves the cap passed, so outOfAttempts reports it).
  attemptOptions.matching.timeLimitSeconds = removal.safetyCapSeconds;
  attemptOptions.matching.branchAndBoundMaximumMatchings =
    std::min(options.matching.branchAndBoundMaximumMatchings, removal.attemptMaximumNodes);
  return attemptOptions;
}

/// The nodes that the penalty edges of `selection` (program ids of `fixed`) cover: ports whose
/// partners the removal took away.
std::vector<int> penaltyNodesOf(const FixedRemovalProblem& fixed, const std::vector<int>& selection)
{
  std::vector<int> nodes;
  for (const int e : selection)
    if (fixed.originalOfEdge[e] < 0)
      nodes.push_back(fixed.problem.edges[e].u);
  return nodes;
}

/// The penalty nodes of the conflict-free relaxation of `fixed` (one matching): when even it
/// needs a penalty edge the removal is infeasible, and these are the ports to grow the group by.
/// Spares the full solve (up to attemptMaximumNodes matchings) of most hopeless groups.
std::vector<int> relaxationPenaltyNodes(const FixedRemovalProblem& fixed,
  const OptimalLayoutOptions& options)
{
  const MinCostMatching relaxation(fixed.problem, options.matching.virtualNodeGadget);
  std::vector<double> cost;
  for (const MatchingEdge& edge : fixed.problem.edges)
    cost.push_back(edge.weight);
  std::vector<int> selected;
  double value = 0;
  if (!relaxation.solve(cost, std::vector<char>(cost.size(), 1), selected, value))
    return {};
  return penaltyNodesOf(fixed, selected);
}

/// The greedy choice (DESIGN §9). A pair often cannot go alone: the ports whose separatrices
/// ended at it may have no other partner (PairNeighbourhood). So the attempts work on groups:
/// first every disjoint candidate at once, shrunk by the pairs that leave a port alone; then,
/// closest first, each remaining candidate grown by the pairs at the ports it leaves alone
/// (chains of pairs along a chord). A group is kept when its Proposition 1 program (with the
/// pairs kept so far) is feasible without penalty edges, valid, and dearer by at most the pair
/// weight per pair of the group. Ports left without any edge are found before a solve (cheap);
/// the solve's penalty edges find the others.
///
/// One object per choice, so that the steps share the original program, the no-good rows
/// gathered over all solves and the best layout so far without passing them around.
class GreedyChoice
{
public:
  GreedyChoice(const QuadMesh& mesh,
    const PortGraph& graph,
    const std::vector<int>& pairOfEdge,
    const OptimalLayoutOptions& options,
    const PairRemovalOptions& removal,
    PairRemovalLayoutResult& result)
    : start(std::chrono::steady_clock::now())
    , mesh(mesh)
    , graph(graph)
    , options(options)
    , removal(removal)
    , result(result)
    , original(makeMatchingProblem(mesh, graph, options.alpha))
    , neighbourhood(mesh, graph, original, result.candidates, pairOfEdge)
    , crossing(crossingFlags(pairOfEdge))
    , attemptOptions(attemptOptionsOf(options, removal))
  {
    result.nodeBudget = attemptNodeBudget(original, crossing, removal);
  }

  /// Chooses result.removed and fills the result with the best layout found.
  void run()
  {
    if (!attempt({}, best, bestProgram).accepted)
    {
      result.optimal = best.optimal; // as optimiseLayout: B's layout when nothing better is valid
      result.optimal.fellBackToBaseComplex = true;
      result.optimal.message = "no valid layout found; returning B";
      return;
    }
    removeDisjointAtOnce();
    removeGrownGroups();
    std::sort(result.removed.begin(), result.removed.end());
    result.optimal = std::move(best.optimal);
    result.programMatching = result.optimal.matching;
    result.optimal.matching.selectedEdges = best.realEdges;
    result.program = std::move(bestProgram);
  }

private:
  /// Solves the program of G with `pairs` removed (and the no-good rows gathered so far). `step`
  /// and `program` receive the solve and its program; `step` stays untouched when the
  /// relaxation already shows the removal infeasible. The empty set is B's own program, solved
  /// with the full options.
  Attempt attempt(const std::vector<int>& pairs, Step& step, MatchingProblem& program)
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
      outcome.penaltyNodes = relaxationPenaltyNodes(fixed, options);
      if (!outcome.penaltyNodes.empty())
        return outcome;
    }
    step = solveFixed(fixed, vertices, pairs.empty() ? options : attemptOptions);
    ++result.solves;
    if (!pairs.empty())
      result.attemptNodes += std::max(1, step.optimal.matching.iterations);
    // The rows the safety net added hold for every later attempt too (they are in G ids).
    for (size_t r = keptRows; r < fixed.problem.noGoods.size(); ++r)
      noGoods.push_back(originalEdges(fixed, fixed.problem.noGoods[r]));
    program = fixed.problem;
    outcome.penaltyNodes = penaltyNodesOf(fixed, step.programSelection);
    outcome.accepted = step.valid && outcome.penaltyNodes.empty();
    return outcome;
  }

  /// The safety-net solve of `fixed`, whose removed pairs are `vertices`; a selection with a
  /// penalty edge stops it at once (no layout fix can make it acceptable).
  Step solveFixed(FixedRemovalProblem& fixed,
    const std::vector<std::pair<Vertex, Vertex>>& vertices,
    const OptimalLayoutOptions& solveOptions) const
  {
    ProgramMap map;
    map.toGraph = [&](const std::vector<int>& s) { return originalEdges(fixed, s); };
    map.removalEdges = [](const Layout&, int) { return std::vector<int>{}; };
    map.programEdge = [&](int g) { return fixed.edgeOfOriginal[g]; };
    map.hopeless = [&](const std::vector<int>& s) { return usesPenaltyEdge(fixed, s); };
    const auto removedVertices = [&](const std::vector<int>&) { return vertices; };
    return solveWithSafetyNet(mesh, graph, solveOptions, fixed.problem, map, removedVertices);
  }

  /// True (and result.stoppedEarly set) once the attempts, the node budget or the safety cap
  /// are used up.
  bool outOfAttempts()
  {
    if (result.attempts >= removal.maximumAttempts || result.attemptNodes >= result.nodeBudget)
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
  }

  double elapsed() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// Tries result.removed + group; keeps it when accepted and cheap enough. Returns the attempt.
  Attempt tryGroup(const std::vector<int>& group)
  {
    ++result.attempts;
    Step step;
    MatchingProblem program;
    const std::vector<int> tried = merged(result.removed, group);
    Attempt outcome = attempt(tried, step, program);
    refuseOrCount(outcome, step, group.size());
    if (outcome.accepted)
    {
      best = std::move(step);
      bestProgram = std::move(program);
      result.removed = tried;
    }
    return outcome;
  }

  /// The refusal bookkeeping: an accepted attempt dearer than the best by more than the pair
  /// weight per pair of the group is refused; every refusal is counted by its reason.
  void refuseOrCount(Attempt& outcome, const Step& step, size_t groupSize)
  {
    if (outcome.accepted &&
      step.optimal.matching.objective >
        best.optimal.matching.objective + removal.pairWeight * groupSize)
    {
      outcome.accepted = false;
      ++result.refusedTooDear;
    }
    else if (!outcome.accepted)
      ++(outcome.penaltyNodes.empty() ? result.refusedInvalid : result.refusedUnmatched);
  }

  /// Drops from `pairs` the pairs that take the base edges of the `lonely` port nodes. False
  /// when no such pair is in `pairs` (dropping cannot help).
  bool drop(std::vector<int>& pairs, const std::vector<int>& lonely) const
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
  }

  /// Every candidate sharing no vertex with a closer one (the candidates come closest first).
  std::vector<int> disjointCandidates() const
  {
    std::vector<int> group;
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
    return group;
  }

  /// 1. Every disjoint candidate at once, closest first; the pairs that leave a port alone are
  /// dropped (before the solve for ports without any edge, after it for penalty edges).
  void removeDisjointAtOnce()
  {
    std::vector<int> group = disjointCandidates();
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
  }

  /// Whether candidate p shares no vertex of its kind with a removed pair.
  bool isFree(int p) const
  {
    const SingularityPair& candidate = result.candidates[p];
    bool free = true;
    for (const int q : result.removed)
      free = free && candidate.valence3 != result.candidates[q].valence3 &&
        candidate.valence5 != result.candidates[q].valence5;
    return free;
  }

  /// 2. Closest first, each candidate not yet taken, grown by the pairs at the ports it leaves
  /// alone until no port is left alone, no pair is there to add, or the group is too large.
  /// Passes repeat while one keeps a group: a kept group changes which ports are left alone.
  /// Measured: growth 12 and 6 passes remove no more pairs (suzanne_subdiv_f500/f2000,
  /// fandisk_like_f2000); the groups end at ports whose singularity has no free candidate.
  void removeGrownGroups()
  {
    constexpr int maximumPasses = 3;
    std::set<std::vector<int>> triedGroups; // removed ∪ group, as tried
    for (int pass = 0, kept = 1; pass < maximumPasses && kept > 0 && !outOfAttempts(); ++pass)
    {
      kept = 0;
      for (int p = 0; p < static_cast<int>(result.candidates.size()) && !outOfAttempts(); ++p)
        if (isFree(p) && growAndTry(p, triedGroups))
          ++kept;
    }
  }

  /// Grows the group {p} and tries it after each growth (unless result.removed ∪ group was tried
  /// before); true when a group was kept.
  bool growAndTry(int p, std::set<std::vector<int>>& triedGroups)
  {
    constexpr int maximumGrowth = 6;
    std::vector<int> group = { p };
    for (int growth = 0; growth <= maximumGrowth && !outOfAttempts(); ++growth)
    {
      const std::vector<int> all = merged(result.removed, group);
      std::vector<int> lonely = neighbourhood.orphanedPorts(all);
      if (lonely.empty())
      {
        if (!triedGroups.insert(all).second)
          return false;
        const Attempt outcome = tryGroup(group);
        if (outcome.accepted)
          return true;
        lonely = outcome.penaltyNodes;
      }
      if (lonely.empty())
        return false; // invalid layout or too dear: growing does not help
      const std::vector<int> added = pairsAtPorts(lonely, all);
      if (added.empty())
        return false;
      group = merged(group, added);
    }
    return false;
  }

  /// One free pair per lonely port node (the pair at that port, disjoint from `all` and from
  /// the pairs added before it), in the order of the nodes.
  std::vector<int> pairsAtPorts(const std::vector<int>& lonely, const std::vector<int>& all) const
  {
    std::vector<int> added;
    for (const int node : lonely)
    {
      const int q = neighbourhood.pairAtPort(node, merged(all, added));
      if (q >= 0)
        added.push_back(q);
    }
    return added;
  }

  const std::chrono::steady_clock::time_point start; ///< of the choice, for the safety cap
  const QuadMesh& mesh;
  const PortGraph& graph;
  const OptimalLayoutOptions& options;
  const PairRemovalOptions& removal;
  PairRemovalLayoutResult& result;
  const MatchingProblem original;
  const PairNeighbourhood neighbourhood;
  const std::vector<char> crossing;
  const OptimalLayoutOptions attemptOptions;
  std::vector<std::vector<int>> noGoods; ///< in G ids, gathered over all solves
  Step best;                             ///< the best accepted solve so far (B's at first)
  MatchingProblem bestProgram;           ///< its program
};

void chooseGreedily(const QuadMesh& mesh,
  const PortGraph& graph,
  const std::vector<int>& pairOfEdge,
  const OptimalLayoutOptions& options,
  const PairRemovalOptions& removal,
  PairRemovalLayoutResult& result)
{
  GreedyChoice(mesh, graph, pairOfEdge, options, removal, result).run();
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
