// Abaqus .inp, written directly. Gmsh 4.8's INP writer (checked on Debian's libgmsh 4.8.4)
// does not serve: it writes quads as CPS4 (plane-stress continuum, refused in a 3D model)
// rather than shells; a node set needs a physical group, and one on curves also writes T3D2
// truss elements without section; it prints coordinates with 14 significant digits.
#include "vtkQuadMeshFEMExport.h"
#include "vtkQuadMeshFEMModel.h"

#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
/// The shortest text that reads back as exactly `value` (so coordinates survive bit for bit).
std::string ShortestReal(double value)
{
  if (value == 0.0)
    return "0."; // -0 too
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos)
    text += "."; // Abaqus reads "3" as well, but "3." says it is a real
  return text;
}

/// An *ELSET or *NSET data block: 1-based ids, 16 per line (Abaqus' limit for set data lines).
template<typename Ids>
void WriteSet(FILE* out, const char* keyword, const std::string& name, const Ids& ids)
{
  std::fprintf(out, "*%s, %s=%s\n", keyword, keyword, name.c_str());
  for (std::size_t i = 0; i < ids.size(); ++i)
    std::fprintf(out,
      "%lld%s",
      static_cast<long long>(ids[i]) + 1,
      (i + 1) % 16 == 0 || i + 1 == ids.size() ? "\n" : ", ");
}
} // namespace

bool vtkQuadMeshWriteAbaqus(const vtkQuadMeshFEMModel& model,
  double thickness,
  const std::string& path,
  std::string& error)
{
  return vtkQuadMeshWriteTextFile(path,
    error,
    [&](FILE* f)
    {
      std::fprintf(f,
        "*HEADING\nQuadLayout remeshed quad surface: S4R shells, length unit of the input mesh\n"
        "** Element sets: %s and PATCH_<id> (one per layout patch); node sets: BOUNDARY_<l> (one "
        "per boundary loop).\n",
        vtkQuadMeshFEMModel::AllElementsSetName());
      std::fprintf(f, "*NODE\n");
      for (std::size_t i = 0; i < model.Points.size(); ++i)
      {
        const auto& p = model.Points[i];
        std::fprintf(f,
          "%zu, %s, %s, %s\n",
          i + 1,
          ShortestReal(p[0]).c_str(),
          ShortestReal(p[1]).c_str(),
          ShortestReal(p[2]).c_str());
      }
      std::fprintf(f, "*ELEMENT, TYPE=S4R, ELSET=%s\n", vtkQuadMeshFEMModel::AllElementsSetName());
      for (std::size_t e = 0; e < model.Quads.size(); ++e)
      {
        const auto& q = model.Quads[e];
        std::fprintf(f,
          "%zu, %lld, %lld, %lld, %lld\n",
          e + 1,
          static_cast<long long>(q[0]) + 1,
          static_cast<long long>(q[1]) + 1,
          static_cast<long long>(q[2]) + 1,
          static_cast<long long>(q[3]) + 1);
      }
      for (std::size_t k = 0; k < model.PatchIds.size(); ++k)
        WriteSet(
          f, "ELSET", vtkQuadMeshFEMModel::PatchSetName(model.PatchIds[k]), model.PatchMembers[k]);
      for (std::size_t l = 0; l < model.BoundaryLoops.size(); ++l)
        WriteSet(f,
          "NSET",
          vtkQuadMeshFEMModel::BoundarySetName(static_cast<int>(l)),
          model.BoundaryLoops[l]);
      if (thickness > 0.0)
      {
        const char* material = vtkQuadMeshFEMModel::PlaceholderMaterialName();
        std::fprintf(f,
          "** Shell thickness in the input's length unit. %s is a placeholder, not a material:\n"
          "** replace it (and its E = 1, nu = 0.3) before any analysis.\n"
          "*SHELL SECTION, ELSET=%s, MATERIAL=%s\n%s\n*MATERIAL, NAME=%s\n*ELASTIC\n1., 0.3\n",
          material,
          vtkQuadMeshFEMModel::AllElementsSetName(),
          material,
          ShortestReal(thickness).c_str(),
          material);
      }
    });
}
