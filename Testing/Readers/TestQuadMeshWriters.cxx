// vtkQuadMeshOFFWriter and vtkQuadMeshWriter: write -> read round trips give identical points
// and polygons for every format, and the errors make Write() return 0.
#include "ReaderTestUtilities.h"

#include "vtkQuadMeshOFFWriter.h"
#include "vtkQuadMeshReader.h"
#include "vtkQuadMeshWriter.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTestErrorObserver.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

using ql::readertest::Polygon;
using ql::readertest::read;
using ql::readertest::ReadOutcome;
using ql::readertest::ScratchDirectory;

namespace
{
/// Seven points with coordinates that need all 17 digits, a triangle, a quad, a pentagon and a
/// hexagon (the shapes of the OFF reader test, coordinates perturbed).
vtkSmartPointer<vtkPolyData> awkwardMesh()
{
  const double coordinates[7][3] = { { 0.1, 1.0 / 3.0, -2.0 / 7.0 },
    { 1e-300, 1.0, 0.0 },
    { 1.0 + 1e-15, 1.0, 123456789.123456789 },
    { 0.0, 1.0, -0.0 },
    { -1.0, 1.0, 5e-324 },
    { -1.0, 2.2250738585072014e-308, 0.0 },
    { 0.30000000000000004, -1.0, 1.7976931348623157e308 } };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : coordinates)
  {
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polygons;
  const std::vector<Polygon> cells = {
    { 0, 1, 2 }, { 0, 2, 3, 1 }, { 0, 3, 4, 5, 6 }, { 6, 5, 4, 3, 2, 1 }
  };
  for (const Polygon& cell : cells)
  {
    polygons->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polygons);
  return mesh;
}

/// Write() of `writer` with an error observer: its return value and the error text.
template<typename Writer>
std::pair<int, std::string> writeWithObserver(Writer* writer)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->AddObserver(vtkCommand::WarningEvent, errors);
  const int result = writer->Write();
  return { result, errors->GetErrorMessage() };
}

std::string contentsOf(const std::string& file)
{
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
} // namespace

TEST(vtkQuadMeshWriter, RoundTripsEveryFormatExactly)
{
  ScratchDirectory dir;
  const vtkSmartPointer<vtkPolyData> mesh = awkwardMesh();
  for (const char* name : { "mesh.off", "mesh.obj", "mesh.vtp", "mesh.vtk", "MESH.OFF" })
  {
    SCOPED_TRACE(name);
    vtkNew<vtkQuadMeshWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName(dir.path(name).c_str());
    const auto [result, errors] = writeWithObserver(writer.GetPointer());
    ASSERT_EQ(result, 1) << errors;
    const ReadOutcome outcome = read<vtkQuadMeshReader>(dir.path(name));
    ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
    EXPECT_EQ(ql::readertest::pointsOf(outcome.output), ql::readertest::pointsOf(mesh));
    EXPECT_EQ(ql::readertest::polygonsOf(outcome.output), ql::readertest::polygonsOf(mesh));
  }
}

TEST(vtkQuadMeshWriter, VtpHasNoAppendedDataSection)
{
  // ParaView's VTK 9.2 with Debian 12's updated expat fails on <AppendedData> (see the writer):
  // every array must be written inline. (awkwardMesh's 1.8e308 overflows its norm, which only
  // appended mode can write: RoundTripsEveryFormatExactly covers that fallback.)
  ScratchDirectory dir;
  vtkNew<vtkPoints> points;
  for (const double x : { 0.0, 1.0 })
  {
    for (const double y : { 0.0, 1.0 })
    {
      points->InsertNextPoint(x, y, 0.25);
    }
  }
  const vtkIdType quad[4] = { 0, 2, 3, 1 };
  vtkNew<vtkCellArray> polygons;
  polygons->InsertNextCell(4, quad);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polygons);
  // A field array with NaN or infinity (the remesher's per-patch figures of patches without a
  // shape, the taper of a chord with an arc of zero length) must not send the file back to
  // appended mode: VTK's ranges skip them.
  vtkNew<vtkDoubleArray> figures;
  figures->SetName("PatchChordTaper");
  figures->InsertNextValue(std::nan(""));
  figures->InsertNextValue(std::numeric_limits<double>::infinity());
  figures->InsertNextValue(1.5);
  mesh->GetFieldData()->AddArray(figures);
  vtkNew<vtkQuadMeshWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(dir.path("mesh.vtp").c_str());
  ASSERT_EQ(writeWithObserver(writer.GetPointer()).first, 1);
  const std::string text = contentsOf(dir.path("mesh.vtp"));
  EXPECT_EQ(text.find("AppendedData"), std::string::npos);
  EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
  const ReadOutcome outcome = read<vtkQuadMeshReader>(dir.path("mesh.vtp"));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(ql::readertest::pointsOf(outcome.output), ql::readertest::pointsOf(mesh));
  vtkDataArray* read = outcome.output->GetFieldData()->GetArray("PatchChordTaper");
  ASSERT_NE(read, nullptr);
  EXPECT_TRUE(std::isinf(read->GetTuple1(1)));
}

TEST(vtkQuadMeshOFFWriter, WritesHeaderCountsAndPolygonsAsTheyAre)
{
  ScratchDirectory dir;
  vtkNew<vtkQuadMeshOFFWriter> writer;
  writer->SetInputData(awkwardMesh());
  writer->SetFileName(dir.path("mesh.off").c_str());
  ASSERT_EQ(writer->Write(), 1);
  const std::string text = contentsOf(dir.path("mesh.off"));
  EXPECT_EQ(text.substr(0, 10), "OFF\n7 4 0\n");
  EXPECT_NE(text.find("\n0.1 0.3333333333333333 -0.2857142857142857\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n5 0 3 4 5 6\n6 6 5 4 3 2 1\n"), std::string::npos) << text;
}

TEST(vtkQuadMeshOFFWriter, WarnsAboutSkippedNonPolygonCells)
{
  ScratchDirectory dir;
  vtkSmartPointer<vtkPolyData> mesh = awkwardMesh();
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  mesh->SetLines(lines);
  vtkNew<vtkQuadMeshOFFWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(dir.path("lines.off").c_str());
  vtkNew<vtkTest::ErrorObserver> messages;
  writer->AddObserver(vtkCommand::WarningEvent, messages);
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_NE(messages->GetWarningMessage().find("skipped 1 vertex, line and strip cells"),
    std::string::npos);
}

TEST(vtkQuadMeshWriter, UnwritablePathFailsForEveryFormat)
{
  ScratchDirectory dir;
  for (const char* name : { "mesh.off", "mesh.obj", "mesh.vtp", "mesh.vtk" })
  {
    SCOPED_TRACE(name);
    const std::string file = dir.path("no-such-directory/") + name;
    vtkNew<vtkQuadMeshWriter> writer;
    writer->SetInputData(awkwardMesh());
    writer->SetFileName(file.c_str());
    const auto [result, errors] = writeWithObserver(writer.GetPointer());
    EXPECT_EQ(result, 0);
    EXPECT_NE(errors.find(file), std::string::npos) << errors;
    EXPECT_NE(writer->GetErrorCode(), vtkErrorCode::NoError);
  }
  vtkNew<vtkQuadMeshOFFWriter> offWriter;
  offWriter->SetInputData(awkwardMesh());
  const std::string file = dir.path("no-such-directory/direct.off");
  offWriter->SetFileName(file.c_str());
  const auto [result, errors] = writeWithObserver(offWriter.GetPointer());
  EXPECT_EQ(result, 0);
  EXPECT_NE(errors.find(file + ": cannot open for writing"), std::string::npos) << errors;
  EXPECT_EQ(offWriter->GetErrorCode(), vtkErrorCode::CannotOpenFileError);
}

TEST(vtkQuadMeshWriter, UnsupportedExtensionsFail)
{
  ScratchDirectory dir;
  for (const char* name : { "mesh.stl", "mesh.xyz", "mesh", "mesh.ply" })
  {
    SCOPED_TRACE(name);
    vtkNew<vtkQuadMeshWriter> writer;
    writer->SetInputData(awkwardMesh());
    writer->SetFileName(dir.path(name).c_str());
    const auto [result, errors] = writeWithObserver(writer.GetPointer());
    EXPECT_EQ(result, 0);
    EXPECT_NE(errors.find(dir.path(name) + ": unsupported extension"), std::string::npos) << errors;
    EXPECT_NE(errors.find(".obj .off .vtk .vtp"), std::string::npos) << errors;
  }
}

TEST(vtkQuadMeshWriter, NoInputOrNoFileNameFails)
{
  vtkNew<vtkQuadMeshWriter> writer;
  EXPECT_EQ(writeWithObserver(writer.GetPointer()).first, 0);
  writer->SetInputData(awkwardMesh());
  const auto [result, errors] = writeWithObserver(writer.GetPointer());
  EXPECT_EQ(result, 0);
  EXPECT_NE(errors.find("No FileName"), std::string::npos) << errors;
  EXPECT_EQ(writer->GetErrorCode(), vtkErrorCode::NoFileNameError);
}

TEST(vtkQuadMeshWriter, PrintSelfShowsFileName)
{
  vtkNew<vtkQuadMeshWriter> writer;
  writer->SetFileName("some/mesh.vtp");
  std::ostringstream printed;
  writer->Print(printed);
  EXPECT_NE(printed.str().find("FileName: some/mesh.vtp"), std::string::npos);
  vtkNew<vtkQuadMeshOFFWriter> offWriter;
  offWriter->SetFileName("some/mesh.off");
  std::ostringstream offPrinted;
  offWriter->Print(offPrinted);
  EXPECT_NE(offPrinted.str().find("FileName: some/mesh.off"), std::string::npos);
}
