#include "RemeshSnapshot.h"

#include <vtkFeatureCurveExtractor.h>
#include <vtkFeatureCut.h>
#include <vtkPortGraphBuilder.h>
#include <vtkQuadLayoutRemesher.h>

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
  for (vtkIdType i = 0; i < cut->GetNumberOfExcludedEdges(); ++i)
    state.excludedEdges.push_back(
      { cut->GetExcludedEdgePoint(i, 0), cut->GetExcludedEdgePoint(i, 1) });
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
void RemeshSnapshot::restore(StagePipeline& pipeline, double epsilon) const
{
  const State now = stateOf(pipeline);
  // The cut first, then the stages after it: those put back see the same connections as when
  // they ran, so that VTK keeps their outputs.
  if (now.cutStage != state_.cutStage)
    pipeline.setFeatureCut(state_.cutStage);
  vtkFeatureCut* cut = pipeline.featureCut();
  if (stateOf(pipeline).excludedEdges != state_.excludedEdges)
  {
    cut->RemoveAllExcludedEdges();
    for (const auto& [a, b] : state_.excludedEdges)
      cut->AddExcludedEdge(a, b);
  }
  if (now.cut != state_.cut || now.featureAngle != state_.featureAngle)
    pipeline.setFeatures(state_.featureAngle, state_.cut);
  if (!(now.stages == state_.stages))
    pipeline.setLayoutStages(state_.stages);
  vtkQuadLayoutRemesher* remesher = pipeline.remesher();
  remesher->SetKeepCurvedCreaseVertices(state_.keepCurvedCreaseVertices);
  remesher->SetPinSmoothCurvePoints(state_.pinSmoothCurvePoints);
  if (!now.sameLayout(state_))
  {
    pipeline.runMatching(epsilon);
    // as runRemesh does before the remesh (issue 12): the graph's own output feeds the matching
    // only
    pipeline.graphBuilder()->GetOutput(1)->ReleaseData();
  }
  for (int port = 0; port < static_cast<int>(outputs_.size()); ++port)
    remesher->GetOutput(port)->ShallowCopy(outputs_[port]);
  pipeline.setTimes(times_);
}

} // namespace qlcli
