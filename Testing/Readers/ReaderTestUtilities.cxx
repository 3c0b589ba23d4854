#include "ReaderTestUtilities.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTestErrorObserver.h>

#include <fstream>
#include <random>
#include <stdexcept>

namespace ql
{
namespace readertest
{
//------------------------------------------------------------------------------
ScratchDirectory::ScratchDirectory()
{
  std::random_device device;
  const std::filesystem::path base = std::filesystem::temp_directory_path();
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    const std::filesystem::path candidate =
      base / ("quadlayout-readers-" + std::to_string(device()) + "-" + std::to_string(attempt));
    if (std::filesystem::create_directory(candidate))
    {
      this->root_ = candidate;
      return;
    }
  }
  throw std::runtime_error("cannot create a scratch directory in " + base.string());
}

//------------------------------------------------------------------------------
ScratchDirectory::~ScratchDirectory()
{
  std::error_code ignored;
  std::filesystem::remove_all(this->root_, ignored);
}

//------------------------------------------------------------------------------
std::string ScratchDirectory::path(const std::string& name) const
{
  return (this->root_ / name).string();
}

//------------------------------------------------------------------------------
std::string ScratchDirectory::write(const std::string& name, const std::string& bytes) const
{
  const std::string file = this->path(name);
  std::ofstream out(file, std::ios::out | std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out)
  {
    throw std::runtime_error("cannot write " + file);
  }
  return file;
}

//------------------------------------------------------------------------------
ReadOutcome updateWithObservers(vtkAlgorithm* reader)
{
  vtkNew<vtkTest::ErrorObserver> filterErrors;
  vtkNew<vtkTest::ErrorObserver> executiveErrors;
  reader->AddObserver(vtkCommand::ErrorEvent, filterErrors);
  reader->AddObserver(vtkCommand::WarningEvent, filterErrors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  reader->Update();
  ReadOutcome outcome;
  outcome.output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  outcome.filterError = filterErrors->GetError();
  outcome.executiveError = executiveErrors->GetError();
  outcome.errors = filterErrors->GetErrorMessage();
  outcome.warnings = filterErrors->GetWarningMessage();
  reader->RemoveObserver(filterErrors);
  reader->GetExecutive()->RemoveObserver(executiveErrors);
  return outcome;
}

//------------------------------------------------------------------------------
std::vector<std::array<double, 3>> pointsOf(vtkPolyData* data)
{
  std::vector<std::array<double, 3>> points;
  for (vtkIdType i = 0; data && i < data->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> p;
    data->GetPoint(i, p.data());
    points.push_back(p);
  }
  return points;
}

//------------------------------------------------------------------------------
std::vector<Polygon> polygonsOf(vtkPolyData* data)
{
  std::vector<Polygon> polygons;
  if (!data || !data->GetPolys())
  {
    return polygons;
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* cells = data->GetPolys();
  for (cells->InitTraversal(); cells->GetNextCell(ids);)
  {
    polygons.emplace_back(ids->begin(), ids->end());
  }
  return polygons;
}

//------------------------------------------------------------------------------
int countPolygonsOfSize(vtkPolyData* data, vtkIdType size)
{
  int count = 0;
  for (const Polygon& polygon : polygonsOf(data))
  {
    count += static_cast<vtkIdType>(polygon.size()) == size ? 1 : 0;
  }
  return count;
}

//------------------------------------------------------------------------------
std::string sharedDirectory()
{
  const std::filesystem::path shared(QL_SHARED_DIR);
  std::error_code ignored;
  return std::filesystem::is_directory(shared / "data", ignored) ? shared.string() : std::string();
}
} // namespace readertest
} // namespace ql
