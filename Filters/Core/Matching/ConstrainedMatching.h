#ifndef QL_CONSTRAINED_MATCHING_H
#define QL_CONSTRAINED_MATCHING_H

#include "Matching/MatchingProblem.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace ql
{

/// Which engine solves P1 (DESIGN §5).
enum class SolverStrategy
{
  /// LEMON's minimum-weight perfect matching as the bound of a best-first branch-and-bound that
  /// branches on violated conflicts (found lazily through `conflictsAmong`). The default.
  LemonBranchAndBound,
  /// CBC with the conflicts found so far aggregated into clique rows, re-solved in an outer
  /// row-generation loop until the solution has no conflict; MIP start from the
  /// branch-and-bound heuristic's incumbent (or B).
  CbcLazyCliques,
  /// CBC with every conflict pair (`allConflicts`) as a row up front, one solve. For comparison
  /// only: it is the formulation that fails beyond ~300 000 pairs (paper, Figure 9).
  CbcAllPairs,
};

/// How virtual nodes (degree <= 1) are made to fit a perfect-matching oracle (DESIGN §5).
enum class VirtualNodeGadget
{
  /// Clique when it has at most as many slack edges as the graph has edges, else Copy.
  Automatic,
  /// Zero-weight slack edges between every two virtual nodes, plus one slack node joined to every
  /// virtual node when the node count is odd: the virtual nodes left free pair up among
  /// themselves. O(V²) slack edges.
  Clique,
  /// Two copies of the graph, each virtual node joined to its own copy by a zero-weight edge;
  /// a perfect matching is two matchings with the same free virtual nodes, so half of the
  /// optimum is the optimum. Doubles the graph, O(V) slack edges.
  Copy,
};

/// What a progress report of the matching stage carries (MatchingOptions::progress).
struct MatchingProgress
{
  double timeUsed = 0.0; ///< fraction of the time limit used, in [0, 1]
  /// The best objective found so far (a feasible selection, at most B's); NaN before any.
  double incumbent = std::numeric_limits<double>::quiet_NaN();
  /// A proven lower bound on the optimum (<= incumbent); NaN while some part of the problem
  /// has none yet (with several components: until every one has its root solved).
  double bound = std::numeric_limits<double>::quiet_NaN();
};

/// Options of the matching stage (DESIGN §5). Weights are already in the problem's edges (α is
/// applied by whoever builds the problem).
struct MatchingOptions
{
  double timeLimitSeconds = 60.0; ///< wall clock, whole solve; past it, return the best found
  /// Work budget, 0 = none: at most this many nodes per branch-and-bound tree (its dives not
  /// counted) and per CBC solve. Past it, return the best found with status TimeLimit, as for the
  /// clock; unlike the clock, a budget stops at the same place on every machine (tests use it).
  long long maxNodes = 0;
  SolverStrategy strategy = SolverStrategy::LemonBranchAndBound;
  /// 1: one search at a time, the same selection every run. 2 or more: the default engine keeps
  /// the one-thread schedule (the tree within its work budget, then CBC) and CBC's hand-over runs
  /// on `threads` threads in its deterministic mode, unless `sideBySide`; with `sideBySide` the
  /// same objective whenever Optimal, but which optimum is returned may vary.
  int threads = 1;
  /// threads >= 2, a problem in one component: the tree and CBC side by side from the start
  /// (cbcFallback) instead of one after the other. Off: on this loaded 2-core machine the race
  /// lost on every hard instance, the tree burning the second core (QuadLayoutCompareEngines
  /// --threads 2, wall s (CPU s), side by side at load 13.5 -> tree first at load 9.7):
  /// quadriflow_gargoyle ε = 0 8.6 (2.3) -> 2.9 (1.1), ε = 0.05 24.9 (6.7) -> 6.5 (2.6);
  /// torus_f30000 ε = 0: a CBC assertion (cutoff in doOneNode) side by side -> 5.5 (2.2).
  /// Several components always go tree-first.
  bool sideBySide = false;
  /// Same input, same result (CBC: its deterministic parallel mode). Only a time limit that
  /// strikes makes a result depend on the machine.
  bool deterministic = true;
  /// Stop when (objective - lowerBound) <= relativeGap · max(1, |objective|); 0 = prove optimum.
  double relativeGap = 0.0;
  /// Lagrangian multipliers on the conflicts found so far tighten the branch-and-bound's bounds.
  bool lagrangianBounds = true;
  /// After the root's multipliers: fix to 0 every edge whose reduced cost (LP dual of the
  /// matching polytope under the multipliers) proves it absent from any better solution; the
  /// tree and CBC then work on the rest.
  bool reducedCostFixing = true;
  VirtualNodeGadget virtualNodeGadget = VirtualNodeGadget::Automatic;
  /// LemonBranchAndBound with `allConflicts`: before any engine, unit propagation of x_e = 1 and
  /// x_e = 0 on the rows (probeMatchingProblem) removes every edge that lies in no feasible
  /// selection. Same optimum; a tighter conflict-free bound for the tree, a smaller model for CBC.
  bool probing = true;
  /// Solve each connected component of (matching graph ∪ conflict graph) on its own and add the
  /// results up (needs `allConflicts`; not done for CbcAllPairs). Same optimum, far smaller trees.
  bool decomposeComponents = true;
  /// LemonBranchAndBound only, with `allConflicts` and at most `fallbackMaximumPairs` pairs:
  /// CBC joins the tree, on the pairs as the rows of a clique cover (tighter and fewer than
  /// one row per pair). With `sideBySide` and threads >= 2 both run side by side (CBC after
  /// `cbcStartDelaySeconds`, which the easy instances never reach), trade incumbents, and the
  /// first proof stops the other. Otherwise (any thread count) the tree runs alone for at most
  /// `branchAndBoundMaximumMatchings` LEMON solves and at most `branchAndBoundMatchingWork`
  /// edges summed over its solves (work budgets, not a time: the hand-over point, hence the
  /// selection, is the same on every run and machine), then CBC gets the rest of the time,
  /// starting from the tree's incumbent and without the edges the tree fixed by reduced costs.
  /// The better result and bound are kept. Measured (CPU seconds, loaded 2-core machine): the
  /// tree wins where it needs about a thousand cheap matchings (suzanne_noeyes_f2000 at
  /// ε = 0.05: 1 059 matchings of 679 edges, 0.33 s, CBC all pairs 1.8 s); CBC from the tree's
  /// incumbent wins where matchings are large (quadriflow_gargoyle at ε = 0.05, 2 124 edges:
  /// 4.3 s after 300 matchings, 5.4 s after 1 000, 8.3 s after 2 000).
  bool cbcFallback = true;
  long long branchAndBoundMaximumMatchings = 2000;
  double branchAndBoundMatchingWork = 1e6;
  /// A negative delay starts CBC at the tree's first dive and lets it start even when the tree
  /// has finished by then (it is stopped at once): for tests that must see both sides run
  /// whatever the machine's load.
  double cbcStartDelaySeconds = 0.1;
  long long fallbackMaximumPairs = 2000000;
  /// One thread: no fallback with less time left than this (CBC 2.10.8 overruns short limits).
  double fallbackMinimumSeconds = 2.0;
  /// One thread: a root dive more than this far above the conflict-free bound
  /// ((incumbent - bound) / incumbent) hands over to CBC at once, before the multipliers
  /// (fandisk_like_f8000 at ε = 0.05: 48 %; the root's 300 subgradient matchings were 0.6 of
  /// 0.8 CPU s, CBC on pairs alone takes 0.2 s).
  double hopelessRootGap = 0.3;
  /// One thread: a tree whose root leaves its incumbent more than `poorStartGap` above the
  /// Lagrangian bound is far from a proof and its incumbent is a poor MIP start. It then keeps
  /// only `poorRootBudgetShare` of its matchings, and CBC gets CBC's default cuts and heuristics
  /// (on the clique rows, `poorStartCliqueRows`, else one row per pair as CbcAllPairs) instead of
  /// the tuned clique model, whose lack of heuristics only pays from a good start. Measured (CPU s,
  /// ε = 0.05, start gap; clique tuned -> pairs): quadriflow_gargoyle 11 %, 3.7 (pairs: time
  /// limit); suzanne_subdiv_f8000 25 %, 3.5 -> 1.6; fandisk_like_f8000 34 %, 1.2 -> 1.0; qm_neptune
  /// 77 %, 5.0 -> 2.2. Except where the clique cover has at most `largeCliqueRowShare` rows per
  /// pair: there the tuned clique model wins from any start (torus_f30000 at ε = 0: 14 %, 1.6 s
  /// tuned against 11 s on pairs; the meshes above: 19-28 %, gargoyle 14 %). With several
  /// components, the trees run first, each within its budget, and the components they leave open go
  /// to one CBC model together.
  double poorStartGap = 0.15;
  /// One thread, a poor start (above): the clique rows with CBC's default cuts and heuristics
  /// (preprocessed under the rules below) instead of one row per pair. Measured (CPU s, ε = 0.05,
  /// pairs -> clique rows): qm_neptune 1.48 -> 1.20 (4 280 clique rows for 15 055 pairs, the
  /// preprocessing now under the row cap), suzanne_subdiv_f8000 0.48 -> 0.21, fandisk_like_f8000
  /// 0.25 -> 0.15; quadriflow_gargoyle (a good start) unchanged.
  bool poorStartCliqueRows = true;
  /// One thread: CBC preprocesses its hand-over model (probing fixes columns and strengthens
  /// rows into cliques) when it has at most `cbcPreprocessMaximumRows` conflict rows and at least
  /// `cbcPreprocessMinimumRowShare` rows per conflict pair. Measured (CPU s, one thread, off ->
  /// on): quadriflow_gargoyle ε = 0.05 (2 370 clique rows for 16 522 pairs) 3.7 -> 2.4,
  /// suzanne_subdiv_f8000 ε = 0.05 (6 576 pair rows) 1.0 -> 0.5, torus_f30000 ε = 0 (2 223 for
  /// 15 487) 1.5 -> 1.4; qm_neptune ε = 0.05 (15 055 pair rows) 1.5 -> 1.9, its preprocessing
  /// alone 1.2 s, hence the cap. Where the cover's cliques are large (few rows per pair) they
  /// hold what the probing would find, and it only costs: quadriflow_gargoyle ε = 0 (898 rows for
  /// 75 294 pairs) 0.75 -> 0.91, suzanne_subdiv_f8000 ε = 0 (800 for 42 941) 0.63 -> 0.82.
  /// CBC's preprocessing cannot be interrupted: a time limit or an abort waits for it (about
  /// 0.4 s at suzanne_subdiv_f8000's 6 576 rows; 0 here turns it off).
  int cbcPreprocessMaximumRows = 10000;
  /// With CBC's defaults (a poor start) and its preprocessing due (above): CBC first solves the
  /// root alone, without preprocessing and with at most this many cut passes (0: not), and
  /// preprocesses only when that root leaves a gap. After probing (`probing`) the preprocessing
  /// finds no fixing; on qm_neptune at ε = 0.05 it costs 0.44 of CBC's 0.8 CPU s while the root
  /// alone closes the gap in 7 passes (0.36 s); where it pays (suzanne_subdiv_f8000 at ε = 0.05:
  /// 0.1 s preprocessed against 1.5 without, torus_f30000 at ε = 0: 1.1 against 5.0) the capped
  /// root costs 0.2-0.5 s more.
  int rootCutPassesBeforePreprocessing = 10;
  double cbcPreprocessMinimumRowShare = 0.05;
  double largeCliqueRowShare = 0.16;
  double poorRootBudgetShare = 0.25;
  /// Progress and abort (STYLE): called about every 0.1 s of solving with the fraction of the
  /// time limit used and the incumbent and bound so far (of the whole problem); returning false
  /// stops the solve, which then returns its best selection so far (never worse than B) with status
  /// Aborted. The default engine's CBC stage stops at its next node or cut pass; the CBC strategies
  /// (CbcLazyCliques, CbcAllPairs) are not interrupted.
  std::function<bool(const MatchingProgress&)> progress;
};

/// How a solve ended (cf. LEMON's ProblemType).
enum class SolveStatus
{
  Optimal,    ///< proven optimal (within `relativeGap`)
  TimeLimit,  ///< stopped by the time limit (or maxNodes): the best found, never worse than B
  Aborted,    ///< stopped by MatchingOptions::progress: the best found so far, never worse than B
  Infeasible, ///< no conflict-free matching exists (cannot happen when B is valid)
  Failed,     ///< bad input or a solver failure; `message` says why
};

/// Readable name of a status ("Optimal", "TimeLimit", ...).
const char* toString(SolveStatus status);
/// Readable name of a strategy ("LemonBranchAndBound", ...).
const char* toString(SolverStrategy strategy);

/// The result of P1 (DESIGN §5) with its certificate data.
struct MatchingResult
{
  SolveStatus status = SolveStatus::Failed;
  std::vector<int> selectedEdges;    ///< sorted edge ids; never worse than B; empty on Failed
  double objective = 0.0;            ///< Σ w_e over selectedEdges
  double baseComplexObjective = 0.0; ///< Σ w_e over B
  double lowerBound = 0.0;           ///< proven lower bound on the optimum (<= objective)
  double gap = 0.0;                  ///< (objective - lowerBound) / max(1, |objective|)
  int conflictRowsUsed = 0;          ///< clique rows of the Lagrangian (B&B) or rows in the MIP
  int conflictPairsFound = 0;        ///< distinct conflicting pairs discovered by the oracle
  int iterations = 0;                ///< B&B nodes solved, or outer CBC rounds
  double solveSeconds = 0.0;         ///< wall clock
  std::string message;               ///< why, when status != Optimal; else a short summary
};

/// Solves P1 (DESIGN §5): a minimum-weight matching covering every ordinary node exactly once
/// and every virtual node at most once, with no conflicting pair (queried lazily through
/// `problem.conflictsAmong`) and every no-good row respected.
/// Preconditions, checked (status Failed if broken): node ids in range, no self-loop, B is a
/// conflict-free matching that covers every ordinary node, `conflictsAmong` is set
/// (`allConflicts` too for CbcAllPairs). Deterministic for a fixed strategy unless the time limit
/// strikes.
MatchingResult solveConstrainedMatching(const MatchingProblem& problem,
  const MatchingOptions& options = MatchingOptions());

} // namespace ql

#endif
