#include "RemeshFigures.h"

#include "PipelineFigures.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace qlcli
{

namespace
{
namespace arrays = vtkQuadLayoutArrays;

const char* const measures[] = { arrays::ScaledJacobian,
  arrays::AspectRatio,
  arrays::Skew,
  arrays::Warpage,
  arrays::MinimumAngle,
  arrays::Area };
const char* const keys[] = { "scaled_jacobian",
  "aspect_ratio",
  "skew",
  "warpage",
  "minimum_angle_degrees",
  "area" };
const char* const statistics[] = { "min", "p1", "median", "p99", "max" };

vtkDataArray* statisticsOf(vtkPolyData* remeshed, const std::string& prefix, const char* measure)
{
  return remeshed->GetFieldData()->GetArray((prefix + measure + "ElementStatistics").c_str());
}

JsonObject qualityOf(vtkPolyData* remeshed, const std::string& prefix)
{
  JsonObject json;
  for (int m = 0; m < 6; ++m)
    if (vtkDataArray* a = statisticsOf(remeshed, prefix, measures[m]))
    {
      JsonObject stat;
      for (int k = 0; k < 5; ++k)
        stat.add(statistics[k], a->GetComponent(0, k));
      json.add(keys[m], stat);
    }
  json.add("inverted", field(remeshed, (prefix + arrays::NumberOfInvertedElements).c_str()));
  json.add("poor", field(remeshed, (prefix + arrays::NumberOfPoorElements).c_str()));
  return json;
}

std::string sizingOf(vtkPolyData* remeshed)
{
  vtkAbstractArray* a = remeshed->GetFieldData()->GetAbstractArray(arrays::SizingMode);
  return a && a->GetNumberOfValues() > 0 ? a->GetVariantValue(0).ToString() : std::string();
}
} // namespace

//------------------------------------------------------------------------------
JsonObject remeshFigures(vtkPolyData* remeshed)
{
  JsonObject json;
  json.add("sizing", sizingOf(remeshed));
  json.add("grid", field(remeshed, arrays::GridResolution));
  json.add("edge_length", realField(remeshed, arrays::TargetEdgeLength));
  json.add("target_faces", realField(remeshed, arrays::TargetFaces));
  json.add("chords", field(remeshed, arrays::NumberOfChords));
  json.add("smoothing_sweeps", field(remeshed, arrays::SmoothingSweeps));
  json.add("element_quality",
    JsonObject()
      .add("output", qualityOf(remeshed, ""))
      .add("input", qualityOf(remeshed, arrays::InputPrefix)));
  return json;
}

//------------------------------------------------------------------------------
RemeshGrade gradeRemesh(vtkPolyData* remeshed, long long inputFaces, double featureEdgesCut)
{
  RemeshGrade grade;
  grade.featureEdgesCut = featureEdgesCut;
  vtkDataArray* area = statisticsOf(remeshed, "", arrays::Area);
  vtkDataArray* inputArea = statisticsOf(remeshed, arrays::InputPrefix, arrays::Area);
  vtkDataArray* aspect = statisticsOf(remeshed, "", arrays::AspectRatio);
  vtkDataArray* inputAspect = statisticsOf(remeshed, arrays::InputPrefix, arrays::AspectRatio);
  const long long faces = remeshed->GetNumberOfPolys();
  if (!area || !inputArea || !aspect || !inputAspect || faces == 0 || inputFaces <= 0)
    return grade;
  std::ostringstream text;
  text << std::setprecision(3);
  // Each bound: its name, the figure, its allowance and the unit printed.
  const auto bound =
    [&grade, &text](
      const char* name, double figure, double allowance, const char* unit, bool missed)
  {
    text << (text.tellp() > 0 ? ", " : "") << name << " " << figure << " (" << allowance << unit
         << ")";
    if (!missed)
      return;
    grade.missed.push_back(name);
    grade.miss += std::log(figure / allowance);
  };
  const std::string input = arrays::InputPrefix;
  const double poor = double(field(remeshed, arrays::NumberOfPoorElements)) / double(faces);
  const double inputPoor =
    double(field(remeshed, (input + arrays::NumberOfPoorElements).c_str())) / double(inputFaces);
  bound("poor", 100 * poor, 100 * (inputPoor + 0.002), " %", poor > inputPoor + 0.002);
  const long long inverted = field(remeshed, arrays::NumberOfInvertedElements);
  const long long inputInverted =
    field(remeshed, (input + arrays::NumberOfInvertedElements).c_str());
  // Counted + 1 on both sides: one inverted element where the input has none is a miss by a
  // factor 2, one beyond the input's 3 (torus_f30000_s0) by 5 / 4.
  text << (text.tellp() > 0 ? ", " : "") << "inverted " << inverted << " (" << inputInverted << ")";
  if (inverted > 0 && inverted > inputInverted)
  {
    grade.missed.push_back("inverted");
    grade.miss += std::log(double(inverted + 1) / double(inputInverted + 1));
  }
  // p99 / p1 (components 3 and 1 of Minimum, P1, Median, P99, Maximum)
  const auto spread = [](vtkDataArray* a) { return a->GetComponent(0, 3) / a->GetComponent(0, 1); };
  const double areaBound = std::max(1.5 * spread(inputArea), 6.0);
  bound("area", spread(area), areaBound, "", spread(area) > areaBound);
  const double aspectBound = std::max(1.25 * inputAspect->GetComponent(0, 3), 2.5);
  bound("aspect",
    aspect->GetComponent(0, 3),
    aspectBound,
    "",
    aspect->GetComponent(0, 3) > aspectBound);
  grade.figures = text.str();
  return grade;
}

//------------------------------------------------------------------------------
bool RemeshGrade::betterThan(const RemeshGrade& other) const
{
  // (a relative tolerance: the same remesh made again grades the same, bit for bit, but a
  // figure within 0.1 % of another is no reason to give up glued creases)
  constexpr double same = 1e-3;
  if (miss < other.miss - same)
    return true;
  if (miss > other.miss + same)
    return false;
  return featureEdgesCut > other.featureEdgesCut;
}

//------------------------------------------------------------------------------
std::string RemeshGrade::describe() const
{
  std::ostringstream text;
  text << std::setprecision(3) << figures << "; ";
  if (missed.empty())
    text << "every bound met";
  else
    text << "bounds missed by a factor " << std::exp(miss) << " in all";
  text << ", " << std::llround(featureEdgesCut) << " feature edges glued";
  return text.str();
}

//------------------------------------------------------------------------------
void printElementQuality(vtkPolyData* remeshed, std::ostream& out)
{
  out << "element quality (Verdict), input -> output:\n";
  out << "  " << std::left << std::setw(22) << "measure";
  for (const char* s : statistics)
    out << std::setw(22) << s;
  out << "\n";
  const auto cell = [&](vtkDataArray* in, vtkDataArray* o, int k)
  {
    std::ostringstream text;
    text << std::setprecision(3) << (in ? in->GetComponent(0, k) : 0.0) << " -> "
         << (o ? o->GetComponent(0, k) : 0.0);
    out << std::setw(22) << text.str();
  };
  for (int m = 0; m < 6; ++m)
  {
    vtkDataArray* in = statisticsOf(remeshed, arrays::InputPrefix, measures[m]);
    vtkDataArray* o = statisticsOf(remeshed, "", measures[m]);
    if (!in && !o)
      continue;
    out << "  " << std::setw(22) << keys[m];
    for (int k = 0; k < 5; ++k)
      cell(in, o, k);
    out << "\n";
  }
  const std::string input = arrays::InputPrefix;
  out << "  " << std::setw(22) << "scaled Jacobian <= 0"
      << field(remeshed, (input + arrays::NumberOfInvertedElements).c_str()) << " -> "
      << field(remeshed, arrays::NumberOfInvertedElements) << "\n";
  out << "  " << std::setw(22) << "scaled Jacobian < 0.2"
      << field(remeshed, (input + arrays::NumberOfPoorElements).c_str()) << " -> "
      << field(remeshed, arrays::NumberOfPoorElements) << "\n";
}

} // namespace qlcli
