#include "StatsCommand.h"

#include "CommandLine.h"
#include "JsonWriter.h"
#include "PipelineFigures.h"
#include "RunRemesh.h"
#include "StagePipeline.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>
#include <vtkQuadMeshValidator.h>
#include <vtkSingularityExtractor.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sys/resource.h>
#include <utility>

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

namespace
{
/// The process's peak resident set so far (getrusage's ru_maxrss is in kB on Linux).
long long peakMemoryBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;
}

/// User + system CPU seconds of the process (robust against a loaded machine, unlike wall).
double cpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}
/// Peak resident memory of the whole process (getrusage), and per input quad (the budget of
/// issue 12 is ~350 bytes per quad for the whole run, VTK's libraries included), and CPU time.
JsonObject memoryFigures(long long quads, long long librariesBytes)
{
  const long long peak = peakMemoryBytes();
  JsonObject json;
  json.add("peak_memory_bytes", peak);
  json.add("memory_before_input_bytes", librariesBytes);
  json.add("peak_bytes_per_quad", quads > 0 ? static_cast<double>(peak) / quads : 0.0);
  json.add("cpu_seconds", cpuSeconds());
  return json;
}

/// The reference for "fast" (DESIGN §10): VTK's own vtkOBJReader parsing the same file, best
/// of `repeat` runs, wall and CPU seconds (CPU is the fairer figure on a loaded machine);
/// zeros when the input is not an .obj file.
std::pair<double, double> vtkObjReaderSeconds(const std::string& path, int repeat)
{
  if (path.size() < 4 || path.compare(path.size() - 4, 4, ".obj") != 0)
    return { 0.0, 0.0 };
  double best = 0.0, bestCpu = 0.0;
  for (int r = 0; r < repeat; ++r)
  {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path.c_str());
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = cpuSeconds();
    reader->Update();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpuSeconds() - cpuStart;
    best = r == 0 ? seconds : std::min(best, seconds);
    bestCpu = r == 0 ? cpu : std::min(bestCpu, cpu);
  }
  return { best, bestCpu };
}
} // namespace

//------------------------------------------------------------------------------
int runBench(int argc, char** argv, int first)
{
  const Arguments arguments(argc,
    argv,
    first,
    { "json", "cut-features" },
    { "repeat",
      "until",
      "feature-angle",
      "epsilon",
      "alpha",
      "time-limit",
      "strategy",
      "threads",
      "grid",
      "target-edge-length",
      "target-faces",
      "max-memory" });
  const int repeat = arguments.integer("repeat", 10, 1, 100000);
  const std::string until = arguments.text("until", "graph");
  if (until != "base-complex" && until != "graph" && until != "match" && until != "run")
    throw UsageError("--until expects base-complex, graph, match or run, got '" + until + "'");
  const double epsilon = arguments.number("epsilon", 0.0, 0.0, 1.0);
  const long long librariesBytes = peakMemoryBytes(); // VTK & co. before any mesh
  StagePipeline pipeline(meshArgument(arguments));
  configureMatcher(arguments, pipeline.matcher());
  configureRemesher(arguments, pipeline.remesher());
  configureMemory(arguments, pipeline.graphBuilder());
  configureFeatures(arguments, pipeline, true);
  std::vector<std::vector<double>> samples;
  std::vector<double> remeshPer100k;    // remesh + smoothing seconds per 100 000 output quads
  std::vector<double> remeshCpuPer100k; // the same in CPU seconds (all threads)
  double smoothingShare = 0;            // of the last run
  std::vector<std::vector<double>> cpuSamples; // per stage, CPU seconds of the process
  std::vector<std::string> stages;
  std::vector<long long> stagePeaks; // peak resident bytes at the end of each stage, last run
  const double featureAngle = arguments.number("feature-angle", 35.0, 0.0, 180.0);
  const bool cut = pipeline.cutsFeatures();
  for (int r = 0; r < repeat; ++r)
  {
    pipeline.invalidate();
    const auto runStart = std::chrono::steady_clock::now();
    const double runCpuStart = cpuSeconds();
    if (until == "run")
    {
      // What `run` does, rounds and fallbacks included, from the same start every repeat.
      pipeline.setFeatures(featureAngle, cut);
      pipeline.featureCut()->RemoveAllExcludedEdges();
      pipeline.matcher()->RemoveAllRefusedPairs();
      remeshAsRun(pipeline, featureAngle, epsilon);
    }
    else if (until == "match")
      pipeline.runMatching(epsilon);
    else if (until == "graph")
      pipeline.runPortGraph(epsilon);
    else
      pipeline.runBaseComplex();
    double total = 0, cpuTotal = 0;
    stagePeaks.clear();
    for (size_t s = 0; s < pipeline.times().size(); ++s)
    {
      if (r == 0)
      {
        stages.push_back(pipeline.times()[s].stage);
        samples.emplace_back();
        cpuSamples.emplace_back();
      }
      samples[s].push_back(pipeline.times()[s].seconds);
      cpuSamples[s].push_back(pipeline.times()[s].cpuSeconds);
      stagePeaks.push_back(pipeline.times()[s].peakBytes);
      total += pipeline.times()[s].seconds;
      cpuTotal += pipeline.times()[s].cpuSeconds;
    }
    if (r == 0)
    {
      stages.push_back("total");
      samples.emplace_back();
      cpuSamples.emplace_back();
    }
    if (until == "run")
    {
      // The stages are those of the last round; the total counts every round (a re-cut
      // optimises the layout again).
      total = std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
      cpuTotal = cpuSeconds() - runCpuStart;
    }
    samples.back().push_back(total);
    if (until == "run")
    {
      vtkPolyData* remeshed = pipeline.remesher()->GetOutput();
      const double quads = std::max<double>(1.0, double(remeshed->GetNumberOfPolys()));
      const double meshing = realField(remeshed, arrays::RemeshSeconds);
      const double smoothing = realField(remeshed, arrays::SmoothingSeconds);
      remeshPer100k.push_back(1e5 / quads * (meshing + smoothing));
      remeshCpuPer100k.push_back(1e5 / quads * realField(remeshed, arrays::RemeshCpuSeconds));
      smoothingShare = meshing + smoothing > 0 ? smoothing / (meshing + smoothing) : 0;
    }
    cpuSamples.back().push_back(cpuTotal);
  }
  JsonObject json;
  json.add("input", pipeline.inputName());
  json.add("repeat", repeat);
  json.add("faces", static_cast<long long>(pipeline.extractor()->GetOutput()->GetNumberOfPolys()));
  json.add("total_trace_length",
    field(pipeline.extractor()->GetOutput(), vtkQuadLayoutArrays::TotalTraceLength));
  if (until != "base-complex")
    json.add(
      "graph_edges", field(pipeline.graphBuilder()->GetOutput(0), arrays::NumberOfGraphEdges));
  JsonObject perStage;
  for (size_t s = 0; s < stages.size(); ++s)
  {
    std::vector<double>& v = samples[s];
    std::sort(v.begin(), v.end());
    std::sort(cpuSamples[s].begin(), cpuSamples[s].end());
    JsonObject stat;
    stat.add("min_seconds", v.front());
    stat.add("median_seconds", v[v.size() / 2]);
    stat.add("max_seconds", v.back());
    stat.add("min_cpu_seconds", cpuSamples[s].front());
    if (s < stagePeaks.size())
      stat.add("peak_memory_bytes_after", stagePeaks[s]);
    perStage.add(stages[s], stat);
  }
  json.add("stages", perStage);
  if (!remeshPer100k.empty())
  {
    std::sort(remeshPer100k.begin(), remeshPer100k.end());
    std::sort(remeshCpuPer100k.begin(), remeshCpuPer100k.end());
    json.add("remeshed_faces",
      static_cast<long long>(pipeline.remesher()->GetOutput()->GetNumberOfPolys()));
    json.add("remesh_and_smoothing_seconds_per_100k_quads",
      JsonObject()
        .add("min", remeshPer100k.front())
        .add("median", remeshPer100k[remeshPer100k.size() / 2])
        .add("min_cpu", remeshCpuPer100k.front())
        .add("smoothing_share", smoothingShare));
  }
  const long long quads = pipeline.extractor()->GetOutput()->GetNumberOfPolys();
  const JsonObject memory = memoryFigures(quads, librariesBytes);
  json.append(memory);
  // After the memory figures: the reference reader's own memory must not count as ours.
  const auto [referenceParse, referenceCpu] = vtkObjReaderSeconds(meshArgument(arguments), repeat);
  JsonObject reference;
  if (referenceParse > 0)
  {
    reference.add("vtk_obj_reader_seconds", referenceParse);
    reference.add("vtk_obj_reader_cpu_seconds", referenceCpu);
    reference.add("read_over_vtk_obj_reader", samples[0].front() / referenceParse);
    reference.add("total_over_vtk_obj_reader", samples.back().front() / referenceParse);
    if (referenceCpu > 0)
    {
      reference.add("read_cpu_over_vtk_obj_reader_cpu", cpuSamples[0].front() / referenceCpu);
      reference.add("total_cpu_over_vtk_obj_reader_cpu", cpuSamples.back().front() / referenceCpu);
    }
    json.append(reference);
  }
  if (arguments.has("json"))
  {
    json.write(std::cout);
    std::cout << "\n";
  }
  else
  {
    std::cout << pipeline.inputName() << ", " << repeat
              << " runs (min / median wall seconds, min CPU seconds)\n";
    for (size_t s = 0; s < stages.size(); ++s)
      std::cout << "  " << std::left << std::setw(19) << stages[s] << std::fixed
                << std::setprecision(4) << samples[s].front() << " / "
                << samples[s][samples[s].size() / 2] << "  cpu " << cpuSamples[s].front()
                << (s < stagePeaks.size() ? "  peak " + std::to_string(stagePeaks[s] >> 20) + " MB"
                                          : std::string())
                << "\n";
    if (!remeshPer100k.empty())
      std::cout << "  remesh + smoothing per 100 000 output quads (" << std::defaultfloat
                << pipeline.remesher()->GetOutput()->GetNumberOfPolys() << " quads): " << std::fixed
                << std::setprecision(4) << remeshPer100k.front() << " / "
                << remeshPer100k[remeshPer100k.size() / 2] << " s, cpu " << remeshCpuPer100k.front()
                << " s (smoothing " << std::setprecision(0) << 100 * smoothingShare << " %)\n";
    memory.writeTable(std::cout);
    reference.writeTable(std::cout);
  }
  return 0;
}

} // namespace qlcli
