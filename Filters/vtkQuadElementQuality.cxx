#include "vtkQuadElementQuality.h"

#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkMath.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace
{
namespace arrays = vtkQuadLayoutArrays;

using QuadMeasure = double (*)(vtkCell*);

const QuadMeasure measures[] = { &vtkMeshQuality::QuadScaledJacobian,
  &vtkMeshQuality::QuadAspectRatio,
  &vtkMeshQuality::QuadSkew,
  &vtkMeshQuality::QuadWarpage,
  &vtkMeshQuality::QuadMinAngle,
  &vtkMeshQuality::QuadArea };

/// Nearest-rank percentile q ∈ [0, 1] of sorted values.
double percentile(const std::vector<double>& sorted, double q)
{
  const size_t n = sorted.size();
  return sorted[std::min(n - 1, static_cast<size_t>(std::llround(q * double(n - 1))))];
}
} // namespace

//------------------------------------------------------------------------------
const std::vector<std::string>& vtkQuadElementQuality::MeasureNames()
{
  static const std::vector<std::string> names = { arrays::ScaledJacobian,
    arrays::AspectRatio,
    arrays::Skew,
    arrays::Warpage,
    arrays::MinimumAngle,
    arrays::Area };
  return names;
}

//------------------------------------------------------------------------------
vtkQuadElementQuality::Report vtkQuadElementQuality::Measure(vtkPolyData* mesh)
{
  const std::vector<std::string>& names = MeasureNames();
  const vtkIdType cells = mesh->GetNumberOfCells();
  std::vector<vtkNew<vtkDoubleArray>> columns(names.size());
  std::vector<std::vector<double>> values(names.size());
  for (size_t m = 0; m < names.size(); ++m)
  {
    columns[m]->SetName(names[m].c_str());
    columns[m]->SetNumberOfValues(cells);
  }
  Report report;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    mesh->GetCell(c, cell);
    const bool quad = cell->GetCellType() == VTK_QUAD ||
      (cell->GetCellType() == VTK_POLYGON && cell->GetNumberOfPoints() == 4);
    for (size_t m = 0; m < names.size(); ++m)
    {
      const double value = quad ? measures[m](cell->GetRepresentativeCell()) : vtkMath::Nan();
      columns[m]->SetValue(c, value);
      if (quad)
        values[m].push_back(value);
    }
    if (!quad)
      continue;
    ++report.quads;
    const double sj = columns[0]->GetValue(c);
    report.inverted += sj <= 0 ? 1 : 0;
    report.poor += sj < 0.2 ? 1 : 0;
  }
  for (size_t m = 0; m < names.size(); ++m)
  {
    mesh->GetCellData()->RemoveArray(names[m].c_str());
    mesh->GetCellData()->AddArray(columns[m]);
    Summary summary;
    summary.measure = names[m];
    std::vector<double>& v = values[m];
    if (!v.empty())
    {
      std::sort(v.begin(), v.end());
      summary.minimum = v.front();
      summary.p1 = percentile(v, 0.01);
      summary.median = percentile(v, 0.5);
      summary.p99 = percentile(v, 0.99);
      summary.maximum = v.back();
    }
    report.measures.push_back(summary);
  }
  return report;
}

//------------------------------------------------------------------------------
void vtkQuadElementQuality::AddToFieldData(vtkFieldData* fields,
  const Report& report,
  const std::string& prefix)
{
  for (const Summary& s : report.measures)
  {
    // "Element" keeps them apart from the per-patch AspectRatioStatistics of the layout.
    const std::string name = prefix + s.measure + "ElementStatistics";
    auto array = vtkQuadLayoutFieldData::Named<vtkDoubleArray>(name.c_str(), 5, 1);
    const char* components[5] = { "Minimum", "P1", "Median", "P99", "Maximum" };
    for (int k = 0; k < 5; ++k)
      array->SetComponentName(k, components[k]);
    const double tuple[5] = { s.minimum, s.p1, s.median, s.p99, s.maximum };
    array->SetTypedTuple(0, tuple);
    fields->RemoveArray(name.c_str());
    fields->AddArray(array);
  }
  vtkQuadLayoutFieldData::AddInt(
    fields, (prefix + arrays::NumberOfInvertedElements).c_str(), report.inverted);
  vtkQuadLayoutFieldData::AddInt(
    fields, (prefix + arrays::NumberOfPoorElements).c_str(), report.poor);
}
