#ifndef QL_CLI_REMESH_FIGURES_H
#define QL_CLI_REMESH_FIGURES_H

#include "JsonWriter.h"

#include <ostream>

class vtkPolyData;

namespace qlcli
{

/// The figures of the remesh (vtkQuadLayoutRemesher's output 0): sizing, grid, target_faces,
/// edge_length, chords, smoothing_sweeps and `element_quality` = { output: {...}, input: {...} },
/// each with min, p1, median, p99, max per Verdict measure, inverted (scaled Jacobian <= 0),
/// poor (< 0.2) and quads.
JsonObject remeshFigures(vtkPolyData* remeshed);

/// The element-quality table: one line per measure, input → output.
void printElementQuality(vtkPolyData* remeshed, std::ostream& out);

} // namespace qlcli

#endif
