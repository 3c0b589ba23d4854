#include "CommandLine.h"
#include "PipelineFigures.h"
#include "StagePipeline.h"
#include "StatsCommand.h"

namespace qlcli
{

//------------------------------------------------------------------------------
int runGraph(int argc, char** argv, int first)
{
  const Arguments arguments(
    argc, argv, first, { "json", "cut-features" }, { "epsilon", "max-memory", "feature-angle" });
  const double epsilon = arguments.number("epsilon", 0.0, 0.0, 1.0);
  StagePipeline pipeline(meshArgument(arguments));
  configureMemory(arguments, pipeline.graphBuilder());
  configureFeatures(arguments, pipeline, true);
  pipeline.runPortGraph(epsilon);
  JsonObject json = baseComplexFigures(pipeline);
  const JsonObject graph = portGraphFigures(pipeline);
  json.append(graph);
  json.add("seconds", stageTimes(pipeline));
  printFigures(pipeline, arguments.has("json"), json, { graph }, epsilon);
  return 0;
}

} // namespace qlcli
