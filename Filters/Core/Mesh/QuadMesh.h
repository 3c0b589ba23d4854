#ifndef QL_QUAD_MESH_H
#define QL_QUAD_MESH_H

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ql
{

/// Index handles (DESIGN §2). Plain integers so that per-element data is a std::vector.
using Vertex = int;
using Halfedge = int;
using Face = int;
constexpr int invalidIndex = -1;

/// Thrown by toQuadMesh (with the first problems of validateQuadMesh) and by QuadMesh's
/// constructor (with the first problem it meets) when the faces are not a valid quad mesh.
class InvalidMeshError : public std::runtime_error
{
public:
  /// `problems`: one line per problem, each indented by two spaces (ValidationReport::summary).
  explicit InvalidMeshError(const std::string& problems)
    : std::runtime_error("not a valid quad mesh:\n" + problems)
    , problems_(problems)
  {
  }
  /// The problem lines alone, for a message with its own first line.
  const std::string& problems() const { return problems_; }

private:
  std::string problems_;
};

/// Connectivity of a pure-quad, edge- and vertex-manifold, consistently oriented surface,
/// possibly with boundary (DESIGN §2). Halfedge h = 4f + i runs from corner i to corner i+1 of
/// face f, so next, prev and face are arithmetic and only `opposite` is stored. Positions and
/// all other per-element data live outside, in std::vector indexed by the handles.
class QuadMesh
{
public:
  QuadMesh() = default;

  /// Builds the connectivity. Vertices that no face uses are allowed (valence 0, never
  /// singular). Throws InvalidMeshError naming the face, edge or vertex on non-manifold,
  /// inconsistently oriented or degenerate (repeated vertex) input, or an index out of range.
  /// Cost: O(F log F).
  QuadMesh(int numberOfVertices, std::vector<std::array<Vertex, 4>> faces);

  int numberOfVertices() const { return static_cast<int>(valence_.size()); }
  int numberOfFaces() const { return static_cast<int>(faces_.size()); }
  int numberOfHalfedges() const { return 4 * numberOfFaces(); }
  /// Number of undirected edges: interior edges once, boundary edges once.
  int numberOfEdges() const { return numberOfEdges_; }

  const std::array<Vertex, 4>& face(Face f) const { return faces_[f]; }
  const std::vector<std::array<Vertex, 4>>& faces() const { return faces_; }

  static Face faceOf(Halfedge h) { return h >> 2; }
  static int cornerOf(Halfedge h) { return h & 3; }
  static Halfedge halfedge(Face f, int corner) { return 4 * f + (corner & 3); }
  static Halfedge next(Halfedge h) { return (h & ~3) | ((h + 1) & 3); }
  static Halfedge prev(Halfedge h) { return (h & ~3) | ((h + 3) & 3); }
  /// The halfedge running the other way along the same edge, or invalidIndex on the boundary.
  Halfedge opposite(Halfedge h) const { return opposite_[h]; }
  bool isBoundaryHalfedge(Halfedge h) const { return opposite_[h] == invalidIndex; }

  Vertex tail(Halfedge h) const { return faces_[faceOf(h)][cornerOf(h)]; }
  Vertex tip(Halfedge h) const { return faces_[faceOf(h)][(cornerOf(h) + 1) & 3]; }

  /// Number of incident faces (DESIGN §2).
  int valence(Vertex v) const { return valence_[v]; }
  bool isBoundaryVertex(Vertex v) const { return isBoundaryVertex_[v]; }
  /// Interior with valence != 4, or boundary with valence != 2 (DESIGN §2).
  bool isSingular(Vertex v) const
  {
    if (valence_[v] == 0)
      return false;
    return isBoundaryVertex_[v] ? valence_[v] != 2 : valence_[v] != 4;
  }
  bool isRegularInterior(Vertex v) const { return !isBoundaryVertex_[v] && valence_[v] == 4; }

  /// σ(g) = opposite(prev(g)): the next outgoing halfedge counter-clockwise around tail(g), or
  /// invalidIndex when prev(g) is a boundary halfedge (DESIGN §2).
  Halfedge nextOutgoingCcw(Halfedge g) const { return opposite_[prev(g)]; }
  /// σ⁻¹(g) = next(opposite(g)): the next outgoing halfedge clockwise, or invalidIndex.
  Halfedge nextOutgoingCw(Halfedge g) const
  {
    const Halfedge o = opposite_[g];
    return o == invalidIndex ? invalidIndex : next(o);
  }
  /// β(h) = next(opposite(next(h))): the straight continuation through the regular interior
  /// vertex tip(h) (DESIGN §2). Precondition: tip(h) is regular interior.
  Halfedge straightStep(Halfedge h) const { return next(opposite_[next(h)]); }

  /// A port leaves a singular vertex along an interior edge (DESIGN §2).
  bool isPort(Halfedge h) const
  {
    return h != invalidIndex && !isBoundaryHalfedge(h) && isSingular(tail(h));
  }

  /// Every outgoing halfedge of v, counter-clockwise; on the boundary it starts at the
  /// outgoing boundary halfedge. Empty for an unused vertex. Cost: O(valence).
  std::vector<Halfedge> outgoing(Vertex v) const;

  /// Halfedges without opposite, grouped in loops (each loop in boundary order).
  std::vector<std::vector<Halfedge>> boundaryLoops() const;

  /// V - E + F over the vertices that faces use.
  int eulerCharacteristic() const;

  /// Number of used vertices.
  int numberOfUsedVertices() const;

private:
  // The constructor's steps, in order; each throws InvalidMeshError naming what it found.
  void checkFacesAndCountValences();
  void pairHalfedges();
  void markBoundaryAndPickOutgoing();
  void checkOneFanPerVertex() const;

  std::vector<std::array<Vertex, 4>> faces_;
  std::vector<Halfedge> opposite_;
  std::vector<int> valence_;
  std::vector<char> isBoundaryVertex_;
  std::vector<Halfedge> someOutgoing_; ///< per vertex; the boundary one when there is one
  int numberOfEdges_ = 0;
};

} // namespace ql

#endif
