#include "vtkQuadMeshFEMWriter.h"

#include "vtkQuadMeshFEMExport.h"
#include "vtkQuadMeshFEMModel.h"
#include "vtkQuadMeshFileNames.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <unistd.h>

vtkStandardNewMacro(vtkQuadMeshFEMWriter);

namespace
{
const char* FormatName(int format)
{
  switch (format)
  {
    case vtkQuadMeshFEMWriter::Exodus:
      return "Exodus II";
    case vtkQuadMeshFEMWriter::Abaqus:
      return "Abaqus";
    case vtkQuadMeshFEMWriter::Nastran:
      return "Nastran";
    case vtkQuadMeshFEMWriter::Gmsh:
      return "Gmsh";
    default:
      return "from the extension";
  }
}

/// The temporary file beside `fileName`: hidden, unique per process, same extension in lower
/// case (Gmsh picks its format by the extension, case-sensitively).
std::string TemporaryName(const std::string& fileName)
{
  const std::filesystem::path path(fileName);
  const std::string name = "." + path.stem().string() + "." + std::to_string(getpid()) +
    ".partial" + vtkQuadMeshLowerCaseExtension(fileName.c_str());
  return (path.parent_path() / name).string();
}
} // namespace

//------------------------------------------------------------------------------
vtkQuadMeshFEMWriter::vtkQuadMeshFEMWriter()
{
  this->SetPatchIdArrayName("PatchId");
}

//------------------------------------------------------------------------------
vtkQuadMeshFEMWriter::~vtkQuadMeshFEMWriter()
{
  this->SetPatchIdArrayName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkQuadMeshFEMWriter::GetSupportedExtensions()
{
  return ".bdf .e .exo .inp .msh .nas";
}

//------------------------------------------------------------------------------
int vtkQuadMeshFEMWriter::FormatOfExtension(const char* extension)
{
  const std::string e = extension ? extension : "";
  if (e == ".exo" || e == ".e")
    return Exodus;
  if (e == ".inp")
    return Abaqus;
  if (e == ".bdf" || e == ".nas")
    return Nastran;
  if (e == ".msh")
    return Gmsh;
  return FromExtension;
}

//------------------------------------------------------------------------------
void vtkQuadMeshFEMWriter::WriteData()
{
  vtkPolyData* input = this->GetInputToWrite();
  if (!input)
  {
    return;
  }
  const std::string fileName = this->FileName;
  int format = this->Format;
  if (format == FromExtension)
    format = FormatOfExtension(vtkQuadMeshLowerCaseExtension(this->FileName).c_str());
  if (format == FromExtension)
  {
    vtkErrorMacro(<< fileName << ": unknown finite-element format extension '"
                  << vtkQuadMeshLowerCaseExtension(this->FileName)
                  << "'; supported: " << GetSupportedExtensions() << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }

  vtkQuadMeshFEMModel model;
  std::string error;
  if (!vtkQuadMeshFEMModel::Build(input, this->PatchIdArrayName, model, error))
  {
    vtkErrorMacro(<< fileName << ": cannot export: " << error << ".");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  if (model.PatchIdsMissing)
    vtkWarningMacro(<< fileName << ": no cell array '"
                    << (this->PatchIdArrayName ? this->PatchIdArrayName : "")
                    << "': every element goes to PATCH_0.");

  // Create the temporary file first: an unwritable directory is then reported with the
  // system's reason, the same way for every format.
  const std::string temporary = TemporaryName(fileName);
  if (!std::ofstream(temporary))
  {
    vtkErrorMacro(<< fileName << ": cannot create a file there (" << std::strerror(errno) << ").");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  bool written = false;
  switch (format)
  {
    case Exodus:
      written = vtkQuadMeshWriteExodus(model, this->ShellThickness, temporary, error);
      break;
    case Abaqus:
      written = vtkQuadMeshWriteAbaqus(model, this->ShellThickness, temporary, error);
      break;
    case Nastran:
      written = vtkQuadMeshWriteNastran(model, this->ShellThickness, temporary, error);
      break;
    default:
      written = vtkQuadMeshWriteGmsh(model, this->ShellThickness, temporary, error);
      break;
  }
  std::error_code renamed, removed;
  if (written)
    std::filesystem::rename(temporary, fileName, renamed);
  if (!written || renamed)
  {
    std::filesystem::remove(temporary, removed);
    const std::string why =
      written ? "cannot rename the temporary file (" + renamed.message() + ")" : error;
    vtkErrorMacro(<< fileName << ": writing " << FormatName(format) << " failed: " << why << ".");
    this->SetErrorCode(vtkErrorCode::UnknownError);
  }
}

//------------------------------------------------------------------------------
void vtkQuadMeshFEMWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: " << FormatName(this->Format) << "\n";
  os << indent << "ShellThickness: " << this->ShellThickness << "\n";
  os << indent
     << "PatchIdArrayName: " << (this->PatchIdArrayName ? this->PatchIdArrayName : "(none)")
     << "\n";
}
