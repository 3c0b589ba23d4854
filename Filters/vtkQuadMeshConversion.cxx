#include "vtkQuadMeshConversion.h"

#include "Mesh/ValidateQuadMesh.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <exception>

namespace
{
/// Holds a shared object in a vtkInformation, with what it was computed from: the points of a
/// polydata, their data array and one of its cell arrays (identity and MTime), and optionally
/// the core mesh it was computed on, so that a changed input misses.
class vtkQuadMeshCoreHolder : public vtkObject
{
public:
  static vtkQuadMeshCoreHolder* New();
  vtkTypeMacro(vtkQuadMeshCoreHolder, vtkObject);

  /// The key of `input`'s current points and `cells` (its polygons or its lines).
  void SetKey(vtkPolyData* input, vtkCellArray* cells)
  {
    vtkPoints* points = input->GetPoints();
    this->Points = points;
    this->PointsData = points->GetData();
    this->PointsTime = points->GetMTime();
    this->Cells = cells;
    this->CellsTime = cells ? cells->GetMTime() : 0;
  }
  bool Fits(vtkPolyData* input, vtkCellArray* cells, const vtkQuadMeshCore* owner) const
  {
    vtkPoints* points = input->GetPoints();
    return points == this->Points && points->GetData() == this->PointsData &&
      points->GetMTime() == this->PointsTime && cells == this->Cells &&
      (cells ? cells->GetMTime() : 0) == this->CellsTime && this->Owner.lock().get() == owner;
  }

  std::shared_ptr<const void> Payload;
  std::weak_ptr<const vtkQuadMeshCore> Owner; ///< empty for the core itself

protected:
  vtkQuadMeshCoreHolder() = default;
  ~vtkQuadMeshCoreHolder() override = default;

private:
  // Compared, never dereferenced: the holder lives in the points array's information.
  const void* Points = nullptr;
  const void* PointsData = nullptr;
  const void* Cells = nullptr;
  vtkMTimeType PointsTime = 0;
  vtkMTimeType CellsTime = 0;

  vtkQuadMeshCoreHolder(const vtkQuadMeshCoreHolder&) = delete;
  void operator=(const vtkQuadMeshCoreHolder&) = delete;
};
vtkStandardNewMacro(vtkQuadMeshCoreHolder);
} // namespace

vtkInformationKeyMacro(vtkQuadMeshConversion, SHARED_CORE, ObjectBase);
vtkInformationKeyMacro(vtkQuadMeshConversion, SHARED_LAYOUT, ObjectBase);

//------------------------------------------------------------------------------
const ql::TraceSet& vtkQuadMeshCore::Traces() const
{
  std::call_once(this->TracesOnce,
    [this]
    {
      if (!this->TracesStore)
        this->TracesStore = std::make_unique<ql::TraceSet>(ql::traceSeparatrices(this->mesh));
    });
  return *this->TracesStore;
}

//------------------------------------------------------------------------------
void vtkQuadMeshCore::AdoptTraces(ql::TraceSet&& traces) const
{
  std::call_once(this->TracesOnce,
    [this, &traces] { this->TracesStore = std::make_unique<ql::TraceSet>(std::move(traces)); });
}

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
  // Double coordinates (what the readers make) are copied directly; a virtual GetPoint per
  // point showed at 1 M quads.
  auto* doubles = input->GetPoints() ? vtkDoubleArray::FastDownCast(input->GetPoints()->GetData())
                                     : static_cast<vtkDoubleArray*>(nullptr);
  if (doubles && doubles->GetNumberOfComponents() == 3)
  {
    const double* p = doubles->GetPointer(0);
    for (vtkIdType i = 0; i < numberOfPoints; ++i, p += 3)
      mesh.points[i] = ql::Vec3(p[0], p[1], p[2]);
  }
  else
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
std::shared_ptr<const vtkQuadMeshCore> vtkQuadMeshConversion::SharedCoreOrError(vtkAlgorithm* self,
  vtkPolyData* input)
{
  vtkInformation* information = nullptr;
  if (input && input->GetPoints() && input->GetPoints()->GetData() &&
    input->GetNumberOfStrips() == 0)
  {
    information = input->GetPoints()->GetData()->GetInformation();
    auto* holder = vtkQuadMeshCoreHolder::SafeDownCast(information->Get(SHARED_CORE()));
    if (holder && holder->Fits(input, input->GetPolys(), nullptr))
      return std::static_pointer_cast<const vtkQuadMeshCore>(holder->Payload);
  }
  auto core = std::make_shared<vtkQuadMeshCore>();
  if (!ToCoreOrError(self, input, core->geometry, core->mesh))
    return nullptr;
  if (information)
    Attach(input, core);
  return core;
}

//------------------------------------------------------------------------------
void vtkQuadMeshConversion::Attach(vtkPolyData* input, std::shared_ptr<vtkQuadMeshCore> core)
{
  core->geometry.polygons.clear(); // the faces are core->mesh's; do not keep them twice
  core->geometry.polygons.shrink_to_fit();
  vtkNew<vtkQuadMeshCoreHolder> holder;
  holder->Payload = std::move(core);
  input->GetPoints()->GetData()->GetInformation()->Set(SHARED_CORE(), holder);
  holder->SetKey(input, input->GetPolys()); // after Set, in case it counts in the MTime
}

//------------------------------------------------------------------------------
void vtkQuadMeshConversion::AttachValidatedCore(vtkPolyData* output, ql::PolygonMesh&& geometry)
{
  if (!output || !output->GetPoints() || !output->GetPoints()->GetData() ||
    output->GetNumberOfStrips() > 0)
    return;
  try
  {
    // What ql::toQuadMesh does once its validation passed.
    std::vector<std::array<ql::Vertex, 4>> faces(geometry.polygons.size());
    for (size_t f = 0; f < faces.size(); ++f)
      std::copy(geometry.polygons[f].begin(), geometry.polygons[f].end(), faces[f].begin());
    auto core = std::make_shared<vtkQuadMeshCore>();
    core->mesh = ql::QuadMesh(static_cast<int>(geometry.points.size()), std::move(faces));
    core->geometry = std::move(geometry);
    Attach(output, std::move(core));
  }
  catch (const std::exception&)
  {
    // Not attached: the next stage converts and reports the problem itself.
  }
}

//------------------------------------------------------------------------------
void vtkQuadMeshConversion::AttachBuiltCore(vtkPolyData* output,
  std::vector<ql::Vec3>&& points,
  ql::QuadMesh&& mesh)
{
  if (!output || !output->GetPoints() || !output->GetPoints()->GetData() ||
    output->GetNumberOfStrips() > 0)
    return;
  auto core = std::make_shared<vtkQuadMeshCore>();
  core->geometry.points = std::move(points);
  core->mesh = std::move(mesh);
  Attach(output, std::move(core));
}

//------------------------------------------------------------------------------
void vtkQuadMeshConversion::AttachLayout(vtkPolyData* selection,
  const std::shared_ptr<const vtkQuadMeshCore>& core,
  std::shared_ptr<const ql::Layout> layout)
{
  if (!selection || !selection->GetPoints() || !selection->GetPoints()->GetData() || !core)
    return;
  vtkNew<vtkQuadMeshCoreHolder> holder;
  holder->Payload = std::move(layout);
  holder->Owner = core;
  selection->GetPoints()->GetData()->GetInformation()->Set(SHARED_LAYOUT(), holder);
  holder->SetKey(selection, selection->GetLines());
}

//------------------------------------------------------------------------------
std::shared_ptr<const ql::Layout> vtkQuadMeshConversion::TakeAttachedLayout(vtkPolyData* selection,
  const vtkQuadMeshCore& core)
{
  if (!selection || !selection->GetPoints() || !selection->GetPoints()->GetData())
    return nullptr;
  auto* holder = vtkQuadMeshCoreHolder::SafeDownCast(
    selection->GetPoints()->GetData()->GetInformation()->Get(SHARED_LAYOUT()));
  if (!holder || !holder->Fits(selection, selection->GetLines(), &core))
    return nullptr;
  auto layout = std::static_pointer_cast<const ql::Layout>(holder->Payload);
  // Handed over once: the layout is per face and the selection may live on (ParaView), so it
  // is not kept there; a later run of the remesher alone builds it again.
  selection->GetPoints()->GetData()->GetInformation()->Remove(SHARED_LAYOUT());
  return layout;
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
  // Exactly sized: grown cell by cell, the arrays kept up to twice their size.
  vtkIdType corners = 0;
  for (const auto& polygon : mesh.polygons)
    corners += static_cast<vtkIdType>(polygon.size());
  polys->AllocateExact(static_cast<vtkIdType>(mesh.polygons.size()), corners);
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
