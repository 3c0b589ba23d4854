// The engines of P1 (DESIGN §5) on real meshes, interleaved (A, B, A, B, ...) so that a loaded
// machine slows every engine alike: one markdown row per mesh, ε and engine with the solve
// seconds of every repetition, their median, the status, objective and bound. Not run by ctest.
//   QuadLayoutCompareEngines [--repeat N] [--time-limit S] [--threads N] [--epsilon E]...
//     [--engine default|cbc-all-pairs|cbc|tree-only|cbc-cliques]... MESH|FOLDER...
// Without --epsilon: 0 and 0.05; without --engine: default and cbc-all-pairs.

#include "FilterTestUtilities.h"
#include "Matching/ConstrainedMatching.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraph.h"
#include "PortGraph/PortGraphProblem.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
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
    options.branchAndBoundMaximumSeconds = 0.0;
  }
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

} // namespace

int main(int argc, char** argv)
{
  const Settings settings = parse(argc, argv);
  if (settings.meshes.empty())
  {
    std::cerr << "usage: QuadLayoutCompareEngines [--repeat N] [--time-limit S] [--threads N] "
                 "[--epsilon E]... [--engine NAME]... MESH|FOLDER...\n";
    return 2;
  }
  std::printf("| mesh | ε | edges | pairs | engine | seconds (each run) | median s | status | "
              "objective | bound |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : settings.meshes)
  {
    const ql::QuadMesh mesh = ql::toQuadMesh(ql::test::readMesh(path));
    for (double epsilon : settings.epsilons)
    {
      ql::PortGraphOptions graphOptions;
      graphOptions.epsilon = epsilon;
      const ql::PortGraph graph = ql::buildPortGraph(mesh, graphOptions);
      const ql::MatchingProblem problem = ql::makeMatchingProblem(mesh, graph, 10.0);
      const std::size_t pairs = problem.allConflicts().size();
      std::map<std::string, std::vector<double>> seconds;
      std::map<std::string, ql::MatchingResult> last;
      for (int run = 0; run < settings.repeat; ++run)
      {
        for (const std::string& engine : settings.engines)
        {
          // EXPERIMENT: "name+VAR=value;VAR=value" sets environment variables for that run.
          const std::string::size_type plus = engine.find('+');
          std::vector<std::string> names;
          if (plus != std::string::npos)
          {
            std::stringstream list(engine.substr(plus + 1));
            std::string item;
            while (std::getline(list, item, ';'))
            {
              const std::string::size_type eq = item.find('=');
              names.push_back(item.substr(0, eq));
              setenv(names.back().c_str(), item.substr(eq + 1).c_str(), 1);
            }
          }
          const ql::MatchingResult result = ql::solveConstrainedMatching(
            problem, engineOptions(engine.substr(0, plus), settings));
          for (const std::string& name : names)
            unsetenv(name.c_str());
          seconds[engine].push_back(result.solveSeconds);
          last[engine] = result;
        }
      }
      for (const std::string& engine : settings.engines)
      {
        std::vector<double> times = seconds[engine];
        std::ostringstream each;
        for (std::size_t i = 0; i < times.size(); ++i)
          each << (i ? " " : "") << std::fixed << std::setprecision(2) << times[i];
        std::sort(times.begin(), times.end());
        const double median = times.size() % 2 == 1
          ? times[times.size() / 2]
          : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
        const ql::MatchingResult& result = last[engine];
        std::printf("| %s | %g | %zu | %zu | %s | %s | %.2f | %s | %.0f | %.1f |\n",
          baseName(path).c_str(),
          epsilon,
          problem.edges.size(),
          pairs,
          engine.c_str(),
          each.str().c_str(),
          median,
          ql::toString(result.status),
          result.objective,
          result.lowerBound);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
