// Helpers of the libFuzzer targets: a silent VTK output window, the input as a file (the readers
// read files), error capture, and a failure that libFuzzer records as a crash with its input.
#ifndef QL_FUZZ_SUPPORT_H
#define QL_FUZZ_SUPPORT_H

#include "FuzzFail.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace qlfuzz
{
/// Discards VTK's messages: the targets see them through ErrorCapture instead, and printing
/// millions of them would be the whole cost of a run.
class SilentOutputWindow : public vtkOutputWindow
{
public:
  static SilentOutputWindow* New()
  {
    SilentOutputWindow* window = new SilentOutputWindow;
    window->InitializeObjectBase();
    return window;
  }
  void DisplayText(const char*) override {}
};

inline void silenceVtk()
{
  vtkNew<SilentOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
}

/// The first error message an object reported.
class ErrorCapture : public vtkCommand
{
public:
  static ErrorCapture* New() { return new ErrorCapture; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    if (this->Message.empty())
    {
      this->Message = callData ? static_cast<const char*>(callData) : "(no text)";
    }
  }
  std::string Message;
};

/// Writes the input to a file of this process with extension `extension` and returns its path.
inline std::string writeInput(const uint8_t* data, size_t size, const char* extension)
{
  static const std::string directory = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
  const std::string path = directory + "/quadlayout-fuzz-" + std::to_string(getpid()) + extension;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out)
  {
    fail("cannot write the input to " + path);
  }
  return path;
}

/// Every polygon has >= 3 corners and only point ids of existing points.
inline void checkPolygons(vtkPolyData* data)
{
  const vtkIdType points = data->GetNumberOfPoints();
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = data->GetPolys();
  for (vtkIdType cell = 0; cell < polys->GetNumberOfCells(); ++cell)
  {
    polys->GetCellAtId(cell, ids);
    if (ids->GetNumberOfIds() < 3)
    {
      fail("polygon " + std::to_string(cell) + " has fewer than 3 corners");
    }
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      if (ids->GetId(i) < 0 || ids->GetId(i) >= points)
      {
        fail("polygon " + std::to_string(cell) + " uses point " + std::to_string(ids->GetId(i)) +
          " of " + std::to_string(points));
      }
    }
  }
}
} // namespace qlfuzz

#endif
