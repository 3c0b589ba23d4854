/**
 * @file    vtkQuadMeshTextParsing.h
 * @brief   private helpers of the OFF and OBJ readers: whole-file input, lines, tokens, numbers
 *
 * Numbers are parsed with std::from_chars, so that the result does not depend on the C locale
 * (strtod reads "1,5" in a German locale). Not wrapped, not installed.
 */
#ifndef vtkQuadMeshTextParsing_h
#define vtkQuadMeshTextParsing_h

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace vtkQuadMeshTextParsing
{
/// Read all of `path` into `contents`; on failure `why` says why (errno text).
inline bool ReadWholeFile(const char* path, std::string& contents, std::string& why)
{
  errno = 0;
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in)
  {
    why = std::string("cannot open file: ") + (errno ? std::strerror(errno) : "unknown error");
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
  {
    why = "read error";
    return false;
  }
  contents = buffer.str();
  return true;
}

/// Whitespace as the OFF and OBJ formats mean it (NUL counts as a character, not a space).
inline bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// The lines of a text, numbered from 1, without their end-of-line characters.
class LineCursor
{
public:
  explicit LineCursor(std::string_view text)
    : Text(text)
  {
  }

  /// Next line into `line`; false at the end of the text. A last line without '\n' counts.
  bool Next(std::string_view& line)
  {
    if (this->Position >= this->Text.size())
    {
      return false;
    }
    const std::size_t end = this->Text.find('\n', this->Position);
    const std::size_t stop = end == std::string_view::npos ? this->Text.size() : end;
    line = this->Text.substr(this->Position, stop - this->Position);
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    this->Position = stop == this->Text.size() ? stop : stop + 1;
    ++this->LineNumber;
    return true;
  }

  /// Number of the line Next() returned last (0 before the first call).
  long long Line() const { return this->LineNumber; }

  /// Fraction of the text consumed, for UpdateProgress().
  double Progress() const
  {
    return this->Text.empty() ? 1.0 : static_cast<double>(this->Position) / this->Text.size();
  }

private:
  std::string_view Text;
  std::size_t Position = 0;
  long long LineNumber = 0;
};

/// `line` up to its first `#`.
inline std::string_view StripComment(std::string_view line)
{
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

/// Split `line` at whitespace into `tokens` (views into `line`).
inline void Tokenize(std::string_view line, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && IsSpace(line[i]))
    {
      ++i;
    }
    const std::size_t begin = i;
    while (i < line.size() && !IsSpace(line[i]))
    {
      ++i;
    }
    if (i > begin)
    {
      tokens.push_back(line.substr(begin, i - begin));
    }
  }
}

/// Parse a whole token as a double; "nan" and "inf" are accepted (the validator reports them).
inline bool ParseDouble(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty() || token.front() == '+')
  {
    return false;
  }
  const char* end = token.data() + token.size();
  const std::from_chars_result result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

/// Parse a whole token as a decimal integer (a leading sign allowed).
inline bool ParseInteger(std::string_view token, long long& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty() || token.front() == '+')
  {
    return false;
  }
  const char* end = token.data() + token.size();
  const std::from_chars_result result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

/// A token for an error message: quoted, at most 32 characters, non-printables as \xNN.
inline std::string Quote(std::string_view token)
{
  static const char* hex = "0123456789abcdef";
  std::string quoted = "'";
  const std::size_t shown = token.size() > 32 ? 32 : token.size();
  for (std::size_t i = 0; i < shown; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f)
    {
      quoted += static_cast<char>(c);
    }
    else
    {
      quoted += "\\x";
      quoted += hex[c >> 4];
      quoted += hex[c & 15];
    }
  }
  if (shown < token.size())
  {
    quoted += "...";
  }
  return quoted + "'";
}

/// Points (x, y, z interleaved) and polygons (offsets, connectivity) as a reader collects them.
struct PolygonSoup
{
  std::vector<double> Coordinates;
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;

  vtkIdType NumberOfPoints() const { return static_cast<vtkIdType>(this->Coordinates.size() / 3); }
  vtkIdType NumberOfPolygons() const { return static_cast<vtkIdType>(this->Offsets.size() - 1); }
  void EndPolygon() { this->Offsets.push_back(static_cast<vtkIdType>(this->Connectivity.size())); }

  /// Copy into `output`: double-precision points in file order, polygons in file order.
  void CopyTo(vtkPolyData* output) const
  {
    vtkNew<vtkDoubleArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(this->NumberOfPoints());
    std::copy(this->Coordinates.begin(), this->Coordinates.end(), coordinates->GetPointer(0));
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);

    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfTuples(static_cast<vtkIdType>(this->Offsets.size()));
    std::copy(this->Offsets.begin(), this->Offsets.end(), offsets->GetPointer(0));
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfTuples(static_cast<vtkIdType>(this->Connectivity.size()));
    std::copy(this->Connectivity.begin(), this->Connectivity.end(), connectivity->GetPointer(0));
    vtkNew<vtkCellArray> polygons;
    polygons->SetData(offsets, connectivity);

    output->Initialize();
    output->SetPoints(points);
    output->SetPolys(polygons);
  }
};
} // namespace vtkQuadMeshTextParsing

#endif
