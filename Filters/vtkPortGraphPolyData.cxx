#include "vtkPortGraphPolyData.h"

#include "vtkQuadLayoutArrays.h"
#include "vtkQuadLayoutFieldData.h"
#include "vtkQuadMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

namespace
{
/// Position on the surface of a point of a face's unit square.
ql::Vec3 surfacePoint(const ql::QuadMesh& mesh,
  const ql::PolygonMesh& geometry,
  ql::Face f,
  const ql::FacePoint& p,
  std::int64_t denominator)
{
  return vtkQuadMeshConversion::SurfacePoint(
    mesh, geometry, f, double(p.x) / double(denominator), double(p.y) / double(denominator));
}

} // namespace

//------------------------------------------------------------------------------
void vtkPortGraphPolyData::Write(const ql::QuadMesh& mesh,
  const ql::PolygonMesh& geometry,
  const ql::PortGraph& graph,
  const std::vector<int>& edges,
  vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto edgeId = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::EdgeId);
  auto from = vtkQuadLayoutFieldData::Named<vtkIdTypeArray>(vtkQuadLayoutArrays::PortFrom, 2);
  auto to = vtkQuadLayoutFieldData::Named<vtkIdTypeArray>(vtkQuadLayoutArrays::PortTo, 2);
  auto base = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::BaseLength);
  auto offset = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::OffsetLength);
  auto side = vtkQuadLayoutFieldData::Named<vtkIntArray>(vtkQuadLayoutArrays::Side);
  auto inB =
    vtkQuadLayoutFieldData::Named<vtkUnsignedCharArray>(vtkQuadLayoutArrays::InBaseComplex);
  auto diagonal =
    vtkQuadLayoutFieldData::Named<vtkUnsignedCharArray>(vtkQuadLayoutArrays::IsDiagonal);
  const std::vector<ql::PortGraphEdgeRecord> records = ql::portGraphRecords(mesh, graph);
  // Exactly sized: grown point by point, the arrays kept up to twice their size (a million
  // quads' graph has two million points, 50 MB of them).
  vtkIdType numberOfPoints = 0;
  for (const int id : edges)
  {
    const ql::PortGraphEdge& e = graph.edges[id];
    numberOfPoints +=
      1 + static_cast<vtkIdType>(e.inBaseComplex ? e.pieces.size() / 2 : e.pieces.size());
  }
  points->Allocate(numberOfPoints);
  lines->AllocateExact(static_cast<vtkIdType>(edges.size()), numberOfPoints);
  std::vector<vtkIdType> ids;
  for (const int id : edges)
  {
    const ql::PortGraphEdge& e = graph.edges[id];
    ids.clear();
    if (e.inBaseComplex)
    { // along mesh edges: the trace's vertices
      ids.push_back(points->InsertNextPoint(geometry.points[e.vertexA].data()));
      const std::size_t steps = e.pieces.size() / 2; // two pieces per halfedge
      for (std::size_t k = 0; k < steps; ++k)
      {
        const ql::SeparatrixPiece& piece = e.pieces[2 * k];
        ids.push_back(points->InsertNextPoint(
          surfacePoint(mesh, geometry, piece.face, piece.to, piece.denominator).data()));
      }
    }
    else
    {
      const ql::SeparatrixPiece& first = e.pieces.front();
      ids.push_back(points->InsertNextPoint(
        surfacePoint(mesh, geometry, first.face, first.from, first.denominator).data()));
      for (const ql::SeparatrixPiece& piece : e.pieces)
        ids.push_back(points->InsertNextPoint(
          surfacePoint(mesh, geometry, piece.face, piece.to, piece.denominator).data()));
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    const ql::PortGraphEdgeRecord& r = records[id];
    edgeId->InsertNextValue(id);
    const vtkIdType fromPair[2] = { r.fromA, r.fromB };
    const vtkIdType toPair[2] = { r.toA, r.toB };
    from->InsertNextTypedTuple(fromPair);
    to->InsertNextTypedTuple(toPair);
    base->InsertNextValue(r.base);
    offset->InsertNextValue(r.offset);
    side->InsertNextValue(r.side);
    inB->InsertNextValue(r.inBaseComplex ? 1 : 0);
    diagonal->InsertNextValue(e.isDiagonal ? 1 : 0);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(edgeId);
  cd->AddArray(from);
  cd->AddArray(to);
  cd->AddArray(base);
  cd->AddArray(offset);
  cd->AddArray(side);
  cd->AddArray(inB);
  cd->AddArray(diagonal);
}

//------------------------------------------------------------------------------
bool vtkPortGraphPolyData::Read(vtkPolyData* input,
  std::vector<ql::PortGraphEdgeRecord>& records,
  std::vector<int>& edgeIds,
  std::string& why)
{
  records.clear();
  edgeIds.clear();
  vtkCellData* cd = input->GetCellData();
  const vtkIdType n = input->GetNumberOfCells();
  const auto get = [&](const char* name, int components) -> vtkDataArray*
  {
    vtkDataArray* a = cd->GetArray(name);
    if (!a || a->GetNumberOfComponents() != components || a->GetNumberOfTuples() != n)
    {
      why = std::string("the port graph input lacks the cell array ") + name + " (" +
        std::to_string(components) +
        " component(s), one per edge); connect output port 1 of "
        "vtkPortGraphBuilder";
      return nullptr;
    }
    return a;
  };
  vtkDataArray* id = get(vtkQuadLayoutArrays::EdgeId, 1);
  vtkDataArray* from = id ? get(vtkQuadLayoutArrays::PortFrom, 2) : nullptr;
  vtkDataArray* to = from ? get(vtkQuadLayoutArrays::PortTo, 2) : nullptr;
  vtkDataArray* base = to ? get(vtkQuadLayoutArrays::BaseLength, 1) : nullptr;
  vtkDataArray* offset = base ? get(vtkQuadLayoutArrays::OffsetLength, 1) : nullptr;
  vtkDataArray* side = offset ? get(vtkQuadLayoutArrays::Side, 1) : nullptr;
  vtkDataArray* inB = side ? get(vtkQuadLayoutArrays::InBaseComplex, 1) : nullptr;
  if (!inB)
    return false;
  for (vtkIdType c = 0; c < n; ++c)
  {
    ql::PortGraphEdgeRecord r;
    r.fromA = static_cast<int>(from->GetComponent(c, 0));
    r.fromB = static_cast<int>(from->GetComponent(c, 1));
    r.toA = static_cast<int>(to->GetComponent(c, 0));
    r.toB = static_cast<int>(to->GetComponent(c, 1));
    r.base = static_cast<int>(base->GetComponent(c, 0));
    r.offset = static_cast<int>(offset->GetComponent(c, 0));
    r.side = static_cast<int>(side->GetComponent(c, 0));
    r.inBaseComplex = inB->GetComponent(c, 0) != 0;
    records.push_back(r);
    edgeIds.push_back(static_cast<int>(id->GetComponent(c, 0)));
  }
  return true;
}
