#include "vtkQuadMeshPolyDataWriter.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkPolyData.h>

//------------------------------------------------------------------------------
vtkQuadMeshPolyDataWriter::vtkQuadMeshPolyDataWriter() = default;

//------------------------------------------------------------------------------
vtkQuadMeshPolyDataWriter::~vtkQuadMeshPolyDataWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkQuadMeshPolyDataWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
int vtkQuadMeshPolyDataWriter::FillInputPortInformation(int vtkNotUsed(port), vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkQuadMeshPolyDataWriter::GetInputToWrite()
{
  vtkPolyData* input = this->GetInput();
  if (!input)
  {
    vtkErrorMacro(<< "No polydata to write.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return nullptr;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return nullptr;
  }
  return input;
}

//------------------------------------------------------------------------------
void vtkQuadMeshPolyDataWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
