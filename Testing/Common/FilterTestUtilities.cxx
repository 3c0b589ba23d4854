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
#include <cstdlib>
#include <filesystem>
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
  const char* begin = cell.c_str();
  char* end = nullptr;
  const long value = std::strtol(begin, &end, 10);
  if (end == begin)
  {
    ADD_FAILURE() << "table cell '" << cell << "' does not start with an integer";
    return -1;
  }
  return static_cast<int>(value);
}

//------------------------------------------------------------------------------
std::vector<TableRow> meshTable(const std::string& folder,
  const std::string& keyColumn,
  int occurrence,
  const std::string& subfolder)
{
  const std::string readme = folder + "/README.md";
  const std::vector<TableRow> rows = readMarkdownTable(readme, keyColumn, occurrence);
  if (rows.empty())
  {
    ADD_FAILURE() << "no table number " << occurrence << " with a column '" << keyColumn << "' in "
                  << readme;
    return rows;
  }
  size_t columns = 0;
  for (const TableRow& row : rows)
    columns = std::max(columns, row.size());
  for (size_t i = 0; i < rows.size(); ++i)
  {
    const auto file = rows[i].find("file");
    if (file == rows[i].end() || file->second.empty() || rows[i].size() != columns)
    {
      ADD_FAILURE() << readme << ": table row " << i + 1 << " has no file or fewer columns ("
                    << rows[i].size() << ") than the header (" << columns << ")";
      return {};
    }
    if (!std::filesystem::is_regular_file(folder + "/" + file->second))
      ADD_FAILURE() << readme << " lists " << file->second << ", which is absent";
  }
  size_t meshes = 0;
  const std::filesystem::path where = std::filesystem::path(folder) / subfolder;
  for (const auto& entry : std::filesystem::directory_iterator(where))
    meshes += entry.is_regular_file() && entry.path().extension() == ".obj";
  if (rows.size() != meshes)
    ADD_FAILURE() << readme << " table " << occurrence << " has " << rows.size() << " rows for "
                  << meshes << " .obj files in " << where.string();
  return rows;
}

} // namespace test
} // namespace ql
