#include "CommandLine.h"
#include "PipelineFigures.h"
#include "StagePipeline.h"
#include "StatsCommand.h"

#include <iomanip>
#include <iostream>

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
int runMatch(int argc, char** argv, int first)
{
  const Arguments arguments(argc, argv, first, { "json" },
    { "alpha", "epsilon", "time-limit", "strategy", "threads" });
  const double epsilon = arguments.number("epsilon", 0.0, 0.0, 1.0);
  StagePipeline pipeline(meshArgument(arguments));
  configureMatcher(arguments, pipeline.matcher());
  pipeline.runMatching(epsilon);
  JsonObject json = baseComplexFigures(pipeline);
  json.append(portGraphFigures(pipeline));
  const JsonObject matching = matchingFigures(pipeline);
  json.append(matching);
  json.add("seconds", stageTimes(pipeline));
  if (arguments.has("json"))
  {
    json.write(std::cout);
    std::cout << "\n";
    return 0;
  }
  std::cout << pipeline.inputName() << " (epsilon " << epsilon << ")\n";
  portGraphFigures(pipeline).writeTable(std::cout);
  matching.writeTable(std::cout);
  for (const StageTime& t : pipeline.times())
    std::cout << "  " << std::left << std::setw(28) << (t.stage + " (s)") << std::fixed
              << std::setprecision(4) << t.seconds << "\n";
  return 0;
}

} // namespace qlcli
