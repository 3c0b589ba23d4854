#include "vtkQuadElementQuality.h"

#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMath.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuad.h>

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

/// Index of the nearest-rank percentile q ∈ [0, 1] among n sorted values.
size_t percentileRank(size_t n, double q)
{
  return std::min(n - 1, static_cast<size_t>(std::llround(q * double(n - 1))));
}

/// Minimum, p1, median, p99 and maximum of `v` (reordered): the values a full sort gives at
/// those ranks, by selection in O(n) (sorting the input's million values per measure was most
/// of the quality report at 1 M quads, issue 12).
void orderStatistics(std::vector<double>& v, vtkQuadElementQuality::Summary& summary)
{
  const size_t n = v.size();
  const size_t ranks[3] = {
    percentileRank(n, 0.01), percentileRank(n, 0.5), percentileRank(n, 0.99)
  };
  double* const values[3] = { &summary.p1, &summary.median, &summary.p99 };
  auto first = v.begin();
  for (int k = 0; k < 3; ++k) // increasing ranks: each selection works right of the last
  {
    std::nth_element(first, v.begin() + ranks[k], v.end());
    *values[k] = v[ranks[k]];
    first = v.begin() + ranks[k];
  }
  summary.minimum = *std::min_element(v.begin(), v.end());
  summary.maximum = *std::max_element(v.begin(), v.end());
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
  std::vector<char> isQuad(cells, 0);
  for (size_t m = 0; m < names.size(); ++m)
  {
    columns[m]->SetName(names[m].c_str());
    columns[m]->SetNumberOfValues(cells);
  }
  Report report;
  // The measures read only the cell's four points: one vtkQuad refilled per cell, instead of
  // GetCell's generic cell (a visible share of the quality report at 1 M quads, issue 12).
  vtkNew<vtkQuad> cell;
  vtkNew<vtkIdList> ids;
  double point[3];
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const int type = mesh->GetCellType(c);
    mesh->GetCellPoints(c, ids);
    const bool quad = (type == VTK_QUAD || type == VTK_POLYGON) && ids->GetNumberOfIds() == 4;
    if (quad)
      for (int i = 0; i < 4; ++i)
      {
        mesh->GetPoint(ids->GetId(i), point);
        cell->GetPoints()->SetPoint(i, point);
      }
    for (size_t m = 0; m < names.size(); ++m)
    {
      const double value = quad ? measures[m](cell) : vtkMath::Nan();
      columns[m]->SetValue(c, value);
    }
    if (!quad)
      continue;
    isQuad[c] = 1;
    ++report.quads;
    const double sj = columns[0]->GetValue(c);
    report.inverted += sj <= 0 ? 1 : 0;
    report.poor += sj < arrays::PoorScaledJacobian ? 1 : 0;
  }
  std::vector<double> v; // one measure's quad values at a time (not six copies at once)
  v.reserve(report.quads);
  for (size_t m = 0; m < names.size(); ++m)
  {
    v.clear();
    for (vtkIdType c = 0; c < cells; ++c)
      if (isQuad[c])
        v.push_back(columns[m]->GetValue(c));
    mesh->GetCellData()->RemoveArray(names[m].c_str());
    mesh->GetCellData()->AddArray(columns[m]);
    Summary summary;
    summary.measure = names[m];
    if (!v.empty())
    {
      orderStatistics(v, summary);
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
