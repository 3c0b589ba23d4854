#include "FilterTestUtilities.h"

#include "vtkQuadMeshConversion.h"
#include "vtkQuadMeshReader.h"

#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTestErrorObserver.h>

#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>
#include <sstream>
#include <sys/stat.h>

namespace ql
{
namespace test
{

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> toPolyData(const PolygonMesh& mesh)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkQuadMeshConversion::ToPolyData(mesh, data);
  return data;
}

//------------------------------------------------------------------------------
UpdateOutcome updateAndCollectErrors(vtkAlgorithm* algorithm)
{
  vtkNew<vtkTest::ErrorObserver> filterErrors, executiveErrors;
  const unsigned long a = algorithm->AddObserver(vtkCommand::ErrorEvent, filterErrors);
  const unsigned long b = algorithm->AddObserver(vtkCommand::WarningEvent, filterErrors);
  const unsigned long c =
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  algorithm->Update();
  algorithm->RemoveObserver(a);
  algorithm->RemoveObserver(b);
  algorithm->GetExecutive()->RemoveObserver(c);
  UpdateOutcome outcome;
  if (filterErrors->GetError())
    outcome.filterError = filterErrors->GetErrorMessage();
  if (filterErrors->GetWarning())
    outcome.warning = filterErrors->GetWarningMessage();
  outcome.executiveError = executiveErrors->GetError();
  return outcome;
}

//------------------------------------------------------------------------------
PolygonMesh readMesh(const std::string& path)
{
  vtkNew<vtkQuadMeshReader> reader;
  reader->SetFileName(path.c_str());
  const UpdateOutcome outcome = updateAndCollectErrors(reader);
  PolygonMesh mesh;
  std::string why;
  if (!outcome.filterError.empty() ||
    !vtkQuadMeshConversion::ToPolygonMesh(reader->GetOutput(), mesh, why))
    ADD_FAILURE() << "cannot read " << path << ": " << outcome.filterError << why;
  return mesh;
}

//------------------------------------------------------------------------------
long long fieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? static_cast<long long>(array->GetTuple1(0)) : -1;
}

//------------------------------------------------------------------------------
std::string sharedDirectory()
{
  struct stat info;
  const std::string dir = QL_SHARED_DIR;
  return (stat((dir + "/data").c_str(), &info) == 0) ? dir : std::string();
}

//------------------------------------------------------------------------------
std::vector<TableRow> readMarkdownTable(const std::string& readme,
  const std::string& keyColumn,
  int occurrence)
{
  std::ifstream in(readme);
  std::vector<TableRow> rows;
  std::vector<std::string> header;
  std::string line;
  const auto cells = [](const std::string& text)
  {
    std::vector<std::string> result;
    std::stringstream stream(text.substr(1));
    std::string cell;
    while (std::getline(stream, cell, '|'))
    {
      const size_t first = cell.find_first_not_of(' ');
      const size_t last = cell.find_last_not_of(' ');
      result.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    return result;
  };
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] != '|')
    {
      if (!rows.empty() && occurrence-- == 0)
        break; // the wanted table ended
      rows.clear();
      header.clear();
      continue;
    }
    const std::vector<std::string> row = cells(line);
    if (header.empty())
    {
      if (std::find(row.begin(), row.end(), keyColumn) != row.end())
        header = row;
      continue;
    }
    if (!row.empty() && row[0].rfind("---", 0) == 0)
      continue;
    TableRow entry;
    for (size_t i = 0; i < header.size() && i < row.size(); ++i)
      entry[header[i]] = row[i];
    rows.push_back(entry);
  }
  return occurrence <= 0 ? rows : std::vector<TableRow>();
}

//------------------------------------------------------------------------------
int leadingInteger(const std::string& cell)
{
  return std::stoi(cell);
}

} // namespace test
} // namespace ql
