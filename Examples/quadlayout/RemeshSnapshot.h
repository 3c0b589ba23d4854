#ifndef QL_CLI_REMESH_SNAPSHOT_H
#define QL_CLI_REMESH_SNAPSHOT_H

#include "StagePipeline.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

namespace qlcli
{

/// One remesh candidate of `run`, kept while another one is tried in the pipeline: what tells the
/// candidates apart (the cut on or off and its excluded edges, the glue's two variants) and the
/// remesher's three outputs. restore() sets that state again and puts the outputs back instead of
/// remeshing the same layout again: the remesh is deterministic, so a remesh would give them bit
/// for bit (torus_f30000_s0 remeshed 4 of its 9 times only to restore one, 1.1-1.3 s each). The
/// trials that change the cut (a re-cut, the uncut layout) run on a new vtkFeatureCut and new
/// stages after it (StagePipeline::setFeatureCut, renewLayoutStages), so those before are put
/// back with their outputs up to date and the matching is not run again either (their outputs
/// feed the grades, the later rounds and run's figures); VTK runs them again only where a
/// parameter was changed in place.
class RemeshSnapshot
{
public:
  /// Takes the state and the remesher's outputs as they are now (shallow copies: a remesh run
  /// later fills new arrays, VTK's outputs being initialised before each execution).
  explicit RemeshSnapshot(StagePipeline& pipeline);
  /// Back to the state and outputs taken, and the stage times of the run that made them. VTK
  /// still takes the remesher for out of date (its parameters or inputs were set after it ran),
  /// so a runRemesh would remesh again: run calls it next only after changing a parameter.
  /// Throws std::logic_error when the saved cut was changed in place (trials that change the cut
  /// run on a new one: restoring it would have VTK cut and remesh again).
  void restore(StagePipeline& pipeline) const;

private:
  struct State
  {
    bool cut = false;
    double featureAngle = 0;
    vtkSmartPointer<vtkFeatureCut> cutStage; ///< the object: a re-cut is tried on a new one
    StagePipeline::LayoutStages stages;      ///< so are a re-cut's and the uncut layout's
    std::vector<std::array<vtkIdType, 2>> excludedEdges;
    bool keepCurvedCreaseVertices = false;
    bool pinSmoothCurvePoints = false;
  };
  static State stateOf(StagePipeline& pipeline);

  State state_;
  std::array<vtkSmartPointer<vtkPolyData>, 3> outputs_;
  std::vector<StageTime> times_;
};

} // namespace qlcli

#endif
