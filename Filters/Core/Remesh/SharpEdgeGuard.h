#ifndef QL_SHARP_EDGE_GUARD_H
#define QL_SHARP_EDGE_GUARD_H

#include "Mesh/PolygonMesh.h"

#include <array>
#include <vector>

namespace ql
{

/// An edge between two quads (`faces`) whose points `a` < `b` do not move.
struct StayingEdge
{
  int a = -1, b = -1;
  int faces[2] = { -1, -1 };
};

/// The edges of `quads` between two points that stay (`movable` 0) and have exactly two faces
/// (a boundary or non-manifold edge has no dihedral angle to keep), in increasing (a, b) order.
/// Cost: O(F log F).
std::vector<StayingEdge> stayingEdges(const std::vector<std::array<int, 4>>& quads,
  const std::vector<char>& movable);

/// The sharp edges a smoothing must keep sharp (DESIGN §8): the edges of a quad mesh between two
/// points that stay (`movable` 0: the glue's curve points), whose dihedral angle (between the
/// normals of their two quads, each the cross product of its diagonals, as sharp_edges_kept.py
/// measures it) is above `degrees` when the guard is built. Each must stay at or above
/// min(its starting angle, degrees + margin): a crease just above the angle may not fall below
/// it, and the others keep a margin for the rounding of the written coordinates. The quads along
/// a crease can then be smoothed like the others instead of staying as placed (whose elements,
/// sized by the input's curve vertices, made suzanne_noeyes_f2000_s0's largest and smallest).
/// Only the faces beside a guarded edge have guarded edges; the two faces of one are partners.
class SharpEdgeGuard
{
public:
  /// No guarded edge.
  SharpEdgeGuard() = default;

  /// Finds the guarded edges of `quads` at `points`. degrees <= 0: none. Cost: O(F log F).
  SharpEdgeGuard(const std::vector<std::array<int, 4>>& quads,
    const std::vector<Vec3>& points,
    const std::vector<char>& movable,
    double degrees,
    double margin = 1.0);

  bool empty() const { return edges_.empty(); }
  int numberOfEdges() const { return static_cast<int>(edges_.size()); }

  /// Whether every guarded edge of face f is at or above its bound at `points`.
  bool holds(int f,
    const std::vector<std::array<int, 4>>& quads,
    const std::vector<Vec3>& points) const;

  /// The faces across the guarded edges of face f: [partners(f), partnersEnd(f)). Moving a point
  /// of f changes the angle of those edges, which also depends on the partners' points.
  const int* partners(int f) const { return partner_.data() + first_[f]; }
  const int* partnersEnd(int f) const { return partner_.data() + first_[f + 1]; }

  /// The dihedral angle (degrees) between quads f and g at `points`; 0 when one is degenerate
  /// (as atan2(0, 0) gives in sharp_edges_kept.py).
  static double dihedralDegrees(const std::array<int, 4>& f,
    const std::array<int, 4>& g,
    const std::vector<Vec3>& points);

private:
  struct Edge
  {
    int faces[2] = { -1, -1 };
    double bound = 0; ///< degrees
  };
  std::vector<Edge> edges_;
  std::vector<int> first_;   ///< CSR per face into edgeOf_ / partner_
  std::vector<int> edgeOf_;  ///< guarded edges of each face
  std::vector<int> partner_; ///< the face across each of them
};

} // namespace ql

#endif
