#include "Remesh/ChordTaper.h"

#include <algorithm>
#include <limits>

namespace ql
{

std::vector<PatchChords> measureChordTapers(const Layout& layout, const RemeshResult& remeshed)
{
  std::vector<PatchChords> result(layout.patches.size());
  if (remeshed.chordOfArc.size() != layout.arcs.size() || !(remeshed.edgeLength > 0))
    return result;
  struct Range
  {
    double shortest = std::numeric_limits<double>::infinity(), longest = 0, sum = 0;
    int arcs = 0;
  };
  std::vector<Range> chord(static_cast<size_t>(remeshed.numberOfChords));
  for (size_t a = 0; a < remeshed.chordOfArc.size(); ++a)
  {
    const int c = remeshed.chordOfArc[a];
    if (c < 0 || c >= remeshed.numberOfChords)
      continue;
    Range& r = chord[static_cast<size_t>(c)];
    r.shortest = std::min(r.shortest, remeshed.arcLength[a]);
    r.longest = std::max(r.longest, remeshed.arcLength[a]);
    r.sum += remeshed.arcLength[a];
    ++r.arcs;
  }
  for (size_t p = 0; p < layout.patches.size(); ++p)
  {
    if (layout.patches[p].boundaryCycles.empty())
      continue;
    PatchChords& figures = result[p];
    double shortestChord = std::numeric_limits<double>::infinity();
    for (const int half : layout.patches[p].boundaryCycles.front())
    {
      const int c = remeshed.chordOfArc[static_cast<size_t>(layout.halfArcs[half].arc)];
      if (c < 0 || c >= remeshed.numberOfChords)
        continue;
      const Range& r = chord[static_cast<size_t>(c)];
      figures.taper = std::max(figures.taper,
        r.shortest > 0 ? r.longest / r.shortest : std::numeric_limits<double>::infinity());
      shortestChord = std::min(shortestChord, r.sum / r.arcs / remeshed.edgeLength);
    }
    if (figures.taper > 0)
      figures.shortestChord = shortestChord;
  }
  return result;
}

} // namespace ql
