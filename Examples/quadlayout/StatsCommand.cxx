#include "StatsCommand.h"

#include "CommandLine.h"
#include "JsonWriter.h"
#include "PipelineFigures.h"
#include "StagePipeline.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkQuadMeshValidator.h>
#include <vtkSingularityExtractor.h>

#include <iomanip>
#include <iostream>

namespace qlcli
{

namespace
{
namespace arrays = vtkQuadLayoutArrays;

//------------------------------------------------------------------------------
void printTable(StagePipeline& pipeline)
{
  vtkPolyData* mesh = pipeline.extractor()->GetOutput();
  vtkPolyData* validated = pipeline.validator()->GetOutput();
  const auto row = [](const char* name, long long value)
  { std::cout << "  " << std::left << std::setw(28) << name << value << "\n"; };
  std::cout << pipeline.inputName() << "\n";
  row("vertices", mesh->GetNumberOfPoints());
  row("faces", mesh->GetNumberOfPolys());
  row("boundary loops", field(mesh, arrays::NumberOfBoundaryLoops));
  row("Euler characteristic", field(mesh, arrays::EulerCharacteristic));
  row("connected components", field(validated, arrays::ConnectedComponents));
  std::cout << "  " << std::left << std::setw(28) << "validity problems"
            << "none"
            << (field(validated, "NumberOfUnusedPoints") > 0 ? " (unused points: " +
                     std::to_string(field(validated, "NumberOfUnusedPoints")) + ")"
                                                             : std::string())
            << "\n";
  row("singular vertices", field(mesh, arrays::NumberOfSingularities));
  if (vtkDataArray* histogram = mesh->GetFieldData()->GetArray(arrays::SingularitiesByValence))
    for (vtkIdType i = 0; i < histogram->GetNumberOfTuples(); ++i)
      std::cout << "    valence " << std::left << std::setw(18)
                << static_cast<int>(histogram->GetComponent(i, 0))
                << static_cast<long long>(histogram->GetComponent(i, 1)) << "\n";
  row("  on the boundary", field(mesh, arrays::NumberOfBoundarySingularities));
  row("separatrices of B", field(mesh, arrays::NumberOfSeparatrices));
  row("longest separatrix (edges)", field(mesh, arrays::LongestSeparatrix));
  row("patches of B", field(mesh, arrays::NumberOfBaseComplexPatches));
  vtkPolyData* features = pipeline.featureCurves()->GetOutput();
  std::cout << "  " << std::left << std::setw(28) << "feature angle (degrees)"
            << pipeline.featureCurves()->GetFeatureAngle() << "\n";
  row("feature edges", field(features, arrays::NumberOfFeatureEdges));
  row("feature curves", field(features, arrays::NumberOfFeatureCurves));
  row("feature corners", field(features, arrays::NumberOfFeatureCorners));
  if (field(mesh, arrays::NumberOfSingularities) == 0)
    std::cout << "  note: no singular vertex: there is no layout to optimise (the mesh is "
                 "passed through unchanged)\n";
}

} // namespace

//------------------------------------------------------------------------------
std::string meshArgument(const Arguments& arguments)
{
  if (arguments.positional().size() > 1)
    throw UsageError(
      "expected at most one mesh file, got " + std::to_string(arguments.positional().size()));
  return arguments.positional().empty() ? std::string() : arguments.positional()[0];
}

//------------------------------------------------------------------------------
void configureFeatures(const Arguments& arguments, StagePipeline& pipeline, bool cutAllowed)
{
  const double degrees = arguments.number("feature-angle", 35.0, 0.0, 180.0);
  // At 0 the user's feature edges (OBJ `l` lines, FeatureEdge line cells) are still cut, as
  // `run` does; without them the cut is the input itself.
  const bool cut = cutAllowed && arguments.has("cut-features");
  pipeline.setFeatures(degrees, cut);
}

//------------------------------------------------------------------------------
int runStats(int argc, char** argv, int first)
{
  const Arguments arguments(argc, argv, first, { "json" }, { "feature-angle" });
  StagePipeline pipeline(meshArgument(arguments));
  configureFeatures(arguments, pipeline, false);
  pipeline.runBaseComplex();
  if (arguments.has("json"))
  {
    JsonObject json = baseComplexFigures(pipeline);
    json.add("seconds", stageTimes(pipeline));
    json.write(std::cout);
    std::cout << "\n";
  }
  else
    printTable(pipeline);
  return 0;
}

} // namespace qlcli
