#ifndef QLCLI_PAIR_FIGURES_H
#define QLCLI_PAIR_FIGURES_H

#include "CommandLine.h"
#include "JsonWriter.h"
#include "vtkConstrainedMatching.h"

#include <vtkPolyData.h>

namespace qlcli
{

/// --remove-singularity-pairs, --max-pair-size S, --pair-weight W onto the matcher (DESIGN §9).
void configurePairRemoval(const Arguments& arguments, vtkConstrainedMatching* matcher);

/// stats.json's removal keys: removable_pairs and removed_singularity_pairs (from the matcher's
/// selection; 0 when removal is off) and output_singularities (singular vertices of `remeshed`:
/// interior valence != 4, boundary valence != 2, valence = incident faces).
JsonObject pairRemovalFigures(vtkConstrainedMatching* matcher, vtkPolyData* remeshed);

/// The remesh's feedback to the pair choice (issue 16: a removal must not add elements of scaled
/// Jacobian <= 0): each inverted element of `remeshed` in a patch whose region holds removed
/// pairs refuses the removed pair of that patch nearest to it (AddRefusedPair on the matcher).
/// Returns the number of pairs refused; 0 when no inverted element lies in such a patch.
int refusePairsOfInvertedElements(vtkConstrainedMatching* matcher, vtkPolyData* remeshed);

} // namespace qlcli

#endif
