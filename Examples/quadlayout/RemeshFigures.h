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

/// How far a remesh misses issue 10's element-quality bounds against the input, for choosing
/// between remesh candidates by degree rather than by the number of bounds missed. The bounds, by
/// name ("poor", "inverted", "area", "aspect"): scaled Jacobian < 0.2 at most the input's share +
/// 0.2 %, no scaled Jacobian <= 0 beyond the input's count, area p99/p1 at most max(1.5 × the
/// input's, 6), aspect ratio p99 at most max(1.25 × the input's, 2.5). Each missed bound adds
/// ln(figure / allowance), the factor by which it is missed (area p99/p1 and aspect p99 against
/// their bounds, the poor share against the input's + 0.2 %, the count of scaled Jacobian <= 0 +
/// 1 against the input's + 1). Ties (in particular, every bound met) go to the candidate that
/// glues more of the input's feature edges.
struct RemeshGrade
{
  std::vector<std::string> missed; ///< the missed bounds' names
  double miss = 0;                 ///< Σ ln(figure / allowance) over them; 0 when all are met
  double featureEdgesCut = 0;      ///< the candidate's glued feature edges (0 uncut)
  /// A clearly smaller miss, or the same miss with more feature edges glued.
  bool betterThan(const RemeshGrade& other) const;
  /// "poor 0.0673 (0.21 %), inverted 4 (3), area 15.4 (6), aspect 4.5 (2.5); bounds missed by a
  /// factor 5.75 in all, 10 feature edges glued" (the input's figure or the bound in brackets)
  std::string describe() const;
  std::string figures; ///< the text of describe(), less the feature edges
};

/// The grade of `remeshed` (see RemeshGrade), with `featureEdgesCut` feature edges glued;
/// `inputFaces`: the input's face count (for its share of poor elements).
RemeshGrade gradeRemesh(vtkPolyData* remeshed, long long inputFaces, double featureEdgesCut);

/// The element-quality table: one line per measure, input → output.
void printElementQuality(vtkPolyData* remeshed, std::ostream& out);

} // namespace qlcli

#endif
