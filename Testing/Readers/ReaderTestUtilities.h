// Helpers of the reader and writer tests: a scratch directory, running a reader with error
// observers, and the points and polygons of a polydata as plain values.
#ifndef QL_READER_TEST_UTILITIES_H
#define QL_READER_TEST_UTILITIES_H

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace ql
{
namespace readertest
{
/// A fresh directory under the system temporary directory, removed with its content.
class ScratchDirectory
{
public:
  ScratchDirectory();
  ~ScratchDirectory();
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  /// Path of `name` inside the directory (the file is not created).
  std::string path(const std::string& name) const;
  /// Writes `bytes` to `name` (binary, as given) and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const;

private:
  std::filesystem::path root_;
};

/// What one Update() of a reader reported.
struct ReadOutcome
{
  vtkSmartPointer<vtkPolyData> output; ///< the reader's output after Update()
  bool filterError = false;            ///< the reader invoked ErrorEvent
  bool executiveError = false;         ///< the executive saw RequestData fail
  std::string errors;                  ///< all error texts of the reader
  std::string warnings;                ///< all warning texts of the reader
  bool succeeded() const { return !this->filterError && !this->executiveError; }
};

/// Sets `fileName` on `reader` (which must have SetFileName), updates it with observers on the
/// reader and its executive, and collects the outcome.
ReadOutcome updateWithObservers(vtkAlgorithm* reader);

template<typename Reader>
ReadOutcome read(const std::string& fileName)
{
  vtkSmartPointer<Reader> reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(fileName.c_str());
  return updateWithObservers(reader);
}

using Polygon = std::vector<vtkIdType>;
std::vector<std::array<double, 3>> pointsOf(vtkPolyData* data);
std::vector<Polygon> polygonsOf(vtkPolyData* data);
/// Number of polygons with `size` vertices.
int countPolygonsOfSize(vtkPolyData* data, vtkIdType size);

/// The team's shared folder, or "" when it (or its data/ folder) is absent.
std::string sharedDirectory();
} // namespace readertest
} // namespace ql

#endif
