#include "CommandLine.h"
#include "PipelineFigures.h"
#include "StagePipeline.h"
#include "StatsCommand.h"

#include <iomanip>
#include <iostream>

namespace qlcli
{

//------------------------------------------------------------------------------
int runGraph(int argc, char** argv, int first)
{
  const Arguments arguments(argc, argv, first, { "json" }, { "epsilon" });
  const double epsilon = arguments.number("epsilon", 0.0, 0.0, 1.0);
  StagePipeline pipeline(meshArgument(arguments));
  pipeline.runPortGraph(epsilon);
  JsonObject json = baseComplexFigures(pipeline);
  const JsonObject graph = portGraphFigures(pipeline);
  json.append(graph);
  json.add("seconds", stageTimes(pipeline));
  if (arguments.has("json"))
  {
    json.write(std::cout);
    std::cout << "\n";
    return 0;
  }
  std::cout << pipeline.inputName() << " (epsilon " << epsilon << ")\n";
  graph.writeTable(std::cout);
  for (const StageTime& t : pipeline.times())
    std::cout << "  " << std::left << std::setw(28) << (t.stage + " (s)") << std::fixed
              << std::setprecision(4) << t.seconds << "\n";
  return 0;
}

} // namespace qlcli
