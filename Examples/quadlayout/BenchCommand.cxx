// `quadlayout bench`: times every stage up to --until, N times, with peak memory, the remesh's
// speed per 100 000 output quads and VTK's own OBJ parse of the same file as the reference.
#include "CommandLine.h"
#include "JsonWriter.h"
#include "PipelineFigures.h"
#include "RunRemesh.h"
#include "StagePipeline.h"
#include "StatsCommand.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>
#include <vtkQuadLayoutRemesher.h>
#include <vtkSingularityExtractor.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <utility>

namespace qlcli
{

namespace
{
namespace arrays = vtkQuadLayoutArrays;

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
  json.add("cpu_seconds", processCpuSeconds());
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
    const double cpuStart = processCpuSeconds();
    reader->Update();
    const double seconds = secondsSince(start);
    const double cpu = processCpuSeconds() - cpuStart;
    best = r == 0 ? seconds : std::min(best, seconds);
    bestCpu = r == 0 ? cpu : std::min(bestCpu, cpu);
  }
  return { best, bestCpu };
}

/// Minimum, median and maximum of samples (sorted in place).
struct Spread
{
  double min = 0, median = 0, max = 0;
};
Spread spreadOf(std::vector<double>& samples)
{
  std::sort(samples.begin(), samples.end());
  return { samples.front(), samples[samples.size() / 2], samples.back() };
}

/// The samples of all repeats: wall and CPU seconds per stage (the last one the total), the
/// peak memory after each stage of the last repeat, and the remesh's seconds per 100 000
/// output quads when the run went that far.
class BenchSamples
{
public:
  void add(const StagePipeline& pipeline, double total, double cpuTotal)
  {
    const auto& times = pipeline.times();
    if (stages.empty())
    {
      for (const StageTime& time : times)
        stages.push_back(time.stage);
      stages.push_back("total");
      wall.resize(stages.size());
      cpu.resize(stages.size());
    }
    peaks.clear();
    for (size_t s = 0; s < times.size(); ++s)
    {
      wall[s].push_back(times[s].seconds);
      cpu[s].push_back(times[s].cpuSeconds);
      peaks.push_back(times[s].peakBytes);
    }
    wall.back().push_back(total);
    cpu.back().push_back(cpuTotal);
  }

  void addRemesh(vtkPolyData* remeshed)
  {
    const double quads = std::max<double>(1.0, double(remeshed->GetNumberOfPolys()));
    const double meshing = realField(remeshed, arrays::RemeshSeconds);
    const double smoothing = realField(remeshed, arrays::SmoothingSeconds);
    remeshPer100k.push_back(1e5 / quads * (meshing + smoothing));
    remeshCpuPer100k.push_back(1e5 / quads * realField(remeshed, arrays::RemeshCpuSeconds));
    smoothingShare = meshing + smoothing > 0 ? smoothing / (meshing + smoothing) : 0;
    remeshedFaces = remeshed->GetNumberOfPolys();
  }

  /// Sorts the samples; call once, after the last repeat.
  void summarise()
  {
    for (size_t s = 0; s < stages.size(); ++s)
    {
      wallSpread.push_back(spreadOf(wall[s]));
      cpuSpread.push_back(spreadOf(cpu[s]));
    }
    if (!remeshPer100k.empty())
    {
      remeshSpread = spreadOf(remeshPer100k);
      remeshCpuSpread = spreadOf(remeshCpuPer100k);
    }
  }

  JsonObject stagesJson() const
  {
    JsonObject perStage;
    for (size_t s = 0; s < stages.size(); ++s)
    {
      JsonObject stat;
      stat.add("min_seconds", wallSpread[s].min);
      stat.add("median_seconds", wallSpread[s].median);
      stat.add("max_seconds", wallSpread[s].max);
      stat.add("min_cpu_seconds", cpuSpread[s].min);
      if (s < peaks.size())
        stat.add("peak_memory_bytes_after", peaks[s]);
      perStage.add(stages[s], stat);
    }
    return perStage;
  }

  bool hasRemesh() const { return !remeshPer100k.empty(); }

  JsonObject remeshJson() const
  {
    return JsonObject()
      .add("min", remeshSpread.min)
      .add("median", remeshSpread.median)
      .add("min_cpu", remeshCpuSpread.min)
      .add("smoothing_share", smoothingShare);
  }

  void printStages(std::ostream& out) const
  {
    for (size_t s = 0; s < stages.size(); ++s)
      out << "  " << std::left << std::setw(19) << stages[s] << std::fixed << std::setprecision(4)
          << wallSpread[s].min << " / " << wallSpread[s].median << "  cpu " << cpuSpread[s].min
          << (s < peaks.size() ? "  peak " + std::to_string(peaks[s] >> 20) + " MiB"
                               : std::string())
          << "\n";
    if (hasRemesh())
      out << "  remesh + smoothing per 100 000 output quads (" << remeshedFaces
          << " quads): " << std::fixed << std::setprecision(4) << remeshSpread.min << " / "
          << remeshSpread.median << " s, cpu " << remeshCpuSpread.min << " s (smoothing "
          << std::setprecision(0) << 100 * smoothingShare << " %)\n";
  }

  double minWall(size_t stage) const { return wallSpread[stage].min; }
  double minCpu(size_t stage) const { return cpuSpread[stage].min; }
  double minTotalWall() const { return wallSpread.back().min; }
  double minTotalCpu() const { return cpuSpread.back().min; }
  long long remeshedFaces = 0;

private:
  std::vector<std::string> stages;
  std::vector<std::vector<double>> wall, cpu; // per stage, every repeat
  std::vector<long long> peaks;               // peak resident bytes after each stage, last run
  std::vector<double> remeshPer100k;          // remesh + smoothing seconds per 100 000 output quads
  std::vector<double> remeshCpuPer100k;       // the same in CPU seconds (all threads)
  double smoothingShare = 0;                  // of the last run
  std::vector<Spread> wallSpread, cpuSpread;
  Spread remeshSpread, remeshCpuSpread;
};

/// One repeat: the pipeline up to `until`, from the same start every time.
void runOnce(StagePipeline& pipeline,
  const std::string& until,
  double featureAngle,
  bool cut,
  double epsilon)
{
  pipeline.invalidate();
  if (until == "run")
  {
    // What `run` does, rounds and fallbacks included.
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
}

/// The reference parse and the ratios of ours to it (empty when the input is not OBJ).
JsonObject referenceFigures(const std::string& path, int repeat, const BenchSamples& samples)
{
  const auto [referenceParse, referenceCpu] = vtkObjReaderSeconds(path, repeat);
  JsonObject reference;
  if (referenceParse <= 0)
    return reference;
  reference.add("vtk_obj_reader_seconds", referenceParse);
  reference.add("vtk_obj_reader_cpu_seconds", referenceCpu);
  reference.add("read_over_vtk_obj_reader", samples.minWall(0) / referenceParse);
  reference.add("total_over_vtk_obj_reader", samples.minTotalWall() / referenceParse);
  if (referenceCpu > 0)
  {
    reference.add("read_cpu_over_vtk_obj_reader_cpu", samples.minCpu(0) / referenceCpu);
    reference.add("total_cpu_over_vtk_obj_reader_cpu", samples.minTotalCpu() / referenceCpu);
  }
  return reference;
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
      "max-memory",
      "smoothing-sweeps" });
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
  const double featureAngle = arguments.number("feature-angle", 35.0, 0.0, 180.0);
  const bool cut = pipeline.cutsFeatures();

  BenchSamples samples;
  for (int r = 0; r < repeat; ++r)
  {
    const auto runStart = std::chrono::steady_clock::now();
    const double runCpuStart = processCpuSeconds();
    runOnce(pipeline, until, featureAngle, cut, epsilon);
    double total = 0, cpuTotal = 0;
    for (const StageTime& time : pipeline.times())
    {
      total += time.seconds;
      cpuTotal += time.cpuSeconds;
    }
    if (until == "run")
    {
      // The stages are those of the last round; the total counts every round (a re-cut
      // optimises the layout again).
      total = secondsSince(runStart);
      cpuTotal = processCpuSeconds() - runCpuStart;
      samples.addRemesh(pipeline.remesher()->GetOutput());
    }
    samples.add(pipeline, total, cpuTotal);
  }
  samples.summarise();

  JsonObject json;
  json.add("input", pipeline.inputName());
  json.add("repeat", repeat);
  json.add("faces", static_cast<long long>(pipeline.extractor()->GetOutput()->GetNumberOfPolys()));
  json.add("total_trace_length",
    field(pipeline.extractor()->GetOutput(), vtkQuadLayoutArrays::TotalTraceLength));
  if (until != "base-complex")
    json.add(
      "graph_edges", field(pipeline.graphBuilder()->GetOutput(0), arrays::NumberOfGraphEdges));
  json.add("stages", samples.stagesJson());
  if (samples.hasRemesh())
  {
    json.add("remeshed_faces", samples.remeshedFaces);
    json.add("remesh_and_smoothing_seconds_per_100k_quads", samples.remeshJson());
  }
  const long long quads = pipeline.extractor()->GetOutput()->GetNumberOfPolys();
  const JsonObject memory = memoryFigures(quads, librariesBytes);
  json.append(memory);
  // After the memory figures: the reference reader's own memory must not count as ours.
  const JsonObject reference = referenceFigures(meshArgument(arguments), repeat, samples);
  json.append(reference);
  if (arguments.has("json"))
  {
    json.write(std::cout);
    std::cout << "\n";
    return 0;
  }
  std::cout << pipeline.inputName() << ", " << repeat
            << " runs (min / median wall seconds, min CPU seconds)\n";
  samples.printStages(std::cout);
  memory.writeTable(std::cout);
  reference.writeTable(std::cout);
  return 0;
}

} // namespace qlcli
