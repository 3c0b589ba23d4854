// Progress and abort of the filters (issue 12): the validator, the graph builder and the
// remesher report progress between the steps of their work (and every 65 536 items of their
// longest loops), and stop when an observer sets AbortExecute; the matching's observers see the
// solver's incumbent and bound.
#include "FilterTestUtilities.h"
#include "StageChain.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadMeshValidator.h"

#include "Mesh/MeshGenerators.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
/// Counts an algorithm's ProgressEvents and the fractions they carried; with `abortAt` >= 0,
/// sets AbortExecute at the first fraction at or above it.
struct ProgressLog
{
  std::vector<double> fractions;
  double abortAt = -1.0;
  vtkNew<vtkCallbackCommand> command;
  explicit ProgressLog(vtkAlgorithm* algorithm)
  {
    command->SetClientData(this);
    command->SetCallback(
      [](vtkObject* caller, unsigned long, void* clientData, void* callData)
      {
        auto* log = static_cast<ProgressLog*>(clientData);
        const double fraction = *static_cast<double*>(callData);
        log->fractions.push_back(fraction);
        if (log->abortAt >= 0 && fraction >= log->abortAt)
          static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      });
    algorithm->AddObserver(vtkCommand::ProgressEvent, command);
  }
  /// Reports strictly between 0 and 1: VTK's own are 0 and 1 only.
  int inner() const
  {
    int count = 0;
    for (double f : fractions)
      count += f > 0.0 && f < 1.0 ? 1 : 0;
    return count;
  }
};

vtkSmartPointer<vtkPolyData> plate()
{
  return ql::test::toPolyData(ql::makeShellPlateWithHoles(4));
}
} // namespace

TEST(FilterProgress, ValidatorReportsBetweenItsChecksAndStopsOnAbort)
{
  vtkNew<vtkQuadMeshValidator> validator;
  validator->SetInputData(plate());
  ProgressLog log(validator);
  validator->Update();
  EXPECT_TRUE(validator->GetIsValid());
  // Conversion, the checks (points, faces, edges in three parts, fans, orientation), output.
  EXPECT_GE(log.inner(), 10);
  for (size_t i = 1; i < log.fractions.size(); ++i)
    EXPECT_GE(log.fractions[i], log.fractions[i - 1]); // never back

  vtkNew<vtkQuadMeshValidator> stopped;
  stopped->SetInputData(plate());
  ProgressLog stopLog(stopped);
  stopLog.abortAt = 0.3; // inside the core's checks
  stopped->Update();
  EXPECT_FALSE(stopped->GetIsValid());
  EXPECT_EQ(stopped->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_LT(stopLog.inner(), log.inner());
}

TEST(FilterProgress, GraphBuilderAndRemesherReportAndStopOnAbort)
{
  vtkSmartPointer<vtkPolyData> input = plate();
  ql::test::StageChain chain(input);
  ProgressLog builderLog(chain.builder);
  ProgressLog remesherLog(chain.remesher);
  chain.remesher->Update();
  ASSERT_GT(chain.remesher->GetOutput()->GetNumberOfCells(), 0);
  // G's steps, the conflict enumeration, the output; the remesh's steps and its outputs.
  EXPECT_GE(builderLog.inner(), 8);
  EXPECT_GE(remesherLog.inner(), 10);

  ql::test::StageChain stopped(input);
  ProgressLog stoppedBuilder(stopped.builder);
  stoppedBuilder.abortAt = 0.2; // inside buildPortGraph
  stopped.builder->Update();
  EXPECT_EQ(stopped.builder->GetGraphOutput()->GetNumberOfCells(), 0);
  EXPECT_LT(stoppedBuilder.inner(), builderLog.inner());

  ql::test::StageChain stoppedRemesh(input);
  ProgressLog stoppedRemesher(stoppedRemesh.remesher);
  stoppedRemesher.abortAt = 0.35; // inside remeshLayout's patch loop
  stoppedRemesh.remesher->Update();
  EXPECT_EQ(stoppedRemesh.remesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_LT(stoppedRemesher.inner(), remesherLog.inner());
}

TEST(FilterProgress, MatchingObserversSeeIncumbentAndBound)
{
  // The gargoyle's optimum takes the branch-and-bound about a second: several reports.
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  ql::test::StageChain chain(
    ql::test::toPolyData(ql::test::readMesh(shared + "/data/real/quadriflow_gargoyle.obj")));
  struct Figures
  {
    double incumbent, bound;
  };
  std::vector<Figures> seen;
  int events = 0;
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(&seen);
  command->SetCallback(
    [](vtkObject* caller, unsigned long, void* clientData, void*)
    {
      auto* matcher = static_cast<vtkConstrainedMatching*>(caller);
      static_cast<std::vector<Figures>*>(clientData)
        ->push_back({ matcher->GetProgressIncumbent(), matcher->GetProgressBound() });
    });
  chain.matching->AddObserver(vtkCommand::ProgressEvent, command);
  chain.matching->Update();
  vtkPolyData* out = chain.matching->GetOutput();
  const double objective =
    out->GetFieldData()->GetArray(vtkQuadLayoutArrays::Objective)->GetTuple1(0);
  const double base =
    out->GetFieldData()->GetArray(vtkQuadLayoutArrays::BaseComplexObjective)->GetTuple1(0);
  int withBoth = 0;
  for (const Figures& f : seen)
  {
    ++events;
    if (std::isnan(f.incumbent))
      continue;
    EXPECT_LE(f.incumbent, base + 1e-9);
    EXPECT_GE(f.incumbent, objective - 1e-9);
    if (!std::isnan(f.bound))
    {
      EXPECT_LE(f.bound, f.incumbent + 1e-9);
      EXPECT_LE(f.bound, objective + 1e-9);
      ++withBoth;
    }
  }
  EXPECT_GE(events, 3);
  EXPECT_GE(withBoth, 1);
  // After the update the figures are cleared (no solve running).
  EXPECT_TRUE(std::isnan(chain.matching->GetProgressIncumbent()));
}
