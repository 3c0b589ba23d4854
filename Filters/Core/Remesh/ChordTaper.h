#ifndef QL_CHORD_TAPER_H
#define QL_CHORD_TAPER_H

#include "Layout/Layout.h"
#include "Remesh/PatchRemesher.h"

#include <vector>

namespace ql
{

/// How the chords of one sized patch constrain its elements (DESIGN §7): n(c) is shared by every
/// arc of a chord, so where a chord's arcs differ in length its elements differ in size or shape
/// by that ratio whatever the count; and a chord shorter than h / 2 still gets one segment, so
/// its elements are small whatever the count. The figures a remesh's worst elements are explained
/// by (issue 10: "say which patch and why").
struct PatchChords
{
  double taper = 0;         ///< the larger of its two chords' longest / shortest arc; 0 unsized
  double shortestChord = 0; ///< the shorter of its chords' mean arc length L(c), over h; 0 unsized
};

/// Per layout patch of a sized remesh (`remeshed.chordOfArc` filled), its chord figures; patches
/// that were not sized (passed through, or the uniform grid) get zeros. An arc of zero length
/// makes the taper infinite. Cost: O(arcs + patches' boundary arcs).
std::vector<PatchChords> measureChordTapers(const Layout& layout, const RemeshResult& remeshed);

} // namespace ql

#endif
