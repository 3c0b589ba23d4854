#ifndef vtkQuadMeshFileNames_h
#define vtkQuadMeshFileNames_h

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

/// private: the extension of `fileName` in lower case (".obj"), which selects the format in
/// vtkQuadMeshReader and vtkQuadMeshWriter.
inline std::string vtkQuadMeshLowerCaseExtension(const char* fileName)
{
  std::string extension = std::filesystem::path(fileName).extension().string();
  std::transform(extension.begin(),
    extension.end(),
    extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

#endif
