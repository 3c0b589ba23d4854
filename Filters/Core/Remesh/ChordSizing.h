#ifndef QL_CHORD_SIZING_H
#define QL_CHORD_SIZING_H

#include "Layout/Layout.h"

#include <vector>

namespace ql
{

/// The chords of a layout (DESIGN §7): classes of arcs under "opposite sides of one patch".
/// Two patches sharing an arc share its chord, so segment counts per chord give a conforming
/// mesh by construction.
struct Chords
{
  std::vector<int> chordOfArc; ///< per arc: chord id, -1 for arcs of no sized patch
  std::vector<double> length;  ///< per chord: mean surface length of its arcs, L(c)
  std::vector<int> segments;   ///< per chord: n(c) = max(1, round(L(c) / h))
  std::vector<int> firstChordOfPatch, secondChordOfPatch; ///< per patch: sides 0/2 and 1/3
};

/// Unites the opposite arcs of every patch with `sized[p]` != 0 (each must be valid: 4 sides of
/// one arc each) and averages `arcLength` per chord. Segments are left empty (see sizeChords).
/// Cost: O(arcs + patches).
Chords findChords(const Layout& layout,
  const std::vector<double>& arcLength,
  const std::vector<char>& sized);

/// n(c) = max(1, round(L(c) / h)) for every chord. Precondition: h > 0.
void sizeChords(Chords& chords, double h);

/// Σ over sized patches of n(c1) × n(c2): the face count the current segments give.
long long sizedFaceCount(const Chords& chords, const std::vector<char>& sized);

/// Sizes the chords for about `faces` faces and returns the nominal element size
/// h = sqrt(Σ L(c1) L(c2) / faces): n(c) starts at max(1, floor(L(c) / h)) and the chord with
/// the longest elements L(c) / n(c) gains a segment while the count is below `faces` and stays
/// within 15 % above it, then the one refinement that ends closest to `faces` is made (one h for
/// all chords makes the count jump where many chords have the same length). Cost: O(patches) per
/// added segment, O(chords × patches) in all.
double edgeLengthForFaceCount(Chords& chords, const std::vector<char>& sized, long long faces);

} // namespace ql

#endif
