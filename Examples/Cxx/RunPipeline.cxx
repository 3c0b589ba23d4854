// RunPipeline: the QuadLayout stages chained explicitly, each updated in turn and its field
// data printed.
//
//   RunPipeline [MESH] [--resolution K]
//
// MESH is read by vtkQuadMeshReader (.obj .off .ply .vtk .vtp); without it the default input
// (vtkQuadMeshSource's shell plate) is used. Exit code 0 on success, 1 when a stage fails.

#include <vtkAbstractArray.h>
#include <vtkCommand.h>
#include <vtkConstrainedMatching.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPortGraphBuilder.h>
#include <vtkQuadLayoutRemesher.h>
#include <vtkQuadMeshReader.h>
#include <vtkQuadMeshSource.h>
#include <vtkQuadMeshValidator.h>
#include <vtkSingularityExtractor.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
/// Remembers the first error an algorithm reports, so that a failed stage can say why.
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    if (callData && this->Message.empty())
      this->Message = static_cast<const char*>(callData);
  }
  std::string Message;
};

//------------------------------------------------------------------------------
/// Updates `algorithm`; on failure prints the stage's error and returns false.
bool Run(vtkAlgorithm* algorithm, const char* stage)
{
  vtkNew<ErrorObserver> errors;
  algorithm->AddObserver(vtkCommand::ErrorEvent, errors);
  const bool ok = algorithm->GetExecutive()->Update() == 1 && errors->Message.empty();
  if (!ok)
  {
    // VTK's text starts with "ERROR: In file, line N\n<class> (<address>): "; keep the tail.
    std::string why = errors->Message.empty() ? "no details" : errors->Message;
    std::ostringstream sender;
    sender << algorithm->GetClassName() << " (" << static_cast<void*>(algorithm) << "): ";
    const size_t at = why.find(sender.str());
    if (at != std::string::npos)
      why.erase(0, at + sender.str().size());
    while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
      why.pop_back();
    std::cerr << "RunPipeline: " << stage << " failed: " << why << "\n";
  }
  return ok;
}

//------------------------------------------------------------------------------
/// Prints the size of `data` and the field data arrays it adds to `upstream`'s (at most 4
/// tuples or strings each); the stages pass their input's field data through.
void PrintStage(const char* stage, vtkPolyData* data, vtkPolyData* upstream = nullptr)
{
  std::cout << stage << ": " << data->GetNumberOfPoints() << " points, " << data->GetNumberOfCells()
            << " cells\n";
  vtkFieldData* fieldData = data->GetFieldData();
  for (int a = 0; a < fieldData->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fieldData->GetAbstractArray(a);
    if (upstream && array->GetName() &&
      upstream->GetFieldData()->GetAbstractArray(array->GetName()))
      continue;
    std::cout << "  " << (array->GetName() ? array->GetName() : "(unnamed)") << " =";
    const vtkIdType shown = std::min<vtkIdType>(array->GetNumberOfTuples(), 4);
    if (auto* strings = vtkStringArray::SafeDownCast(array))
    {
      for (vtkIdType i = 0; i < shown; ++i)
        std::cout << (i ? " | " : " ") << strings->GetValue(i);
    }
    else if (auto* numbers = vtkDataArray::SafeDownCast(array))
    {
      for (vtkIdType i = 0; i < shown; ++i)
      {
        std::cout << (i ? ", " : " ");
        for (int c = 0; c < numbers->GetNumberOfComponents(); ++c)
          std::cout << (c ? " " : "") << numbers->GetComponent(i, c);
      }
    }
    if (array->GetNumberOfTuples() > shown)
      std::cout << " ... (" << array->GetNumberOfTuples() << " values)";
    std::cout << "\n";
  }
}
} // namespace

//------------------------------------------------------------------------------
int main(int argc, char* argv[])
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // the executive's failure echo
  std::string meshPath;
  int gridResolution = 9;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--resolution" && i + 1 < argc)
      gridResolution = std::atoi(argv[++i]);
    else if (argument == "-h" || argument == "--help")
    {
      std::cout << "usage: RunPipeline [MESH] [--resolution K]\n";
      return 0;
    }
    else
      meshPath = argument;
  }

  // Source: a file, or the bundled default input.
  vtkSmartPointer<vtkPolyDataAlgorithm> source;
  if (meshPath.empty())
    source = vtkSmartPointer<vtkQuadMeshSource>::New();
  else
  {
    auto reader = vtkSmartPointer<vtkQuadMeshReader>::New();
    reader->SetFileName(meshPath.c_str());
    source = reader;
  }
  if (!Run(source, "reading"))
    return EXIT_FAILURE;
  PrintStage(meshPath.empty() ? "vtkQuadMeshSource" : "vtkQuadMeshReader", source->GetOutput());

  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputConnection(source->GetOutputPort());
  if (!Run(validator, "vtkQuadMeshValidator"))
    return EXIT_FAILURE;
  PrintStage("vtkQuadMeshValidator", validator->GetOutput());
  if (!validator->GetIsValid())
  {
    std::cerr << "RunPipeline: the input is not a valid quad mesh (see ValidationMessages)\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkSingularityExtractor> extractor;
  extractor->SetInputConnection(validator->GetOutputPort());
  if (!Run(extractor, "vtkSingularityExtractor"))
    return EXIT_FAILURE;
  PrintStage("vtkSingularityExtractor", extractor->GetOutput(), validator->GetOutput());
  PrintStage(
    "vtkSingularityExtractor port 1 (singular vertices)", extractor->GetSingularitiesOutput());
  PrintStage("vtkSingularityExtractor port 2 (separatrices)", extractor->GetSeparatricesOutput());

  vtkNew<vtkPortGraphBuilder> builder;
  builder->SetInputConnection(extractor->GetOutputPort(0));
  if (!Run(builder, "vtkPortGraphBuilder"))
    return EXIT_FAILURE;
  PrintStage("vtkPortGraphBuilder", builder->GetOutput(), extractor->GetOutput());
  PrintStage("vtkPortGraphBuilder port 1 (graph)", builder->GetGraphOutput());

  // Two inputs: the mesh on port 0, the graph on port 1.
  vtkNew<vtkConstrainedMatching> matching;
  matching->SetInputConnection(0, builder->GetOutputPort(0));
  matching->SetGraphConnection(builder->GetOutputPort(1));
  if (!Run(matching, "vtkConstrainedMatching"))
    return EXIT_FAILURE;
  PrintStage("vtkConstrainedMatching", matching->GetOutput());

  vtkNew<vtkQuadLayoutRemesher> remesher;
  remesher->SetInputConnection(0, validator->GetOutputPort());
  remesher->SetSelectionConnection(matching->GetOutputPort());
  remesher->SetSizingModeToUniformGrid(); // K given: the K×K grid per patch
  remesher->SetGridResolution(gridResolution);
  if (!Run(remesher, "vtkQuadLayoutRemesher"))
    return EXIT_FAILURE;
  PrintStage("vtkQuadLayoutRemesher", remesher->GetOutput(0));
  PrintStage("vtkQuadLayoutRemesher port 1 (layout arcs)", remesher->GetLayoutOutput());

  std::cout << "RunPipeline: done\n";
  return EXIT_SUCCESS;
}
