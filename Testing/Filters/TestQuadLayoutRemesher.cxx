#include "BaseComplexChecks.h"
#include "FilterTestUtilities.h"
#include "StageChain.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadMeshConversion.h"

#include "BaseComplex/BaseComplex.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "vtkConstrainedMatching.h"
#include "vtkPortGraphBuilder.h"
#include "vtkQuadLayoutRemesher.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
/// Counts the executions of an algorithm (EndEvent fires once per RequestData).
struct ExecutionCounter
{
  int count = 0;
  vtkNew<vtkCallbackCommand> callback;
  explicit ExecutionCounter(vtkAlgorithm* algorithm)
  {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<ExecutionCounter*>(self)->count; });
    algorithm->AddObserver(vtkCommand::EndEvent, callback);
  }
};

} // namespace

TEST(vtkQuadLayoutRemesher, ShellPlateRemeshKeepsTheTopology)
{
  const ql::PolygonMesh polygons = ql::makeShellPlateWithHoles(2);
  auto input = ql::test::toPolyData(polygons);
  ql::test::StageChain chain(input);
  chain.remesher->SetSizingModeToUniformGrid();
  chain.remesher->SetGridResolution(4);
  const auto outcome = ql::test::updateAndCollectErrors(chain.remesher);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;

  vtkPolyData* out = chain.remesher->GetOutput(0);
  const long long patches = ql::test::fieldValue(out, arrays::NumberOfLayoutPatches);
  EXPECT_EQ(out->GetNumberOfPolys(), patches * 16);
  EXPECT_LT(patches, ql::test::fieldValue(out, arrays::NumberOfBaseComplexPatches));
  EXPECT_EQ(
    patches, ql::test::fieldValue(chain.matching->GetOutput(), arrays::NumberOfLayoutPatches));
  auto* patchId = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray(arrays::PatchId));
  ASSERT_NE(patchId, nullptr);
  EXPECT_EQ(patchId->GetRange()[0], 0);
  EXPECT_EQ(patchId->GetRange()[1], patches - 1);
  auto* uv = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray(arrays::PatchUV));
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetNumberOfComponents(), 2);
  auto* aspect = out->GetFieldData()->GetArray(arrays::PatchAspectRatio);
  ASSERT_NE(aspect, nullptr);
  EXPECT_EQ(aspect->GetNumberOfTuples(), patches);
  auto* angles = out->GetFieldData()->GetArray(arrays::CornerAngleStatistics);
  ASSERT_NE(angles, nullptr);
  EXPECT_GT(angles->GetComponent(0, 0), 0.0);
  EXPECT_LT(angles->GetComponent(0, 1), 180.0);

  // The remeshed mesh is a valid quad mesh with the input's topology and singularities.
  ql::PolygonMesh remeshed;
  std::string why;
  ASSERT_TRUE(vtkQuadMeshConversion::ToPolygonMesh(out, remeshed, why));
  const ql::ValidationReport report = ql::validateQuadMesh(remeshed);
  ASSERT_TRUE(report.isValid()) << report.summary();
  const ql::QuadMesh before = ql::toQuadMesh(polygons), after = ql::toQuadMesh(remeshed);
  EXPECT_EQ(after.eulerCharacteristic(), before.eulerCharacteristic());
  EXPECT_EQ(after.boundaryLoops().size(), before.boundaryLoops().size());
  EXPECT_EQ(ql::test::singularValenceHistogram(after), ql::test::singularValenceHistogram(before));
  // And its own base complex is the layout.
  EXPECT_EQ(static_cast<long long>(ql::extractBaseComplex(after).patches.size()), patches);

  vtkPolyData* arcs = chain.remesher->GetLayoutOutput();
  EXPECT_EQ(arcs->GetNumberOfLines(), ql::test::fieldValue(out, arrays::NumberOfLayoutArcs));
  EXPECT_NE(arcs->GetCellData()->GetArray(arrays::IsBoundary), nullptr);
  vtkPolyData* labelled = chain.remesher->GetLabelledInputOutput();
  auto* layoutPatch = labelled->GetCellData()->GetArray(arrays::LayoutPatchId);
  ASSERT_NE(layoutPatch, nullptr);
  // Every input face (the plate has polygons only) lies in a layout patch, and every layout
  // patch holds input faces.
  ASSERT_EQ(layoutPatch->GetNumberOfTuples(), input->GetNumberOfCells());
  std::set<long long> labels;
  for (vtkIdType f = 0; f < layoutPatch->GetNumberOfTuples(); ++f)
    labels.insert(static_cast<long long>(layoutPatch->GetTuple1(f)));
  EXPECT_EQ(*labels.begin(), 0) << "an input face in no layout patch";
  EXPECT_EQ(*labels.rbegin(), patches - 1);
  EXPECT_EQ(static_cast<long long>(labels.size()), patches);
}

TEST(vtkQuadLayoutRemesher, ChangingAlphaRerunsOnlyTheMatchingAndAfter)
{
  auto input = ql::test::toPolyData(ql::makeShellPlateWithHoles(2));
  ql::test::StageChain chain(input);
  ExecutionCounter builderRuns(chain.builder), matchingRuns(chain.matching),
    remesherRuns(chain.remesher);
  chain.remesher->Update();
  EXPECT_EQ(builderRuns.count, 1);
  EXPECT_EQ(matchingRuns.count, 1);
  chain.matching->SetAlpha(1.0);
  chain.remesher->Update();
  EXPECT_EQ(builderRuns.count, 1) << "the graph does not depend on α";
  EXPECT_EQ(matchingRuns.count, 2);
  EXPECT_EQ(remesherRuns.count, 2);
  chain.remesher->SetTargetEdgeLength(0.5);
  chain.remesher->Update();
  EXPECT_EQ(matchingRuns.count, 2) << "the selection does not depend on the sizing";
  EXPECT_EQ(remesherRuns.count, 3);
  chain.builder->SetEpsilon(0.1);
  chain.remesher->Update();
  EXPECT_EQ(builderRuns.count, 2);
  EXPECT_EQ(matchingRuns.count, 3);
}

TEST(vtkQuadLayoutRemesher, RejectsASelectionFromAnotherMesh)
{
  ql::test::StageChain chain(ql::test::toPolyData(ql::makeShellPlateWithHoles(2)));
  chain.matching->Update();
  vtkNew<vtkQuadLayoutRemesher> remesher;
  remesher->SetInputData(ql::test::toPolyData(ql::makeSubdividedCube(3)));
  remesher->SetInputData(1, chain.matching->GetOutput());
  const auto outcome = ql::test::updateAndCollectErrors(remesher);
  EXPECT_NE(outcome.filterError.find("does not fit the mesh"), std::string::npos)
    << outcome.filterError;
  EXPECT_TRUE(outcome.executiveError);
}

// The per-patch shape summaries and the per-element Verdict summaries are different arrays:
// each summary agrees with the values it summarises (a name clash once overwrote the former).
TEST(vtkQuadLayoutRemesher, PatchAndElementSummariesAreTheirOwnArrays)
{
  ql::test::StageChain chain(ql::test::toPolyData(ql::makeShellPlateWithHoles(2)));
  const auto outcome = ql::test::updateAndCollectErrors(chain.remesher);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkFieldData* fields = chain.remesher->GetOutput(0)->GetFieldData();
  vtkDataArray* perPatch = fields->GetArray(arrays::PatchAspectRatio);
  vtkDataArray* patchSummary = fields->GetArray(arrays::AspectRatioStatistics);
  ASSERT_NE(perPatch, nullptr);
  ASSERT_NE(patchSummary, nullptr);
  ASSERT_EQ(patchSummary->GetNumberOfComponents(), 3); // min, max, mean
  double lowest = perPatch->GetComponent(0, 0), highest = lowest;
  for (vtkIdType p = 0; p < perPatch->GetNumberOfTuples(); ++p)
  {
    lowest = std::min(lowest, perPatch->GetComponent(p, 0));
    highest = std::max(highest, perPatch->GetComponent(p, 0));
  }
  EXPECT_DOUBLE_EQ(patchSummary->GetComponent(0, 0), lowest);
  EXPECT_DOUBLE_EQ(patchSummary->GetComponent(0, 1), highest);

  vtkDataArray* perElement = chain.remesher->GetOutput(0)->GetCellData()->GetArray("AspectRatio");
  vtkDataArray* elementSummary = fields->GetArray("AspectRatioElementStatistics");
  ASSERT_NE(perElement, nullptr);
  ASSERT_NE(elementSummary, nullptr);
  ASSERT_EQ(elementSummary->GetNumberOfComponents(), 5); // min, p1, median, p99, max
  double range[2];
  perElement->GetRange(range, 0);
  EXPECT_DOUBLE_EQ(elementSummary->GetComponent(0, 0), range[0]);
  EXPECT_DOUBLE_EQ(elementSummary->GetComponent(0, 4), range[1]);
}
