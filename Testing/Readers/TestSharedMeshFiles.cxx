// The team's real meshes (../shared/data/real and ../shared/data/quadriflow): every file in
// their READMEs' tables, the bad/ ones included (they are bad quad meshes, not bad files), reads
// with vtkQuadMeshReader to the table's V and F. Skips when the shared folder is absent
// (fails when QUADLAYOUT_REQUIRE_SHARED_DATA is on).
#include "ReaderTestUtilities.h"
#include "SharedData.h"

#include "vtkQuadMeshReader.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using ql::readertest::read;
using ql::readertest::ReadOutcome;

namespace
{
struct TableRow
{
  std::string file;
  long long vertices = -1;
  long long faces = -1;
};

std::vector<std::string> cellsOf(const std::string& line)
{
  std::vector<std::string> cells;
  std::istringstream in(line.substr(1)); // after the leading '|'
  for (std::string cell; std::getline(in, cell, '|');)
  {
    const std::size_t begin = cell.find_first_not_of(' ');
    const std::size_t end = cell.find_last_not_of(' ');
    cells.push_back(begin == std::string::npos ? "" : cell.substr(begin, end - begin + 1));
  }
  return cells;
}

/// The rows of every markdown table in `readme` that has `file`, `V` and `F` columns.
std::vector<TableRow> readTables(const std::string& readme)
{
  std::ifstream in(readme);
  std::vector<TableRow> rows;
  std::vector<std::string> header;
  for (std::string line; std::getline(in, line);)
  {
    if (line.rfind("|", 0) != 0)
    {
      header.clear();
      continue;
    }
    const std::vector<std::string> cells = cellsOf(line);
    if (header.empty())
    {
      header = cells;
      continue;
    }
    if (cells.empty() || cells[0].rfind("---", 0) == 0)
    {
      continue;
    }
    TableRow row;
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i)
    {
      if (header[i] == "file")
      {
        row.file = cells[i];
      }
      else if (header[i] == "V")
      {
        row.vertices = std::stoll(cells[i]);
      }
      else if (header[i] == "F")
      {
        row.faces = std::stoll(cells[i]);
      }
    }
    if (!row.file.empty() && row.vertices >= 0 && row.faces >= 0)
    {
      rows.push_back(row);
    }
  }
  return rows;
}

void checkFolder(const std::string& folder, std::size_t minimumRows)
{
  const std::vector<TableRow> rows = readTables(folder + "/README.md");
  ASSERT_GE(rows.size(), minimumRows) << "tables of " << folder << "/README.md not understood";
  for (const TableRow& row : rows)
  {
    SCOPED_TRACE(row.file);
    const ReadOutcome outcome = read<vtkQuadMeshReader>(folder + "/" + row.file);
    ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
    EXPECT_EQ(outcome.output->GetNumberOfPoints(), row.vertices);
    EXPECT_EQ(outcome.output->GetNumberOfPolys(), row.faces);
    EXPECT_EQ(outcome.output->GetNumberOfCells(), row.faces);
  }
}
} // namespace

TEST(SharedMeshFiles, RealMeshesMatchTheirTable)
{
  const std::string shared = ql::readertest::sharedDirectory();
  if (shared.empty())
  {
    QL_SHARED_DATA_MISSING() << "shared folder " << QL_SHARED_DIR << " (with data/) not found";
  }
  checkFolder(shared + "/data/real", 20); // 17 good meshes and 3 in bad/
}

TEST(SharedMeshFiles, QuadriFlowMeshesMatchTheirTable)
{
  const std::string shared = ql::readertest::sharedDirectory();
  if (shared.empty())
  {
    QL_SHARED_DATA_MISSING() << "shared folder " << QL_SHARED_DIR << " (with data/) not found";
  }
  checkFolder(shared + "/data/quadriflow", 11);
}
