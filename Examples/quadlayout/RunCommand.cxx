#include "CommandLine.h"
#include "ExportCommand.h"
#include "LayoutPicture.h"
#include "PairFigures.h"
#include "PipelineFigures.h"
#include "RemeshFigures.h"
#include "RunRemesh.h"
#include "StagePipeline.h"
#include "StatsCommand.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkQuadMeshWriter.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <sys/stat.h>
#include <utility>

namespace qlcli
{

namespace
{
void writeMesh(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkQuadMeshWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  if (!writer->Write())
    throw InputError("cannot write " + path);
}

/// mkdir -p: creates `path` and its missing parents.
void makeDirectory(const std::string& path)
{
  for (size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1))
  {
    const std::string prefix = path.substr(0, slash);
    struct stat info;
    if (stat(prefix.c_str(), &info) == 0)
    {
      if (!S_ISDIR(info.st_mode))
        throw InputError(prefix + " exists and is not a directory");
    }
    else if (mkdir(prefix.c_str(), 0755) != 0)
      throw InputError("cannot create the output directory " + prefix);
    if (slash == std::string::npos)
      return;
  }
}

/// stats.json's figures of every stage and of the remeshed mesh `remeshed`.
JsonObject runFigures(StagePipeline& pipeline, vtkPolyData* remeshed)
{
  JsonObject json = baseComplexFigures(pipeline);
  json.append(portGraphFigures(pipeline));
  json.append(matchingFigures(pipeline));
  json.append(remeshFigures(remeshed));
  json.append(pairRemovalFigures(pipeline.matcher(), remeshed));
  json.add("remeshed_faces", static_cast<long long>(remeshed->GetNumberOfPolys()));
  json.add("remeshed_vertices", static_cast<long long>(remeshed->GetNumberOfPoints()));
  json.add("layout_nodes", field(remeshed, vtkQuadLayoutArrays::NumberOfLayoutNodes));
  json.add("layout_arcs", field(remeshed, vtkQuadLayoutArrays::NumberOfLayoutArcs));
  // The patch statistics field arrays (min, max, mean), where the remesher wrote them.
  for (const auto& [array, key] :
    { std::pair{ vtkQuadLayoutArrays::AspectRatioStatistics, "patch_aspect_ratio" },
      std::pair{ vtkQuadLayoutArrays::CornerAngleStatistics, "patch_corner_angle_degrees" } })
    if (vtkDataArray* a = remeshed->GetFieldData()->GetArray(array))
      json.add(key,
        JsonObject()
          .add("min", a->GetComponent(0, 0))
          .add("max", a->GetComponent(0, 1))
          .add("mean", a->GetComponent(0, 2)));
  return json;
}

/// layout.png in `directory`: "written", or "skipped: " and why writeLayoutPicture could not.
std::string writePicture(StagePipeline& pipeline, const std::string& directory)
{
  vtkPolyData* remeshed = pipeline.remesher()->GetOutput(0);
  std::string pictureNote = "written";
  LayoutPictureContent content;
  content.input = pipeline.extractor()->GetOutput(0);
  content.baseSeparatrices = pipeline.extractor()->GetSeparatricesOutput();
  content.singularities = pipeline.extractor()->GetSingularitiesOutput();
  content.remeshed = remeshed;
  content.layoutArcs = pipeline.remesher()->GetLayoutOutput();
  content.featureCurves = pipeline.featureCurves()->GetOutput();
  content.singularityPairs = pipeline.matcher()->GetPairsOutput();
  content.baseComplexPatches = static_cast<int>(
    field(pipeline.extractor()->GetOutput(0), vtkQuadLayoutArrays::NumberOfBaseComplexPatches));
  content.layoutPatches =
    static_cast<int>(field(remeshed, vtkQuadLayoutArrays::NumberOfLayoutPatches));
  std::string why;
  const auto pictureStart = std::chrono::steady_clock::now();
  if (!writeLayoutPicture(content, directory + "/layout.png", 2400, 800, why))
  {
    pictureNote = "skipped: " + why;
    std::cerr << "quadlayout: layout.png " << pictureNote << std::endl;
  }
  else
    std::cerr
      << "quadlayout: picture done in "
      << std::chrono::duration<double>(std::chrono::steady_clock::now() - pictureStart).count()
      << " s" << std::endl;
  return pictureNote;
}
} // namespace

//------------------------------------------------------------------------------
int runRun(int argc, char** argv, int first)
{
  const auto start = std::chrono::steady_clock::now();
  const Arguments arguments(argc,
    argv,
    first,
    { "no-picture", "remove-singularity-pairs" },
    { "output",
      "alpha",
      "epsilon",
      "grid",
      "time-limit",
      "strategy",
      "threads",
      "export",
      "shell-thickness",
      "target-edge-length",
      "target-faces",
      "max-memory",
      "feature-angle",
      "max-pair-size",
      "pair-weight",

      "smoothing-sweeps" });
  const std::string directory = arguments.text("output", "");
  if (directory.empty())
    throw UsageError("run needs an output directory: -o DIR");
  const double epsilon = arguments.number("epsilon", 0.0, 0.0, 1.0);
  // --export is checked before anything runs: an unknown format writes nothing.
  const std::vector<std::string> exportFormats = arguments.has("export")
    ? parseExportFormats(arguments.text("export", ""))
    : std::vector<std::string>();
  const double shellThickness = arguments.number("shell-thickness", 0.0, 0.0, 1e300);
  if (arguments.has("shell-thickness") && (exportFormats.empty() || !(shellThickness > 0.0)))
    throw UsageError("--shell-thickness needs --export and a thickness > 0");
  StagePipeline pipeline(meshArgument(arguments));
  pipeline.setProgress(true);
  configureMatcher(arguments, pipeline.matcher());
  configurePairRemoval(arguments, pipeline.matcher());
  configureRemesher(arguments, pipeline.remesher());
  configureMemory(arguments, pipeline.graphBuilder());
  configureFeatures(arguments, pipeline, false);
  // With features on, the layout is optimised on the mesh cut open along them and the remesh
  // glues the cut back (DESIGN §8), so that the creases become rows of edges; the uniform grid
  // (one K for every arc) cannot glue, so --grid keeps the uncut layout. At --feature-angle 0
  // the user's feature edges (OBJ `l` lines, FeatureEdge line cells) are still cut; without
  // them the cut is the input itself, so the result is the uncut one.
  const double featureAngle = arguments.number("feature-angle", 35.0, 0.0, 180.0);
  if (!arguments.has("grid"))
    pipeline.setFeatures(featureAngle, true);
  std::cerr << "quadlayout: input " << pipeline.inputName() << std::endl;
  remeshAsRun(pipeline, featureAngle, epsilon);
  makeDirectory(directory);

  vtkPolyData* remeshed = pipeline.remesher()->GetOutput(0);
  vtkPolyData* arcs = pipeline.remesher()->GetLayoutOutput();
  writeMesh(arcs, directory + "/layout.vtp");
  writeMesh(remeshed, directory + "/remeshed.vtp");
  writeMesh(remeshed, directory + "/remeshed.obj");
  exportRemeshed(remeshed, directory, exportFormats, shellThickness);

  JsonObject json = runFigures(pipeline, remeshed);
  const std::string pictureNote =
    arguments.has("no-picture") ? "not asked for" : writePicture(pipeline, directory);
  json.add("picture", pictureNote);
  json.add("seconds", stageTimes(pipeline));
  json.add("total_seconds",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::ofstream out(directory + "/stats.json");
  json.write(out);
  out << "\n";
  if (!out)
    throw InputError("cannot write " + directory + "/stats.json");
  std::cerr << "quadlayout: wrote " << directory << "/{layout.vtp, remeshed.vtp, remeshed.obj, "
            << "stats.json" << (pictureNote == "written" ? ", layout.png" : "") << "}" << std::endl;
  json.writeTable(std::cout);
  printElementQuality(remeshed, std::cout);
  return 0;
}

//------------------------------------------------------------------------------
void configureRemesher(const Arguments& arguments, vtkQuadLayoutRemesher* remesher)
{
  const int modes = int(arguments.has("grid")) + int(arguments.has("target-edge-length")) +
    int(arguments.has("target-faces"));
  if (modes > 1)
    throw UsageError("--grid, --target-edge-length and --target-faces exclude each other");
  remesher->SetGridResolution(arguments.integer("grid", 9, 1, 256));
  if (arguments.has("grid"))
    remesher->SetSizingModeToUniformGrid();
  else if (arguments.has("target-faces"))
  {
    remesher->SetSizingModeToTargetFaces();
    remesher->SetTargetFaces(arguments.integer("target-faces", 10000, 1, 1000000000));
  }
  else
  {
    remesher->SetSizingModeToTargetEdgeLength();
    remesher->SetTargetEdgeLength(arguments.number("target-edge-length", 0.0, 1e-300, 1e300));
  }
  // 0 keeps the unsmoothed placement (arc samples and Coons fill), e.g. to compare against it.
  // The default is the filter's own, so that the CLI and a pipeline give the same mesh.
  remesher->SetSmoothingSweeps(
    arguments.integer("smoothing-sweeps", remesher->GetSmoothingSweeps(), 0, 1000));
}

} // namespace qlcli
