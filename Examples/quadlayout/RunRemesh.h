#ifndef QL_CLI_RUN_REMESH_H
#define QL_CLI_RUN_REMESH_H

#include "StagePipeline.h"

namespace qlcli
{

/// The remesh of `run`, through layout and remesh, with all its rounds: with the pipeline
/// cutting features, the glued remesh, cut again without the curve pieces a glue cannot count
/// (up to 4 rounds), the uncut layout when the cut fails or keeps too few feature edges, the
/// inverted-element and quality-bounds guards (the uncut layout when it is better); with
/// --remove-singularity-pairs, the refusal rounds of pairs whose removal inverts elements.
/// `bench --until run` times the same. May call pipeline.setFeatures(featureAngle, false) and
/// add excluded edges to the cut and refused pairs to the matcher. Throws InputError as the
/// stages do.
void remeshAsRun(StagePipeline& pipeline, double featureAngle, double epsilon);

} // namespace qlcli

#endif
