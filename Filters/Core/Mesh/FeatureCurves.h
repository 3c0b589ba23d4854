#ifndef QL_FEATURE_CURVES_H
#define QL_FEATURE_CURVES_H

#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace ql
{

/// Thrown by findFeatureCurves when a user-given feature edge is not an edge of the mesh; the
/// message names the edge's index in the list and its two points.
class InvalidFeatureEdgeError : public std::runtime_error
{
public:
  InvalidFeatureEdgeError(const std::string& message, int edgeIndex)
    : std::runtime_error(message)
    , edgeIndex_(edgeIndex)
  {
  }
  /// The index of the offending pair in FeatureOptions::userEdges.
  int edgeIndex() const { return edgeIndex_; }

private:
  int edgeIndex_;
};

/// Options of findFeatureCurves (DESIGN §8).
struct FeatureOptions
{
  /// An interior edge is a feature edge when the angle between the normals of its two faces
  /// exceeds this (degrees, strictly). 0 (or less) turns the dihedral test off.
  double featureAngleDegrees = 35.0;
  /// A curve vertex whose two curve edges turn by more than this (degrees, the angle between
  /// the incoming and the outgoing edge direction) is a corner even when the faces on both
  /// sides would stay regular after the cut.
  double cornerAngleDegrees = 35.0;
  /// Feature edges given by the user as point pairs (in either order), added to the detected
  /// ones. Pairs on the mesh boundary are already boundaries and are skipped; a pair that is
  /// no edge of the mesh is an error.
  std::vector<std::array<Vertex, 2>> userEdges;
  /// Edges (point pairs, either order) that are no feature edges whatever the angle or the
  /// user says: the curves a glue could not count (run leaves them uncut and tries again).
  /// Pairs that are no feature edge are ignored.
  std::vector<std::array<Vertex, 2>> excludedEdges;
};

/// One feature curve: a maximal chain of feature edges between corners, or a closed loop
/// without corner.
struct FeatureCurve
{
  /// The curve's points in order; an open curve starts and ends at a corner (the two may be
  /// the same vertex); a closed one does not repeat its first point at the end.
  std::vector<Vertex> vertices;
  /// halfedges[i] runs from vertices[i] to vertices[i + 1] (cyclically when closed); its face
  /// is on the curve's left.
  std::vector<Halfedge> halfedges;
  bool closed = false;
};

/// Everything findFeatureCurves found.
struct FeatureCurves
{
  std::vector<char> isFeatureHalfedge; ///< per halfedge; both halves of a feature edge are set
  std::vector<int> curveOfHalfedge;    ///< per halfedge, the curve id or -1
  std::vector<char> isCorner;          ///< per vertex
  std::vector<FeatureCurve> curves;    ///< deterministic order (by first corner, then CCW)
  int numberOfFeatureEdges = 0;
  int numberOfCorners = 0;
  int numberOfSkippedUserEdges = 0; ///< user pairs on the boundary (already boundaries)
};

/// Degrees per radian, 180/π (M_PI is not standard C++).
constexpr double degreesPerRadian = 57.29577951308232;

/// The angle (degrees) between two vectors, by atan2(|a×b|, a·b): accurate near 0° and 180°,
/// where acos is not. 0 when either is zero.
double angleDegrees(const Vec3& a, const Vec3& b);

/// The normal of quad `q` of `points`, not normalised: the cross product of its diagonals
/// (q[2] - q[0]) × (q[3] - q[1]), twice its area vector for a planar quad.
Vec3 quadNormal(const std::array<Vertex, 4>& q, const std::vector<Vec3>& points);

/// quadNormal of face f of `mesh`.
inline Vec3 quadNormal(const QuadMesh& mesh, const std::vector<Vec3>& points, Face f)
{
  return quadNormal(mesh.face(f), points);
}

/// The angle (degrees) between the normals of the two faces of the interior edge of `h` (a
/// quad's normal is the cross product of its diagonals); 0 for a boundary halfedge or a face
/// of zero area.
double dihedralAngleDegrees(const QuadMesh& mesh, const std::vector<Vec3>& points, Halfedge h);

/// Finds the feature edges (dihedral angle or user list), their corners and chains them into
/// curves (DESIGN §8). A vertex is a corner when it is a dangling curve end (one feature edge),
/// a junction (three or more), a curve end on the mesh boundary, or a curve vertex where the
/// curve turns: combinatorially (the faces on one side of the curve are not exactly 2, so the
/// vertex would be a boundary singularity of the cut mesh) or geometrically (more than
/// cornerAngleDegrees). Throws InvalidFeatureEdgeError for a user pair that is not an edge.
/// Cost: O(E log E) with user edges, O(E) otherwise.
FeatureCurves findFeatureCurves(const QuadMesh& mesh,
  const std::vector<Vec3>& points,
  const FeatureOptions& options = {});

} // namespace ql

#endif
