/**
 * @file    vtkQuadMeshTextParsing.h
 * @brief   private helpers of the OFF and OBJ readers: streamed lines, tokens, numbers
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
#include <vtkTypeInt32Array.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace vtkQuadMeshTextParsing
{
/// Whitespace as the OFF and OBJ formats mean it (NUL is not text: LineReader rejects it).
inline bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// The lines of a file, numbered from 1, without their end-of-line characters, read in blocks:
/// memory stays bounded by the longest line whatever the file's size, so that a huge file of
/// garbage is rejected at its first bad line instead of being read whole. A line is refused
/// (Failed(), with the line's number) when it holds a NUL byte (binary data, not text) or is
/// longer than MaximumLineBytes. A UTF-8 byte-order mark at the start is skipped.
class LineReader
{
public:
  static constexpr std::size_t MaximumLineBytes = std::size_t(16) << 20;

  /// Opens `path`; on failure `why` says why (errno text).
  bool Open(const char* path, std::string& why)
  {
    errno = 0;
    this->In.open(path, std::ios::in | std::ios::binary);
    if (!this->In)
    {
      why = std::string("cannot open file: ") + (errno ? std::strerror(errno) : "unknown error");
      return false;
    }
    // The size for Progress() only: no seeking, so that pipes and FIFOs can be read too.
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    this->FileSize = error ? 0.0 : static_cast<double>(size);
    return true;
  }

  /// Next line into `line` (valid until the next call); false at the end of the file or when
  /// the line is refused (then Failed() is true). A last line without '\n' counts.
  bool Next(std::string_view& line)
  {
    if (this->Failed())
    {
      return false;
    }
    this->Current.clear();
    bool sawNewline = false;
    while (!sawNewline)
    {
      if (this->BlockPosition == this->BlockEnd && !this->FillBlock())
      {
        if (this->Failed())
        {
          return false;
        }
        if (this->Current.empty())
        {
          return false; // end of file
        }
        break; // a last line without '\n'
      }
      const char* begin = this->Block.data() + this->BlockPosition;
      const std::size_t available = this->BlockEnd - this->BlockPosition;
      const void* newline = std::memchr(begin, '\n', available);
      const std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : available;
      if (std::memchr(begin, '\0', length))
      {
        return this->Refuse("a NUL byte: binary data, not a text file");
      }
      if (this->Current.size() + length > MaximumLineBytes)
      {
        return this->Refuse("the line is longer than " + std::to_string(MaximumLineBytes >> 20) +
          " MiB: not a text mesh file");
      }
      this->Current.append(begin, length);
      this->BlockPosition += newline ? length + 1 : length;
      this->Consumed += static_cast<double>(newline ? length + 1 : length);
      sawNewline = newline != nullptr;
    }
    ++this->LineNumber;
    line = this->Current;
    if (this->LineNumber == 1 && line.substr(0, 3) == "\xEF\xBB\xBF")
    {
      line.remove_prefix(3); // UTF-8 byte-order mark
    }
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    return true;
  }

  /// Number of the line Next() returned last (0 before the first call).
  long long Line() const { return this->LineNumber; }

  /// Why the line after Line() was refused ("" when none was).
  bool Failed() const { return !this->Refusal.empty(); }
  const std::string& Failure() const { return this->Refusal; }

  /// Fraction of the file consumed, for UpdateProgress().
  double Progress() const
  {
    return this->FileSize > 0.0 ? std::min(1.0, this->Consumed / this->FileSize) : 1.0;
  }

private:
  bool FillBlock()
  {
    this->BlockPosition = this->BlockEnd = 0;
    if (!this->In)
    {
      return false;
    }
    this->In.read(this->Block.data(), static_cast<std::streamsize>(this->Block.size()));
    this->BlockEnd = static_cast<std::size_t>(this->In.gcount());
    if (this->In.bad())
    {
      this->Refusal = "read error";
      return false;
    }
    return this->BlockEnd > 0;
  }

  bool Refuse(const std::string& why)
  {
    this->Refusal = why;
    this->Current.clear();
    ++this->LineNumber; // the refused line, so that Line() names it
    return false;
  }

  std::ifstream In;
  std::vector<char> Block = std::vector<char>(std::size_t(1) << 16);
  std::size_t BlockPosition = 0;
  std::size_t BlockEnd = 0;
  std::string Current;
  long long LineNumber = 0;
  double Consumed = 0.0;
  double FileSize = 0.0;
  std::string Refusal;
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

/// A growing array in malloc'd memory that a VTK array then adopts without a copy. realloc
/// grows a large block by remapping its pages, where std::vector copies them and touches
/// fresh ones: at 1 M quads the vector growth and the final copy into VTK arrays were most of
/// the reader's time after the parse (memmove and page faults, issue 12).
template<typename T>
class AdoptableBuffer
{
public:
  AdoptableBuffer() = default;
  AdoptableBuffer(const AdoptableBuffer&) = delete;
  AdoptableBuffer& operator=(const AdoptableBuffer&) = delete;
  ~AdoptableBuffer() { std::free(this->Data); }

  void push_back(T value)
  {
    if (this->Size == this->Capacity)
    {
      const std::size_t capacity = std::max<std::size_t>(1024, 2 * this->Capacity);
      T* grown = static_cast<T*>(std::realloc(this->Data, capacity * sizeof(T)));
      if (!grown)
      {
        throw std::bad_alloc();
      }
      this->Data = grown;
      this->Capacity = capacity;
    }
    this->Data[this->Size++] = value;
  }
  std::size_t size() const { return this->Size; }

  /// Hands the values to `array` (which frees them) and leaves this buffer empty.
  template<typename Array>
  void MoveTo(Array* array, int components)
  {
    array->SetNumberOfComponents(components);
    if (this->Size == 0)
    {
      array->SetNumberOfTuples(0);
      return;
    }
    T* data = static_cast<T*>(std::realloc(this->Data, this->Size * sizeof(T))); // fit
    data = data ? data : this->Data;
    array->SetArray(data, static_cast<vtkIdType>(this->Size), 0, Array::VTK_DATA_ARRAY_FREE);
    this->Data = nullptr;
    this->Size = this->Capacity = 0;
  }

  /// Hands the values to `array` as 32-bit integers (each must fit) and leaves this buffer
  /// empty. Narrowed in place: value i is read before its four bytes at 4 i are written over
  /// (4 i <= 8 i), then realloc gives the upper half back; no second block.
  void MoveNarrowedTo(vtkTypeInt32Array* array)
  {
    static_assert(sizeof(T) == 8, "narrows 64-bit values");
    array->SetNumberOfComponents(1);
    if (this->Size == 0)
    {
      array->SetNumberOfTuples(0);
      return;
    }
    char* bytes = reinterpret_cast<char*>(this->Data);
    for (std::size_t i = 0; i < this->Size; ++i)
    {
      T wide;
      std::memcpy(&wide, bytes + i * sizeof(T), sizeof(T));
      const vtkTypeInt32 narrow = static_cast<vtkTypeInt32>(wide);
      std::memcpy(bytes + i * sizeof(vtkTypeInt32), &narrow, sizeof(vtkTypeInt32));
    }
    void* fitted = std::realloc(this->Data, this->Size * sizeof(vtkTypeInt32));
    array->SetArray(static_cast<vtkTypeInt32*>(fitted ? fitted : static_cast<void*>(this->Data)),
      static_cast<vtkIdType>(this->Size),
      0,
      vtkTypeInt32Array::VTK_DATA_ARRAY_FREE);
    this->Data = nullptr;
    this->Size = this->Capacity = 0;
  }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
  std::size_t Capacity = 0;
};

/// Points (x, y, z interleaved) and polygons (offsets, connectivity) as a reader collects them.
struct PolygonSoup
{
  AdoptableBuffer<double> Coordinates;
  AdoptableBuffer<vtkIdType> Offsets;
  AdoptableBuffer<vtkIdType> Connectivity;

  PolygonSoup() { this->Offsets.push_back(0); }

  vtkIdType NumberOfPoints() const { return static_cast<vtkIdType>(this->Coordinates.size() / 3); }
  vtkIdType NumberOfPolygons() const { return static_cast<vtkIdType>(this->Offsets.size() - 1); }
  void EndPolygon() { this->Offsets.push_back(static_cast<vtkIdType>(this->Connectivity.size())); }

  /// Moves the arrays into `output` (no copy; the soup is empty afterwards): double-precision
  /// points in file order, polygons in file order. The polygons in 32-bit storage when every id
  /// fits (below ~500 M quads): it lives through the whole pipeline, and halving it saves 20 MB
  /// at 1 M quads (issue 12).
  void CopyTo(vtkPolyData* output)
  {
    const vtkIdType numberOfPoints = this->NumberOfPoints();
    vtkNew<vtkDoubleArray> coordinates;
    this->Coordinates.MoveTo(coordinates.Get(), 3);
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);

    vtkNew<vtkCellArray> polygons;
    const vtkIdType limit = std::numeric_limits<vtkTypeInt32>::max();
    if (numberOfPoints <= limit && static_cast<vtkIdType>(this->Connectivity.size()) <= limit)
    {
      vtkNew<vtkTypeInt32Array> offsets, connectivity;
      this->Offsets.MoveNarrowedTo(offsets.Get());
      this->Connectivity.MoveNarrowedTo(connectivity.Get());
      polygons->SetData(offsets, connectivity);
    }
    else
    {
      vtkNew<vtkIdTypeArray> offsets, connectivity;
      this->Offsets.MoveTo(offsets.Get(), 1);
      this->Connectivity.MoveTo(connectivity.Get(), 1);
      polygons->SetData(offsets, connectivity);
    }

    output->Initialize();
    output->SetPoints(points);
    output->SetPolys(polygons);
  }
};
} // namespace vtkQuadMeshTextParsing

#endif
