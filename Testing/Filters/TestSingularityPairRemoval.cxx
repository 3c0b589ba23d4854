// Singularity-pair removal through the filters (DESIGN §9): vtkConstrainedMatching's removal
// properties and outputs, and vtkQuadLayoutRemesher remeshing the patches that hold the pairs.
#include "FilterTestUtilities.h"
#include "StageChain.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadMeshConversion.h"

#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
int singularVertices(const ql::QuadMesh& mesh)
{
  int count = 0;
  for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    count += mesh.isSingular(v) ? 1 : 0;
  return count;
}

/// The quad mesh of a filter's output (points included: the validator checks them).
ql::QuadMesh coreOf(vtkPolyData* data)
{
  ql::PolygonMesh polygons;
  std::string why;
  if (!vtkQuadMeshConversion::ToPolygonMesh(data, polygons, why))
    ADD_FAILURE() << "not a polygon mesh: " << why;
  return ql::toQuadMesh(polygons);
}
} // namespace

TEST(vtkConstrainedMatching, PairRemovalPropertiesHaveTheirDefaults)
{
  vtkNew<vtkConstrainedMatching> matcher;
  EXPECT_FALSE(matcher->GetRemoveSingularityPairs());
  EXPECT_EQ(matcher->GetMaximumPairSize(), 8);
  EXPECT_EQ(matcher->GetPairWeight(), 100.0);
  EXPECT_EQ(matcher->GetNumberOfOutputPorts(), 2);
  matcher->SetMaximumPairSize(0);
  EXPECT_EQ(matcher->GetMaximumPairSize(), 1);
  matcher->SetPairWeight(-1);
  EXPECT_EQ(matcher->GetPairWeight(), 0.0);
  matcher->RemoveSingularityPairsOn();
  std::ostringstream printed;
  matcher->Print(printed);
  for (const char* text : { "RemoveSingularityPairs: 1", "MaximumPairSize: 1", "PairWeight: 0" })
    EXPECT_NE(printed.str().find(text), std::string::npos) << text << " in\n" << printed.str();
}

TEST(vtkConstrainedMatching, RemovedPairsAreRemeshedAway)
{
  const ql::PolygonMesh polygons = ql::makeGridWithRotatedEdge(12, 12, 5, 5);
  const ql::QuadMesh input = ql::toQuadMesh(polygons);
  vtkSmartPointer<vtkPolyData> data = ql::test::toPolyData(polygons);
  ql::test::StageChain chain(data);
  chain.matching->RemoveSingularityPairsOn();
  const auto outcome = ql::test::updateAndCollectErrors(chain.remesher);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkPolyData* selection = chain.matching->GetOutput(0);
  vtkPolyData* pairs = chain.matching->GetPairsOutput();
  const long long removed = ql::test::fieldValue(selection, arrays::RemovedSingularityPairs);
  EXPECT_EQ(removed, 2);
  EXPECT_EQ(ql::test::fieldValue(selection, arrays::RemovablePairs), pairs->GetNumberOfCells());
  vtkDataArray* removedVertices = selection->GetFieldData()->GetArray(arrays::RemovedSingularities);
  ASSERT_NE(removedVertices, nullptr);
  EXPECT_EQ(removedVertices->GetNumberOfTuples(), 2 * removed);
  for (vtkIdType i = 0; i < removedVertices->GetNumberOfTuples(); ++i)
  {
    const int v = static_cast<int>(removedVertices->GetTuple1(i));
    EXPECT_EQ(input.valence(v), i % 2 == 0 ? 3 : 5);
  }
  vtkDataArray* flag = pairs->GetCellData()->GetArray(arrays::PairRemoved);
  vtkDataArray* size = pairs->GetCellData()->GetArray(arrays::PairSize);
  ASSERT_TRUE(flag && size);
  long long flagged = 0;
  for (vtkIdType c = 0; c < pairs->GetNumberOfCells(); ++c)
  {
    flagged += static_cast<long long>(flag->GetTuple1(c));
    EXPECT_LE(size->GetTuple1(c), 4);
  }
  EXPECT_EQ(flagged, removed);

  const ql::QuadMesh output = coreOf(chain.remesher->GetOutput(0));
  EXPECT_EQ(singularVertices(output), singularVertices(input) - 2 * removed);
  EXPECT_EQ(output.eulerCharacteristic(), input.eulerCharacteristic());
  EXPECT_EQ(output.boundaryLoops().size(), input.boundaryLoops().size());
}

TEST(vtkConstrainedMatching, WithoutRemovalNoPairIsReported)
{
  vtkSmartPointer<vtkPolyData> data =
    ql::test::toPolyData(ql::makeGridWithRotatedEdge(12, 12, 5, 5));
  ql::test::StageChain chain(data);
  const auto outcome = ql::test::updateAndCollectErrors(chain.remesher);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkPolyData* selection = chain.matching->GetOutput(0);
  EXPECT_EQ(selection->GetFieldData()->GetArray(arrays::RemovedSingularities), nullptr);
  EXPECT_EQ(chain.matching->GetPairsOutput()->GetNumberOfCells(), 0);
  // The removal-free remesh keeps every singular vertex (DESIGN §6).
  const ql::QuadMesh output = coreOf(chain.remesher->GetOutput(0));
  const ql::QuadMesh input = ql::toQuadMesh(ql::makeGridWithRotatedEdge(12, 12, 5, 5));
  EXPECT_EQ(singularVertices(output), singularVertices(input));
}
