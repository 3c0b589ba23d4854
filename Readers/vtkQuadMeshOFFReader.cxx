#include "vtkQuadMeshOFFReader.h"

#include "vtkQuadMeshTextParsing.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkQuadMeshOFFReader);

namespace
{
using namespace vtkQuadMeshTextParsing;

/// What the header `[ST][C][N][4][n]OFF` announces.
struct OFFHeader
{
  bool Texture = false;
  bool Colour = false;
  bool Normal = false;
  bool FourD = false;
  bool AnyDimension = false;
};

//------------------------------------------------------------------------------
/// Reads the prefix letters of `word` (the header with any spaces between its letters removed)
/// up to a final "OFF". The letters may come in any order (files in the wild write NCOFF as
/// well as CNOFF), each at most once.
bool ParseHeaderKeyword(std::string_view word, OFFHeader& header)
{
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF")
  {
    return false;
  }
  word.remove_suffix(3);
  header = OFFHeader();
  while (!word.empty())
  {
    bool* flag = nullptr;
    std::size_t length = 1;
    switch (word.front())
    {
      case 'S':
        flag = word.substr(0, 2) == "ST" ? &header.Texture : nullptr;
        length = 2;
        break;
      case 'C':
        flag = &header.Colour;
        break;
      case 'N':
        flag = &header.Normal;
        break;
      case '4':
        flag = &header.FourD;
        break;
      case 'n':
        flag = &header.AnyDimension;
        break;
      default:
        break;
    }
    if (!flag || *flag)
    {
      return false; // an unknown or repeated letter
    }
    *flag = true;
    word.remove_prefix(length);
  }
  return true;
}

/// True when `token` is made of header prefix letters only (the "N" of "N OFF").
bool IsHeaderPrefix(std::string_view token)
{
  OFFHeader ignored;
  return ParseHeaderKeyword(std::string(token) + "OFF", ignored);
}

/// Parses one OFF text; on failure Error holds "<file>, line <n>: <what>".
class OFFParser
{
public:
  OFFParser(const std::string& fileName, LineReader& lines, vtkAlgorithm* progress)
    : FileName(fileName)
    , Lines(lines)
    , Progress(progress)
  {
  }

  bool Parse(PolygonSoup& soup);

  std::string Error;
  unsigned long ErrorCode = vtkErrorCode::NoError;

private:
  bool Fail(std::string what, unsigned long code = vtkErrorCode::FileFormatError)
  {
    if (this->Lines.Failed()) // the line itself was refused: say that, not what was missing
    {
      what = this->Lines.Failure();
      code = vtkErrorCode::FileFormatError;
    }
    std::ostringstream message;
    message << this->FileName << ", line " << (this->Lines.Line() > 0 ? this->Lines.Line() : 1)
            << ": " << what;
    this->Error = message.str();
    this->ErrorCode = code;
    return false;
  }

  /// Next line with content after comments are removed, tokenized into Tokens.
  bool NextContentLine()
  {
    std::string_view line;
    while (this->Lines.Next(line))
    {
      Tokenize(StripComment(line), this->Tokens);
      if (!this->Tokens.empty())
      {
        return true;
      }
    }
    return false;
  }

  bool Aborted()
  {
    if (++this->Steps % 16384 == 0)
    {
      this->Progress->UpdateProgress(this->Lines.Progress());
    }
    return this->Progress->GetAbortExecute() != 0;
  }

  /// What a vertex line holds, for messages: "x y z, normal, colour r g b [a]".
  std::string VertexLayout() const
  {
    std::string layout = this->Dimension == 3 ? "x y z"
      : this->Dimension == 4 && !this->Header.AnyDimension
      ? "x y z w"
      : std::to_string(this->Dimension) + " coordinates";
    layout += this->Header.Normal ? ", normal" : "";
    layout += this->Header.Colour ? ", colour r g b [a]" : "";
    layout += this->Header.Texture ? ", texture s t" : "";
    return layout;
  }

  bool ParseHeader(std::vector<std::string_view>& rest);
  bool ParseCounts(std::vector<std::string_view> rest);
  bool ParseVertices(PolygonSoup& soup);
  bool ParseFaces(PolygonSoup& soup);

  std::string FileName;
  LineReader& Lines;
  vtkAlgorithm* Progress;
  std::vector<std::string_view> Tokens;
  OFFHeader Header;
  long long Dimension = 3;
  long long ValuesPerVertex = 3; ///< at least; a colour may have one value more
  long long NumberOfVertices = 0;
  long long NumberOfFaces = 0;
  long long Steps = 0;
};

//------------------------------------------------------------------------------
bool OFFParser::Parse(PolygonSoup& soup)
{
  std::vector<std::string_view> rest;
  return this->ParseHeader(rest) && this->ParseCounts(rest) && this->ParseVertices(soup) &&
    this->ParseFaces(soup);
}

//------------------------------------------------------------------------------
bool OFFParser::ParseHeader(std::vector<std::string_view>& rest)
{
  if (!this->NextContentLine())
  {
    return this->Fail("the file is empty (expected an OFF header)");
  }
  // The prefix letters may stand apart from OFF ("N OFF", "ST C OFF"): join them first.
  std::size_t keywordEnd = 0;
  std::string keyword;
  while (keywordEnd < this->Tokens.size() - 1 && IsHeaderPrefix(this->Tokens[keywordEnd]))
  {
    keyword += this->Tokens[keywordEnd++];
  }
  keyword += this->Tokens[keywordEnd];
  if (!ParseHeaderKeyword(keyword, this->Header))
  {
    return this->Fail(
      "expected an OFF header ([ST][C][N][4][n]OFF), found " + Quote(this->Tokens[0]));
  }
  rest.assign(this->Tokens.begin() + keywordEnd + 1, this->Tokens.end());
  if (!rest.empty() && rest.front() == "BINARY")
  {
    return this->Fail("binary OFF is not supported; convert the file to ASCII OFF");
  }
  this->Dimension = this->Header.FourD ? 4 : 3;
  if (this->Header.AnyDimension)
  {
    if (rest.empty())
    {
      if (!this->NextContentLine())
      {
        return this->Fail("expected the dimension of an nOFF file, file ends",
          vtkErrorCode::PrematureEndOfFileError);
      }
      rest = this->Tokens;
    }
    long long dimension = 0;
    if (!ParseInteger(rest.front(), dimension) || dimension < 1 || dimension > 1000)
    {
      return this->Fail(
        "expected the dimension of an nOFF file (an integer from 1 to 1000), found " +
        Quote(rest.front()));
    }
    this->Dimension = dimension + (this->Header.FourD ? 1 : 0);
    rest.erase(rest.begin());
  }
  // Per vertex: the coordinates, then a normal (N), a colour (C: r g b [a]), texture
  // coordinates (ST).
  this->ValuesPerVertex = this->Dimension + (this->Header.Normal ? 3 : 0) +
    (this->Header.Colour ? 3 : 0) + (this->Header.Texture ? 2 : 0);
  return true;
}

//------------------------------------------------------------------------------
bool OFFParser::ParseCounts(std::vector<std::string_view> rest)
{
  if (rest.empty())
  {
    if (!this->NextContentLine())
    {
      return this->Fail("missing counts 'NVertices NFaces NEdges' after the header",
        vtkErrorCode::PrematureEndOfFileError);
    }
    rest = this->Tokens;
  }
  if (rest.size() < 2)
  {
    return this->Fail(
      "missing counts: expected 'NVertices NFaces NEdges', found only " + Quote(rest.front()));
  }
  long long counts[3] = { 0, 0, 0 };
  const char* names[3] = { "vertex count", "face count", "edge count" };
  for (std::size_t i = 0; i < 3 && i < rest.size(); ++i)
  {
    if (!ParseInteger(rest[i], counts[i]))
    {
      return this->Fail(
        "the " + std::string(names[i]) + " " + Quote(rest[i]) + " is not an integer");
    }
    if (counts[i] < 0)
    {
      return this->Fail("negative " + std::string(names[i]) + " " + std::to_string(counts[i]));
    }
  }
  this->NumberOfVertices = counts[0];
  this->NumberOfFaces = counts[1];
  return true;
}

//------------------------------------------------------------------------------
bool OFFParser::ParseVertices(PolygonSoup& soup)
{
  const long long kept = this->Dimension < 3 ? this->Dimension : 3;
  for (long long vertex = 0; vertex < this->NumberOfVertices; ++vertex)
  {
    if (!this->NextContentLine())
    {
      return this->Fail("expected " + std::to_string(this->NumberOfVertices) +
          " vertices, file ends after " + std::to_string(vertex),
        vtkErrorCode::PrematureEndOfFileError);
    }
    const long long values = static_cast<long long>(this->Tokens.size());
    if (values < this->Dimension)
    {
      return this->Fail("vertex " + std::to_string(vertex) + " has " + std::to_string(values) +
        " coordinates, expected " + std::to_string(this->Dimension));
    }
    if (values < this->ValuesPerVertex)
    {
      return this->Fail("vertex " + std::to_string(vertex) + " has " + std::to_string(values) +
        " values, expected " + std::to_string(this->ValuesPerVertex) + " (" + this->VertexLayout() +
        ")");
    }
    // The normal, colour and texture values are not kept, but must be numbers; values after
    // them are ignored as before (some writers append a colour to plain OFF vertices).
    const long long announced = this->ValuesPerVertex + (this->Header.Colour ? 1 : 0);
    for (long long i = this->Dimension; i < values && i < announced; ++i)
    {
      double ignored = 0.0;
      if (!ParseDouble(this->Tokens[i], ignored))
      {
        return this->Fail("vertex " + std::to_string(vertex) + ": " + Quote(this->Tokens[i]) +
          " is not a number (" + this->VertexLayout() + ")");
      }
    }
    for (long long i = 0; i < 3; ++i)
    {
      double value = 0.0;
      if (i < kept && !ParseDouble(this->Tokens[i], value))
      {
        return this->Fail(
          "vertex " + std::to_string(vertex) + ": " + Quote(this->Tokens[i]) + " is not a number");
      }
      soup.Coordinates.push_back(value);
    }
    if (this->Aborted())
    {
      return this->Fail("aborted", vtkErrorCode::UserError);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool OFFParser::ParseFaces(PolygonSoup& soup)
{
  for (long long face = 0; face < this->NumberOfFaces; ++face)
  {
    if (!this->NextContentLine())
    {
      return this->Fail("expected " + std::to_string(this->NumberOfFaces) +
          " faces, file ends after " + std::to_string(face),
        vtkErrorCode::PrematureEndOfFileError);
    }
    const std::string name = "face " + std::to_string(face);
    long long size = 0;
    if (!ParseInteger(this->Tokens[0], size))
    {
      return this->Fail(
        name + ": the vertex count " + Quote(this->Tokens[0]) + " is not an integer");
    }
    if (size < 3)
    {
      return this->Fail(
        name + " has " + std::to_string(size) + " vertices; a face needs at least 3");
    }
    const long long listed = static_cast<long long>(this->Tokens.size()) - 1;
    if (listed < size)
    {
      return this->Fail(name + " declares " + std::to_string(size) + " vertices but lists " +
        std::to_string(listed));
    }
    for (long long i = 1; i <= size; ++i)
    {
      long long index = 0;
      if (!ParseInteger(this->Tokens[i], index))
      {
        return this->Fail(
          name + ": the vertex index " + Quote(this->Tokens[i]) + " is not an integer");
      }
      if (index < 0 || index >= this->NumberOfVertices)
      {
        return this->Fail(name + " uses vertex " + std::to_string(index) + ", but there are " +
          std::to_string(this->NumberOfVertices) + " vertices");
      }
      soup.Connectivity.push_back(static_cast<vtkIdType>(index));
    }
    // Tokens after the indices are the face's colour: ignored.
    soup.EndPolygon();
    if (this->Aborted())
    {
      return this->Fail("aborted", vtkErrorCode::UserError);
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkQuadMeshOFFReader::vtkQuadMeshOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkQuadMeshOFFReader::~vtkQuadMeshOFFReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkQuadMeshOFFReader::RequestData(vtkInformation* vtkNotUsed(request),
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
  OFFParser parser(this->FileName, lines, this);
  if (!parser.Parse(soup))
  {
    vtkErrorMacro(<< parser.Error);
    this->SetErrorCode(parser.ErrorCode);
    return 0; // output left empty by the executive
  }
  soup.CopyTo(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkQuadMeshOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
