// vtkConstrainedMatching on its own (DESIGN §5–6): its properties, its errors (no graph, a graph
// of another mesh), the time-limit warning, and the field data against the core's certificate.
#include "FilterTestUtilities.h"
#include "StageChain.h"
#include "vtkConstrainedMatching.h"
#include "vtkPortGraphBuilder.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
double realField(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : std::nan("");
}

/// A graph builder on `polygons` and a matcher connected to it.
struct Chain
{
  vtkNew<vtkPortGraphBuilder> builder;
  vtkNew<vtkConstrainedMatching> matcher;
  explicit Chain(const ql::PolygonMesh& polygons)
  {
    builder->SetInputData(ql::test::toPolyData(polygons));
    matcher->SetInputConnection(0, builder->GetOutputPort(0));
    matcher->SetGraphConnection(builder->GetOutputPort(1));
  }
};

/// The figures of an output that every result must satisfy (DESIGN §5): objective <= B's,
/// bound <= objective, gap consistent, Σ Weight = objective, Weight = base + α·offset.
void expectConsistentFigures(vtkPolyData* out, double alpha)
{
  const double objective = realField(out, arrays::Objective);
  const double base = realField(out, arrays::BaseComplexObjective);
  const double bound = realField(out, arrays::LowerBound);
  EXPECT_LE(objective, base + 1e-9);
  EXPECT_LE(bound, objective + 1e-9);
  EXPECT_NEAR(realField(out, arrays::Gap), (objective - bound) / std::max(1.0, objective), 1e-12);
  EXPECT_DOUBLE_EQ(realField(out, arrays::Alpha), alpha);
  vtkDataArray* weight = out->GetCellData()->GetArray(arrays::Weight);
  vtkDataArray* baseLength = out->GetCellData()->GetArray(arrays::BaseLength);
  vtkDataArray* offsetLength = out->GetCellData()->GetArray(arrays::OffsetLength);
  ASSERT_TRUE(weight && baseLength && offsetLength);
  ASSERT_EQ(weight->GetNumberOfTuples(), out->GetNumberOfCells());
  double sum = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_DOUBLE_EQ(
      weight->GetTuple1(c), baseLength->GetTuple1(c) + alpha * offsetLength->GetTuple1(c));
    sum += weight->GetTuple1(c);
  }
  EXPECT_NEAR(sum, objective, 1e-9 * std::max(1.0, objective));
  EXPECT_LE(ql::test::fieldValue(out, arrays::NumberOfLayoutPatches),
    ql::test::fieldValue(out, arrays::NumberOfBaseComplexPatches));
}
} // namespace

TEST(vtkConstrainedMatching, PropertiesHaveTheirDefaultsAndRanges)
{
  vtkNew<vtkConstrainedMatching> matcher;
  EXPECT_EQ(matcher->GetAlpha(), 10.0);
  EXPECT_EQ(matcher->GetTimeLimit(), 60.0);
  EXPECT_EQ(matcher->GetStrategy(), vtkConstrainedMatching::LemonBranchAndBound);
  EXPECT_EQ(matcher->GetThreads(), 1);
  EXPECT_EQ(matcher->GetRelativeGap(), 0.0);
  EXPECT_EQ(matcher->GetNumberOfInputPorts(), 2);
  matcher->SetAlpha(-1);
  EXPECT_EQ(matcher->GetAlpha(), 0.0);
  matcher->SetTimeLimit(0);
  EXPECT_EQ(matcher->GetTimeLimit(), 0.001);
  matcher->SetStrategy(7);
  EXPECT_EQ(matcher->GetStrategy(), vtkConstrainedMatching::CbcAllPairs);
  matcher->SetThreads(0);
  EXPECT_EQ(matcher->GetThreads(), 1);
  matcher->SetRelativeGap(2);
  EXPECT_EQ(matcher->GetRelativeGap(), 1.0);
  std::ostringstream printed;
  matcher->SetAlpha(2.5);
  matcher->Print(printed);
  for (const char* text :
    { "Alpha: 2.5", "TimeLimit: 0.001", "Strategy: 2", "Threads: 1", "RelativeGap: 1" })
    EXPECT_NE(printed.str().find(text), std::string::npos) << text << " in\n" << printed.str();
}

TEST(vtkConstrainedMatching, FieldDataCertifyTheSolution)
{
  for (const int strategy : { vtkConstrainedMatching::LemonBranchAndBound,
         vtkConstrainedMatching::CbcLazyCliques,
         vtkConstrainedMatching::CbcAllPairs })
  {
    SCOPED_TRACE(strategy);
    Chain chain(ql::makeShellPlateWithHoles(1));
    chain.matcher->SetStrategy(strategy);
    chain.matcher->SetAlpha(5);
    const auto outcome = ql::test::updateAndCollectErrors(chain.matcher);
    ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
    EXPECT_TRUE(outcome.warning.empty()) << outcome.warning;
    vtkPolyData* out = chain.matcher->GetOutput();
    EXPECT_EQ(ql::test::stringField(out, arrays::Status), "Optimal");
    EXPECT_EQ(ql::test::stringField(out, arrays::Strategy),
      strategy == 0     ? "LemonBranchAndBound"
        : strategy == 1 ? "CbcLazyCliques"
                        : "CbcAllPairs");
    EXPECT_GT(out->GetNumberOfCells(), 0);
    expectConsistentFigures(out, 5.0);
    EXPECT_LT(realField(out, arrays::Objective), realField(out, arrays::BaseComplexObjective))
      << "the plate's B is not optimal";
    EXPECT_EQ(ql::test::fieldValue(out, arrays::NoGoodRounds), 0);
  }
}

TEST(vtkConstrainedMatching, MissingGraphIsAnError)
{
  vtkNew<vtkConstrainedMatching> matcher;
  matcher->SetInputData(0, ql::test::toPolyData(ql::makeShellPlateWithHoles(1)));
  const auto outcome = ql::test::updateAndCollectErrors(matcher);
  EXPECT_TRUE(!outcome.filterError.empty() || outcome.executiveError);
  EXPECT_EQ(matcher->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkConstrainedMatching, GraphOfAnotherMeshIsAnError)
{
  Chain chain(ql::makeShellPlateWithHoles(1));
  chain.builder->Update();
  vtkNew<vtkPolyData> graph;
  graph->DeepCopy(chain.builder->GetOutput(1));
  vtkNew<vtkConstrainedMatching> matcher;
  matcher->SetInputData(0, ql::test::toPolyData(ql::makeSubdividedCube(3)));
  matcher->SetInputData(1, graph);
  const auto outcome = ql::test::updateAndCollectErrors(matcher);
  EXPECT_TRUE(outcome.executiveError);
  EXPECT_FALSE(outcome.filterError.empty());
  EXPECT_NE(outcome.filterError.find("port graph"), std::string::npos) << outcome.filterError;
  EXPECT_EQ(matcher->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkConstrainedMatching, TimeLimitGivesAWarningAndItsGap)
{
  // 1 ms on the gargoyle, whose optimum takes the branch-and-bound seconds (DESIGN "Reference
  // results"): the limit strikes on any machine.
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  Chain chain(ql::test::readMesh(shared + "/data/real/quadriflow_gargoyle.obj"));
  chain.matcher->SetTimeLimit(0.001);
  const auto outcome = ql::test::updateAndCollectErrors(chain.matcher);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  EXPECT_NE(outcome.warning.find("Time limit of 0.001 s reached"), std::string::npos)
    << outcome.warning;
  vtkPolyData* out = chain.matcher->GetOutput();
  EXPECT_EQ(ql::test::stringField(out, arrays::Status), "TimeLimit");
  EXPECT_GT(realField(out, arrays::Gap), 0.0);
  expectConsistentFigures(out, 10.0);
}
