// vtkQuadMeshReader: choice by extension, and the errors of the formats it refuses or whose
// reader fails.
#include "ReaderTestUtilities.h"

#include "vtkQuadMeshReader.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <sstream>

using ql::readertest::read;
using ql::readertest::ReadOutcome;
using ql::readertest::ScratchDirectory;

namespace
{
const char* const quadOBJ = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
const char* const quadOFF = "OFF\n4 1 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
const char* const quadPLY = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
const char* const quadVTK = "# vtk DataFile Version 3.0\nquad\nASCII\nDATASET POLYDATA\n"
                            "POINTS 4 double\n0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\n";
const char* const gridVTK = "# vtk DataFile Version 3.0\ngrid\nASCII\n"
                            "DATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                            "0 0 0 1 0 0 1 1 0 0 1 0\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n9\n";
const char* const quadVTP =
  "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
  "<Piece NumberOfPoints=\"4\" NumberOfPolys=\"1\">\n<Points>\n"
  "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
  "0 0 0 1 0 0 1 1 0 0 1 0</DataArray>\n</Points>\n<Polys>\n"
  "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
  "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
  "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";

void expectQuad(const ReadOutcome& outcome)
{
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 4);
  ASSERT_EQ(outcome.output->GetNumberOfPolys(), 1);
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output)[0], (ql::readertest::Polygon{ 0, 1, 2, 3 }));
  EXPECT_EQ(ql::readertest::pointsOf(outcome.output)[2], (std::array<double, 3>{ 1, 1, 0 }));
}

void expectFailure(const ReadOutcome& outcome, const std::string& what)
{
  EXPECT_TRUE(outcome.filterError);
  EXPECT_TRUE(outcome.executiveError) << "RequestData did not return 0";
  EXPECT_NE(outcome.errors.find(what), std::string::npos)
    << "expected '" << what << "' in: " << outcome.errors;
  ASSERT_NE(outcome.output, nullptr);
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 0);
}
} // namespace

TEST(vtkQuadMeshReader, ReadsEveryFormatByExtension)
{
  ScratchDirectory dir;
  const std::pair<const char*, const char*> files[] = { { "quad.obj", quadOBJ },
    { "quad.off", quadOFF },
    { "quad.ply", quadPLY },
    { "quad.vtk", quadVTK },
    { "quad.vtp", quadVTP },
    { "QUAD.OBJ", quadOBJ },
    { "Quad.Off", quadOFF },
    { "quad.PLY", quadPLY },
    { "quad.VTK", quadVTK },
    { "quad.VtP", quadVTP } };
  for (const auto& [name, text] : files)
  {
    SCOPED_TRACE(name);
    const ReadOutcome outcome = read<vtkQuadMeshReader>(dir.write(name, text));
    expectQuad(outcome);
    EXPECT_TRUE(outcome.warnings.empty()) << outcome.warnings;
  }
}

TEST(vtkQuadMeshReader, OurReadersMessagesAreReportedOnceWithFileAndLine)
{
  ScratchDirectory dir;
  const std::string file = dir.write("cube.off", "OFF\n4 1 4\n0 0 0\n1 0 0\n");
  const ReadOutcome outcome = read<vtkQuadMeshReader>(file);
  expectFailure(outcome, file + ", line 4: expected 4 vertices, file ends after 2");
  EXPECT_EQ(outcome.errors.find(file, outcome.errors.find(file) + 1), std::string::npos)
    << "file named twice: " << outcome.errors;
}

TEST(vtkQuadMeshReader, ForwardsWarnings)
{
  ScratchDirectory dir;
  const ReadOutcome outcome =
    read<vtkQuadMeshReader>(dir.write("points.obj", std::string(quadOBJ) + "p 1 2\n"));
  expectQuad(outcome);
  EXPECT_NE(outcome.warnings.find("ignored 2 point element(s)"), std::string::npos)
    << outcome.warnings;
}

TEST(vtkQuadMeshReader, PassesOBJLineElementsOnAsFeatureEdgeLines)
{
  ScratchDirectory dir;
  const ReadOutcome outcome =
    read<vtkQuadMeshReader>(dir.write("lines.obj", std::string(quadOBJ) + "l 1 2\n"));
  expectQuad(outcome);
  EXPECT_TRUE(outcome.warnings.empty()) << outcome.warnings;
  ASSERT_EQ(outcome.output->GetNumberOfLines(), 1);
  vtkDataArray* marks = outcome.output->GetCellData()->GetArray("FeatureEdge");
  ASSERT_NE(marks, nullptr);
  EXPECT_EQ(marks->GetComponent(0, 0), 1); // the line (lines come before polygons)
  EXPECT_EQ(marks->GetComponent(1, 0), 0); // the quad
}

TEST(vtkQuadMeshReader, RefusesSTL)
{
  ScratchDirectory dir;
  const std::string file = dir.write("part.STL", "solid part\nendsolid part\n");
  expectFailure(read<vtkQuadMeshReader>(file),
    file + " is an STL file: STL stores triangles only; QuadLayout needs a quad mesh");
}

TEST(vtkQuadMeshReader, UnknownExtensionListsTheSupportedOnes)
{
  ScratchDirectory dir;
  for (const char* name : { "mesh.xyz", "mesh", "mesh.obj.bak" })
  {
    SCOPED_TRACE(name);
    const std::string file = dir.write(name, quadOBJ);
    const ReadOutcome outcome = read<vtkQuadMeshReader>(file);
    expectFailure(outcome, file + ": unsupported extension");
    EXPECT_NE(outcome.errors.find(".obj .off .ply .vtk .vtp"), std::string::npos);
  }
  EXPECT_EQ(vtkQuadMeshReader::CanReadFile("a/b.Obj"), 1);
  EXPECT_EQ(vtkQuadMeshReader::CanReadFile("a/b.stl"), 0);
  EXPECT_EQ(vtkQuadMeshReader::CanReadFile(nullptr), 0);
}

TEST(vtkQuadMeshReader, MissingFileAndDirectory)
{
  ScratchDirectory dir;
  const std::string missing = dir.path("missing.obj");
  expectFailure(read<vtkQuadMeshReader>(missing), missing + ": no such file");
  const std::string directory = dir.path("");
  expectFailure(read<vtkQuadMeshReader>(directory + "."), "is a directory");
  vtkNew<vtkQuadMeshReader> reader;
  const ReadOutcome unnamed = ql::readertest::updateWithObservers(reader);
  EXPECT_TRUE(unnamed.executiveError);
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoFileNameError);
}

TEST(vtkQuadMeshReader, LegacyFileThatIsNotPolyData)
{
  ScratchDirectory dir;
  const std::string file = dir.write("grid.vtk", gridVTK);
  expectFailure(read<vtkQuadMeshReader>(file), file + " is not a legacy VTK polydata file");
}

TEST(vtkQuadMeshReader, FailuresOfVTKReadersNameTheFile)
{
  ScratchDirectory dir;
  for (const char* name : { "garbage.vtk", "garbage.vtp", "garbage.ply" })
  {
    SCOPED_TRACE(name);
    const std::string file = dir.write(name, "this is not a mesh file\n\x01\x02\x03 garbage\n");
    expectFailure(read<vtkQuadMeshReader>(file), file);
  }
  const std::string truncatedXML = std::string(quadVTP).substr(0, 200);
  const std::string xml = dir.write("truncated.vtp", truncatedXML);
  expectFailure(read<vtkQuadMeshReader>(xml), xml);
  const std::string empty = dir.write("empty.ply", "");
  expectFailure(read<vtkQuadMeshReader>(empty), empty);
}

TEST(vtkQuadMeshReader, PrintSelfShowsFileName)
{
  vtkNew<vtkQuadMeshReader> reader;
  reader->SetFileName("some/mesh.vtp");
  std::ostringstream printed;
  reader->Print(printed);
  EXPECT_NE(printed.str().find("FileName: some/mesh.vtp"), std::string::npos);
}
