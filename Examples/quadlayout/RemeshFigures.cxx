#include "RemeshFigures.h"

#include "PipelineFigures.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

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
