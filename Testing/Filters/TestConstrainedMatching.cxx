// vtkConstrainedMatching: the selection's certificate (objective <= B's,
// bound <= objective, weights summing to the objective), its error without a port graph and
// its warning at the time limit.
#include "FilterTestUtilities.h"
#include "vtkQuadLayoutArrays.h"

#include "Mesh/MeshGenerators.h"
#include "vtkConstrainedMatching.h"
#include "vtkPortGraphBuilder.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
double doubleField(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() ? a->GetTuple1(0) : -1.0;
}

std::string stringField(vtkPolyData* data, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : std::string();
}

/// builder -> matching on one input.
struct Matching
{
  vtkNew<vtkPortGraphBuilder> builder;
  vtkNew<vtkConstrainedMatching> matching;
  explicit Matching(const ql::PolygonMesh& mesh)
  {
    builder->SetInputData(ql::test::toPolyData(mesh));
    matching->SetInputConnection(0, builder->GetOutputPort(0));
    matching->SetGraphConnection(builder->GetOutputPort(1));
  }
};
} // namespace

TEST(vtkConstrainedMatching, SelectionCarriesItsCertificate)
{
  Matching chain(ql::makeShellPlateWithHoles(1));
  const auto outcome = ql::test::updateAndCollectErrors(chain.matching);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkPolyData* selected = chain.matching->GetOutput();
  EXPECT_EQ(stringField(selected, arrays::Status), "Optimal");
  const double objective = doubleField(selected, arrays::Objective);
  EXPECT_LE(objective, doubleField(selected, arrays::BaseComplexObjective));
  EXPECT_LE(doubleField(selected, arrays::LowerBound), objective + 1e-9);
  vtkDataArray* weight = selected->GetCellData()->GetArray(arrays::Weight);
  ASSERT_NE(weight, nullptr);
  ASSERT_EQ(weight->GetNumberOfTuples(), selected->GetNumberOfLines());
  double sum = 0;
  for (vtkIdType i = 0; i < weight->GetNumberOfTuples(); ++i)
    sum += weight->GetTuple1(i);
  EXPECT_NEAR(sum, objective, 1e-9 * std::max(1.0, objective));
}

TEST(vtkConstrainedMatching, MissingGraphIsAnError)
{
  vtkNew<vtkPortGraphBuilder> builder;
  builder->SetInputData(ql::test::toPolyData(ql::makeShellPlateWithHoles(1)));
  vtkNew<vtkConstrainedMatching> matching;
  matching->SetInputConnection(0, builder->GetOutputPort(0)); // no graph on port 1
  const auto outcome = ql::test::updateAndCollectErrors(matching);
  EXPECT_NE(outcome.filterError.find("No port graph on input port 1"), std::string::npos)
    << outcome.filterError;
  EXPECT_NE(outcome.filterError.find("Port Graph Builder"), std::string::npos)
    << outcome.filterError;
  EXPECT_TRUE(outcome.executiveError);
  EXPECT_EQ(matching->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkConstrainedMatching, TimeLimitKeepsTheBestLayoutWithAWarning)
{
  // The generated meshes solve within a millisecond; qex_botijo_quadcover (1096 faces) needs
  // about 0.3 s, far more than the 1 ms allowed here on any machine: the solve stops at the
  // limit and returns a layout no worse than B, with its gap.
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    GTEST_SKIP() << "no shared folder (QUADLAYOUT_SHARED_DIR)";
  Matching chain(ql::test::readMesh(shared + "/data/real/qex_botijo_quadcover.obj"));
  chain.builder->Update();
  chain.matching->SetTimeLimit(0.001);
  const auto outcome = ql::test::updateAndCollectErrors(chain.matching);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkPolyData* selected = chain.matching->GetOutput();
  ASSERT_EQ(stringField(selected, arrays::Status), "TimeLimit");
  EXPECT_NE(outcome.warning.find("Time limit of 0.001 s reached"), std::string::npos)
    << outcome.warning;
  const double objective = doubleField(selected, arrays::Objective);
  EXPECT_LE(objective, doubleField(selected, arrays::BaseComplexObjective));
  EXPECT_LE(doubleField(selected, arrays::LowerBound), objective + 1e-9);
  EXPECT_GE(doubleField(selected, arrays::Gap), 0.0);
}
