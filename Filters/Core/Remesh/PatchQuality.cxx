#include "Remesh/PatchQuality.h"

#include "Mesh/FeatureCurves.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace ql
{

namespace
{
/// Directed boundary edges of one patch, keyed by tail.
struct PatchBoundary
{
  std::map<int, int> nextOnBoundary; ///< tail -> tip of the boundary edge leaving it
  std::map<int, int> facesAtVertex;  ///< vertex -> number of the patch's faces using it
};
} // namespace

//------------------------------------------------------------------------------
std::vector<PatchQuality> measurePatches(const PolygonMesh& mesh,
  const std::vector<int>& patchOfFace,
  int numberOfPatches)
{
  std::vector<PatchBoundary> boundaries(numberOfPatches);
  std::vector<std::map<std::pair<int, int>, int>> directed(numberOfPatches);
  for (size_t f = 0; f < mesh.polygons.size(); ++f)
  {
    const int p = patchOfFace[f];
    if (p < 0)
      continue;
    const auto& q = mesh.polygons[f];
    for (size_t i = 0; i < q.size(); ++i)
    {
      ++boundaries[p].facesAtVertex[q[i]];
      ++directed[p][{ q[i], q[(i + 1) % q.size()] }];
    }
  }
  std::vector<PatchQuality> result(numberOfPatches);
  for (int p = 0; p < numberOfPatches; ++p)
  {
    for (const auto& [edge, count] : directed[p])
      if (!directed[p].count({ edge.second, edge.first }))
        boundaries[p].nextOnBoundary[edge.first] = edge.second;
    std::vector<int> corners;
    for (const auto& [v, count] : boundaries[p].facesAtVertex)
      if (count == 1)
        corners.push_back(v);
    if (corners.size() != 4 || boundaries[p].nextOnBoundary.empty())
      continue;
    // Walk the boundary once from the first corner; sides end at corners.
    PatchQuality& quality = result[p];
    const auto& next = boundaries[p].nextOnBoundary;
    const auto isCorner = [&](int v) { return boundaries[p].facesAtVertex.at(v) == 1; };
    const auto previousOf = [&](int v)
    {
      for (const auto& [tail, tip] : next)
        if (tip == v)
          return tail;
      return -1;
    };
    int side = -1, v = corners[0];
    const size_t steps = next.size();
    double angleSum = 0;
    quality.minimumCornerAngle = std::numeric_limits<double>::max();
    bool closed = false;
    for (size_t k = 0; k <= steps; ++k)
    {
      if (isCorner(v))
      {
        if (side == 3)
        {
          closed = v == corners[0];
          break;
        }
        ++side;
        const int before = previousOf(v), after = next.at(v);
        if (before < 0)
          break;
        const Vec3 a = mesh.points[before] - mesh.points[v],
                   b = mesh.points[after] - mesh.points[v];
        // Not angleDegrees, which is 0 at a zero-length side: atan2 gives 180° there
        // (suzanne_subdiv_f2000_s0's largest corner angle).
        const double angle = std::atan2(a.cross(b).norm(), a.dot(b)) * degreesPerRadian;
        quality.minimumCornerAngle = std::min(quality.minimumCornerAngle, angle);
        quality.maximumCornerAngle = std::max(quality.maximumCornerAngle, angle);
        angleSum += angle;
      }
      const auto it = next.find(v);
      if (it == next.end())
        break;
      quality.sideLengths[side] += (mesh.points[it->second] - mesh.points[v]).norm();
      v = it->second;
    }
    if (!closed)
      continue;
    quality.meanCornerAngle = angleSum / 4;
    const double a = quality.sideLengths[0] + quality.sideLengths[2];
    const double b = quality.sideLengths[1] + quality.sideLengths[3];
    // A pair of sides of (next to) zero length, as coincident input points make, is reported
    // as infinite, not as a ratio near 1e300: VTK's ranges skip infinities, while a finite
    // figure beyond ~1e154 overflows the norms the XML writer computes, which made it write
    // the .vtp appended (suzanne_subdiv_f8000_s0 with pair removal: 1.5e299), unreadable by
    // ParaView 9.2 with Debian's updated expat (vtkQuadMeshWriter).
    const double ratio = std::max(a, b) / std::min(a, b);
    quality.aspectRatio =
      ratio <= largestAspectRatio ? ratio : std::numeric_limits<double>::infinity();
    quality.measured = true;
  }
  return result;
}

//------------------------------------------------------------------------------
void summarisePatches(const std::vector<PatchQuality>& patches,
  QualitySummary& aspectRatio,
  QualitySummary& cornerAngle)
{
  aspectRatio = cornerAngle = QualitySummary();
  int count = 0;
  for (const PatchQuality& q : patches)
  {
    if (!q.measured)
      continue;
    if (count == 0)
    {
      aspectRatio.minimum = aspectRatio.maximum = q.aspectRatio;
      cornerAngle.minimum = q.minimumCornerAngle;
      cornerAngle.maximum = q.maximumCornerAngle;
    }
    aspectRatio.minimum = std::min(aspectRatio.minimum, q.aspectRatio);
    aspectRatio.maximum = std::max(aspectRatio.maximum, q.aspectRatio);
    cornerAngle.minimum = std::min(cornerAngle.minimum, q.minimumCornerAngle);
    cornerAngle.maximum = std::max(cornerAngle.maximum, q.maximumCornerAngle);
    aspectRatio.mean += q.aspectRatio;
    cornerAngle.mean += q.meanCornerAngle;
    ++count;
  }
  if (count > 0)
  {
    aspectRatio.mean /= count;
    cornerAngle.mean /= count;
  }
}

} // namespace ql
