#include "vtkQuadMeshReader.h"

#include "vtkQuadMeshErrorCapture.h"
#include "vtkQuadMeshFileNames.h"
#include "vtkQuadMeshOBJReader.h"
#include "vtkQuadMeshOFFReader.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <string>
#include <system_error>

vtkStandardNewMacro(vtkQuadMeshReader);

namespace
{
//------------------------------------------------------------------------------
template<typename Reader>
vtkSmartPointer<vtkAlgorithm> MakeReader(const char* fileName)
{
  vtkNew<Reader> reader;
  reader->SetFileName(fileName);
  return vtkSmartPointer<vtkAlgorithm>(reader.GetPointer());
}

/// The reader for `extension` with its file name set, or null for an unsupported extension.
vtkSmartPointer<vtkAlgorithm> MakeReaderFor(const std::string& extension, const char* fileName)
{
  if (extension == ".obj")
  {
    return MakeReader<vtkQuadMeshOBJReader>(fileName);
  }
  if (extension == ".off")
  {
    return MakeReader<vtkQuadMeshOFFReader>(fileName);
  }
  if (extension == ".ply")
  {
    return MakeReader<vtkPLYReader>(fileName);
  }
  if (extension == ".vtk")
  {
    return MakeReader<vtkPolyDataReader>(fileName);
  }
  if (extension == ".vtp")
  {
    return MakeReader<vtkXMLPolyDataReader>(fileName);
  }
  return nullptr;
}

/// Why a file cannot be read, with the vtkErrorCode that says so (no message: it can).
struct Failure
{
  std::string message;
  unsigned long code = vtkErrorCode::NoError;
};

/// The file exists, is no directory, and its extension names a format with a reader.
Failure checkFile(const char* fileName, const std::string& extension)
{
  const std::string name(fileName);
  const std::string supported = vtkQuadMeshReader::GetSupportedExtensions();
  std::error_code ignored;
  const std::filesystem::path path(fileName);
  if (!std::filesystem::exists(path, ignored))
    return { name + ": no such file.", vtkErrorCode::FileNotFoundError };
  if (std::filesystem::is_directory(path, ignored))
    return { name + ": is a directory, not a mesh file.", vtkErrorCode::CannotOpenFileError };
  if (extension == ".stl")
    return { name + " is an STL file: STL stores triangles only; QuadLayout needs a quad mesh" +
        " (supported: " + supported + ").",
      vtkErrorCode::FileFormatError };
  if (!MakeReaderFor(extension, fileName))
    return { name + ": unsupported extension '" + extension + "'; supported: " + supported + ".",
      vtkErrorCode::FileFormatError };
  return {};
}

/// What went wrong in the format's reader (empty when nothing did). Some VTK readers fail with
/// a warning only (vtkPLYReader), or with nothing at all, or read nothing without a word.
std::string readFailure(vtkAlgorithm* reader,
  vtkQuadMeshErrorCapture* capture,
  vtkPolyData* result,
  bool ownReader,
  const char* fileName)
{
  if (capture->Failed || reader->GetErrorCode() != vtkErrorCode::NoError || !result)
  {
    std::string failure = !capture->Errors.empty() ? capture->Errors : capture->Warnings;
    if (failure.empty())
    {
      failure = std::string(reader->GetClassName()) + " could not read it";
      if (reader->GetErrorCode() != vtkErrorCode::NoError)
      {
        failure +=
          std::string(" (") + vtkErrorCode::GetStringFromErrorCode(reader->GetErrorCode()) + ")";
      }
    }
    return failure;
  }
  std::error_code ignored;
  if (!ownReader && result->GetNumberOfPoints() == 0 &&
    std::filesystem::file_size(std::filesystem::path(fileName), ignored) > 0)
  {
    return std::string(reader->GetClassName()) + " read no points from a non-empty file";
  }
  return {};
}
} // namespace

//------------------------------------------------------------------------------
vtkQuadMeshReader::vtkQuadMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkQuadMeshReader::~vtkQuadMeshReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkQuadMeshReader::GetSupportedExtensions()
{
  return ".obj .off .ply .vtk .vtp";
}

//------------------------------------------------------------------------------
int vtkQuadMeshReader::CanReadFile(const char* fileName)
{
  return fileName && MakeReaderFor(vtkQuadMeshLowerCaseExtension(fileName), fileName) ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkQuadMeshReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector),
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }

  // Phase 1: the file exists and its extension names a format we read.
  const std::string extension = vtkQuadMeshLowerCaseExtension(this->FileName);
  const Failure unreadable = checkFile(this->FileName, extension);
  if (!unreadable.message.empty())
  {
    vtkErrorMacro(<< unreadable.message);
    this->SetErrorCode(unreadable.code);
    return 0;
  }
  vtkSmartPointer<vtkAlgorithm> reader = MakeReaderFor(extension, this->FileName); // not null

  // Phase 2: run the format's reader with its messages captured, so that they are reported once.
  vtkNew<vtkQuadMeshErrorCapture> capture;
  capture->Watch(reader);
  if (vtkXMLPolyDataReader* xml = vtkXMLPolyDataReader::SafeDownCast(reader))
  {
    xml->SetReaderErrorObserver(capture);
    xml->SetParserErrorObserver(capture);
  }
  if (vtkPolyDataReader* legacy = vtkPolyDataReader::SafeDownCast(reader))
  {
    if (!legacy->IsFilePolyData())
    {
      vtkErrorMacro(<< this->FileName << " is not a legacy VTK polydata file"
                    << (capture->Errors.empty() ? "" : ": ") << capture->Errors << ".");
      this->SetErrorCode(vtkErrorCode::FileFormatError);
      return 0;
    }
  }
  reader->Update();

  // Phase 3: what went wrong, if anything, in one message.
  vtkPolyData* result = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  const bool ownReader = extension == ".obj" || extension == ".off";
  const std::string failure = readFailure(reader, capture, result, ownReader, this->FileName);
  if (!failure.empty())
  {
    // Our readers already name the file and line; VTK's do not always.
    const bool named = failure.find(this->FileName) != std::string::npos;
    vtkErrorMacro(<< (named ? "" : std::string(this->FileName) + ": ") << failure);
    const unsigned long code = reader->GetErrorCode();
    this->SetErrorCode(code != vtkErrorCode::NoError ? code : vtkErrorCode::FileFormatError);
    return 0;
  }
  if (!capture->Warnings.empty())
  {
    vtkWarningMacro(<< capture->Warnings);
  }
  output->ShallowCopy(result);
  return 1;
}

//------------------------------------------------------------------------------
void vtkQuadMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
