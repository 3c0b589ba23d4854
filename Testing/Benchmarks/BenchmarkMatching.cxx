// Engines of P1 (DESIGN §5) on synthetic crossing-segment instances: LEMON branch-and-bound,
// CBC with lazy clique rows, CBC with every pair row up front. Not run by ctest:
//   QuadLayoutBenchmarks [--benchmark_filter=...]   (QL_BENCHMARK_TIME_LIMIT, default 30 s)

#include "Matching/ConstrainedMatching.h"
#include "MatchingProblemGenerators.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

namespace
{

struct Instance
{
  const char* name;
  ql::CrossingSegmentsOptions options;
};

ql::CrossingSegmentsOptions instanceOptions(int columns, int rows, double radius, double cone)
{
  ql::CrossingSegmentsOptions options;
  options.columns = columns;
  options.rows = rows;
  options.radius = radius;
  options.coneSlope = cone;
  return options;
}

const Instance kInstances[] = {
  { "grid42_r5", instanceOptions(42, 42, 5.0, 1.0) },      // ~4k binaries, ~12k conflicts
  { "grid30_r10", instanceOptions(30, 30, 10.0, 1.0) },    // ~7k binaries, ~310k conflicts
  { "grid40_r9.5", instanceOptions(40, 40, 9.5, 1.0) },    // ~11k binaries, ~400k conflicts
  { "hard20_cone1.2", instanceOptions(20, 20, 5.0, 1.2) }, // wide cones: many tight conflicts
};

const ql::MatchingProblem& problemFor(int index)
{
  static std::map<int, ql::MatchingProblem> cache;
  auto found = cache.find(index);
  if (found == cache.end())
  {
    found = cache.emplace(index, ql::makeCrossingSegmentsProblem(kInstances[index].options)).first;
  }
  return found->second;
}

double timeLimit()
{
  const char* value = std::getenv("QL_BENCHMARK_TIME_LIMIT");
  return value != nullptr ? std::atof(value) : 30.0;
}

void solve(benchmark::State& state, int index, ql::SolverStrategy strategy)
{
  const ql::MatchingProblem& problem = problemFor(index);
  const double conflicts = static_cast<double>(problem.allConflicts().size());
  ql::MatchingResult result;
  for (auto _ : state)
  {
    ql::MatchingOptions options;
    options.strategy = strategy;
    options.timeLimitSeconds = timeLimit();
    result = ql::solveConstrainedMatching(problem, options);
    // Not DoNotOptimize(result.objective): Benchmark 1.7's "+m,r" constraint garbles doubles.
    benchmark::ClobberMemory();
  }
  state.counters["binaries"] = static_cast<double>(problem.edges.size());
  state.counters["conflicts"] = conflicts;
  state.counters["optimal"] = result.status == ql::SolveStatus::Optimal ? 1.0 : 0.0;
  state.counters["objective"] = result.objective;
  state.counters["B"] = result.baseComplexObjective;
  state.counters["lowerBound"] = result.lowerBound;
  state.counters["gap"] = result.gap;
  state.counters["iterations"] = result.iterations;
  state.counters["rows"] = result.conflictRowsUsed;
  state.counters["pairsFound"] = result.conflictPairsFound;
  state.SetLabel(std::string(ql::toString(result.status)) + " objective " +
    std::to_string(static_cast<long long>(std::llround(result.objective))));
}

const int kRegistered = []
{
  const ql::SolverStrategy strategies[] = { ql::SolverStrategy::LemonBranchAndBound,
    ql::SolverStrategy::CbcLazyCliques,
    ql::SolverStrategy::CbcAllPairs };
  for (int index = 0; index < static_cast<int>(std::size(kInstances)); ++index)
  {
    for (ql::SolverStrategy strategy : strategies)
    {
      const std::string name =
        std::string("Matching/") + kInstances[index].name + "/" + ql::toString(strategy);
      benchmark::RegisterBenchmark(
        name.c_str(), [index, strategy](benchmark::State& state) { solve(state, index, strategy); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
    }
  }
  return 0;
}();

} // namespace

BENCHMARK_MAIN();
