#include "vtkOptimalBaseComplex.h"

#include "vtkConstrainedMatching.h"
#include "vtkPortGraphBuilder.h"
#include "vtkQuadLayoutRemesher.h"

#include <vtkAbstractArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <map>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkOptimalBaseComplex);

namespace
{
/// Keeps the first error of the inner stages, named by the stage's label in ParaView.
/// vtkErrorMacro hands its observers "ERROR: In <file>, line <n>\n<class> (<address>): <message>
/// \n\n"; the observer rebuilds that prefix from the caller, so that only the message is kept.
class StageErrors : public vtkCommand
{
public:
  static StageErrors* New() { return new StageErrors; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override
  {
    if (!message.empty() || !callData)
      return;
    std::string text = static_cast<const char*>(callData);
    std::ostringstream prefix;
    prefix << caller->GetClassName() << " (" << static_cast<void*>(caller) << "): ";
    const size_t at = text.find(prefix.str());
    if (at != std::string::npos)
      text.erase(0, at + prefix.str().size());
    while (!text.empty() && text.back() == '\n')
      text.pop_back();
    const auto label = labels.find(caller);
    message =
      (label == labels.end() ? std::string(caller->GetClassName()) : label->second) + ": " + text;
  }
  std::map<vtkObject*, std::string> labels; ///< stage -> its name in ParaView's menu
  std::string message;
};

/// Adds every field array of `from` that `to` does not have yet.
void mergeFieldData(vtkFieldData* from, vtkFieldData* to)
{
  for (int i = 0; i < from->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = from->GetAbstractArray(i);
    if (array && array->GetName() && !to->GetAbstractArray(array->GetName()))
      to->AddArray(array);
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkOptimalBaseComplex::vtkOptimalBaseComplex()
  : InputCopy(vtkSmartPointer<vtkPolyData>::New())
  , Builder(vtkSmartPointer<vtkPortGraphBuilder>::New())
  , Matching(vtkSmartPointer<vtkConstrainedMatching>::New())
  , Remesher(vtkSmartPointer<vtkQuadLayoutRemesher>::New())
{
  this->SetNumberOfOutputPorts(3);
  this->Builder->SetInputData(this->InputCopy);
  this->Matching->SetInputConnection(0, this->Builder->GetOutputPort(0));
  this->Matching->SetGraphConnection(this->Builder->GetOutputPort(1));
  this->Remesher->SetInputConnection(0, this->Builder->GetOutputPort(0));
  this->Remesher->SetSelectionConnection(this->Matching->GetOutputPort(0));
}

//------------------------------------------------------------------------------
vtkOptimalBaseComplex::~vtkOptimalBaseComplex() = default;

//------------------------------------------------------------------------------
vtkPolyData* vtkOptimalBaseComplex::GetLayoutOutput()
{
  return this->GetOutput(1);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkOptimalBaseComplex::GetSelectionOutput()
{
  return this->GetOutput(2);
}

//------------------------------------------------------------------------------
void vtkOptimalBaseComplex::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
  os << indent << "Strategy: " << this->Strategy << "\n";
  os << indent << "Threads: " << this->Threads << "\n";
  os << indent << "RelativeGap: " << this->RelativeGap << "\n";
  os << indent << "GridResolution: " << this->GridResolution << "\n";
  os << indent << "SizingMode: " << this->SizingMode << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TargetFaces: " << this->TargetFaces << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
}

//------------------------------------------------------------------------------
int vtkOptimalBaseComplex::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  if (!input || input->GetNumberOfCells() == 0)
    return 1; // empty in, empty out

  // Copy the input only when it changed, so that the inner stages keep what they computed.
  if (input->GetMTime() > this->InputCopyTime || this->InputCopy->GetNumberOfCells() == 0)
  {
    this->InputCopy->ShallowCopy(input);
    this->InputCopyTime = input->GetMTime();
  }
  this->Builder->SetEpsilon(this->Epsilon);
  this->Matching->SetAlpha(this->Alpha);
  this->Matching->SetTimeLimit(this->TimeLimit);
  this->Matching->SetStrategy(this->Strategy);
  this->Matching->SetThreads(this->Threads);
  this->Matching->SetRelativeGap(this->RelativeGap);
  this->Remesher->SetGridResolution(this->GridResolution);
  this->Remesher->SetSizingMode(this->SizingMode);
  this->Remesher->SetTargetEdgeLength(this->TargetEdgeLength);
  this->Remesher->SetTargetFaces(this->TargetFaces);
  this->Remesher->SetFeatureAngle(this->FeatureAngle);

  vtkNew<StageErrors> errors;
  errors->labels = { { this->Builder, "Port Graph Builder" },
    { this->Matching, "Constrained Matching" },
    { this->Remesher, "Quad Layout Remesher" } };
  vtkAlgorithm* stages[] = { this->Builder, this->Matching, this->Remesher };
  unsigned long tags[3];
  for (int i = 0; i < 3; ++i)
    tags[i] = stages[i]->AddObserver(vtkCommand::ErrorEvent, errors);
  const int ok = this->Remesher->GetExecutive()->Update();
  for (int i = 0; i < 3; ++i)
    stages[i]->RemoveObserver(tags[i]);
  if (!ok || !errors->message.empty())
  {
    vtkErrorMacro(<< (errors->message.empty() ? std::string("an inner stage failed")
                                              : errors->message));
    return 0;
  }

  vtkPolyData* remeshed = vtkPolyData::GetData(outputVector, 0);
  remeshed->ShallowCopy(this->Remesher->GetOutput(0));
  // The output's field data is its own: merge the other stages' figures into a copy.
  vtkNew<vtkFieldData> fields;
  fields->ShallowCopy(this->Remesher->GetOutput(0)->GetFieldData());
  mergeFieldData(this->Matching->GetOutput()->GetFieldData(), fields);
  mergeFieldData(this->Builder->GetOutput(0)->GetFieldData(), fields);
  remeshed->SetFieldData(fields);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(this->Remesher->GetOutput(1));
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(this->Matching->GetOutput());
  return 1;
}
