// The engines of P1 (DESIGN §5) on real meshes, interleaved (A, B, A, B, ...) so that a loaded
// machine slows every engine alike: one markdown row per mesh, ε and engine with the solve
// seconds of every repetition, their median, the status, objective and bound. Not run by ctest.
//   QuadLayoutCompareEngines [--repeat N] [--time-limit S] [--threads N] [--epsilon E]...
//     [--engine default|default-budget=N|default-preprocess-rows=N|default-poor-pairs|
//      default-side-by-side|default-no-probing|default-no-root-first|default-before|
//      cbc-all-pairs|cbc|tree-only|cbc-cliques]... MESH|FOLDER...
// Without --epsilon: 0 and 0.05; without --engine: default and cbc-all-pairs. default-budget=N is
// the default engine with N LEMON matchings before the one-thread hand-over to CBC;
// default-preprocess-rows=N lets CBC preprocess hand-over models of at most N conflict rows;
// default-poor-pairs hands a poor start to CBC on one row per pair (poorStartCliqueRows off);
// default-side-by-side races the tree and CBC on one component with --threads 2 (sideBySide);
// default-no-probing skips the probing that removes edges of no feasible selection (probing);
// default-no-root-first preprocesses at once (rootCutPassesBeforePreprocessing 0);
// default-before does neither.
// --crossing CxR:RADIUS:CONE[:SEED] adds a synthetic crossing-segment instance (C×R grid points,
// MatchingProblemGenerators.h) beyond the shared meshes: 40x40:9.5:1 has ~11 k binaries and
// ~400 k conflict pairs, 60x60:9.5:1 ~1 M.

#include "FilterTestUtilities.h"
#include "Matching/ConstrainedMatching.h"
#include "MatchingProblemGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraph.h"
#include "PortGraph/PortGraphProblem.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <dirent.h>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{

struct Settings
{
  int repeat = 2;
  double timeLimit = 60.0;
  int threads = 1;
  std::vector<double> epsilons;
  std::vector<std::string> engines;
  std::vector<std::string> meshes;
  std::vector<std::string> crossing; ///< CxR:RADIUS:CONE[:SEED]
};

bool isDirectory(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

/// The .obj and .off files of a folder, sorted.
std::vector<std::string> meshesIn(const std::string& folder)
{
  std::vector<std::string> found;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (const dirent* entry = readdir(dir))
    {
      const std::string name = entry->d_name;
      const std::string::size_type dot = name.rfind('.');
      if (dot != std::string::npos && (name.substr(dot) == ".obj" || name.substr(dot) == ".off"))
      {
        found.push_back(folder + "/" + name);
      }
    }
    closedir(dir);
  }
  std::sort(found.begin(), found.end());
  return found;
}

Settings parse(int argc, char** argv)
{
  Settings settings;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    const bool hasValue = i + 1 < argc;
    if (argument == "--repeat" && hasValue)
      settings.repeat = std::max(1, std::atoi(argv[++i]));
    else if (argument == "--time-limit" && hasValue)
      settings.timeLimit = std::atof(argv[++i]);
    else if (argument == "--threads" && hasValue)
      settings.threads = std::max(1, std::atoi(argv[++i]));
    else if (argument == "--epsilon" && hasValue)
      settings.epsilons.push_back(std::atof(argv[++i]));
    else if (argument == "--crossing" && hasValue)
      settings.crossing.push_back(argv[++i]);
    else if (argument == "--engine" && hasValue)
      settings.engines.push_back(argv[++i]);
    else if (isDirectory(argument))
    {
      for (const std::string& mesh : meshesIn(argument))
        settings.meshes.push_back(mesh);
    }
    else
      settings.meshes.push_back(argument);
  }
  if (settings.epsilons.empty())
    settings.epsilons = { 0.0, 0.05 };
  if (settings.engines.empty())
    settings.engines = { "default", "cbc-all-pairs" };
  return settings;
}

/// The options of one named engine.
ql::MatchingOptions engineOptions(const std::string& engine, const Settings& settings)
{
  ql::MatchingOptions options;
  options.timeLimitSeconds = settings.timeLimit;
  options.threads = settings.threads;
  if (engine == "cbc-all-pairs")
    options.strategy = ql::SolverStrategy::CbcAllPairs;
  else if (engine == "cbc")
    options.strategy = ql::SolverStrategy::CbcLazyCliques;
  else if (engine == "tree-only")
    options.cbcFallback = false;
  else if (engine == "cbc-cliques")
  {
    // The default engine's CBC part alone: one thread, no time for the tree.
    options.threads = 1;
    options.branchAndBoundMaximumMatchings = 0;
  }
  else if (engine == "default-poor-pairs")
    options.poorStartCliqueRows = false;
  else if (engine == "default-no-probing")
    options.probing = false;
  else if (engine == "default-no-root-first")
    options.rootCutPassesBeforePreprocessing = 0;
  else if (engine == "default-before")
  {
    // The default engine before probing and the root-first solve (main on 2026-12-22).
    options.probing = false;
    options.rootCutPassesBeforePreprocessing = 0;
  }
  else if (engine == "default-side-by-side")
    options.sideBySide = true;
  else if (engine.rfind("default-budget=", 0) == 0)
    options.branchAndBoundMaximumMatchings = std::atoll(engine.c_str() + 15);
  else if (engine.rfind("default-preprocess-rows=", 0) == 0)
    options.cbcPreprocessMaximumRows = std::atoi(engine.c_str() + 24);
  else if (engine != "default")
  {
    std::cerr << "unknown engine '" << engine << "'\n";
    std::exit(2);
  }
  return options;
}

std::string baseName(const std::string& path)
{
  const std::string::size_type slash = path.rfind('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return name.substr(0, name.rfind('.'));
}

//------------------------------------------------------------------------------------------------
/// Runs every engine `repeat` times, interleaved, and prints one row per engine.
void compareEngines(const std::string& name,
  const std::string& epsilon,
  const ql::MatchingProblem& problem,
  const Settings& settings)
{
  const std::size_t pairs = problem.allConflicts().size();
  std::map<std::string, std::vector<double>> seconds, cpu;
  std::map<std::string, ql::MatchingResult> last;
  for (int run = 0; run < settings.repeat; ++run)
  {
    for (const std::string& engine : settings.engines)
    {
      const std::clock_t cpuStart = std::clock();
      const ql::MatchingResult result =
        ql::solveConstrainedMatching(problem, engineOptions(engine, settings));
      seconds[engine].push_back(result.solveSeconds);
      cpu[engine].push_back(static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC);
      last[engine] = result;
    }
  }
  for (const std::string& engine : settings.engines)
  {
    std::vector<double> times = seconds[engine];
    std::ostringstream each;
    for (std::size_t i = 0; i < times.size(); ++i)
      each << (i ? " " : "") << std::fixed << std::setprecision(2) << times[i] << " ("
           << cpu[engine][i] << ")";
    std::sort(times.begin(), times.end());
    const double median = times.size() % 2 == 1
      ? times[times.size() / 2]
      : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
    const ql::MatchingResult& result = last[engine];
    std::printf("| %s | %s | %zu | %zu | %s | %s | %.2f | %s | %.0f | %.1f |\n",
      name.c_str(),
      epsilon.c_str(),
      problem.edges.size(),
      pairs,
      engine.c_str(),
      each.str().c_str(),
      median,
      ql::toString(result.status),
      result.objective,
      result.lowerBound);
    if (std::getenv("QL_SHOW_MESSAGE") != nullptr)
      std::printf("    %s\n", result.message.c_str());
    std::fflush(stdout);
  }
}

//------------------------------------------------------------------------------------------------
/// "CxR:RADIUS:CONE[:SEED]" as generator options; exits on a malformed text.
ql::CrossingSegmentsOptions crossingOptions(const std::string& text)
{
  ql::CrossingSegmentsOptions options;
  unsigned seed = 1;
  const int read = std::sscanf(text.c_str(),
    "%dx%d:%lf:%lf:%u",
    &options.columns,
    &options.rows,
    &options.radius,
    &options.coneSlope,
    &seed);
  if (read < 4)
  {
    std::cerr << "--crossing expects CxR:RADIUS:CONE[:SEED], got '" << text << "'\n";
    std::exit(2);
  }
  options.seed = seed;
  return options;
}

} // namespace

int main(int argc, char** argv)
{
  const Settings settings = parse(argc, argv);
  if (settings.meshes.empty() && settings.crossing.empty())
  {
    std::cerr << "usage: QuadLayoutCompareEngines [--repeat N] [--time-limit S] [--threads N] "
                 "[--epsilon E]... [--engine NAME]... [--crossing CxR:RADIUS:CONE[:SEED]]... "
                 "MESH|FOLDER...\n";
    return 2;
  }
  std::printf("| mesh | ε | edges | pairs | engine | wall s (CPU s) each run | median wall s | "
              "status | objective | bound |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : settings.meshes)
  {
    const ql::QuadMesh mesh = ql::toQuadMesh(ql::test::readMesh(path));
    for (double epsilon : settings.epsilons)
    {
      ql::PortGraphOptions graphOptions;
      graphOptions.epsilon = epsilon;
      const ql::PortGraph graph = ql::buildPortGraph(mesh, graphOptions);
      std::ostringstream label;
      label << epsilon;
      compareEngines(
        baseName(path), label.str(), ql::makeMatchingProblem(mesh, graph, 10.0), settings);
    }
  }
  for (const std::string& text : settings.crossing)
  {
    compareEngines(
      "crossing " + text, "-", ql::makeCrossingSegmentsProblem(crossingOptions(text)), settings);
  }
  return 0;
}
