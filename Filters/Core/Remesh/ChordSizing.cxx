#include "Remesh/ChordSizing.h"

#include "Common/Assert.h"
#include "Common/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace ql
{

//------------------------------------------------------------------------------
Chords findChords(const Layout& layout,
  const std::vector<double>& arcLength,
  const std::vector<char>& sized)
{
  const int arcs = static_cast<int>(layout.arcs.size());
  const int patches = static_cast<int>(layout.patches.size());
  UnionFind classes(arcs);
  std::vector<char> used(arcs, 0);
  const auto arcOfSide = [&](int p, int s)
  { return layout.halfArcs[layout.patches[p].boundaryCycles.front()[s]].arc; };
  for (int p = 0; p < patches; ++p)
  {
    if (!sized[p])
      continue;
    QL_ASSERT(layout.patches[p].boundaryCycles.size() == 1 && layout.patches[p].visits.size() == 4,
      "chords need four-sided patches");
    for (int s = 0; s < 4; ++s)
      used[arcOfSide(p, s)] = 1;
    classes.unite(arcOfSide(p, 0), arcOfSide(p, 2));
    classes.unite(arcOfSide(p, 1), arcOfSide(p, 3));
  }
  std::vector<int> label;
  classes.label(label);
  Chords chords;
  chords.chordOfArc.assign(arcs, -1);
  std::vector<int> chordOfLabel(arcs, -1), members;
  for (int a = 0; a < arcs; ++a)
  {
    if (!used[a])
      continue;
    int& c = chordOfLabel[label[a]];
    if (c < 0)
    {
      c = static_cast<int>(chords.length.size());
      chords.length.push_back(0);
      members.push_back(0);
    }
    chords.chordOfArc[a] = c;
    chords.length[c] += arcLength[a];
    ++members[c];
  }
  for (size_t c = 0; c < chords.length.size(); ++c)
    chords.length[c] /= members[c];
  chords.firstChordOfPatch.assign(patches, -1);
  chords.secondChordOfPatch.assign(patches, -1);
  for (int p = 0; p < patches; ++p)
    if (sized[p])
    {
      chords.firstChordOfPatch[p] = chords.chordOfArc[arcOfSide(p, 0)];
      chords.secondChordOfPatch[p] = chords.chordOfArc[arcOfSide(p, 1)];
    }
  return chords;
}

//------------------------------------------------------------------------------
void sizeChords(Chords& chords, double h)
{
  QL_ASSERT(h > 0, "the element size h must be positive");
  chords.segments.resize(chords.length.size());
  for (size_t c = 0; c < chords.length.size(); ++c)
    chords.segments[c] = static_cast<int>(std::max(1.0, std::round(chords.length[c] / h)));
}

//------------------------------------------------------------------------------
long long sizedFaceCount(const Chords& chords, const std::vector<char>& sized)
{
  long long faces = 0;
  for (size_t p = 0; p < sized.size(); ++p)
    if (sized[p])
      faces += static_cast<long long>(chords.segments[chords.firstChordOfPatch[p]]) *
        chords.segments[chords.secondChordOfPatch[p]];
  return faces;
}

//------------------------------------------------------------------------------
double edgeLengthForFaceCount(Chords& chords, const std::vector<char>& sized, long long faces)
{
  QL_ASSERT(faces > 0, "the target face count must be positive");
  double area = 0;
  for (size_t p = 0; p < sized.size(); ++p)
    if (sized[p])
      area +=
        chords.length[chords.firstChordOfPatch[p]] * chords.length[chords.secondChordOfPatch[p]];
  const double h = std::sqrt(std::max(area, 1e-300) / double(faces));
  // Rounding every chord with one h makes the count jump where many chords have about the
  // same length (integer-grid meshes): start from floor(L / h) and refine, one chord at a
  // time, the chord whose elements are the longest, while that brings the count closer.
  const size_t n = chords.length.size();
  chords.segments.resize(n);
  for (size_t c = 0; c < n; ++c)
    chords.segments[c] = static_cast<int>(std::max(1.0, std::floor(chords.length[c] / h)));
  using Entry = std::pair<double, int>; // (element length L / n, chord), longest first
  std::priority_queue<Entry> longest;
  for (size_t c = 0; c < n; ++c)
    longest.emplace(chords.length[c] / chords.segments[c], static_cast<int>(c));
  // First only refinements that stay within 15 % above the target (a chord crossed by many
  // patches would jump far past it and block the finer ones), then, if still below, the one
  // that ends closest to it. Leaving a long chord coarse costs element size uniformity, so the
  // 15 % margin (inside issue 10's 25 % tolerance) is spent on it. Counts are exact (a chord
  // crossing itself in a patch adds 2n + 1 faces there, not 2n).
  const double ceiling = 1.15 * double(faces);
  long long count = sizedFaceCount(chords, sized);
  std::vector<std::pair<long long, int>> skipped; // (count with one more segment, chord)
  while (!longest.empty() && count < faces)
  {
    const int c = longest.top().second;
    longest.pop();
    ++chords.segments[c];
    const long long refined = sizedFaceCount(chords, sized);
    if (double(refined) > ceiling)
    {
      --chords.segments[c];
      skipped.emplace_back(refined, c);
      continue;
    }
    count = refined;
    longest.emplace(chords.length[c] / chords.segments[c], c);
  }
  int closest = -1;
  long long closestMiss = std::llabs(count - faces);
  for (const auto& [refined, c] : skipped)
    if (std::llabs(refined - faces) < closestMiss)
    {
      closestMiss = std::llabs(refined - faces);
      closest = c;
    }
  if (closest >= 0 && count < faces)
    ++chords.segments[closest];
  return h;
}

} // namespace ql
