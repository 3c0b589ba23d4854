#ifndef QL_LAYOUT_CHECK_H
#define QL_LAYOUT_CHECK_H

#include "Layout/Layout.h"
#include "Mesh/QuadMesh.h"

#include <string>
#include <utility>
#include <vector>

namespace ql
{

/// What checkLayout can find wrong (DESIGN §6).
enum class LayoutProblemKind
{
  WrongCornerCount,     ///< a patch without exactly 4 convex corners
  FlatVisit,            ///< a wedge of exactly 180°
  ReflexVisit,          ///< a wedge of more than 180°
  SingularVertexInside, ///< a singular vertex strictly inside a patch
  NotADisk,             ///< several boundary cycles, or one without node
  OverlappingLines,     ///< two selected lines share a segment
  EulerCharacteristic,  ///< V - E + F != χ(M)
  SeparatedPair         ///< the two singularities of a removed pair lie in different patches
};

/// One problem, with the culprits for the solver's safety net (DESIGN §6).
struct LayoutProblem
{
  LayoutProblemKind kind;
  int patch = -1;         ///< the invalid patch, -1 for a global problem
  int node = -1;          ///< for a visit or an inner singular vertex
  std::vector<int> lines; ///< culprit lines: the pair at a flat wedge, else the bounding lines
  std::string message;
};

/// The result of checkLayout.
struct LayoutCheck
{
  std::vector<LayoutProblem> problems;
  int vertices = 0, edges = 0, faces = 0; ///< V = nodes, E = (Σ wedges + boundary nodes) / 2
  int eulerCharacteristic = 0;            ///< V - E + F
  int expectedEulerCharacteristic = 0;    ///< χ(M)
  std::vector<int> invalidPatches;
  bool isValid() const { return problems.empty(); }
};

/// The selected lines bounding `patch`, sorted, without duplicates.
std::vector<int> linesBoundingPatch(const Layout& layout, int patch);

/// Checks every patch (4 convex corners, no flat or reflex visit, no singular vertex inside,
/// a disk) and the Euler characteristic (DESIGN §6). Problems name the patch and carry the
/// culprit lines: the two lines at a flat wedge, the lines bounding an invalid patch.
LayoutCheck checkLayout(const QuadMesh& mesh, const Layout& layout);

/// The same check for a layout from which singularity pairs were removed (DESIGN §9): each
/// removed pair (valence-3 vertex, valence-5 vertex) must lie strictly inside one patch, which is
/// then valid with exactly those singular vertices inside (still 4 convex corners); no other
/// singular vertex may be inside a patch. Removed vertices are no layout vertices in the Euler
/// check. With no pair this is checkLayout.
LayoutCheck checkLayout(const QuadMesh& mesh,
  const Layout& layout,
  const std::vector<std::pair<Vertex, Vertex>>& removedPairs);

} // namespace ql

#endif
