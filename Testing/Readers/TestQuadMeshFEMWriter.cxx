// vtkQuadMeshFEMWriter without the CLI: a plate with a hole (2 boundary loops, 4 patches with
// ids 0, 3, 5, 7, coordinates that need 17 digits) written to every format. Exodus is read back
// by vtkExodusIIReader; the .inp and .bdf cards are checked as text (the independent readers,
// Gmsh and meshio, run on real meshes in Testing/CLI); every error path leaves no file.
#include "ReaderTestUtilities.h"

#include "vtkQuadMeshFEMWriter.h"
#include "vtkQuadMeshWriter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkExodusIIReader.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTestErrorObserver.h>

#include <gmsh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

using ql::readertest::ScratchDirectory;

namespace
{
constexpr int columns = 6, rows = 4; // quads; the two quads (2, 2) and (3, 2) are a hole

/// The plate: (columns + 1) x (rows + 1) points, quads counter-clockwise, PatchId by quadrant.
vtkSmartPointer<vtkPolyData> plateWithHole()
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i)
      points->InsertNextPoint(i / 3.0 - 1e-7 * std::sqrt(2.0),
        -j * 12345.678901234567,
        (i - 3) * (j - 2) * -1.0000000000049e-7);
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkIntArray> patch;
  patch->SetName("PatchId");
  const int patchOfQuadrant[4] = { 0, 3, 5, 7 };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
    {
      if (j == 2 && (i == 2 || i == 3))
        continue;
      const vtkIdType a = j * (columns + 1) + i;
      const vtkIdType quad[4] = { a, a + 1, a + columns + 2, a + columns + 1 };
      quads->InsertNextCell(4, quad);
      patch->InsertNextValue(patchOfQuadrant[(i >= 3 ? 1 : 0) + (j >= 2 ? 2 : 0)]);
    }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  mesh->GetCellData()->AddArray(patch);
  return mesh;
}

struct Outcome
{
  int result = 0;
  std::string errors, warnings;
};

Outcome write(vtkPolyData* mesh, const std::string& file, double thickness = 0.0)
{
  vtkNew<vtkQuadMeshFEMWriter> writer;
  vtkNew<vtkTest::ErrorObserver> observer;
  writer->AddObserver(vtkCommand::ErrorEvent, observer);
  writer->AddObserver(vtkCommand::WarningEvent, observer);
  writer->SetInputData(mesh);
  writer->SetFileName(file.c_str());
  writer->SetShellThickness(thickness);
  Outcome outcome;
  outcome.result = writer->Write();
  outcome.errors = observer->GetErrorMessage();
  outcome.warnings = observer->GetWarningMessage();
  return outcome;
}

std::string contentsOf(const std::string& file)
{
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int countLinesStartingWith(const std::string& text, const std::string& start)
{
  int count = text.rfind(start, 0) == 0 ? 1 : 0;
  for (std::size_t at = text.find("\n" + start); at != std::string::npos;
       at = text.find("\n" + start, at + 1))
    ++count;
  return count;
}

/// The files in `directory`: after a failed write, no final and no temporary file.
std::vector<std::string> filesIn(const std::string& directory)
{
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    names.push_back(entry.path().filename().string());
  return names;
}
} // namespace

TEST(vtkQuadMeshFEMWriter, ExodusReadsBackThroughVtkExodusIIReader)
{
  ScratchDirectory dir;
  const vtkSmartPointer<vtkPolyData> mesh = plateWithHole();
  const Outcome outcome = write(mesh, dir.path("plate.exo"), 0.25);
  ASSERT_EQ(outcome.result, 1) << outcome.errors;
  EXPECT_EQ(filesIn(std::filesystem::path(dir.path("plate.exo")).parent_path().string()),
    std::vector<std::string>{ "plate.exo" }); // the temporary file was renamed

  vtkNew<vtkExodusIIReader> reader;
  reader->SetFileName(dir.path("plate.exo").c_str());
  reader->UpdateInformation();
  EXPECT_EQ(reader->GetNumberOfNodesInFile(), mesh->GetNumberOfPoints());
  EXPECT_EQ(reader->GetNumberOfElementsInFile(), mesh->GetNumberOfCells());
  ASSERT_EQ(reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_BLOCK), 4);
  std::set<std::string> blocks;
  int elements = 0;
  for (int b = 0; b < 4; ++b)
  {
    blocks.insert(reader->GetObjectName(vtkExodusIIReader::ELEM_BLOCK, b));
    elements += reader->GetNumberOfEntriesInObject(vtkExodusIIReader::ELEM_BLOCK, b);
    ASSERT_GE(reader->GetNumberOfObjectAttributes(vtkExodusIIReader::ELEM_BLOCK, b), 1);
    EXPECT_STREQ(reader->GetObjectAttributeName(vtkExodusIIReader::ELEM_BLOCK, b, 0), "THICKNESS");
  }
  EXPECT_EQ(blocks, (std::set<std::string>{ "PATCH_0", "PATCH_3", "PATCH_5", "PATCH_7" }));
  EXPECT_EQ(elements, mesh->GetNumberOfCells());
  ASSERT_EQ(reader->GetNumberOfObjects(vtkExodusIIReader::NODE_SET), 2);
  EXPECT_STREQ(reader->GetObjectName(vtkExodusIIReader::NODE_SET, 0), "BOUNDARY_0");
  EXPECT_STREQ(reader->GetObjectName(vtkExodusIIReader::NODE_SET, 1), "BOUNDARY_1");
  // Loops are numbered by their smallest edge: the outer one (point 0) first.
  EXPECT_EQ(reader->GetNumberOfEntriesInObject(vtkExodusIIReader::NODE_SET, 0), 20);
  EXPECT_EQ(reader->GetNumberOfEntriesInObject(vtkExodusIIReader::NODE_SET, 1), 6);
  ASSERT_EQ(reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_SET), 1);
  EXPECT_STREQ(reader->GetObjectName(vtkExodusIIReader::ELEM_SET, 0), "ALL_ELEMENTS");
  EXPECT_EQ(
    reader->GetNumberOfEntriesInObject(vtkExodusIIReader::ELEM_SET, 0), mesh->GetNumberOfCells());
}

TEST(vtkQuadMeshFEMWriter, AbaqusCardsAndSets)
{
  ScratchDirectory dir;
  ASSERT_EQ(write(plateWithHole(), dir.path("plate.inp"), 1.5).result, 1);
  const std::string inp = contentsOf(dir.path("plate.inp"));
  EXPECT_NE(
    inp.find("\n*ELEMENT, TYPE=S4R, ELSET=ALL_ELEMENTS\n1, 1, 2, 9, 8\n"), std::string::npos);
  for (const char* set : { "*ELSET, ELSET=PATCH_0\n",
         "*ELSET, ELSET=PATCH_7\n",
         "*NSET, NSET=BOUNDARY_0\n",
         "*NSET, NSET=BOUNDARY_1\n" })
    EXPECT_NE(inp.find(set), std::string::npos) << set;
  EXPECT_EQ(inp.find("BOUNDARY_2"), std::string::npos);
  EXPECT_EQ(countLinesStartingWith(inp, "*ELSET"), 4);
  // Shortest round-trip coordinates: node 2 is (1/3 - 1e-7 sqrt 2, 0, -4.0000000000196e-7).
  EXPECT_NE(inp.find("\n2, 0.3333331919119771, 0., -4.0000000000196e-07\n"), std::string::npos)
    << inp.substr(0, 300);
  EXPECT_NE(inp.find("*SHELL SECTION, ELSET=ALL_ELEMENTS, MATERIAL=PLACEHOLDER_MATERIAL\n1.5\n"
                     "*MATERIAL, NAME=PLACEHOLDER_MATERIAL\n"),
    std::string::npos);
  ASSERT_EQ(write(plateWithHole(), dir.path("bare.inp")).result, 1);
  EXPECT_EQ(contentsOf(dir.path("bare.inp")).find("SECTION"), std::string::npos);
}

TEST(vtkQuadMeshFEMWriter, NastranLargeFieldKeepsTwelveDigits)
{
  ScratchDirectory dir;
  const vtkSmartPointer<vtkPolyData> mesh = plateWithHole();
  ASSERT_EQ(write(mesh, dir.path("plate.bdf"), 0.125).result, 1);
  const std::string bdf = contentsOf(dir.path("plate.bdf"));
  EXPECT_EQ(countLinesStartingWith(bdf, "GRID*"), mesh->GetNumberOfPoints());
  EXPECT_EQ(countLinesStartingWith(bdf, "CQUAD4"), mesh->GetNumberOfCells());
  EXPECT_EQ(countLinesStartingWith(bdf, "PSHELL"), 4);
  EXPECT_EQ(countLinesStartingWith(bdf, "MAT1"), 1);
  EXPECT_EQ(countLinesStartingWith(bdf, "SET1"), 3); // two loops and ALL_ELEMENTS
  EXPECT_NE(
    bdf.find("\nCQUAD4         1       1       1       2       9       8\n"), std::string::npos);
  EXPECT_NE(bdf.find("\nSET1           3       1    THRU      22\n"), std::string::npos);
  EXPECT_NE(
    bdf.find("\nPSHELL         8       1    .125       1               1\n"), std::string::npos);

  // Every real within 16 columns, with a decimal point, and within 1e-12 of the plate's size.
  const double scale = 4 * 12345.678901234567;
  std::istringstream lines(bdf);
  std::string line, continuation;
  vtkIdType point = 0;
  while (std::getline(lines, line))
  {
    if (line.rfind("GRID*", 0) != 0)
      continue;
    std::getline(lines, continuation);
    const std::string fields[3] = {
      line.substr(40, 16), line.substr(56, 16), continuation.substr(8, 16)
    };
    double expected[3];
    mesh->GetPoint(point++, expected);
    for (int k = 0; k < 3; ++k)
    {
      std::string text = fields[k];
      EXPECT_NE(text.find('.'), std::string::npos) << text;
      const std::size_t sign = text.find_last_of("+-");
      if (sign != std::string::npos && sign > 0 && text[sign - 1] != ' ')
        text.insert(sign, "E");
      EXPECT_LE(std::abs(std::stod(text) - expected[k]), 1e-12 * scale) << fields[k];
    }
  }
  EXPECT_EQ(point, mesh->GetNumberOfPoints());
}

TEST(vtkQuadMeshFEMWriter, GmshLeavesAnApplicationsGmshAsItWas)
{
  ScratchDirectory dir;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("application");
  gmsh::option::setNumber("Mesh.Binary", 1);
  ASSERT_EQ(write(plateWithHole(), dir.path("plate.msh")).result, 1);
  std::string current;
  gmsh::model::getCurrent(current);
  std::vector<std::string> models;
  gmsh::model::list(models);
  double binary = 0;
  gmsh::option::getNumber("Mesh.Binary", binary);
  gmsh::finalize();
  EXPECT_EQ(current, "application");
  EXPECT_EQ(std::count(models.begin(), models.end(), "vtkQuadMeshFEMWriter"), 0);
  EXPECT_EQ(binary, 1); // the writer's ASCII setting was put back
  const std::string msh = contentsOf(dir.path("plate.msh"));
  EXPECT_EQ(msh.rfind("$MeshFormat\n4.1 0 8\n", 0), 0u);
  EXPECT_NE(msh.find("2 8 \"PATCH_7\""), std::string::npos);
  EXPECT_NE(msh.find("1 2 \"BOUNDARY_1\""), std::string::npos);
  EXPECT_NE(msh.find("2 9 \"ALL_ELEMENTS\""), std::string::npos);
}

TEST(vtkQuadMeshFEMWriter, ConcurrentGmshWritesAreSerialised)
{
  ScratchDirectory dir;
  const vtkSmartPointer<vtkPolyData> mesh = plateWithHole();
  std::vector<int> results(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back(
      [&, t]
      {
        vtkNew<vtkQuadMeshFEMWriter> writer;
        writer->SetInputData(mesh);
        writer->SetFileName(dir.path("plate" + std::to_string(t) + ".msh").c_str());
        results[t] = writer->Write();
      });
  for (std::thread& thread : threads)
    thread.join();
  for (int t = 0; t < 4; ++t)
  {
    EXPECT_EQ(results[t], 1) << t;
    EXPECT_EQ(contentsOf(dir.path("plate" + std::to_string(t) + ".msh")),
      contentsOf(dir.path("plate0.msh")));
  }
}

TEST(vtkQuadMeshFEMWriter, QuadMeshWriterDispatchesByExtension)
{
  ScratchDirectory dir;
  for (const char* name :
    { "plate.exo", "plate.e", "plate.inp", "plate.bdf", "plate.nas", "PLATE.MSH" })
  {
    SCOPED_TRACE(name);
    vtkNew<vtkQuadMeshWriter> writer;
    writer->SetInputData(plateWithHole());
    writer->SetFileName(dir.path(name).c_str());
    EXPECT_EQ(writer->Write(), 1);
    EXPECT_TRUE(std::filesystem::file_size(dir.path(name)) > 0);
  }
}

TEST(vtkQuadMeshFEMWriter, WithoutPatchIdEverythingIsPatchZero)
{
  ScratchDirectory dir;
  vtkSmartPointer<vtkPolyData> mesh = plateWithHole();
  mesh->GetCellData()->RemoveArray("PatchId");
  const Outcome outcome = write(mesh, dir.path("plate.inp"));
  ASSERT_EQ(outcome.result, 1) << outcome.errors;
  EXPECT_NE(outcome.warnings.find("every element goes to PATCH_0"), std::string::npos);
  const std::string inp = contentsOf(dir.path("plate.inp"));
  EXPECT_EQ(countLinesStartingWith(inp, "*ELSET, ELSET=PATCH_0"), 1);
  EXPECT_EQ(countLinesStartingWith(inp, "*ELSET"), 1);
}

TEST(vtkQuadMeshFEMWriter, BadInputNamesTheProblemAndWritesNothing)
{
  ScratchDirectory dir;
  const std::string root = std::filesystem::path(dir.path("x")).parent_path().string();
  auto triangle = plateWithHole();
  const vtkIdType three[3] = { 0, 1, 8 };
  triangle->GetPolys()->InsertNextCell(3, three);
  vtkIntArray::SafeDownCast(triangle->GetCellData()->GetArray("PatchId"))->InsertNextValue(0);
  auto negative = plateWithHole();
  vtkIntArray::SafeDownCast(negative->GetCellData()->GetArray("PatchId"))->SetValue(5, -1);
  auto nonManifold = plateWithHole();
  const vtkIdType fin[4] = { 8, 9, 36, 35 }; // a third quad on the interior edge (8, 9)
  nonManifold->GetPolys()->InsertNextCell(4, fin);
  vtkIntArray::SafeDownCast(nonManifold->GetCellData()->GetArray("PatchId"))->InsertNextValue(0);
  nonManifold->GetPoints()->InsertNextPoint(0, 0, 1);
  nonManifold->GetPoints()->InsertNextPoint(1, 0, 1);
  std::ofstream(dir.path("a-file")) << "not a directory";

  const struct
  {
    vtkSmartPointer<vtkPolyData> mesh;
    std::string file, message;
  } cases[] = {
    { triangle, dir.path("t.exo"), "cell 22 has 3 points" },
    { negative, dir.path("n.inp"), "cell 5 has PatchId -1" },
    { nonManifold, dir.path("m.msh"), "points 8 and 9 is shared by 3 quads" },
    { plateWithHole(),
      dir.path("a-file/plate.bdf"),
      "cannot create a file there (Not a directory)" },
    { plateWithHole(), dir.path("plate.stl"), "unknown finite-element format extension '.stl'" },
  };
  for (const auto& c : cases)
  {
    SCOPED_TRACE(c.file);
    const Outcome outcome = write(c.mesh, c.file);
    EXPECT_EQ(outcome.result, 0);
    EXPECT_NE(outcome.errors.find(c.file), std::string::npos) << outcome.errors;
    EXPECT_NE(outcome.errors.find(c.message), std::string::npos) << outcome.errors;
    EXPECT_EQ(filesIn(root), std::vector<std::string>{ "a-file" });
  }
}

TEST(vtkQuadMeshFEMWriter, PrintSelfShowsTheParameters)
{
  vtkNew<vtkQuadMeshFEMWriter> writer;
  writer->SetFileName("out/plate.inp");
  writer->SetShellThickness(2.5);
  writer->SetFormat(vtkQuadMeshFEMWriter::Abaqus);
  std::ostringstream printed;
  writer->Print(printed);
  for (const char* text : { "FileName: out/plate.inp",
         "Format: Abaqus",
         "ShellThickness: 2.5",
         "PatchIdArrayName: PatchId" })
    EXPECT_NE(printed.str().find(text), std::string::npos) << text;
}
