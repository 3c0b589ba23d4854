#ifndef QL_BASE_COMPLEX_H
#define QL_BASE_COMPLEX_H

#include "BaseComplex/TraceSeparatrices.h"
#include "Mesh/QuadMesh.h"

#include <map>
#include <vector>

namespace ql
{

/// A patch of the base complex: a component of faces not separated by B (DESIGN §2).
struct BaseComplexPatch
{
  std::vector<Face> faces;
  /// Side lengths when the patch is an a×b grid of quads (rows × columns seen from its first
  /// corner), else 0 × 0. Patches of a mesh without singularity (torus, cylinder) are not grids.
  int rows = 0, columns = 0;
  bool isGrid() const { return rows > 0; }
};

/// The singular vertices of a mesh by valence, interior and boundary apart (DESIGN §2).
struct SingularityCensus
{
  std::map<int, int> interiorByValence; ///< valence -> count
  std::map<int, int> boundaryByValence; ///< valence -> count
  int total = 0;
  int interior() const;
  int onBoundary() const;
};

/// Counts the singular vertices of `mesh`. Cost: O(V).
SingularityCensus countSingularities(const QuadMesh& mesh);

/// The base complex B: separatrices, boundary, patches, and the counts the CLI reports.
struct BaseComplex
{
  TraceSet traces;
  std::vector<char> edgeInB;    ///< per halfedge, see baseComplexEdges
  std::vector<int> patchOfFace; ///< per face: index into patches
  std::vector<BaseComplexPatch> patches;
  std::vector<int> separatrices;                     ///< trace ids, each separatrix once
  std::map<int, int> interiorSingularitiesByValence; ///< valence -> count
  std::map<int, int> boundarySingularitiesByValence; ///< valence -> count
  int numberOfSingularities = 0;
  int longestSeparatrix = 0; ///< in edges
  int gridPatches = 0;       ///< patches that are a×b grids
};

/// Traces B and labels its patches; checks whether each patch is an a×b grid.
/// Cost: O(F + total trace length).
BaseComplex extractBaseComplex(const QuadMesh& mesh);

/// Whether the faces `patch` (all with the same label in `patchOfFace`) form an a×b grid whose
/// sides are cut by `edgeInB`: starting from a face at a patch corner, walks one row and one
/// column and checks that every face is reached exactly once as a regular grid. Returns
/// {rows, columns} or {0, 0}.
std::pair<int, int> measureGridPatch(const QuadMesh& mesh,
  const std::vector<char>& edgeInB,
  const std::vector<int>& patchOfFace,
  const std::vector<Face>& patch);

} // namespace ql

#endif
