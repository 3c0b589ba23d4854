#ifndef QL_FEATURE_CUT_H
#define QL_FEATURE_CUT_H

#include "Mesh/FeatureCurves.h"
#include "Mesh/QuadMesh.h"

#include <array>
#include <vector>

namespace ql
{

/// The mesh cut open along its feature curves (DESIGN §8): the same faces in the same order,
/// with every vertex split into one copy per fan of faces between consecutive feature edges
/// (and the boundary). A curve passing through a vertex splits it in two, a junction of k curves
/// in k, a dangling end not at all, so the feature curves become boundary loops of the cut mesh
/// while the faces stay as they are.
struct FeatureCut
{
  std::vector<std::array<Vertex, 4>> faces; ///< cut vertex ids, face f as the input's face f
  std::vector<Vertex> inputVertex;          ///< per cut vertex, the input vertex it copies
  int numberOfAddedVertices = 0;            ///< cut vertices beyond the input's
  /// Feature edges the cut cannot open: an isolated feature edge (a curve of one edge with two
  /// dangling ends) has no vertex to split, so it stays an interior edge of the cut mesh.
  int numberOfUncutFeatureEdges = 0;

  /// The connectivity of the cut mesh (always a valid quad mesh when the input is one).
  QuadMesh mesh() const { return QuadMesh(static_cast<int>(inputVertex.size()), faces); }
  /// The input's per-vertex data (e.g. positions) carried over to the cut vertices.
  template<typename T>
  std::vector<T> carry(const std::vector<T>& perInputVertex) const
  {
    std::vector<T> result;
    result.reserve(inputVertex.size());
    for (Vertex v : inputVertex)
      result.push_back(perInputVertex[v]);
    return result;
  }
};

/// Cuts `mesh` along the feature edges of `features` (findFeatureCurves on the same mesh).
/// Vertices keep their ids (the copy of a split vertex on the fan that starts first CCW keeps it;
/// boundary vertices: the fan at the boundary); new copies are numbered after them, in vertex
/// order. Cost: O(V + F).
FeatureCut cutAlongFeatureCurves(const QuadMesh& mesh, const FeatureCurves& features);

/// The edges that continue every dangling curve end (an interior, regular vertex with one
/// feature edge) straight on along its mesh line (DESIGN §2's straight step) until the boundary, a
/// singular vertex or a vertex already on a curve or an extension. Why (DESIGN §8 is silent): cut
/// open, a dangling end is a boundary vertex of valence 4, a 360° slit end with three ports whose
/// separatrices all become layout arcs (qm_rockerarm's 127 dangling ends took its cut layout from
/// 75 to 625 patches); continued, the curve passes straight through the end (two faces on each
/// side, a regular boundary vertex of the cut mesh) and the continuation is one layout line,
/// welded back like a curve by the glue. An isolated feature edge gets both ends continued, so
/// that it is cut too. Cost: O(length of the continuations).
std::vector<std::array<Vertex, 2>> danglingEndExtensions(const QuadMesh& mesh,
  const FeatureCurves& features);

/// `features` with danglingEndExtensions added as feature edges (curves and corners found again,
/// corners by `cornerAngleDegrees` as in FeatureOptions); `features` itself when nothing dangles.
FeatureCurves withDanglingEndsExtended(const QuadMesh& mesh,
  const std::vector<Vec3>& points,
  const FeatureCurves& features,
  double cornerAngleDegrees = 35.0);

} // namespace ql

#endif
