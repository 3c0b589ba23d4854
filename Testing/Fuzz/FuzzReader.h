// The body of the OFF and OBJ reader targets: read the input as a file, then either a mesh whose
// polygons are sound, or a clean failure (RequestData failed, an error naming the file and the
// line, an empty output). Never a crash, a leak, a sanitizer report or a hang.
#ifndef QL_FUZZ_READER_H
#define QL_FUZZ_READER_H

#include "FuzzSupport.h"

#include <vtkExecutive.h>
#include <vtkSmartPointer.h>

namespace qlfuzz
{
template<typename Reader>
int fuzzReader(const uint8_t* data, size_t size, const char* extension)
{
  const std::string path = writeInput(data, size, extension);
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<ErrorCapture> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  const int ok = reader->GetExecutive()->Update();
  vtkPolyData* output = reader->GetOutput();
  if (ok && errors->Message.empty())
  {
    checkPolygons(output);
    return 0;
  }
  if (ok)
  {
    fail("an error was reported but RequestData succeeded: " + errors->Message);
  }
  if (errors->Message.find(path + ", line ") == std::string::npos)
  {
    fail("the error does not name the file and the line: " + errors->Message);
  }
  if (output->GetNumberOfPoints() != 0 || output->GetNumberOfCells() != 0)
  {
    fail("a failed read left a non-empty output");
  }
  return 0;
}
} // namespace qlfuzz

#endif
