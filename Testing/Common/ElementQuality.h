#ifndef QL_TEST_ELEMENT_QUALITY_H
#define QL_TEST_ELEMENT_QUALITY_H

#include "Mesh/PolygonMesh.h"

#include <string>

namespace ql
{
namespace test
{

/// The element-quality figures of issue 10's acceptance, measured with VTK's vtkMeshQuality
/// (Verdict) on the quads of `mesh`, independently of the remesher's own field data.
struct QualityFigures
{
  long long quads = 0;
  double minimumScaledJacobian = 0;
  long long inverted = 0;    ///< scaled Jacobian <= 0
  double poorFraction = 0;   ///< fraction with scaled Jacobian < 0.2
  double areaSpread = 0;     ///< area p99 / p1
  double aspectRatioP99 = 0; ///< aspect ratio p99
};

QualityFigures measureQuality(const PolygonMesh& mesh);

/// "faces, SJ min, SJ<0.2 %, area p99/p1, aspect p99" of one mesh, for the report tables.
std::string describe(const QualityFigures& q);

} // namespace test
} // namespace ql

#endif
