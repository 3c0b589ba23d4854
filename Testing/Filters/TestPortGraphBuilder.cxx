#include "FilterTestUtilities.h"
#include "vtkPortGraphPolyData.h"
#include "vtkQuadLayoutArrays.h"
#include "vtkQuadMeshConversion.h"

#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraph.h"
#include "PortGraph/PortGraphAssembly.h"
#include "vtkPortGraphBuilder.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
/// An L-shaped polyomino: its concave corner's separatrices and the convex corners give
/// near-miss candidates (DESIGN §3).
ql::PolygonMesh steppedPlate()
{
  return ql::makeShellPlateWithHoles(1);
}
} // namespace

TEST(vtkPortGraphBuilder, OutputsArraysAndCounts)
{
  const ql::PolygonMesh polygons = steppedPlate();
  vtkNew<vtkPortGraphBuilder> builder;
  builder->SetInputData(ql::test::toPolyData(polygons));
  builder->OutputConflictPairsOn();
  const auto outcome = ql::test::updateAndCollectErrors(builder);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;

  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  vtkPolyData* passed = builder->GetOutput(0);
  EXPECT_EQ(passed->GetNumberOfCells(), static_cast<vtkIdType>(polygons.polygons.size()));
  EXPECT_EQ(ql::test::fieldValue(passed, arrays::NumberOfGraphEdges),
    static_cast<long long>(graph.edges.size()));
  EXPECT_EQ(ql::test::fieldValue(passed, arrays::NumberOfGraphNodes), graph.numberOfNodes());
  EXPECT_EQ(
    ql::test::fieldValue(passed, arrays::NumberOfBaseComplexEdges), graph.numberOfBaseEdges);
  EXPECT_GT(static_cast<int>(graph.edges.size()), graph.numberOfBaseEdges) << "no candidates";
  EXPECT_GE(ql::test::fieldValue(passed, arrays::NumberOfDisjointConflicts), 0);
  auto* pairs =
    vtkIdTypeArray::SafeDownCast(passed->GetFieldData()->GetArray(arrays::ConflictPairs));
  ASSERT_NE(pairs, nullptr);
  EXPECT_EQ(pairs->GetNumberOfComponents(), 2);

  vtkPolyData* lines = builder->GetGraphOutput();
  ASSERT_EQ(lines->GetNumberOfLines(), static_cast<vtkIdType>(graph.edges.size()));
  vtkCellData* cd = lines->GetCellData();
  for (const char* name :
    { arrays::EdgeId, arrays::BaseLength, arrays::OffsetLength, arrays::Side })
    EXPECT_NE(vtkIntArray::SafeDownCast(cd->GetArray(name)), nullptr) << name;
  for (const char* name : { arrays::InBaseComplex, arrays::IsDiagonal })
    EXPECT_NE(vtkUnsignedCharArray::SafeDownCast(cd->GetArray(name)), nullptr) << name;
  auto* from = vtkIdTypeArray::SafeDownCast(cd->GetArray(arrays::PortFrom));
  ASSERT_NE(from, nullptr);
  EXPECT_EQ(from->GetNumberOfComponents(), 2);
  auto* inB = cd->GetArray(arrays::InBaseComplex);
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(inB->GetTuple1(c) != 0, c < graph.numberOfBaseEdges);
    // every polyline starts at its start port's tail
    double start[3], expected[3];
    lines->GetPoint(lines->GetCell(c)->GetPointId(0), start);
    passed->GetPoint(from->GetTypedComponent(c, 0), expected);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(start[k], expected[k], 1e-12);
  }
}

TEST(vtkPortGraphBuilder, PolyDataRoundTripRebuildsTheGraph)
{
  const ql::PolygonMesh polygons = steppedPlate();
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  const ql::TraceSet traces = ql::traceSeparatrices(mesh);
  const ql::PortGraph graph = ql::buildPortGraph(mesh, traces);
  std::vector<int> all(graph.edges.size());
  for (size_t i = 0; i < all.size(); ++i)
    all[i] = static_cast<int>(i);
  vtkNew<vtkPolyData> lines;
  vtkPortGraphPolyData::Write(mesh, polygons, graph, all, lines);
  std::vector<ql::PortGraphEdgeRecord> records;
  std::vector<int> ids;
  std::string why;
  ASSERT_TRUE(vtkPortGraphPolyData::Read(lines, records, ids, why)) << why;
  const ql::PortGraph rebuilt = ql::assemblePortGraph(mesh, traces, records, 0.0);
  ASSERT_EQ(rebuilt.edges.size(), graph.edges.size());
  EXPECT_EQ(rebuilt.numberOfNodes(), graph.numberOfNodes());
  for (size_t e = 0; e < graph.edges.size(); ++e)
  {
    const auto& a = graph.edges[e];
    const auto& b = rebuilt.edges[e];
    EXPECT_EQ(ids[e], static_cast<int>(e));
    EXPECT_EQ(a.nodeA, b.nodeA);
    EXPECT_EQ(a.nodeB, b.nodeB);
    EXPECT_EQ(a.base, b.base);
    EXPECT_EQ(a.offset, b.offset);
    ASSERT_EQ(a.pieces.size(), b.pieces.size()) << "edge " << e;
    for (size_t p = 0; p < a.pieces.size(); ++p)
    {
      EXPECT_EQ(a.pieces[p].face, b.pieces[p].face);
      EXPECT_EQ(a.pieces[p].from, b.pieces[p].from);
      EXPECT_EQ(a.pieces[p].to, b.pieces[p].to);
    }
  }
  ql::checkPortGraph(mesh, rebuilt);
}

TEST(vtkPortGraphBuilder, EpsilonShrinksTheGraph)
{
  auto input = ql::test::toPolyData(ql::makeShellPlateWithHoles(2));
  vtkNew<vtkPortGraphBuilder> builder;
  builder->SetInputData(input);
  builder->Update();
  const long long full = ql::test::fieldValue(builder->GetOutput(), arrays::NumberOfGraphEdges);
  builder->SetEpsilon(0.3);
  builder->Update();
  const long long reduced = ql::test::fieldValue(builder->GetOutput(), arrays::NumberOfGraphEdges);
  EXPECT_LE(reduced, full);
  EXPECT_GE(reduced, ql::test::fieldValue(builder->GetOutput(), arrays::NumberOfBaseComplexEdges));
  EXPECT_EQ(builder->GetGraphOutput()->GetNumberOfLines(), reduced);
}

TEST(vtkPortGraphBuilder, RejectsTriangles)
{
  ql::PolygonMesh mesh = ql::makeGrid(2, 1);
  mesh.polygons[1] = { 1, 4, 5 };
  vtkNew<vtkPortGraphBuilder> builder;
  builder->SetInputData(ql::test::toPolyData(mesh));
  const auto outcome = ql::test::updateAndCollectErrors(builder);
  EXPECT_NE(outcome.filterError.find("not a valid quad mesh"), std::string::npos);
  EXPECT_TRUE(outcome.executiveError);
  // One headline naming the filter as ParaView's menu does, then one line per problem.
  const std::string& error = outcome.filterError;
  EXPECT_EQ(error.find("not a valid quad mesh"), error.rfind("not a valid quad mesh")) << error;
  EXPECT_NE(error.find("the Quad Mesh Validator"), std::string::npos) << error;
  EXPECT_EQ(error.find("vtkQuadMeshValidator"), std::string::npos) << error;
  EXPECT_NE(error.find(":\n  face 1 has 3 corners, expected 4"), std::string::npos) << error;
  EXPECT_EQ(builder->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(builder->GetGraphOutput()->GetNumberOfCells(), 0);
}
