#include "vtkQuadMeshWriter.h"

#include "vtkQuadMeshErrorCapture.h"
#include "vtkQuadMeshFEMWriter.h"
#include "vtkQuadMeshFileNames.h"
#include "vtkQuadMeshOFFWriter.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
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

/// Whether some tuple of finite components has an Euclidean norm that overflows, computed here
/// rather than by GetRange(-1), which would cache the L2_NORM_RANGE key that the writer then
/// writes. Tuples with a NaN or infinite component do not count: VTK's ranges skip them.
bool HasInfiniteNorm(vtkDataArray* array)
{
  if (!array)
  {
    return false;
  }
  const int components = array->GetNumberOfComponents();
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    double squares = 0.0;
    bool finite = true;
    for (int c = 0; c < components; ++c)
    {
      const double value = array->GetComponent(t, c);
      finite = finite && std::isfinite(value);
      squares += value * value;
    }
    if (finite && std::isinf(squares))
    {
      return true;
    }
  }
  return false;
}

bool HasInfiniteNorm(vtkFieldData* arrays)
{
  for (int i = 0; arrays && i < arrays->GetNumberOfArrays(); ++i)
  {
    if (HasInfiniteNorm(arrays->GetArray(i)))
    {
      return true;
    }
  }
  return false;
}

/// True when some numeric array of `mesh` has tuples whose Euclidean norm overflows (finite
/// components beyond ~1e154; NaN or infinite entries, as in the per-patch figures of patches
/// without a shape or the taper of a chord with an arc of zero length, do not count). The inline
/// mode writes each array's L2_NORM_RANGE as an <InformationKey> value, and VTK cannot read an
/// "inf" there back; appended mode writes no such key.
bool HasInfiniteNorm(vtkPolyData* mesh)
{
  return (mesh->GetPoints() && HasInfiniteNorm(mesh->GetPoints()->GetData())) ||
    HasInfiniteNorm(mesh->GetPointData()) || HasInfiniteNorm(mesh->GetCellData()) ||
    HasInfiniteNorm(mesh->GetFieldData());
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
    // Inline (base64 in each DataArray), not the default appended block: with Debian 12's
    // security update of expat (2.5.0-1+deb12u2 and later, reparse deferral), VTK 9.2 (the
    // one inside Debian's ParaView) cannot read files with an <AppendedData> section ("not
    // well-formed (invalid token)"), inline ones it reads. Same size: both are base64 of the
    // zlib-compressed arrays. The exception is data whose norms overflow (see HasInfiniteNorm):
    // such a file stays readable only in appended mode.
    if (HasInfiniteNorm(input))
    {
      writer->SetDataModeToAppended();
    }
    else
    {
      writer->SetDataModeToBinary();
    }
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
