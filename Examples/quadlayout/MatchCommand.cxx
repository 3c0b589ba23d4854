#include "CommandLine.h"
#include "PipelineFigures.h"
#include "StagePipeline.h"
#include "StatsCommand.h"

#include <unistd.h>

namespace qlcli
{

//------------------------------------------------------------------------------
int configureMatcher(const Arguments& arguments, vtkConstrainedMatching* matcher)
{
  matcher->SetAlpha(arguments.number("alpha", 10.0, 0.0, 1.0e6));
  matcher->SetTimeLimit(arguments.number("time-limit", 60.0, 0.001, 1.0e7));
  matcher->SetThreads(arguments.integer("threads", 1, 1, 256));
  const std::string strategy = arguments.text("strategy", "lemon");
  if (strategy == "lemon")
    matcher->SetStrategy(vtkConstrainedMatching::LemonBranchAndBound);
  else if (strategy == "cbc")
    matcher->SetStrategy(vtkConstrainedMatching::CbcLazyCliques);
  else if (strategy == "cbc-all-pairs")
    matcher->SetStrategy(vtkConstrainedMatching::CbcAllPairs);
  else
    throw UsageError("--strategy expects lemon, cbc or cbc-all-pairs, got '" + strategy + "'");
  return 0;
}

//------------------------------------------------------------------------------
void configureMemory(const Arguments& arguments, vtkPortGraphBuilder* graphBuilder)
{
  // Half the physical memory by default: the budget is for G and its conflicts alone, and the
  // mesh, the solver and the remesh need their share.
  const double physical = static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
    static_cast<double>(sysconf(_SC_PAGE_SIZE)) / 1048576.0;
  graphBuilder->SetMaximumMemory(
    arguments.number("max-memory", physical > 0 ? physical / 2 : 0.0, 1.0, 1.0e9));
}

//------------------------------------------------------------------------------
int runMatch(int argc, char** argv, int first)
{
  const Arguments arguments(argc,
    argv,
    first,
    { "json", "cut-features" },
    { "alpha", "epsilon", "time-limit", "strategy", "threads", "max-memory", "feature-angle" });
  const double epsilon = arguments.number("epsilon", 0.0, 0.0, 1.0);
  StagePipeline pipeline(meshArgument(arguments));
  configureMatcher(arguments, pipeline.matcher());
  configureMemory(arguments, pipeline.graphBuilder());
  configureFeatures(arguments, pipeline, true);
  pipeline.runMatching(epsilon);
  JsonObject json = baseComplexFigures(pipeline);
  const JsonObject graph = portGraphFigures(pipeline), matching = matchingFigures(pipeline);
  json.append(graph);
  json.append(matching);
  json.add("seconds", stageTimes(pipeline));
  printFigures(pipeline, arguments.has("json"), json, { graph, matching }, epsilon);
  return 0;
}

} // namespace qlcli
