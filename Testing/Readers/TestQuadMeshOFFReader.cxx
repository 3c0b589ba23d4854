// vtkQuadMeshOFFReader: every header variant, comments, polygon sizes, and every error path
// (message names the file and the line; the executive sees the failure; the output is empty).
#include "ReaderTestUtilities.h"

#include "vtkQuadMeshOFFReader.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using ql::readertest::read;
using ql::readertest::ReadOutcome;
using ql::readertest::ScratchDirectory;

namespace
{
/// A unit cube: 8 vertices, 6 quads, header and counts on lines 1-2, vertices on 3-10,
/// faces on 11-16.
///
///     7-----6
///    /|    /|
///   4-----5 |
///   | 3---|-2
///   |/    |/
///   0-----1
const char* const cubeVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
const char* const cubeFaces = "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

std::string cube()
{
  return std::string("OFF\n8 6 12\n") + cubeVertices + cubeFaces;
}

void expectCube(const ReadOutcome& outcome)
{
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 8);
  EXPECT_EQ(outcome.output->GetNumberOfPolys(), 6);
  EXPECT_EQ(ql::readertest::countPolygonsOfSize(outcome.output, 4), 6);
  const auto points = ql::readertest::pointsOf(outcome.output);
  EXPECT_EQ(points[6], (std::array<double, 3>{ 1, 1, 1 }));
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output)[5], (ql::readertest::Polygon{ 3, 0, 4, 7 }));
}

/// The read failed cleanly, and the message starts with "<file>, line <line>:" and has `what`.
void expectFailure(const ReadOutcome& outcome,
  const std::string& file,
  int line,
  const std::string& what)
{
  const std::string where = file + ", line " + std::to_string(line) + ": ";
  EXPECT_TRUE(outcome.filterError);
  EXPECT_TRUE(outcome.executiveError) << "RequestData did not return 0";
  EXPECT_NE(outcome.errors.find(where), std::string::npos)
    << "expected '" << where << "' in: " << outcome.errors;
  EXPECT_NE(outcome.errors.find(what), std::string::npos)
    << "expected '" << what << "' in: " << outcome.errors;
  ASSERT_NE(outcome.output, nullptr);
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 0);
  EXPECT_EQ(outcome.output->GetNumberOfCells(), 0);
}

ReadOutcome readOFF(const ScratchDirectory& dir, const std::string& name, const std::string& text)
{
  return read<vtkQuadMeshOFFReader>(dir.write(name, text));
}
} // namespace

TEST(vtkQuadMeshOFFReader, ReadsCube)
{
  ScratchDirectory dir;
  const ReadOutcome outcome = readOFF(dir, "cube.off", cube());
  expectCube(outcome);
  EXPECT_FALSE(outcome.output->GetPolys()->IsStorage64Bit()); // every id fits in 32 bits
}

TEST(vtkQuadMeshOFFReader, CountsOnTheHeaderLine)
{
  ScratchDirectory dir;
  expectCube(readOFF(dir, "cube.off", std::string("OFF 8 6 12\n") + cubeVertices + cubeFaces));
  expectCube(readOFF(dir, "cube2.off", std::string("OFF 8 6\n") + cubeVertices + cubeFaces));
}

/// The cube's vertex lines with `suffix` after each.
std::string cubeVerticesWith(const std::string& suffix)
{
  std::ostringstream text;
  std::istringstream vertices(cubeVertices);
  for (std::string line; std::getline(vertices, line);)
  {
    text << line << suffix << "\n";
  }
  return text.str();
}

/// The cube with `header` on line 1, the counts on line 2 and `suffix` after every vertex.
std::string cubeWithHeader(const std::string& header, const std::string& suffix)
{
  return header + "\n8 6 12\n" + cubeVerticesWith(suffix) + cubeFaces;
}

TEST(vtkQuadMeshOFFReader, EveryHeaderVariant)
{
  ScratchDirectory dir;
  struct Variant
  {
    const char* header;
    const char* vertexSuffix; // what the variant appends to x y z
  };
  // Vertex lines: x y z [w] [normal] [colour r g b [a]] [s t] (Geomview's order). The prefix
  // letters come together or apart, in Geomview's order or another.
  const Variant variants[] = {
    { "OFF", "" },
    { "NOFF", " 0 0 1" },
    { "N OFF", " 0 0 1" },
    { "COFF", " 0.5 0.5 0.5 1" },
    { "COFF", " 0.5 0.5 0.5" },
    { "C OFF", " 255 0 0" },
    { "CNOFF", " 0 0 1 255 0 0 255" },
    { "NCOFF", " 0 0 1 255 0 0 255" },
    { "C N OFF", " 0 0 1 255 0 0" },
    { "STOFF", " 0.25 0.75" },
    { "ST OFF", " 0.25 0.75" },
    { "STCOFF", " 1 1 1 0.5 0.5" },
    { "ST C OFF", " 1 1 1 1 0.5 0.5" },
    { "STCNOFF", " 0 0 1 1 1 1 1 0.5 0.5" },
    { "4OFF", " 1" },
    { "4 OFF", " 1" },
    { "C4OFF", " 1 0 0 0 1" },
    { "OFF", " 0 0 0 255" }, // a colour without the C: ignored, as other readers do
  };
  for (const Variant& variant : variants)
  {
    SCOPED_TRACE(std::string(variant.header) + " |" + variant.vertexSuffix);
    expectCube(readOFF(dir, "variant.off", cubeWithHeader(variant.header, variant.vertexSuffix)));
  }
}

TEST(vtkQuadMeshOFFReader, PrefixLettersApartWithCountsOnTheHeaderLine)
{
  ScratchDirectory dir;
  expectCube(readOFF(dir, "n.off", "N OFF 8 6 12\n" + cubeVerticesWith(" 0 0 1") + cubeFaces));
  expectCube(readOFF(dir, "nd.off", std::string("n OFF 3 8 6 12\n") + cubeVertices + cubeFaces));
  expectCube(readOFF(dir, "bom.off", "\xEF\xBB\xBF" + cube()));
}

TEST(vtkQuadMeshOFFReader, MalformedHeadersAndVertexLinesNameTheLine)
{
  ScratchDirectory dir;
  struct Case
  {
    const char* name;
    std::string text;
    int line;
    const char* what;
  };
  const Case cases[] = {
    { "repeated.off", cubeWithHeader("NNOFF", " 0 0 1 0 0 1"), 1, "found 'NNOFF'" },
    { "repeatedapart.off", cubeWithHeader("N N OFF", " 0 0 1"), 1, "found 'N'" },
    { "unknownletter.off", cubeWithHeader("X OFF", ""), 1, "found 'X'" },
    { "lonelyprefix.off", "N\n8 6 12\n", 1, "found 'N'" },
    { "nonormal.off",
      cubeWithHeader("NOFF", ""),
      3,
      "vertex 0 has 3 values, expected 6 (x y z, normal)" },
    { "shortnormal.off", cubeWithHeader("N OFF", " 0 1"), 3, "vertex 0 has 5 values, expected 6" },
    { "shortcolour.off",
      cubeWithHeader("COFF", " 1 1"),
      3,
      "expected 6 (x y z, colour r g b [a])" },
    { "textnormal.off",
      cubeWithHeader("NOFF", " 0 zero 1"),
      3,
      "vertex 0: 'zero' is not a number (x y z, normal)" },
    { "textcolour.off",
      cubeWithHeader("COFF", " 1 1 1 red"),
      3,
      "vertex 0: 'red' is not a number" },
    { "notexture.off",
      cubeWithHeader("STCNOFF", " 0 0 1 1 1 1"),
      3,
      "expected 11 (x y z, normal, colour r g b [a], texture s t)" },
    { "no4th.off", cubeWithHeader("4 OFF", ""), 3, "vertex 0 has 3 coordinates, expected 4" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.name);
    const std::string file = dir.write(c.name, c.text);
    expectFailure(read<vtkQuadMeshOFFReader>(file), file, c.line, c.what);
  }
}

TEST(vtkQuadMeshOFFReader, BinaryDataNamesItsLine)
{
  ScratchDirectory dir;
  const std::string file = dir.write("nul.off", std::string("OFF\n8 6 12\n0 0 0\n1 0\0 0\n", 24));
  expectFailure(read<vtkQuadMeshOFFReader>(file), file, 4, "a NUL byte: binary data");
}

TEST(vtkQuadMeshOFFReader, nOFFWithItsDimension)
{
  ScratchDirectory dir;
  expectCube(readOFF(dir, "n3.off", std::string("nOFF\n3\n8 6 12\n") + cubeVertices + cubeFaces));
  expectCube(
    readOFF(dir, "n3inline.off", std::string("nOFF 3 8 6 12\n") + cubeVertices + cubeFaces));
  // Two-dimensional vertices get z = 0.
  const ReadOutcome square =
    readOFF(dir, "n2.off", "nOFF 2\n4 1 4\n0 0\n1 0\n1 1\n0 1\n4 0 1 2 3\n");
  ASSERT_TRUE(square.succeeded()) << square.errors;
  EXPECT_EQ(ql::readertest::pointsOf(square.output)[2], (std::array<double, 3>{ 1, 1, 0 }));
  const std::string bad = dir.write("n0.off", "nOFF 0\n4 1 4\n");
  expectFailure(read<vtkQuadMeshOFFReader>(bad), bad, 1, "dimension");
}

TEST(vtkQuadMeshOFFReader, CommentsBlankLinesAndCRLF)
{
  ScratchDirectory dir;
  const std::string text = "# made by hand\n\nOFF # the header\n# counts next\n8 6 12\n\n"
                           "0 0 0\n1 0 0 # x\n1 1 0\n\n0 1 0\n# half way\n0 0 1\n1 0 1\n1 1 1\n"
                           "0 1 1\n   \t\n4 0 3 2 1\n4 4 5 6 7 # top\n4 0 1 5 4\n4 1 2 6 5\n"
                           "4 2 3 7 6\n4 3 0 4 7\n# end\n";
  expectCube(readOFF(dir, "comments.off", text));
  std::string crlf;
  for (char c : cube())
  {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  }
  expectCube(readOFF(dir, "crlf.off", crlf));
  std::string noFinalNewline = cube();
  noFinalNewline.pop_back();
  expectCube(readOFF(dir, "nonewline.off", noFinalNewline));
}

TEST(vtkQuadMeshOFFReader, KeepsPolygonsOfEverySizeInOrder)
{
  // A triangle, a quad, a pentagon and a hexagon sharing vertex 0.
  ScratchDirectory dir;
  const std::string text = "OFF\n7 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n-1 1 0\n-1 0 0\n0 -1 0\n"
                           "3 0 1 2\n4 0 2 3 1\n5 0 3 4 5 6\n6 6 5 4 3 2 1\n";
  const ReadOutcome outcome = readOFF(dir, "mixed.off", text);
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  const auto polygons = ql::readertest::polygonsOf(outcome.output);
  ASSERT_EQ(polygons.size(), 4u);
  EXPECT_EQ(polygons[0], (ql::readertest::Polygon{ 0, 1, 2 }));
  EXPECT_EQ(polygons[1], (ql::readertest::Polygon{ 0, 2, 3, 1 }));
  EXPECT_EQ(polygons[2], (ql::readertest::Polygon{ 0, 3, 4, 5, 6 }));
  EXPECT_EQ(polygons[3], (ql::readertest::Polygon{ 6, 5, 4, 3, 2, 1 }));
}

TEST(vtkQuadMeshOFFReader, IgnoresFaceColours)
{
  ScratchDirectory dir;
  const std::string text = "OFF\n4 1 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n";
  const ReadOutcome outcome = readOFF(dir, "colours.off", text);
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output)[0], (ql::readertest::Polygon{ 0, 1, 2, 3 }));
}

TEST(vtkQuadMeshOFFReader, ReadsNonFiniteCoordinatesAndFullPrecision)
{
  ScratchDirectory dir;
  const std::string text =
    "OFF\n4 1 4\nnan 0 0\n1 inf 0\n1 1 -inf\n0.1 0.30000000000000004 +2.5e-300\n4 0 1 2 3\n";
  const ReadOutcome outcome = readOFF(dir, "nonfinite.off", text);
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  const auto points = ql::readertest::pointsOf(outcome.output);
  EXPECT_TRUE(std::isnan(points[0][0]));
  EXPECT_TRUE(std::isinf(points[1][1]) && points[1][1] > 0);
  EXPECT_TRUE(std::isinf(points[2][2]) && points[2][2] < 0);
  EXPECT_EQ(points[3][1], 0.30000000000000004);
  EXPECT_EQ(points[3][2], 2.5e-300);
}

TEST(vtkQuadMeshOFFReader, EmptyMeshIsFine)
{
  ScratchDirectory dir;
  const ReadOutcome outcome = readOFF(dir, "empty-mesh.off", "OFF\n0 0 0\n");
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 0);
}

TEST(vtkQuadMeshOFFReader, ErrorsNameFileAndLine)
{
  ScratchDirectory dir;
  struct Case
  {
    const char* name;
    std::string text;
    int line;
    const char* what;
  };
  const std::string v = cubeVertices;
  const std::string f = cubeFaces;
  const Case cases[] = {
    { "empty.off", "", 1, "the file is empty" },
    { "blank.off", "\n\n  \n", 3, "the file is empty" },
    { "onlycomments.off", "# nothing\n# here\n", 2, "the file is empty" },
    { "noheader.off", "8 6 12\n" + v + f, 1, "expected an OFF header" },
    { "badheader.off", "PLY\n8 6 12\n" + v + f, 1, "found 'PLY'" },
    { "binary.off", "OFF BINARY\n\x00\x00\x00\x08", 1, "binary OFF is not supported" },
    { "nocounts.off", "OFF\n", 1, "missing counts" },
    { "onecount.off", "OFF\n8\n" + v, 2, "missing counts" },
    { "negativecount.off", "OFF\n-8 6 12\n", 2, "negative vertex count -8" },
    { "negativefaces.off", "OFF 8 -6 12\n", 1, "negative face count -6" },
    { "textcount.off", "OFF\neight 6 12\n", 2, "'eight' is not an integer" },
    { "realcount.off", "OFF\n8.5 6 12\n", 2, "'8.5' is not an integer" },
    { "cube.off",
      "OFF\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n\n0 1 0\n0 0 1\n\n\n\n\n",
      12,
      "expected 8 vertices, file ends after 5" },
    { "shortfaces.off",
      "OFF\n8 6 12\n" + v + "4 0 3 2 1\n4 4 5 6 7\n",
      12,
      "expected 6 faces, file ends after 2" },
    { "textcoord.off",
      "OFF\n8 6 12\n0 0 0\n1 x 0\n" + v.substr(12) + f,
      4,
      "vertex 1: 'x' is not a number" },
    { "twocoords.off",
      "OFF\n8 6 12\n0 0 0\n1 0\n" + v.substr(12) + f,
      4,
      "vertex 1 has 2 coordinates, expected 3" },
    { "twoindices.off",
      "OFF\n8 6 12\n" + v + "4 0 3 2 1\n2 0 1\n" + f.substr(20),
      12,
      "face 1 has 2 vertices; a face needs at least 3" },
    { "shortface.off",
      "OFF\n8 6 12\n" + v + "4 0 3 2 1\n4 4 5\n" + f.substr(20),
      12,
      "face 1 declares 4 vertices but lists 2" },
    { "textindex.off",
      "OFF\n8 6 12\n" + v + "4 0 3 two 1\n" + f.substr(10),
      11,
      "face 0: the vertex index 'two' is not an integer" },
    { "textsize.off",
      "OFF\n8 6 12\n" + v + "four 0 3 2 1\n" + f.substr(10),
      11,
      "face 0: the vertex count 'four' is not an integer" },
    { "cube9.off",
      "OFF\n8 6 12\n" + v + "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 9\n",
      14,
      "face 3 uses vertex 9, but there are 8 vertices" },
    { "negativeindex.off",
      "OFF\n8 6 12\n" + v + "4 0 3 2 -1\n" + f.substr(10),
      11,
      "face 0 uses vertex -1, but there are 8 vertices" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.name);
    const std::string file = dir.write(c.name, c.text);
    expectFailure(read<vtkQuadMeshOFFReader>(file), file, c.line, c.what);
  }
}

TEST(vtkQuadMeshOFFReader, MessageMatchesTheDocumentedExample)
{
  ScratchDirectory dir;
  const std::string file = dir.write("cube.off",
    "OFF\n8 6 12\n" + std::string(cubeVertices) + "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 9\n");
  const ReadOutcome outcome = read<vtkQuadMeshOFFReader>(file);
  EXPECT_NE(
    outcome.errors.find("cube.off, line 14: face 3 uses vertex 9, but there are 8 vertices"),
    std::string::npos)
    << outcome.errors;
}

TEST(vtkQuadMeshOFFReader, MissingFileAndNoFileName)
{
  ScratchDirectory dir;
  const std::string file = dir.path("absent.off");
  const ReadOutcome outcome = read<vtkQuadMeshOFFReader>(file);
  EXPECT_TRUE(outcome.executiveError);
  EXPECT_NE(outcome.errors.find(file + ": cannot open file"), std::string::npos) << outcome.errors;

  vtkNew<vtkQuadMeshOFFReader> reader;
  const ReadOutcome unnamed = ql::readertest::updateWithObservers(reader);
  EXPECT_TRUE(unnamed.executiveError);
  EXPECT_NE(unnamed.errors.find("No FileName"), std::string::npos);
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoFileNameError);
}

TEST(vtkQuadMeshOFFReader, ErrorAfterSuccessEmptiesOutputAndSetsErrorCode)
{
  ScratchDirectory dir;
  const std::string good = dir.write("good.off", cube());
  const std::string bad = dir.write("bad.off", "OFF\n8 6 12\n0 0 0\n");
  vtkNew<vtkQuadMeshOFFReader> reader;
  reader->SetFileName(good.c_str());
  expectCube(ql::readertest::updateWithObservers(reader));
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  reader->SetFileName(bad.c_str());
  expectFailure(ql::readertest::updateWithObservers(reader), bad, 3, "file ends after 1");
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::PrematureEndOfFileError);
  reader->SetFileName(good.c_str());
  expectCube(ql::readertest::updateWithObservers(reader));
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
}

TEST(vtkQuadMeshOFFReader, PrintSelfShowsFileName)
{
  vtkNew<vtkQuadMeshOFFReader> reader;
  reader->SetFileName("some/mesh.off");
  std::ostringstream printed;
  reader->Print(printed);
  EXPECT_NE(printed.str().find("FileName: some/mesh.off"), std::string::npos);
}
