#ifndef QLCLI_PAIR_FIGURES_H
#define QLCLI_PAIR_FIGURES_H

#include "CommandLine.h"
#include "JsonWriter.h"
#include "vtkConstrainedMatching.h"

#include <vtkPolyData.h>

#include <array>
#include <vector>

namespace qlcli
{

/// --remove-singularity-pairs, --max-pair-size S, --pair-weight W onto the matcher (DESIGN §9).
void configurePairRemoval(const Arguments& arguments, vtkConstrainedMatching* matcher);

/// stats.json's removal keys: removable_pairs and removed_singularity_pairs (from the matcher's
/// selection; 0 when removal is off) and output_singularities (singular vertices of `remeshed`:
/// interior valence != 4, boundary valence != 2, valence = incident faces).
JsonObject pairRemovalFigures(vtkConstrainedMatching* matcher, vtkPolyData* remeshed);

/// The centres of the elements of scaled Jacobian <= 0 of a remesh (its ScaledJacobian array).
std::vector<std::array<double, 3>> invertedElementCentres(vtkPolyData* remeshed);
/// The centres of the elements whose scaled Jacobian is below `jacobianBound` (or equal to it,
/// when `inclusive`), in cell order.
std::vector<std::array<double, 3>> elementCentresBelow(vtkPolyData* remeshed,
  double jacobianBound,
  bool inclusive);

/// The remesh's feedback to the pair choice (issue 16: a removal must not add elements of scaled
/// Jacobian <= 0 to the run without it). An inverted element of `remeshed` is new when no
/// inverted element of the run without removal (`invertedWithout`, its centres) lies within 3
/// mean edge lengths; when none is new, when (in cell order) no such element is left that
/// explains no other. Each new one refuses one removed pair (AddRefusedPair on the matcher): the
/// nearest one whose patch (RemovedPairPatches = the remesh's PatchId) holds the element, else the
/// nearest one. Returns the number of pairs refused (0: no new inverted element).
int refusePairsOfInvertedElements(vtkConstrainedMatching* matcher,
  vtkPolyData* remeshed,
  const std::vector<std::array<double, 3>>& invertedWithout);

} // namespace qlcli

#endif
