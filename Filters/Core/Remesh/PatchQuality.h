#ifndef QL_PATCH_QUALITY_H
#define QL_PATCH_QUALITY_H

#include "Mesh/PolygonMesh.h"

#include <vector>

namespace ql
{

/// Shape of one remeshed patch measured on the surface (issue "Layout and remesh").
struct PatchQuality
{
  double sideLengths[4] = { 0, 0, 0, 0 }; ///< along the patch boundary, corner to corner
  /// Longer pair of opposite sides over the shorter pair, >= 1; +infinity beyond
  /// largestAspectRatio (sides of zero length).
  double aspectRatio = 0;
  double minimumCornerAngle = 0, maximumCornerAngle = 0, meanCornerAngle = 0; ///< degrees
  bool measured = false; ///< false when the patch is not a disk with 4 corners
};

/// Patch aspect ratios above this are reported as +infinity (PatchQuality::aspectRatio).
constexpr double largestAspectRatio = 1e150;

/// Minimum, maximum and mean of a quantity over the measured patches.
struct QualitySummary
{
  double minimum = 0, maximum = 0, mean = 0;
};

/// Measures every patch of a remeshed mesh whose faces are labelled by `patchOfFace` (ids
/// 0..numberOfPatches-1, -1 for faces to ignore): corners are the patch's vertices used by one
/// face of the patch, sides are the boundary paths between them, corner angles are the angles
/// between the two boundary edges at each corner. Cost: O(faces).
std::vector<PatchQuality> measurePatches(const PolygonMesh& mesh,
  const std::vector<int>& patchOfFace,
  int numberOfPatches);

/// Summaries of aspect ratio and of corner angles (all corners) over measured patches.
void summarisePatches(const std::vector<PatchQuality>& patches,
  QualitySummary& aspectRatio,
  QualitySummary& cornerAngle);

} // namespace ql

#endif
