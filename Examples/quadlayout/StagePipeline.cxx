#include "StagePipeline.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkPolyData.h>
#include <vtkQuadMeshReader.h>
#include <vtkQuadMeshSource.h>
#include <vtkQuadMeshValidator.h>
#include <vtkSingularityExtractor.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace qlcli
{

namespace
{
/// Keeps the first error message of one algorithm without the prefix vtkErrorMacro writes
/// before it ("ERROR: In <file>, line <n>\n<class> (<address>): "), rebuilt from the caller.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override
  {
    if (!callData || !message.empty())
      return;
    message = static_cast<const char*>(callData);
    std::ostringstream prefix;
    prefix << caller->GetClassName() << " (" << static_cast<void*>(caller) << "): ";
    const size_t at = message.find(prefix.str());
    if (at != std::string::npos)
      message.erase(0, at + prefix.str().size());
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
      message.pop_back();
  }
  std::string message;
};

/// Set by Ctrl-C during the matching stage: the solve stops and returns its best layout.
volatile std::sig_atomic_t interrupted = 0;

void onInterrupt(int)
{
  interrupted = 1;
  std::signal(SIGINT, SIG_DFL); // a second Ctrl-C ends the program at once
}

/// The solver's figures for the progress line: " incumbent I, bound L, gap G %", as far as
/// known (vtkConstrainedMatching's ProgressIncumbent/ProgressBound); empty for other stages.
std::string solverFigures(vtkObject* caller)
{
  auto* matcher = vtkConstrainedMatching::SafeDownCast(caller);
  if (!matcher || !std::isfinite(matcher->GetProgressIncumbent()))
    return std::string();
  const double incumbent = matcher->GetProgressIncumbent();
  const double bound = matcher->GetProgressBound();
  std::ostringstream figures;
  figures << std::setprecision(8) << ", incumbent " << incumbent;
  if (std::isfinite(bound))
  {
    const double gap = std::max(0.0, incumbent - bound) / std::max(1.0, std::abs(incumbent));
    figures << ", bound " << bound << ", gap " << std::setprecision(3) << 100.0 * gap << " %";
  }
  else
    figures << ", bound not yet known";
  return figures.str();
}

/// One progress display per stage on stderr: a line rewritten in place on a terminal (every
/// 0.2 s), plain lines otherwise (logs): every 2 s, and whenever the solver's incumbent or bound
/// moved (at most every 0.1 s, the solver's cadence). The matching adds the solver's incumbent,
/// bound and gap. Passes a Ctrl-C on as AbortExecute.
class ProgressDisplay : public vtkCommand
{
public:
  static ProgressDisplay* New() { return new ProgressDisplay; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override
  {
    if (interrupted)
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    const auto now = std::chrono::steady_clock::now();
    const std::string figures = solverFigures(caller);
    const bool moved = !terminal && !figures.empty() && figures != shownFigures;
    if (!moved && now - last < std::chrono::milliseconds(terminal ? 200 : 2000))
      return;
    last = now;
    shownFigures = figures;
    const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
    std::cerr << (terminal ? "\r\033[K" : "") << "quadlayout: " << stage << " "
              << static_cast<int>(100 * fraction) << " %" << figures
              << (interrupted ? " (interrupted: keeping the best layout so far)" : "")
              << (terminal ? "" : "\n") << std::flush;
    shown = true;
  }
  std::string shownFigures;
  std::string stage;
  bool terminal = isatty(2) != 0;
  bool shown = false;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
};
} // namespace

//------------------------------------------------------------------------------
double processCpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

//------------------------------------------------------------------------------
long long peakMemoryBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024; // ru_maxrss is in kB on Linux
}

//------------------------------------------------------------------------------
StagePipeline::StagePipeline(const std::string& meshPath)
{
  if (meshPath.empty())
  {
    inputName_ = "bundled default input (bent shell plate with six staggered holes)";
    source_ = vtkSmartPointer<vtkQuadMeshSource>::New();
  }
  else
  {
    inputName_ = meshPath;
    auto reader = vtkSmartPointer<vtkQuadMeshReader>::New();
    reader->SetFileName(meshPath.c_str());
    source_ = reader;
  }
  validator_ = vtkSmartPointer<vtkQuadMeshValidator>::New();
  validator_->SetInputConnection(source_->GetOutputPort());
  featureCurves_ = vtkSmartPointer<vtkFeatureCurveExtractor>::New();
  featureCurves_->SetInputConnection(validator_->GetOutputPort());
  featureCut_ = vtkSmartPointer<vtkFeatureCut>::New();
  featureCut_->SetInputConnection(validator_->GetOutputPort());
  extractor_ = vtkSmartPointer<vtkSingularityExtractor>::New();
  extractor_->SetInputConnection(validator_->GetOutputPort());
  graphBuilder_ = vtkSmartPointer<vtkPortGraphBuilder>::New();
  graphBuilder_->SetInputConnection(validator_->GetOutputPort());
  matcher_ = vtkSmartPointer<vtkConstrainedMatching>::New();
  remesher_ = vtkSmartPointer<vtkQuadLayoutRemesher>::New();
  connectMatcherAndRemesher();
}

//------------------------------------------------------------------------------
void StagePipeline::connectMatcherAndRemesher()
{
  matcher_->SetInputConnection(0, graphBuilder_->GetOutputPort(0));
  matcher_->SetGraphConnection(graphBuilder_->GetOutputPort(1));
  remesher_->SetInputConnection(0, graphBuilder_->GetOutputPort(0));
  remesher_->SetSelectionConnection(matcher_->GetOutputPort(0));
}

//------------------------------------------------------------------------------
StagePipeline::~StagePipeline() = default;

//------------------------------------------------------------------------------
void StagePipeline::timedUpdate(vtkPolyDataAlgorithm* algorithm, const std::string& stage)
{
  vtkNew<ErrorCollector> errors;
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<ProgressDisplay> display;
  display->stage = stage;
  const unsigned long progressTag =
    progress_ ? algorithm->AddObserver(vtkCommand::ProgressEvent, display) : 0;
  // Ctrl-C stops only the solve (its best layout is still written); elsewhere it ends the run.
  const bool interruptible = progress_ && algorithm == matcher_.GetPointer();
  if (interruptible)
    std::signal(SIGINT, onInterrupt);
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = processCpuSeconds();
  const int ok = algorithm->GetExecutive()->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (interruptible)
    std::signal(SIGINT, SIG_DFL);
  algorithm->RemoveObserver(tag);
  if (progress_)
    algorithm->RemoveObserver(progressTag);
  times_.push_back({ stage, seconds, processCpuSeconds() - cpuStart, peakMemoryBytes() });
  if (progress_ && display->shown && display->terminal)
    std::cerr << "\r\033[K"; // clear the progress line
  if (progress_)
    std::cerr << "quadlayout: " << stage << (ok && errors->message.empty() ? " done" : " FAILED")
              << " in " << seconds << " s" << std::endl;
  if (!ok || !errors->message.empty())
    throw InputError(stage +
      " failed: " + (errors->message.empty() ? std::string("no details") : errors->message));
}

//------------------------------------------------------------------------------
void StagePipeline::runBaseComplex()
{
  times_.clear();
  timedUpdate(source_, "read");
  if (source_->GetOutput()->GetNumberOfCells() == 0)
    throw InputError(inputName_ + " holds no faces (empty mesh)");
  timedUpdate(validator_, "validate");
  if (!validator_->GetIsValid())
    throw InputError(inputName_ + " is not a valid quad mesh:\n" + validator_->GetProblemSummary());
  timedUpdate(featureCurves_, "features");
  if (cutFeatures_)
    timedUpdate(featureCut_, "feature cut");
  timedUpdate(extractor_, "base complex");
}

//------------------------------------------------------------------------------
void StagePipeline::setFeatures(double degrees, bool cut)
{
  featureCurves_->SetFeatureAngle(degrees);
  featureCut_->SetFeatureAngle(degrees);
  remesher_->SetFeatureAngle(degrees); // the smoothing keeps the same feature curves
  cutFeatures_ = cut;
  vtkPolyDataAlgorithm* mesh = cut ? static_cast<vtkPolyDataAlgorithm*>(featureCut_.Get())
                                   : static_cast<vtkPolyDataAlgorithm*>(validator_.Get());
  extractor_->SetInputConnection(mesh->GetOutputPort());
  graphBuilder_->SetInputConnection(mesh->GetOutputPort());
}

//------------------------------------------------------------------------------
void StagePipeline::setFeatureCut(vtkFeatureCut* cut)
{
  featureCut_ = cut;
  featureCut_->SetInputConnection(validator_->GetOutputPort());
  setFeatures(featureCurves_->GetFeatureAngle(), cutFeatures_);
}

//------------------------------------------------------------------------------
std::vector<StagePipeline::PointPair> StagePipeline::excludedEdges(vtkFeatureCut* cut)
{
  std::vector<PointPair> edges;
  for (vtkIdType i = 0; i < cut->GetNumberOfExcludedEdges(); ++i)
    edges.push_back({ cut->GetExcludedEdgePoint(i, 0), cut->GetExcludedEdgePoint(i, 1) });
  return edges;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFeatureCut> StagePipeline::renewedFeatureCut(
  const std::vector<PointPair>& extraExcluded) const
{
  auto next = vtkSmartPointer<vtkFeatureCut>::New();
  next->SetInputConnection(validator_->GetOutputPort());
  // Every parameter of vtkFeatureCut: one added there must be copied here, or the new cut would
  // cut otherwise.
  next->SetFeatureAngle(featureCut_->GetFeatureAngle());
  next->SetCornerAngle(featureCut_->GetCornerAngle());
  next->SetExtendDanglingEnds(featureCut_->GetExtendDanglingEnds());
  for (const auto& [a, b] : excludedEdges(featureCut_))
    next->AddExcludedEdge(a, b);
  for (const auto& [a, b] : extraExcluded)
    next->AddExcludedEdge(a, b);
  return next;
}

//------------------------------------------------------------------------------
void StagePipeline::setLayoutStages(const LayoutStages& stages)
{
  extractor_ = stages.extractor;
  graphBuilder_ = stages.graphBuilder;
  matcher_ = stages.matcher;
  connectMatcherAndRemesher();
  setFeatures(featureCurves_->GetFeatureAngle(), cutFeatures_);
}

//------------------------------------------------------------------------------
void StagePipeline::renewLayoutStages()
{
  LayoutStages next{ vtkSmartPointer<vtkSingularityExtractor>::New(),
    vtkSmartPointer<vtkPortGraphBuilder>::New(),
    vtkSmartPointer<vtkConstrainedMatching>::New() };
  // Every parameter of vtkPortGraphBuilder and vtkConstrainedMatching (vtkSingularityExtractor
  // has none): one added there must be copied here, or the new stages would compute otherwise.
  next.graphBuilder->SetEpsilon(graphBuilder_->GetEpsilon());
  next.graphBuilder->SetOutputConflictPairs(graphBuilder_->GetOutputConflictPairs());
  next.graphBuilder->SetComputeConflictCounts(graphBuilder_->GetComputeConflictCounts());
  next.graphBuilder->SetMaximumMemory(graphBuilder_->GetMaximumMemory());
  vtkConstrainedMatching* matcher = next.matcher;
  matcher->SetAlpha(matcher_->GetAlpha());
  matcher->SetTimeLimit(matcher_->GetTimeLimit());
  matcher->SetStrategy(matcher_->GetStrategy());
  matcher->SetThreads(matcher_->GetThreads());
  matcher->SetRelativeGap(matcher_->GetRelativeGap());
  matcher->SetRemoveSingularityPairs(matcher_->GetRemoveSingularityPairs());
  matcher->SetMaximumPairSize(matcher_->GetMaximumPairSize());
  matcher->SetPairWeight(matcher_->GetPairWeight());
  for (int i = 0; i < matcher_->GetNumberOfRefusedPairs(); ++i)
    matcher->AddRefusedPair(
      matcher_->GetRefusedPairPoint(i, 0), matcher_->GetRefusedPairPoint(i, 1));
  setLayoutStages(next);
}

//------------------------------------------------------------------------------
void StagePipeline::runPortGraph(double epsilon)
{
  runBaseComplex();
  graphBuilder_->SetEpsilon(epsilon);
  timedUpdate(graphBuilder_, "port graph");
}

//------------------------------------------------------------------------------
void StagePipeline::runMatching(double epsilon)
{
  runPortGraph(epsilon);
  timedUpdate(matcher_, "matching");
}

//------------------------------------------------------------------------------
void StagePipeline::runRemesh(double epsilon)
{
  runMatching(epsilon);
  // The graph's own output (a point per piece end, ~40 MB at 1 M quads) feeds the matching only:
  // released before the remesh's memory peak (issue 12); a matching run again rebuilds it.
  graphBuilder_->GetOutput(1)->ReleaseData();
  timedUpdate(remesher_, "layout and remesh");
}

//------------------------------------------------------------------------------
void StagePipeline::invalidate()
{
  source_->Modified();
}

} // namespace qlcli
