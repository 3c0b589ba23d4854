// Nastran bulk data (.bdf), written directly. Gmsh 4.8's BDF writer (checked on Debian's
// libgmsh 4.8.4) does not serve: its GRID coordinates keep 7 significant digits in small and
// free field and 9 in large field, it has no named or node sets (the PID is the elementary or
// first physical tag), and boundary line elements come out as CBAR without property.
#include "vtkQuadMeshFEMExport.h"
#include "vtkQuadMeshFEMModel.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
/// "1.2500" -> "1.25", "3.000" -> "3.": the zeros after the last significant decimal.
std::string TrimZeros(std::string text)
{
  if (text.find('.') != std::string::npos)
    while (text.back() == '0')
      text.pop_back();
  return text;
}

/// Nastran's reading of a real field: "1.5-3" means 1.5E-3.
double ParseNastranReal(const std::string& field)
{
  std::string text = field;
  const std::size_t sign = text.find_last_of("+-");
  if (sign != std::string::npos && sign > 0 && text[sign - 1] != 'E')
    text.insert(sign, "E");
  return std::strtod(text.c_str(), nullptr);
}

/// `value` in at most `width` characters, the more precise of fixed notation without the
/// leading zero ("-.0123", "123.456") and a mantissa with Nastran's E-less exponent
/// ("-1.2345-7"), each with as many digits as fit (the shorter on a tie). Always has a decimal
/// point, as Nastran wants of a real.
std::string NastranReal(double value, int width)
{
  if (value == 0.0)
    return "0.";
  char buffer[400]; // %f of the largest double has 309 digits
  std::string fixed;
  for (int decimals = width; decimals >= 0 && fixed.empty(); --decimals)
  {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string text = buffer;
    if (text.find('.') == std::string::npos)
      text += ".";
    if (text.rfind("0.", 0) == 0)
      text.erase(0, 1);
    else if (text.rfind("-0.", 0) == 0)
      text.erase(1, 1);
    if (static_cast<int>(text.size()) <= width)
      fixed = TrimZeros(text);
  }
  std::string exponential;
  for (int digits = width; digits >= 1 && exponential.empty(); --digits)
  {
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value); // d.ddde+XX
    const std::string text = buffer;
    const std::size_t e = text.find('e');
    const int exponent = std::atoi(text.c_str() + e + 1);
    std::string mantissa = text.substr(0, e);
    if (mantissa.find('.') == std::string::npos)
      mantissa += ".";
    mantissa = TrimZeros(mantissa);
    const std::string candidate =
      mantissa + (exponent < 0 ? "-" : "+") + std::to_string(std::abs(exponent));
    if (static_cast<int>(candidate.size()) <= width)
      exponential = candidate;
  }
  if (fixed.empty() || fixed == "." || fixed == "-.")
    return exponential;
  const double fixedError = std::fabs(ParseNastranReal(fixed) - value);
  const double exponentialError = std::fabs(ParseNastranReal(exponential) - value);
  if (fixedError < exponentialError)
    return fixed;
  if (exponentialError < fixedError)
    return exponential;
  return fixed.size() <= exponential.size() ? fixed : exponential;
}

/// One small-field card: the name, then 8-character fields, 8 per line, continuation lines
/// starting with "+" (fields 10 left blank: Nastran's automatic continuation).
void WriteCard(FILE* out, const char* name, const std::vector<std::string>& fields)
{
  std::fprintf(out, "%-8s", name);
  for (std::size_t i = 0; i < fields.size(); ++i)
  {
    if (i > 0 && i % 8 == 0)
      std::fprintf(out, "\n%-8s", "+");
    std::fprintf(out, "%8s", fields[i].c_str());
  }
  std::fprintf(out, "\n");
}

void WriteGrids(FILE* out, const vtkQuadMeshFEMModel& model)
{
  // GRID* ID CP X1 X2 / * X3: large field, 16 characters per real.
  for (std::size_t i = 0; i < model.Points.size(); ++i)
  {
    const auto& p = model.Points[i];
    std::fprintf(out,
      "GRID*   %16zu%16s%16s%16s\n*       %16s\n",
      i + 1,
      "",
      NastranReal(p[0], 16).c_str(),
      NastranReal(p[1], 16).c_str(),
      NastranReal(p[2], 16).c_str());
  }
}

void WriteSets(FILE* out, const vtkQuadMeshFEMModel& model)
{
  for (std::size_t l = 0; l < model.BoundaryLoops.size(); ++l)
  {
    std::fprintf(out,
      "$ %s: grid points of boundary loop %zu\n",
      vtkQuadMeshFEMModel::BoundarySetName(static_cast<int>(l)).c_str(),
      l);
    std::vector<std::string> fields{ std::to_string(l + 1) };
    for (const vtkIdType p : model.BoundaryLoops[l])
      fields.push_back(std::to_string(p + 1));
    WriteCard(out, "SET1", fields);
  }
  std::fprintf(out, "$ %s: every CQUAD4\n", vtkQuadMeshFEMModel::AllElementsSetName());
  WriteCard(out,
    "SET1",
    { std::to_string(model.BoundaryLoops.size() + 1),
      "1",
      "THRU",
      std::to_string(model.Quads.size()) });
}

void WriteProperties(FILE* out, const vtkQuadMeshFEMModel& model, double thickness)
{
  const std::string t = NastranReal(thickness, 8);
  for (const int patch : model.PatchIds)
  {
    std::fprintf(out, "$ %s\n", vtkQuadMeshFEMModel::PatchSetName(patch).c_str());
    // PID MID1 T MID2 12I/T^3 MID3: membrane, bending and transverse shear of material 1.
    WriteCard(out, "PSHELL", { std::to_string(patch + 1), "1", t, "1", "", "1" });
  }
  std::fprintf(out,
    "$ %s: a placeholder, not a material.\n$ Replace it (and E = 1, NU = 0.3) before any "
    "analysis.\n",
    vtkQuadMeshFEMModel::PlaceholderMaterialName());
  WriteCard(out, "MAT1", { "1", "1.", "", ".3" });
}
} // namespace

bool vtkQuadMeshWriteNastran(const vtkQuadMeshFEMModel& model,
  double thickness,
  const std::string& path,
  std::string& error)
{
  if (model.Points.size() > 99999999 || model.Quads.size() > 99999999 ||
    model.PatchIds.back() >= 99999999)
  {
    error =
      "more than 99999999 grid points, elements or patches do not fit Nastran's 8-character fields";
    return false;
  }
  return vtkQuadMeshWriteTextFile(path,
    error,
    [&](FILE* f)
    {
      std::fprintf(f,
        "$ QuadLayout remeshed quad surface: CQUAD4 shells, length unit of the input mesh.\n"
        "$ Element sets: PID = patch id + 1 (PATCH_<id>, named below); SET1 %zu = %s.\n"
        "$ Node sets: SET1 l + 1 = BOUNDARY_<l>, the grid points of boundary loop l (%zu loops).\n",
        model.BoundaryLoops.size() + 1,
        vtkQuadMeshFEMModel::AllElementsSetName(),
        model.BoundaryLoops.size());
      for (std::size_t k = 0; k < model.PatchIds.size(); ++k)
        std::fprintf(f,
          "$ PID %d = %s (%zu elements)\n",
          model.PatchIds[k] + 1,
          vtkQuadMeshFEMModel::PatchSetName(model.PatchIds[k]).c_str(),
          model.PatchMembers[k].size());
      WriteGrids(f, model);
      for (std::size_t e = 0; e < model.Quads.size(); ++e)
      {
        const auto& q = model.Quads[e];
        WriteCard(f,
          "CQUAD4",
          { std::to_string(e + 1),
            std::to_string(model.PatchOfQuad[e] + 1),
            std::to_string(q[0] + 1),
            std::to_string(q[1] + 1),
            std::to_string(q[2] + 1),
            std::to_string(q[3] + 1) });
      }
      WriteSets(f, model);
      if (thickness > 0.0)
        WriteProperties(f, model, thickness);
      std::fprintf(f, "ENDDATA\n");
    });
}
