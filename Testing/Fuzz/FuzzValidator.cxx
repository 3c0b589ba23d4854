// libFuzzer target: ql::validateQuadMesh on arbitrary polygon soups, and its agreement with the
// QuadMesh constructor: a soup the validator accepts (after the repairs it was asked for) must
// build, as the rest of the pipeline relies on it. Never a crash, a leak, a sanitizer report or
// a hang.
//
// Input format (make_seed_corpus.py writes real meshes in it; libFuzzer mutates it):
//   byte 0            option bits: 1 repairOrientation, 2 dropUnusedPoints, 4 reject degenerate
//   uint16 P          number of points (little-endian), then P × 3 int16 coordinates (value/64;
//                     -32768 is NaN, 32767 is +infinity)
//   then polygons:    a byte n (corners: n % 16), then n uint16 point ids minus 2 (so -2, -1
//                     and ids past P occur), until the input ends.
#include "FuzzFail.h"

#include "Mesh/ValidateQuadMesh.h"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace
{
/// Reads little-endian integers from the input; 0 past its end.
class Bytes
{
public:
  Bytes(const uint8_t* data, size_t size)
    : Data(data)
    , Size(size)
  {
  }
  bool atEnd() const { return this->Position >= this->Size; }
  unsigned byte() { return this->Position < this->Size ? this->Data[this->Position++] : 0u; }
  unsigned uint16()
  {
    const unsigned low = this->byte();
    return low | (this->byte() << 8);
  }

private:
  const uint8_t* Data;
  size_t Size;
  size_t Position = 0;
};

double coordinate(unsigned raw)
{
  const int value = static_cast<int>(raw) - (raw >= 32768u ? 65536 : 0);
  if (value == -32768)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (value == 32767)
  {
    return std::numeric_limits<double>::infinity();
  }
  return value / 64.0;
}

ql::PolygonMesh decode(Bytes& in, ql::ValidationOptions& options)
{
  const unsigned flags = in.byte();
  options.repairOrientation = (flags & 1u) != 0;
  options.dropUnusedPoints = (flags & 2u) != 0;
  options.degenerateFacesAreErrors = (flags & 4u) != 0;
  ql::PolygonMesh mesh;
  const unsigned points = in.uint16() % 1024u;
  for (unsigned i = 0; i < points && !in.atEnd(); ++i)
  {
    const double x = coordinate(in.uint16()), y = coordinate(in.uint16());
    mesh.points.emplace_back(x, y, coordinate(in.uint16()));
  }
  while (!in.atEnd() && mesh.polygons.size() < 4096)
  {
    std::vector<int> polygon(in.byte() % 16u);
    for (int& id : polygon)
    {
      id = static_cast<int>(in.uint16()) - 2;
    }
    mesh.polygons.push_back(std::move(polygon));
  }
  return mesh;
}

/// Builds the QuadMesh of `mesh` directly (not through toQuadMesh, which validates first).
bool builds(const ql::PolygonMesh& mesh, std::string& why)
{
  std::vector<std::array<ql::Vertex, 4>> faces;
  for (const std::vector<int>& polygon : mesh.polygons)
  {
    if (polygon.size() != 4)
    {
      why = "a polygon with " + std::to_string(polygon.size()) + " corners";
      return false;
    }
    faces.push_back({ polygon[0], polygon[1], polygon[2], polygon[3] });
  }
  try
  {
    const ql::QuadMesh quads(static_cast<int>(mesh.points.size()), std::move(faces));
    return true;
  }
  catch (const ql::InvalidMeshError& e)
  {
    why = e.what();
    return false;
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  Bytes in(data, size);
  ql::ValidationOptions options;
  const ql::PolygonMesh mesh = decode(in, options);
  const ql::ValidationReport report = ql::validateQuadMesh(mesh, options);
  if (report.faceValidity.size() != mesh.polygons.size())
  {
    qlfuzz::fail("faceValidity has " + std::to_string(report.faceValidity.size()) +
      " entries for " + std::to_string(mesh.polygons.size()) + " polygons");
  }
  for (const ql::ValidationProblem& problem : report.problems)
  {
    if (problem.message.empty())
    {
      qlfuzz::fail("a problem without a message");
    }
  }
  (void)report.summary();
  std::string why;
  const bool repairs = options.repairOrientation || options.dropUnusedPoints;
  if (report.isValid() && !builds(repairs ? report.repaired : mesh, why))
  {
    qlfuzz::fail("the validator accepts the mesh but QuadMesh rejects it: " + why);
  }
  return 0;
}
