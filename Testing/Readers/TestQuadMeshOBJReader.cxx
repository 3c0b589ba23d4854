// vtkQuadMeshOBJReader: point ids in file order whatever the face-vertex form, negative
// indices, mixed forms, ignored statements, and every error path.
#include "ReaderTestUtilities.h"

#include "vtkQuadMeshOBJReader.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <set>
#include <sstream>

using ql::readertest::Polygon;
using ql::readertest::read;
using ql::readertest::ReadOutcome;
using ql::readertest::ScratchDirectory;

namespace
{
/// A 2×2 grid of quads on 3×3 points, numbered row by row (OBJ indices 1-9):
///
///   7---8---9
///   | 2 | 3 |
///   4---5---6
///   | 0 | 1 |
///   1---2---3
const char* const gridVertices = "v 0 0 0\nv 1 0 0\nv 2 0 0\n"
                                 "v 0 1 0\nv 1 1 0\nv 2 1 0\n"
                                 "v 0 2 0\nv 1 2 0\nv 2 2 0\n";
const std::vector<Polygon> gridQuads = { { 0, 1, 4, 3 },
  { 1, 2, 5, 4 },
  { 3, 4, 7, 6 },
  { 4, 5, 8, 7 } };

/// The 2×2 grid with every face vertex written as `form` ("%" stands for the index).
std::string grid(const std::string& form)
{
  std::ostringstream text;
  text << gridVertices;
  for (int i = 1; i <= 9; ++i)
  {
    text << "vt " << i * 0.1 << " 0\nvn 0 0 1\n";
  }
  for (const Polygon& quad : gridQuads)
  {
    text << "f";
    for (vtkIdType id : quad)
    {
      std::string element = form;
      for (std::size_t at; (at = element.find('%')) != std::string::npos;)
      {
        element.replace(at, 1, std::to_string(id + 1));
      }
      text << " " << element;
    }
    text << "\n";
  }
  return text.str();
}

void expectGrid(const ReadOutcome& outcome)
{
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 9);
  EXPECT_EQ(outcome.output->GetNumberOfPolys(), 4);
  // Narrowed to 32-bit storage in place (every id fits): the same polygons.
  EXPECT_FALSE(outcome.output->GetPolys()->IsStorage64Bit());
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output), gridQuads);
  EXPECT_EQ(ql::readertest::pointsOf(outcome.output)[5], (std::array<double, 3>{ 2, 1, 0 }));
}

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
} // namespace

TEST(vtkQuadMeshOBJReader, EveryFaceVertexFormKeepsConnectivity)
{
  ScratchDirectory dir;
  for (const char* form : { "%", "%/%", "%//%", "%/%/%" })
  {
    SCOPED_TRACE(form);
    expectGrid(read<vtkQuadMeshOBJReader>(dir.write("grid.obj", grid(form))));
  }
}

TEST(vtkQuadMeshOBJReader, SharedPointsWithTextureAndNormalIndices)
{
  // The case vtkOBJReader gets wrong: with vt/vn indices it makes 16 points, not 9.
  ScratchDirectory dir;
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("grid.obj", grid("%/%/%")));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  std::multiset<vtkIdType> uses;
  for (const Polygon& quad : ql::readertest::polygonsOf(outcome.output))
  {
    uses.insert(quad.begin(), quad.end());
  }
  EXPECT_EQ(uses.count(4), 4u); // the centre point is shared by all four quads
  EXPECT_EQ(uses.count(1), 2u);
}

TEST(vtkQuadMeshOBJReader, MixedFormsInOneFile)
{
  ScratchDirectory dir;
  std::string text = std::string(gridVertices) + "vt 0 0\nvn 0 0 1\n" +
    "f 1 2/1 5//1 4/1/1\nf 2//1 3 6/1/1 5/1\nf 4/1/1 5/1/1 8 7\nf 5 6 9 8\n";
  expectGrid(read<vtkQuadMeshOBJReader>(dir.write("mixed.obj", text)));
}

TEST(vtkQuadMeshOBJReader, NegativeIndicesCountBackFromTheLastVertex)
{
  ScratchDirectory dir;
  // Each row's faces come right after the vertices they use.
  const std::string text = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                           "f -6 -5 -2 -3\nf -5/-1 -4 -1 -2\n"
                           "v 0 2 0\nv 1 2 0\nv 2 2 0\n"
                           "f -6 -5 -2 -3\nf 5 -4 -1 -2\n";
  expectGrid(read<vtkQuadMeshOBJReader>(dir.write("negative.obj", text)));
}

TEST(vtkQuadMeshOBJReader, KeepsPolygonsOfEverySize)
{
  ScratchDirectory dir;
  const std::string text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 1 0\nv -1 0 0\nv 0 -1 0\n"
                           "f 1 2 3\nf 1 3 4 2\nf 1 4 5 6 7\nf 7 6 5 4 3 2\n";
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("sizes.obj", text));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  const std::vector<Polygon> expected = {
    { 0, 1, 2 }, { 0, 2, 3, 1 }, { 0, 3, 4, 5, 6 }, { 6, 5, 4, 3, 2, 1 }
  };
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output), expected);
}

TEST(vtkQuadMeshOBJReader, IgnoresOtherStatementsAndWarnsOnceAboutPoints)
{
  ScratchDirectory dir;
  const std::string text = "# exported\nmtllib grid.mtl\no grid\ng part\ns 1\nusemtl red\n" +
    std::string(gridVertices) + "v 5 5 5 1.0\nv 6 6 6 0.5 0.5 0.5\nvp 0.5\n" +
    "f 1 2 5 4\nf 2 3 6 5\r\nf 4 5 8 7 # comment\nf 5 6 \\\n 9 8\n" + "l 1 2 3\nl 4 5\np 1 2\n";
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("extras.obj", text));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 11);
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output), gridQuads);
  EXPECT_EQ(outcome.output->GetNumberOfLines(), 2); // the 'l' elements are read
  EXPECT_NE(outcome.warnings.find("ignored 2 point element(s) ('p')"), std::string::npos)
    << outcome.warnings;
  EXPECT_EQ(outcome.warnings.find("line element(s) ('l')"), std::string::npos) << outcome.warnings;
  EXPECT_EQ(
    outcome.warnings.find("ignored", outcome.warnings.find("ignored") + 1), std::string::npos)
    << "warned more than once: " << outcome.warnings;
}

TEST(vtkQuadMeshOBJReader, NoWarningForAPlainFile)
{
  ScratchDirectory dir;
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("grid.obj", grid("%")));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_TRUE(outcome.warnings.empty()) << outcome.warnings;
  // Without 'l' elements: polygons only, no cell array (as before line elements were read).
  EXPECT_EQ(outcome.output->GetNumberOfCells(), outcome.output->GetNumberOfPolys());
  EXPECT_EQ(outcome.output->GetCellData()->GetNumberOfArrays(), 0);
}

namespace
{
/// The point ids of the output's line cells, in order.
std::vector<Polygon> linesOf(vtkPolyData* data)
{
  std::vector<Polygon> lines;
  vtkCellArray* cells = data->GetLines();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    lines.emplace_back(pts, pts + npts);
  return lines;
}
} // namespace

TEST(vtkQuadMeshOBJReader, LineElementsBecomeFeatureEdgeLines)
{
  ScratchDirectory dir;
  // A polyline along the middle row, a segment with texture indices and relative indices
  // (-5 and -4 are 5 and 6 after the 9 vertices), one before the faces, one forward reference.
  const std::string text = "v 0 0 0\nv 1 0 0\nl 1 2\nl 2 3\n" +
    std::string(gridVertices).substr(16) + "f 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\nf 5 6 9 8\n" +
    "l 4 5 6\nl -5/1 -4/2\nl 2/3 5/4 8\n";
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("lines.obj", text));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_TRUE(outcome.warnings.empty()) << outcome.warnings;
  EXPECT_EQ(outcome.output->GetNumberOfPoints(), 9);
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output), gridQuads);
  const std::vector<Polygon> expected = { { 0, 1 }, { 1, 2 }, { 3, 4, 5 }, { 4, 5 }, { 1, 4, 7 } };
  EXPECT_EQ(linesOf(outcome.output), expected);
  // FeatureEdge covers every cell: 1 on the lines (cells 0-4), 0 on the polygons (5-8).
  vtkDataArray* marks = outcome.output->GetCellData()->GetArray("FeatureEdge");
  ASSERT_NE(marks, nullptr);
  ASSERT_EQ(marks->GetNumberOfTuples(), 9);
  for (vtkIdType cell = 0; cell < 9; ++cell)
    EXPECT_EQ(marks->GetComponent(cell, 0), cell < 5 ? 1 : 0) << "cell " << cell;
}

TEST(vtkQuadMeshOBJReader, LineElementForwardReferenceIsResolvedAtTheEnd)
{
  ScratchDirectory dir;
  const std::string text = "l 1 2\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("forward.obj", text));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(linesOf(outcome.output), (std::vector<Polygon>{ { 0, 1 } }));
}

TEST(vtkQuadMeshOBJReader, ForwardReferencesAreResolvedAtTheEnd)
{
  ScratchDirectory dir;
  const std::string text = "f 1 2 3 4\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("forward.obj", text));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output)[0], (Polygon{ 0, 1, 2, 3 }));
}

TEST(vtkQuadMeshOBJReader, TruncatedLastLine)
{
  ScratchDirectory dir;
  std::string text = grid("%");
  text.pop_back(); // no final newline: the last face is still read
  expectGrid(read<vtkQuadMeshOBJReader>(dir.write("nonewline.obj", text)));
  const std::string cut = dir.write("cut.obj", std::string(gridVertices) + "f 1 2");
  expectFailure(read<vtkQuadMeshOBJReader>(cut), cut, 10, "face has 2 vertices");
}

TEST(vtkQuadMeshOBJReader, ErrorsNameFileAndLine)
{
  ScratchDirectory dir;
  struct Case
  {
    const char* name;
    std::string text;
    int line;
    const char* what;
  };
  const std::string v = gridVertices; // lines 1-9
  const Case cases[] = {
    { "empty.obj", "", 1, "the file is empty" },
    { "comments.obj", "# just\n# comments\n\n", 3, "the file is empty" },
    { "novertices.obj", "o thing\ng part\nvt 0 0\n", 3, "no vertices" },
    { "badx.obj", "v 0 0 0\nv 1 O 0\n", 2, "vertex 2: 'O' is not a number" },
    { "twocoords.obj", "v 0 0 0\nv 1 0\n", 2, "vertex 2 has 2 coordinates, expected 3" },
    { "zero.obj", v + "f 0 1 2\n", 10, "vertex index 0; OBJ indices start at 1" },
    { "mesh.obj",
      v + "f 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\n\nf 5 6 12 8\n",
      14,
      "face uses vertex 12, but there are 9 vertices" },
    { "negative.obj",
      v + "f -1 -2 -10\n",
      10,
      "face uses relative vertex -10, but only 9 vertices precede it" },
    { "twovertices.obj", v + "f 1 2\n", 10, "face has 2 vertices; a face needs at least 3" },
    { "nothing.obj", v + "f\n", 10, "face has 0 vertices" },
    { "badelement.obj", v + "f 1 2/x 3\n", 10, "face vertex '2/x' is not of the form" },
    { "slashes.obj", v + "f 1 2/2/2/2 3\n", 10, "face vertex '2/2/2/2'" },
    { "realindex.obj", v + "f 1 2.0 3\n", 10, "face vertex '2.0'" },
    { "noindex.obj", v + "f 1 /2 3\n", 10, "face vertex '/2'" },
    { "onevertex.obj", v + "f 1 2 5 4\nl 3\n", 11, "line element has 1 vertices; a line needs" },
    { "emptyline.obj", v + "l\n", 10, "line element has 0 vertices" },
    { "linezero.obj", v + "l 0 1\n", 10, "line element uses vertex index 0" },
    { "linebeyond.obj",
      v + "f 1 2 5 4\nl 1 2\n\nl 2 12\n",
      13,
      "line element uses vertex 12, but there are 9 vertices" },
    { "linerelative.obj",
      v + "l -1 -10\n",
      10,
      "line element uses relative vertex -10, but only 9 vertices precede it" },
    { "linenormal.obj", v + "l 1 2//1\n", 10, "line vertex '2//1' is not of the form i or i/t" },
    { "linetexture.obj", v + "l 1/x 2\n", 10, "line vertex '1/x'" },
    { "linereal.obj", v + "l 1 2.5\n", 10, "line vertex '2.5'" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.name);
    const std::string file = dir.write(c.name, c.text);
    expectFailure(read<vtkQuadMeshOBJReader>(file), file, c.line, c.what);
  }
}

TEST(vtkQuadMeshOBJReader, MissingFile)
{
  ScratchDirectory dir;
  const std::string file = dir.path("absent.obj");
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(file);
  EXPECT_TRUE(outcome.executiveError);
  EXPECT_NE(outcome.errors.find(file + ": cannot open file"), std::string::npos) << outcome.errors;
}

TEST(vtkQuadMeshOBJReader, PrintSelfShowsFileName)
{
  vtkNew<vtkQuadMeshOBJReader> reader;
  reader->SetFileName("some/mesh.obj");
  std::ostringstream printed;
  reader->Print(printed);
  EXPECT_NE(printed.str().find("FileName: some/mesh.obj"), std::string::npos);
}

TEST(vtkQuadMeshOBJReader, ContinuationsOverSeveralLinesWithSpacesAndCRLF)
{
  ScratchDirectory dir;
  const std::string text = std::string(gridVertices) + "f 1 \\\n 2 \\  \n5 4\nf 2 3 \\\r\n6 5\r\n" +
    "f 4 5 8 7 # a comment after the face \\\nf 5 6 9 8\n";
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("continued.obj", text));
  ASSERT_TRUE(outcome.succeeded()) << outcome.errors;
  EXPECT_EQ(ql::readertest::polygonsOf(outcome.output), gridQuads);
  // An error in a continued statement names the statement's first line.
  const std::string bad = dir.write("badcont.obj", std::string(gridVertices) + "f 1 2 \\\n x 4\n");
  expectFailure(read<vtkQuadMeshOBJReader>(bad), bad, 10, "face vertex 'x'");
}

TEST(vtkQuadMeshOBJReader, EveryIgnoredStatementOfTheFormatLeavesTheMeshAlone)
{
  ScratchDirectory dir;
  std::ostringstream text;
  text << "\xEF\xBB\xBFmtllib a.mtl b.mtl\no object name with spaces\n"
       << gridVertices << "vt 0.5 0.5\nvt 0.5 0.5 0\nvn 0 0 1\nvp 0.1 0.2\ng left right\n"
       << "s off\nusemtl m\xc3\xa9tal\nf 1/1/1 2/2/1 5/1/1 4/1/1\ns 1\nf 2//1 3//1 6//1 5//1\n"
       << "g\nusemtl red\nf 4/1 5/1 8/1 7/1\no second\nf 5 6 9 8\n";
  const ReadOutcome outcome = read<vtkQuadMeshOBJReader>(dir.write("statements.obj", text.str()));
  expectGrid(outcome);
  EXPECT_TRUE(outcome.warnings.empty()) << outcome.warnings;
}

TEST(vtkQuadMeshOBJReader, BinaryDataNamesItsLine)
{
  ScratchDirectory dir;
  const std::string nulText = std::string(gridVertices) + std::string("f 1 2\0 5 4\n", 11);
  const std::string nulFile = dir.write("nul.obj", nulText);
  expectFailure(read<vtkQuadMeshOBJReader>(nulFile), nulFile, 10, "a NUL byte: binary data");
  const std::string binary = dir.write("binary.obj", "v 0 0 0\n\x89\x01\x7f garbage\n");
  expectFailure(read<vtkQuadMeshOBJReader>(binary),
    binary,
    2,
    "is not an OBJ keyword: binary data, not a text OBJ file");
}
