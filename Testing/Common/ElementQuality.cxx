#include "ElementQuality.h"

#include <vtkCellArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkQuad.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace ql
{
namespace test
{

namespace
{
double percentile(std::vector<double> v, double q)
{
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(std::llround(q * double(v.size() - 1))))];
}
} // namespace

//------------------------------------------------------------------------------
QualityFigures measureQuality(const PolygonMesh& mesh)
{
  QualityFigures q;
  std::vector<double> sj, area, aspect;
  vtkNew<vtkQuad> quad;
  for (const auto& polygon : mesh.polygons)
  {
    if (polygon.size() != 4)
      continue;
    for (int k = 0; k < 4; ++k)
    {
      const Vec3& p = mesh.points[polygon[k]];
      quad->GetPoints()->SetPoint(k, p.x(), p.y(), p.z());
      quad->GetPointIds()->SetId(k, k);
    }
    sj.push_back(vtkMeshQuality::QuadScaledJacobian(quad));
    area.push_back(vtkMeshQuality::QuadArea(quad));
    aspect.push_back(vtkMeshQuality::QuadAspectRatio(quad));
  }
  q.quads = static_cast<long long>(sj.size());
  if (sj.empty())
    return q;
  q.minimumScaledJacobian = *std::min_element(sj.begin(), sj.end());
  long long poor = 0;
  for (const double s : sj)
  {
    q.inverted += s <= 0 ? 1 : 0;
    poor += s < 0.2 ? 1 : 0;
  }
  q.poorFraction = double(poor) / double(sj.size());
  q.areaSpread = percentile(area, 0.99) / percentile(area, 0.01);
  q.aspectRatioP99 = percentile(aspect, 0.99);
  return q;
}

//------------------------------------------------------------------------------
std::string describe(const QualityFigures& q)
{
  std::ostringstream out;
  out.precision(3);
  out << q.quads << " faces, SJ min " << q.minimumScaledJacobian << ", SJ<0.2 "
      << 100 * q.poorFraction << " %, area p99/p1 " << q.areaSpread << ", aspect p99 "
      << q.aspectRatioP99;
  return out.str();
}

} // namespace test
} // namespace ql
