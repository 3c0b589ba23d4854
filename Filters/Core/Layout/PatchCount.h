#ifndef QL_PATCH_COUNT_H
#define QL_PATCH_COUNT_H

#include "Layout/SelectedLine.h"
#include "Mesh/QuadMesh.h"

#include <vector>

namespace ql
{

/// The number of patches of buildLayout(mesh, lines), without building the arrangement, when
/// every piece of `lines` runs along a whole face side (the lines of B): then every face is one
/// polygon and the patches are the faces glued across the sides no line covers. -1 when a piece
/// is a chord or covers part of a side (only buildLayout knows then). O(F + pieces), no exact
/// arithmetic: the safety net needs B's patch count at every resolution, not B's layout
/// (issue 12, DESIGN §10).
int countPatchesOfSideLines(const QuadMesh& mesh, const std::vector<SelectedLine>& lines);

} // namespace ql

#endif
