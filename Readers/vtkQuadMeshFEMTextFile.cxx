// The open/write/close frame of the text FEM formats (see vtkQuadMeshFEMExport.h).
#include "vtkQuadMeshFEMExport.h"

#include <memory>

bool vtkQuadMeshWriteTextFile(const std::string& path,
  std::string& error,
  const std::function<void(FILE*)>& body)
{
  std::unique_ptr<FILE, int (*)(FILE*)> out(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!out)
  {
    error = "cannot open the file";
    return false;
  }
  body(out.get());
  const bool failed = std::ferror(out.get()) != 0;
  if (std::fclose(out.release()) != 0 || failed)
  {
    error = "the disk refused the data";
    return false;
  }
  return true;
}
