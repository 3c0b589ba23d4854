// libFuzzer target: the whole pipeline up to the layout on small inputs, as the CLI chains it.
// The input is an OFF file (the seeds are real meshes cut down to <= 200 faces); inputs the
// reader or the validator reject end there (the reader targets check those paths). On a valid
// quad mesh every later stage must succeed: the port graph, the matching (a short time limit;
// status Optimal, TimeLimit or NothingToOptimise (no port: a torus), objective never above B's),
// the layout and its 2×2 remesh (all quads, point ids in range). Never a crash, a leak, a sanitizer
// report or a hang.
#include "FuzzSupport.h"

#include "vtkQuadLayoutArrays.h"

#include <vtkConstrainedMatching.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkPortGraphBuilder.h>
#include <vtkQuadLayoutRemesher.h>
#include <vtkQuadMeshOFFReader.h>
#include <vtkQuadMeshValidator.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>

namespace
{
constexpr vtkIdType maximumFaces = 200;

/// Updates `algorithm`; true when it succeeded without an error message.
bool update(vtkAlgorithm* algorithm, std::string& error)
{
  vtkNew<qlfuzz::ErrorCapture> errors;
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ErrorEvent, errors);
  const int ok = algorithm->GetExecutive()->Update();
  algorithm->RemoveObserver(tag);
  error = errors->Message;
  return ok && error.empty();
}

/// Updates a stage that must succeed on a valid quad mesh.
void mustUpdate(vtkAlgorithm* algorithm, const char* stage)
{
  std::string error;
  if (!update(algorithm, error))
  {
    qlfuzz::fail(std::string(stage) + " failed on a valid quad mesh: " + error);
  }
}

double fieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfTuples() < 1)
  {
    qlfuzz::fail(std::string("no field ") + name);
  }
  return array->GetTuple1(0);
}

void checkMatching(vtkPolyData* selection)
{
  auto* status = vtkStringArray::SafeDownCast(
    selection->GetFieldData()->GetAbstractArray(vtkQuadLayoutArrays::Status));
  const std::string value = status && status->GetNumberOfValues() ? status->GetValue(0) : "";
  if (value != "Optimal" && value != "TimeLimit" && value != "NothingToOptimise")
  {
    qlfuzz::fail("matching status '" + value + "' on a valid quad mesh");
  }
  const double objective = fieldValue(selection, vtkQuadLayoutArrays::Objective);
  const double base = fieldValue(selection, vtkQuadLayoutArrays::BaseComplexObjective);
  if (!(objective <= base + 1e-9 * std::max(1.0, std::abs(base))))
  {
    qlfuzz::fail("objective " + std::to_string(objective) + " above B's " + std::to_string(base));
  }
}

void checkRemeshed(vtkPolyData* remeshed)
{
  qlfuzz::checkPolygons(remeshed);
  vtkCellArray* polys = remeshed->GetPolys();
  if (polys->GetNumberOfCells() == 0 ||
    polys->GetNumberOfConnectivityIds() != 4 * polys->GetNumberOfCells())
  {
    qlfuzz::fail("the remeshed surface is empty or not all quads");
  }
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  qlfuzz::silenceVtk();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string path = qlfuzz::writeInput(data, size, ".off");
  vtkNew<vtkQuadMeshOFFReader> reader;
  reader->SetFileName(path.c_str());
  std::string error;
  if (!update(reader, error) || reader->GetOutput()->GetNumberOfCells() > maximumFaces)
  {
    return 0;
  }
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputConnection(reader->GetOutputPort());
  if (!update(validator, error) || !validator->GetIsValid())
  {
    return 0;
  }
  vtkNew<vtkPortGraphBuilder> graph;
  graph->SetInputConnection(validator->GetOutputPort());
  mustUpdate(graph, "the port graph");
  vtkNew<vtkConstrainedMatching> matcher;
  matcher->SetInputConnection(0, graph->GetOutputPort(0));
  matcher->SetGraphConnection(graph->GetOutputPort(1));
  matcher->SetTimeLimit(0.1);
  mustUpdate(matcher, "the matching");
  checkMatching(matcher->GetOutput());
  vtkNew<vtkQuadLayoutRemesher> remesher;
  remesher->SetInputConnection(0, graph->GetOutputPort(0));
  remesher->SetSelectionConnection(matcher->GetOutputPort(0));
  remesher->SetGridResolution(2);
  mustUpdate(remesher, "the layout and remesh");
  checkRemeshed(remesher->GetOutput(0));
  return 0;
}
