#include "vtkQuadMeshOBJReader.h"

#include "vtkQuadMeshTextParsing.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkErrorCode.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkQuadMeshOBJReader);

namespace
{
using namespace vtkQuadMeshTextParsing;

/// OBJ statements that carry nothing a quad mesh needs.
bool IsIgnoredKeyword(std::string_view keyword)
{
  static const std::array<std::string_view, 33> ignored = { "vt",
    "vn",
    "vp",
    "g",
    "o",
    "s",
    "usemtl",
    "mtllib",
    "maplib",
    "usemap",
    "lod",
    "bevel",
    "c_interp",
    "d_interp",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "cstype",
    "deg",
    "bmat",
    "step",
    "curv",
    "curv2",
    "surf",
    "parm",
    "trim",
    "hole",
    "scrv",
    "sp",
    "end",
    "con",
    "mg" };
  for (std::string_view word : ignored)
  {
    if (keyword == word)
    {
      return true;
    }
  }
  return false;
}

/// A positive face or line index beyond the vertices read so far, checked once the file is read.
struct ForwardReference
{
  long long Line;
  long long Index;
  const char* Element = "face";
};

/// The `l` statements: one polyline per statement, in file order, as offsets and point ids.
struct LineElements
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;

  vtkIdType NumberOfLines() const { return static_cast<vtkIdType>(this->Offsets.size() - 1); }

  /// Adds the lines to `output` (after its polygons were set) with the cell array FeatureEdge:
  /// 1 on the lines, 0 on the polygons, so that the feature stages keep them as feature edges.
  void CopyTo(vtkPolyData* output) const;
};

/// Parses one OBJ text; on failure Error holds "<file>, line <n>: <what>".
class OBJParser
{
public:
  OBJParser(const std::string& fileName, LineReader& lines, vtkAlgorithm* progress)
    : FileName(fileName)
    , Lines(lines)
    , Progress(progress)
  {
  }

  bool Parse(PolygonSoup& soup);

  /// The `l` statements read by Parse.
  LineElements LineCells;

  /// Ignored statements, for one warning after a successful read ("" when none).
  std::string IgnoredSummary() const;

  std::string Error;
  unsigned long ErrorCode = vtkErrorCode::NoError;

private:
  bool Fail(long long line,
    const std::string& what,
    unsigned long code = vtkErrorCode::FileFormatError)
  {
    std::ostringstream message;
    message << this->FileName << ", line " << (line > 0 ? line : 1) << ": " << what;
    this->Error = message.str();
    this->ErrorCode = code;
    return false;
  }

  bool NextStatement();
  bool ParseVertex(PolygonSoup& soup);
  bool ParseFace(PolygonSoup& soup);
  bool ParseFaceVertex(std::string_view element, PolygonSoup& soup);
  bool ParseLine(const PolygonSoup& soup);
  bool ParseLineVertex(std::string_view element, const PolygonSoup& soup);

  std::string FileName;
  LineReader& Lines;
  vtkAlgorithm* Progress;
  std::string Joined;                   ///< a statement continued over lines with '\'
  long long StatementLine = 0;          ///< first line of the current statement
  std::vector<std::string_view> Tokens; ///< of the current statement, comment removed
  std::vector<ForwardReference> ForwardReferences;
  long long IgnoredPoints = 0;
  long long UnknownStatements = 0;
  std::string FirstUnknown;
  long long FirstUnknownLine = 0;
  long long Steps = 0;
};

//------------------------------------------------------------------------------
/// `statement` without trailing whitespace; true when it then ends in a continuation '\'.
bool EndsInContinuation(std::string_view& statement)
{
  while (!statement.empty() && IsSpace(statement.back()))
  {
    statement.remove_suffix(1);
  }
  if (statement.empty() || statement.back() != '\\')
  {
    return false;
  }
  statement.remove_suffix(1);
  return true;
}

/// True for a keyword of printable ASCII: anything else is binary data, not an OBJ statement.
bool IsTextKeyword(std::string_view keyword)
{
  for (const char c : keyword)
  {
    if (static_cast<unsigned char>(c) < 0x21 || static_cast<unsigned char>(c) > 0x7e)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool OBJParser::NextStatement()
{
  std::string_view line;
  while (this->Lines.Next(line))
  {
    this->StatementLine = this->Lines.Line();
    std::string_view statement = StripComment(line);
    if (EndsInContinuation(statement))
    {
      // A '\' at the end (outside a comment, spaces after it allowed) continues the statement
      // on the next line.
      this->Joined.assign(statement.data(), statement.size());
      bool continues = true;
      while (continues && this->Lines.Next(line))
      {
        std::string_view more = StripComment(line);
        continues = EndsInContinuation(more);
        this->Joined += ' ';
        this->Joined.append(more.data(), more.size());
        if (this->Joined.size() > LineReader::MaximumLineBytes)
        {
          this->Fail(this->StatementLine,
            "the statement continued with '\\' is longer than " +
              std::to_string(LineReader::MaximumLineBytes >> 20) + " MiB: not a text OBJ file");
          return false;
        }
      }
      if (this->Lines.Failed())
      {
        return false;
      }
      statement = this->Joined;
    }
    Tokenize(statement, this->Tokens);
    if (!this->Tokens.empty())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool OBJParser::Parse(PolygonSoup& soup)
{
  bool anyContent = false;
  while (this->NextStatement())
  {
    anyContent = true;
    const std::string_view keyword = this->Tokens[0];
    if (!IsTextKeyword(keyword))
    {
      return this->Fail(this->StatementLine,
        Quote(keyword) + " is not an OBJ keyword: binary data, not a text OBJ file");
    }
    if (keyword == "v")
    {
      if (!this->ParseVertex(soup))
      {
        return false;
      }
    }
    else if (keyword == "f" || keyword == "fo")
    {
      if (!this->ParseFace(soup))
      {
        return false;
      }
    }
    else if (keyword == "l")
    {
      if (!this->ParseLine(soup))
      {
        return false;
      }
    }
    else if (keyword == "p")
    {
      this->IgnoredPoints += static_cast<long long>(this->Tokens.size()) - 1;
    }
    else if (!IsIgnoredKeyword(keyword))
    {
      if (this->UnknownStatements++ == 0)
      {
        this->FirstUnknown = Quote(keyword);
        this->FirstUnknownLine = this->StatementLine;
      }
    }
    if (++this->Steps % 16384 == 0)
    {
      this->Progress->UpdateProgress(this->Lines.Progress());
      if (this->Progress->GetAbortExecute())
      {
        return this->Fail(this->StatementLine, "aborted", vtkErrorCode::UserError);
      }
    }
  }

  if (!this->Error.empty())
  {
    return false; // NextStatement failed
  }
  if (this->Lines.Failed())
  {
    return this->Fail(this->Lines.Line(), this->Lines.Failure());
  }
  const long long lastLine = this->Lines.Line();
  if (!anyContent)
  {
    return this->Fail(lastLine, "the file is empty (no 'v' lines)");
  }
  if (soup.NumberOfPoints() == 0)
  {
    return this->Fail(lastLine, "no vertices: the file has no 'v' lines");
  }
  for (const ForwardReference& reference : this->ForwardReferences)
  {
    if (reference.Index > soup.NumberOfPoints())
    {
      return this->Fail(reference.Line,
        std::string(reference.Element) + " uses vertex " + std::to_string(reference.Index) +
          ", but there are " + std::to_string(soup.NumberOfPoints()) + " vertices");
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool OBJParser::ParseVertex(PolygonSoup& soup)
{
  // Named only on failure (a string per vertex showed at 1 M quads).
  const auto name = [&soup] { return "vertex " + std::to_string(soup.NumberOfPoints() + 1); };
  if (this->Tokens.size() < 4)
  {
    return this->Fail(this->StatementLine,
      name() + " has " + std::to_string(this->Tokens.size() - 1) + " coordinates, expected 3");
  }
  // A fourth value (w, or the r g b of the vertex-colour extension) is ignored.
  for (std::size_t i = 1; i <= 3; ++i)
  {
    double value = 0.0;
    if (!ParseDouble(this->Tokens[i], value))
    {
      return this->Fail(
        this->StatementLine, name() + ": " + Quote(this->Tokens[i]) + " is not a number");
    }
    soup.Coordinates.push_back(value);
  }
  return true;
}

//------------------------------------------------------------------------------
bool OBJParser::ParseFace(PolygonSoup& soup)
{
  const std::size_t size = this->Tokens.size() - 1;
  if (size < 3)
  {
    return this->Fail(this->StatementLine,
      "face has " + std::to_string(size) + " vertices; a face needs at least 3");
  }
  for (std::size_t i = 1; i <= size; ++i)
  {
    if (!this->ParseFaceVertex(this->Tokens[i], soup))
    {
      return false;
    }
  }
  soup.EndPolygon();
  return true;
}

//------------------------------------------------------------------------------
bool OBJParser::ParseFaceVertex(std::string_view element, PolygonSoup& soup)
{
  // Split "i", "i/t", "i//n" or "i/t/n"; only i matters, t and n must be integers if present.
  std::array<std::string_view, 3> parts;
  std::size_t count = 0;
  std::size_t begin = 0;
  bool wellFormed = true;
  while (true)
  {
    const std::size_t slash = element.find('/', begin);
    const std::size_t end = slash == std::string_view::npos ? element.size() : slash;
    if (count == parts.size())
    {
      wellFormed = false; // more than two slashes
      break;
    }
    parts[count++] = element.substr(begin, end - begin);
    if (slash == std::string_view::npos)
    {
      break;
    }
    begin = slash + 1;
  }
  long long index = 0;
  wellFormed = wellFormed && ParseInteger(parts[0], index);
  for (std::size_t i = 1; wellFormed && i < count; ++i)
  {
    long long ignored = 0;
    wellFormed = parts[i].empty() || ParseInteger(parts[i], ignored);
  }
  if (!wellFormed)
  {
    return this->Fail(this->StatementLine,
      "face vertex " + Quote(element) +
        " is not of the form i, i/t, i//n or i/t/n with integer indices");
  }

  const long long known = soup.NumberOfPoints();
  if (index == 0)
  {
    return this->Fail(this->StatementLine, "face uses vertex index 0; OBJ indices start at 1");
  }
  if (index < 0)
  {
    if (index < -known)
    {
      return this->Fail(this->StatementLine,
        "face uses relative vertex " + std::to_string(index) + ", but only " +
          std::to_string(known) + " vertices precede it");
    }
    soup.Connectivity.push_back(static_cast<vtkIdType>(known + index));
    return true;
  }
  if (index > known)
  {
    this->ForwardReferences.push_back({ this->StatementLine, index });
  }
  soup.Connectivity.push_back(static_cast<vtkIdType>(index - 1));
  return true;
}

//------------------------------------------------------------------------------
bool OBJParser::ParseLine(const PolygonSoup& soup)
{
  // `l v1 v2 ... vn`: a polyline of n - 1 segments, each meant as a feature edge of the mesh
  // (whether it is one is checked by the feature stages, which know the mesh's edges).
  const std::size_t size = this->Tokens.size() - 1;
  if (size < 2)
  {
    return this->Fail(this->StatementLine,
      "line element has " + std::to_string(size) + " vertices; a line needs at least 2");
  }
  for (std::size_t i = 1; i <= size; ++i)
  {
    if (!this->ParseLineVertex(this->Tokens[i], soup))
    {
      return false;
    }
  }
  this->LineCells.Offsets.push_back(static_cast<vtkIdType>(this->LineCells.Connectivity.size()));
  return true;
}

//------------------------------------------------------------------------------
bool OBJParser::ParseLineVertex(std::string_view element, const PolygonSoup& soup)
{
  // "i" or "i/t" (a line element has no normals); t must be an integer if present.
  const std::size_t slash = element.find('/');
  long long index = 0;
  long long ignored = 0;
  const bool wellFormed = slash == std::string_view::npos
    ? ParseInteger(element, index)
    : ParseInteger(element.substr(0, slash), index) &&
      ParseInteger(element.substr(slash + 1), ignored);
  if (!wellFormed)
  {
    return this->Fail(this->StatementLine,
      "line vertex " + Quote(element) + " is not of the form i or i/t with integer indices");
  }
  const long long known = soup.NumberOfPoints();
  if (index == 0)
  {
    return this->Fail(
      this->StatementLine, "line element uses vertex index 0; OBJ indices start at 1");
  }
  if (index < 0)
  {
    if (index < -known)
    {
      return this->Fail(this->StatementLine,
        "line element uses relative vertex " + std::to_string(index) + ", but only " +
          std::to_string(known) + " vertices precede it");
    }
    this->LineCells.Connectivity.push_back(static_cast<vtkIdType>(known + index));
    return true;
  }
  if (index > known)
  {
    this->ForwardReferences.push_back({ this->StatementLine, index, "line element" });
  }
  this->LineCells.Connectivity.push_back(static_cast<vtkIdType>(index - 1));
  return true;
}

//------------------------------------------------------------------------------
void LineElements::CopyTo(vtkPolyData* output) const
{
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(this->Offsets.size()));
  std::copy(this->Offsets.begin(), this->Offsets.end(), offsets->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(this->Connectivity.size()));
  std::copy(this->Connectivity.begin(), this->Connectivity.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetLines(lines);
  // Cell data covers every cell, lines first (VTK numbers verts, lines, then polygons).
  vtkNew<vtkUnsignedCharArray> marks;
  marks->SetName("FeatureEdge"); // vtkQuadLayoutArrays::FeatureEdge (Filters, not linked here)
  marks->SetNumberOfValues(output->GetNumberOfCells());
  marks->Fill(0);
  for (vtkIdType line = 0; line < this->NumberOfLines(); ++line)
  {
    marks->SetValue(line, 1);
  }
  output->GetCellData()->AddArray(marks);
}

//------------------------------------------------------------------------------
std::string OBJParser::IgnoredSummary() const
{
  std::ostringstream summary;
  if (this->IgnoredPoints > 0)
  {
    summary << this->FileName << ": ignored " << this->IgnoredPoints
            << " point element(s) ('p'); only faces and line elements are read.";
  }
  if (this->UnknownStatements > 0)
  {
    summary << (summary.tellp() > 0 ? " " : "") << this->FileName << ": ignored "
            << this->UnknownStatements << " statement(s) with an unknown keyword, the first "
            << this->FirstUnknown << " on line " << this->FirstUnknownLine << ".";
  }
  return summary.str();
}
} // namespace

//------------------------------------------------------------------------------
vtkQuadMeshOBJReader::vtkQuadMeshOBJReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkQuadMeshOBJReader::~vtkQuadMeshOBJReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkQuadMeshOBJReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector),
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  LineReader lines;
  std::string why;
  if (!lines.Open(this->FileName, why))
  {
    vtkErrorMacro(<< this->FileName << ": " << why);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }

  PolygonSoup soup;
  OBJParser parser(this->FileName, lines, this);
  if (!parser.Parse(soup))
  {
    vtkErrorMacro(<< parser.Error);
    this->SetErrorCode(parser.ErrorCode);
    return 0; // output left empty by the executive
  }
  const std::string ignored = parser.IgnoredSummary();
  if (!ignored.empty())
  {
    vtkWarningMacro(<< ignored);
  }
  soup.CopyTo(output);
  if (parser.LineCells.NumberOfLines() > 0)
  {
    parser.LineCells.CopyTo(output);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkQuadMeshOBJReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
