#include "StagePipeline.h"

#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkPolyData.h>
#include <vtkQuadMeshReader.h>
#include <vtkQuadMeshSource.h>
#include <vtkQuadMeshValidator.h>
#include <vtkSingularityExtractor.h>

#include <chrono>
#include <iostream>
#include <sstream>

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
} // namespace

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
  extractor_ = vtkSmartPointer<vtkSingularityExtractor>::New();
  extractor_->SetInputConnection(validator_->GetOutputPort());
  graphBuilder_ = vtkSmartPointer<vtkPortGraphBuilder>::New();
  graphBuilder_->SetInputConnection(validator_->GetOutputPort());
  matcher_ = vtkSmartPointer<vtkConstrainedMatching>::New();
  matcher_->SetInputConnection(0, graphBuilder_->GetOutputPort(0));
  matcher_->SetGraphConnection(graphBuilder_->GetOutputPort(1));
  remesher_ = vtkSmartPointer<vtkQuadLayoutRemesher>::New();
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
  const auto start = std::chrono::steady_clock::now();
  const int ok = algorithm->GetExecutive()->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  algorithm->RemoveObserver(tag);
  times_.push_back({ stage, seconds });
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
  timedUpdate(extractor_, "base complex");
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
  timedUpdate(remesher_, "layout and remesh");
}

//------------------------------------------------------------------------------
void StagePipeline::invalidate()
{
  source_->Modified();
}

} // namespace qlcli
