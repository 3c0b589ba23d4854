#include "RemeshSnapshot.h"

#include <vtkFeatureCurveExtractor.h>
#include <vtkFeatureCut.h>
#include <vtkQuadLayoutRemesher.h>

#include <stdexcept>

namespace qlcli
{

//------------------------------------------------------------------------------
RemeshSnapshot::State RemeshSnapshot::stateOf(StagePipeline& pipeline)
{
  State state;
  state.cut = pipeline.cutsFeatures();
  state.featureAngle = pipeline.featureCurves()->GetFeatureAngle();
  vtkFeatureCut* cut = pipeline.featureCut();
  state.cutStage = cut;
  state.stages = pipeline.layoutStages();
  state.excludedEdges = StagePipeline::excludedEdges(cut);
  vtkQuadLayoutRemesher* remesher = pipeline.remesher();
  state.keepCurvedCreaseVertices = remesher->GetKeepCurvedCreaseVertices();
  state.pinSmoothCurvePoints = remesher->GetPinSmoothCurvePoints();
  return state;
}

//------------------------------------------------------------------------------
RemeshSnapshot::RemeshSnapshot(StagePipeline& pipeline)
  : state_(stateOf(pipeline))
  , times_(pipeline.times())
{
  for (int port = 0; port < static_cast<int>(outputs_.size()); ++port)
  {
    outputs_[port] = vtkSmartPointer<vtkPolyData>::New();
    outputs_[port]->ShallowCopy(pipeline.remesher()->GetOutput(port));
  }
}

//------------------------------------------------------------------------------
void RemeshSnapshot::restore(StagePipeline& pipeline) const
{
  const State now = stateOf(pipeline);
  // The cut first, then the stages after it: those put back see the same connections as when
  // they ran, so that VTK keeps their outputs (and the matching is not run again: its output,
  // the graph's and the remesher's are those of the remesh restored).
  if (now.cutStage != state_.cutStage)
    pipeline.setFeatureCut(state_.cutStage);
  // A trial that changes the cut runs on a new one (cutAgainWithout's probe), so the one saved is
  // as it was; changing it in place would make VTK cut, match and remesh again beside the
  // outputs restored.
  const State restored = stateOf(pipeline);
  if (restored.excludedEdges != state_.excludedEdges || now.featureAngle != state_.featureAngle)
    throw std::logic_error("RemeshSnapshot: the saved feature cut was changed in place");
  if (now.cut != state_.cut)
    pipeline.setFeatures(state_.featureAngle, state_.cut);
  if (now.stages != state_.stages)
    pipeline.setLayoutStages(state_.stages);
  vtkQuadLayoutRemesher* remesher = pipeline.remesher();
  remesher->SetKeepCurvedCreaseVertices(state_.keepCurvedCreaseVertices);
  remesher->SetPinSmoothCurvePoints(state_.pinSmoothCurvePoints);
  for (int port = 0; port < static_cast<int>(outputs_.size()); ++port)
    remesher->GetOutput(port)->ShallowCopy(outputs_[port]);
  pipeline.setTimes(times_);
}

} // namespace qlcli
