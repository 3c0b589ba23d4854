#include "vtkQuadMeshWriter.h"

#include "vtkQuadMeshErrorCapture.h"
#include "vtkQuadMeshFEMWriter.h"
#include "vtkQuadMeshFileNames.h"
#include "vtkQuadMeshOFFWriter.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <string>

vtkStandardNewMacro(vtkQuadMeshWriter);

namespace
{
/// Runs `writer` on `input` with its messages captured; true when it reported success.
template<typename Writer>
bool RunWriter(Writer* writer,
  vtkPolyData* input,
  const char* fileName,
  vtkQuadMeshErrorCapture* capture,
  unsigned long& errorCode)
{
  writer->SetInputData(input);
  writer->SetFileName(fileName);
  capture->Watch(writer);
  const int written = writer->Write();
  errorCode = writer->GetErrorCode();
  return written != 0 && !capture->Failed && errorCode == vtkErrorCode::NoError;
}
} // namespace

//------------------------------------------------------------------------------
vtkQuadMeshWriter::vtkQuadMeshWriter() = default;

//------------------------------------------------------------------------------
vtkQuadMeshWriter::~vtkQuadMeshWriter() = default;

//------------------------------------------------------------------------------
const char* vtkQuadMeshWriter::GetSupportedExtensions()
{
  return ".obj .off .vtk .vtp, and for finite-element solvers .bdf .e .exo .inp .msh .nas";
}

//------------------------------------------------------------------------------
void vtkQuadMeshWriter::WriteData()
{
  vtkPolyData* input = this->GetInputToWrite();
  if (!input)
  {
    return;
  }

  const std::string extension = vtkQuadMeshLowerCaseExtension(this->FileName);
  vtkNew<vtkQuadMeshErrorCapture> capture;
  unsigned long code = vtkErrorCode::NoError;
  bool written = false;
  if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    written = RunWriter(writer.GetPointer(), input, this->FileName, capture, code);
  }
  else if (extension == ".vtk")
  {
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetFileTypeToBinary(); // ASCII legacy files keep 11 significant digits only
    written = RunWriter(writer.GetPointer(), input, this->FileName, capture, code);
  }
  else if (extension == ".obj")
  {
    vtkNew<vtkOBJWriter> writer;
    written = RunWriter(writer.GetPointer(), input, this->FileName, capture, code);
  }
  else if (extension == ".off")
  {
    vtkNew<vtkQuadMeshOFFWriter> writer;
    written = RunWriter(writer.GetPointer(), input, this->FileName, capture, code);
  }
  else if (vtkQuadMeshFEMWriter::FormatOfExtension(extension.c_str()) !=
    vtkQuadMeshFEMWriter::FromExtension)
  {
    vtkNew<vtkQuadMeshFEMWriter> writer; // no shell section: set one on vtkQuadMeshFEMWriter
    written = RunWriter(writer.GetPointer(), input, this->FileName, capture, code);
  }
  else
  {
    vtkErrorMacro(<< this->FileName << ": unsupported extension '" << extension << "'"
                  << (extension == ".stl" ? " (STL stores triangles only)" : "")
                  << "; supported: " << GetSupportedExtensions() << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }

  if (!written)
  {
    std::string why = !capture->Errors.empty() ? capture->Errors : capture->Warnings;
    if (why.empty())
    {
      why = std::string("writing failed (") + vtkErrorCode::GetStringFromErrorCode(code) + ")";
    }
    const bool named = why.find(this->FileName) != std::string::npos;
    vtkErrorMacro(<< (named ? "" : std::string(this->FileName) + ": ") << why);
    this->SetErrorCode(code != vtkErrorCode::NoError ? code : vtkErrorCode::UnknownError);
    return;
  }
  if (!capture->Warnings.empty())
  {
    vtkWarningMacro(<< capture->Warnings);
  }
}

//------------------------------------------------------------------------------
void vtkQuadMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
