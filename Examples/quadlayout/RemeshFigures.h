#ifndef QL_CLI_REMESH_FIGURES_H
#define QL_CLI_REMESH_FIGURES_H

#include "JsonWriter.h"

#include <ostream>
#include <string>
#include <vector>

class vtkPolyData;

namespace qlcli
{

/// The figures of the remesh (vtkQuadLayoutRemesher's output 0): sizing, grid, target_faces,
/// edge_length, chords, smoothing_sweeps and `element_quality` = { output: {...}, input: {...} },
/// each with min, p1, median, p99, max per Verdict measure, inverted (scaled Jacobian <= 0),
/// poor (< 0.2) and quads.
JsonObject remeshFigures(vtkPolyData* remeshed);

/// Issue 10's element-quality bounds against the input that `remeshed` misses, by name ("poor",
/// "inverted", "area", "aspect"; empty when it meets them all): scaled Jacobian < 0.2 at most the
/// input's share + 0.2 %, no scaled Jacobian <= 0 beyond the input's count, area p99/p1 at most
/// max(1.5 × the input's, 6), aspect ratio p99 at most max(1.25 × the input's, 2.5).
/// `inputFaces`: the input's face count (for its share of poor elements).
std::vector<std::string> missedQualityBounds(vtkPolyData* remeshed, long long inputFaces);

/// The element-quality table: one line per measure, input → output.
void printElementQuality(vtkPolyData* remeshed, std::ostream& out);

} // namespace qlcli

#endif
