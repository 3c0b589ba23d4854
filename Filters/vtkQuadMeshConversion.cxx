#include "vtkQuadMeshConversion.h"

#include "Mesh/ValidateQuadMesh.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <exception>

//------------------------------------------------------------------------------
bool vtkQuadMeshConversion::ToPolygonMesh(vtkPolyData* input,
  ql::PolygonMesh& mesh,
  std::string& why)
{
  mesh = ql::PolygonMesh();
  if (!input)
  {
    why = "no input";
    return false;
  }
  if (input->GetNumberOfStrips() > 0)
  {
    why = "the input has " + std::to_string(input->GetNumberOfStrips()) +
      " triangle strips (a triangle format), not quads";
    return false;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  mesh.points.resize(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    mesh.points[i] = ql::Vec3(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = input->GetPolys();
  if (!polys)
    return true;
  mesh.polygons.reserve(polys->GetNumberOfCells());
  auto iterator = vtk::TakeSmartPointer(polys->NewIterator());
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iterator->GetCurrentCell(size, ids);
    mesh.polygons.emplace_back(ids, ids + size);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkQuadMeshConversion::ToCore(vtkPolyData* input,
  ql::PolygonMesh& geometry,
  ql::QuadMesh& mesh,
  std::string& why)
{
  if (!ToPolygonMesh(input, geometry, why))
  {
    why = "  " + why;
    return false;
  }
  try
  {
    mesh = ql::toQuadMesh(geometry);
  }
  catch (const ql::InvalidMeshError& e)
  {
    why = e.problems();
    return false;
  }
  catch (const std::exception& e)
  {
    why = std::string("  ") + e.what();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkQuadMeshConversion::InvalidInputMessage(const std::string& problems)
{
  return "Input is not a valid quad mesh (the Quad Mesh Validator marks every problem):\n" +
    problems;
}

//------------------------------------------------------------------------------
bool vtkQuadMeshConversion::ToCoreOrError(vtkAlgorithm* self,
  vtkPolyData* input,
  ql::PolygonMesh& geometry,
  ql::QuadMesh& mesh)
{
  std::string why;
  if (ToCore(input, geometry, mesh, why))
    return true;
  vtkErrorWithObjectMacro(self, << InvalidInputMessage(why));
  return false;
}

//------------------------------------------------------------------------------
void vtkQuadMeshConversion::ToPolyData(const ql::PolygonMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (const auto& polygon : mesh.polygons)
  {
    ids.assign(polygon.begin(), polygon.end());
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
}

//------------------------------------------------------------------------------
ql::Vec3 vtkQuadMeshConversion::SurfacePoint(const ql::QuadMesh& mesh,
  const ql::PolygonMesh& geometry,
  ql::Face f,
  double x,
  double y)
{
  const auto& q = mesh.face(f);
  return (1 - x) * (1 - y) * geometry.points[q[0]] + x * (1 - y) * geometry.points[q[1]] +
    x * y * geometry.points[q[2]] + (1 - x) * y * geometry.points[q[3]];
}
