// Exodus II through the Exodus II library that VTK ships (VTK::exodusII, the library
// vtkExodusIIWriter itself calls). vtkExodusIIWriter (VTK 9.1 and 9.2) cannot write this model:
// it names every element type after the VTK cell ("quad" for VTK_QUAD, never SHELL4, in the
// static GetCellTypeName); it rebuilds its vtkModelMetadata on every write (CheckParameters ->
// CreateDefaultMetadata), so block attributes such as a thickness cannot be given; the blocks
// of one grid all take the grid's name; node sets come only from a reader-shaped multiblock;
// and it writes no element sets.
#include "vtkQuadMeshFEMExport.h"
#include "vtkQuadMeshFEMModel.h"

#include <vtk_exodusII.h>

#include <cstdio>
#include <string>
#include <vector>

namespace
{
/// The Exodus library's last error as text.
std::string ExodusError(const char* what)
{
  const char* message = nullptr;
  const char* function = nullptr;
  int code = 0;
  ex_get_err(&message, &function, &code);
  return std::string(what) + " (Exodus: " + (message && *message ? message : "no message") + ")";
}

/// Closes the file on every path out of the writer.
struct ExodusFile
{
  int Id = -1;
  ~ExodusFile()
  {
    if (this->Id >= 0)
      ex_close(this->Id);
  }
};

/// `names` as the char* array the Exodus API takes.
std::vector<char*> Pointers(std::vector<std::string>& names)
{
  std::vector<char*> pointers;
  for (std::string& name : names)
    pointers.push_back(&name[0]);
  return pointers;
}

bool WriteCoordinates(int exo, const vtkQuadMeshFEMModel& model)
{
  std::vector<double> x, y, z;
  for (const auto& p : model.Points)
  {
    x.push_back(p[0]);
    y.push_back(p[1]);
    z.push_back(p[2]);
  }
  std::vector<std::string> axes{ "x", "y", "z" };
  return ex_put_coord(exo, x.data(), y.data(), z.data()) >= 0 &&
    ex_put_coord_names(exo, Pointers(axes).data()) >= 0;
}

/// One SHELL4 block per patch (id patch + 1); elements are numbered block after block, so the
/// element number map takes each element back to its cell (cell id + 1).
bool WriteBlocks(int exo, const vtkQuadMeshFEMModel& model, double thickness)
{
  const int attributes = thickness > 0.0 ? 1 : 0;
  std::vector<int> elementMap;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < model.PatchIds.size(); ++k)
  {
    const std::vector<vtkIdType>& members = model.PatchMembers[k];
    const int block = model.PatchIds[k] + 1;
    if (ex_put_block(exo, EX_ELEM_BLOCK, block, "SHELL4", members.size(), 4, 0, 0, attributes) < 0)
      return false;
    std::vector<int> connectivity;
    for (const vtkIdType quad : members)
    {
      for (const vtkIdType point : model.Quads[quad])
        connectivity.push_back(static_cast<int>(point) + 1);
      elementMap.push_back(static_cast<int>(quad) + 1);
    }
    if (ex_put_conn(exo, EX_ELEM_BLOCK, block, connectivity.data(), nullptr, nullptr) < 0)
      return false;
    if (attributes)
    {
      const std::vector<double> values(members.size(), thickness);
      std::vector<std::string> attributeNames{ "THICKNESS" };
      if (ex_put_attr(exo, EX_ELEM_BLOCK, block, values.data()) < 0 ||
        ex_put_attr_names(exo, EX_ELEM_BLOCK, block, Pointers(attributeNames).data()) < 0)
        return false;
    }
    names.push_back(vtkQuadMeshFEMModel::PatchSetName(model.PatchIds[k]));
  }
  return ex_put_names(exo, EX_ELEM_BLOCK, Pointers(names).data()) >= 0 &&
    ex_put_id_map(exo, EX_ELEM_MAP, elementMap.data()) >= 0;
}

/// Node set l + 1 = BOUNDARY_<l>; element set 1 = every element.
bool WriteSets(int exo, const vtkQuadMeshFEMModel& model)
{
  std::vector<std::string> names;
  for (std::size_t l = 0; l < model.BoundaryLoops.size(); ++l)
  {
    std::vector<int> nodes;
    for (const vtkIdType point : model.BoundaryLoops[l])
      nodes.push_back(static_cast<int>(point) + 1);
    const int id = static_cast<int>(l) + 1;
    if (ex_put_set_param(exo, EX_NODE_SET, id, nodes.size(), 0) < 0 ||
      ex_put_set(exo, EX_NODE_SET, id, nodes.data(), nullptr) < 0)
      return false;
    names.push_back(vtkQuadMeshFEMModel::BoundarySetName(static_cast<int>(l)));
  }
  if (!names.empty() && ex_put_names(exo, EX_NODE_SET, Pointers(names).data()) < 0)
    return false;
  std::vector<int> all;
  for (std::size_t e = 0; e < model.Quads.size(); ++e)
    all.push_back(static_cast<int>(e) + 1);
  return ex_put_set_param(exo, EX_ELEM_SET, 1, all.size(), 0) >= 0 &&
    ex_put_set(exo, EX_ELEM_SET, 1, all.data(), nullptr) >= 0 &&
    ex_put_name(exo, EX_ELEM_SET, 1, vtkQuadMeshFEMModel::AllElementsSetName()) >= 0;
}
} // namespace

bool vtkQuadMeshWriteExodus(const vtkQuadMeshFEMModel& model,
  double thickness,
  const std::string& path,
  std::string& error)
{
  if (model.Points.size() > 2147483647u || model.Quads.size() > 2147483647u / 4)
  {
    error = "the mesh is too large for 32-bit Exodus ids";
    return false;
  }
  // Errors come back through ex_get_err (ex_opts is process-wide: left as the application set it).
  int computeWordSize = sizeof(double);
  int storageWordSize = sizeof(double); // coordinates read back bit for bit
  ExodusFile file;
  file.Id = ex_create(path.c_str(), EX_CLOBBER, &computeWordSize, &storageWordSize);
  if (file.Id < 0)
  {
    error = ExodusError("cannot create the file");
    return false;
  }
  ex_init_params init{};
  std::snprintf(init.title, sizeof init.title, "QuadLayout remeshed quad surface (SHELL4)");
  init.num_dim = 3;
  init.num_nodes = static_cast<int64_t>(model.Points.size());
  init.num_elem = static_cast<int64_t>(model.Quads.size());
  init.num_elem_blk = static_cast<int64_t>(model.PatchIds.size());
  init.num_node_sets = static_cast<int64_t>(model.BoundaryLoops.size());
  init.num_elem_sets = 1;
  init.num_elem_maps = 0;
  std::vector<std::string> info{ "Written by QuadLayout's vtkQuadMeshFEMWriter.",
    "Coordinates in the length unit of the input mesh (not scaled).",
    "Blocks PATCH_<id>: layout patches; node sets BOUNDARY_<l>: boundary loops;",
    "element set ALL_ELEMENTS. THICKNESS (if present): shell thickness, same unit." };
  if (ex_put_init_ext(file.Id, &init) < 0 ||
    ex_put_info(file.Id, static_cast<int>(info.size()), Pointers(info).data()) < 0)
  {
    error = ExodusError("cannot write the header");
    return false;
  }
  if (!WriteCoordinates(file.Id, model))
  {
    error = ExodusError("cannot write the coordinates");
    return false;
  }
  if (!WriteBlocks(file.Id, model, thickness))
  {
    error = ExodusError("cannot write the element blocks");
    return false;
  }
  if (!WriteSets(file.Id, model))
  {
    error = ExodusError("cannot write the sets");
    return false;
  }
  const int id = file.Id;
  file.Id = -1;
  if (ex_close(id) < 0)
  {
    error = ExodusError("cannot close the file");
    return false;
  }
  return true;
}
