// Gmsh MSH 4.1 through Gmsh's C++ API (Debian libgmsh-dev): one in-memory model per write,
// physical groups as the sets.
//
// Gmsh's API is one global state per process and not thread-safe. GmshSession serialises the
// writes of this library with a mutex, initialises Gmsh for the write and finalises it after,
// unless the application had initialised it already; then only the model added here is
// removed and the application's current model and options are restored. (An application that
// initialised Gmsh and then removed all its models looks uninitialised: Gmsh is finalised.)
#include "vtkQuadMeshFEMExport.h"
#include "vtkQuadMeshFEMModel.h"

#include <gmsh.h>

#include <algorithm>
#include <exception>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace
{
class GmshSession
{
public:
  GmshSession()
    : Lock(Mutex())
  {
    // Gmsh 4.8 has no isInitialized(): an initialised Gmsh lists at least one model; before
    // the first initialize() the list is empty, after a finalize() the call throws.
    std::vector<std::string> models;
    try
    {
      gmsh::model::list(models);
    }
    catch (...)
    {
      models.clear();
    }
    this->Owned = models.empty();
    if (this->Owned)
      gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    else
      gmsh::model::getCurrent(this->PreviousModel);
    gmsh::option::getNumber("General.Terminal", this->PreviousTerminal);
    gmsh::option::setNumber("General.Terminal", 0); // errors come back as exceptions
    gmsh::model::add(ModelName());
  }
  ~GmshSession()
  {
    try
    {
      gmsh::model::setCurrent(ModelName());
      gmsh::model::remove();
      if (this->Owned)
        gmsh::finalize();
      else
      {
        gmsh::option::setNumber("General.Terminal", this->PreviousTerminal);
        if (!this->PreviousModel.empty())
          gmsh::model::setCurrent(this->PreviousModel);
      }
    }
    catch (...) // a destructor must not throw; Gmsh's state is then the application's problem
    {
    }
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

private:
  static std::mutex& Mutex()
  {
    static std::mutex mutex;
    return mutex;
  }
  static const char* ModelName() { return "vtkQuadMeshFEMWriter"; }

  std::lock_guard<std::mutex> Lock;
  bool Owned = false;
  std::string PreviousModel;
  double PreviousTerminal = 0.0;
};

/// Fills the current Gmsh model: surface k + 1 holds the quads of patch k, curve l + 1 the
/// boundary loop l as 2-node lines; physical groups name them.
void BuildModel(const vtkQuadMeshFEMModel& model)
{
  const std::size_t patches = model.PatchIds.size();
  std::vector<int> surfaces;
  for (std::size_t k = 0; k < patches; ++k)
    surfaces.push_back(gmsh::model::addDiscreteEntity(2, static_cast<int>(k) + 1));

  // Each node is classified on the surface of the first quad that uses it (unused points on
  // the first surface), so that every node is written once.
  std::vector<int> surfaceOfPoint(model.Points.size(), -1);
  std::vector<int> patchIndex(model.Quads.size());
  for (std::size_t k = 0; k < patches; ++k)
    for (const vtkIdType quad : model.PatchMembers[k])
      patchIndex[quad] = static_cast<int>(k);
  for (std::size_t q = 0; q < model.Quads.size(); ++q)
    for (const vtkIdType point : model.Quads[q])
      if (surfaceOfPoint[point] < 0)
        surfaceOfPoint[point] = patchIndex[q];
  std::vector<std::vector<std::size_t>> tags(patches);
  std::vector<std::vector<double>> coordinates(patches);
  for (std::size_t i = 0; i < model.Points.size(); ++i)
  {
    const int k = std::max(surfaceOfPoint[i], 0);
    tags[k].push_back(i + 1);
    coordinates[k].insert(coordinates[k].end(), model.Points[i].begin(), model.Points[i].end());
  }
  const int quadrangle = 3, line = 1; // Gmsh element types
  for (std::size_t k = 0; k < patches; ++k)
  {
    gmsh::model::mesh::addNodes(2, surfaces[k], tags[k], coordinates[k]);
    std::vector<std::size_t> elements, nodes;
    for (const vtkIdType quad : model.PatchMembers[k])
    {
      elements.push_back(static_cast<std::size_t>(quad) + 1);
      for (const vtkIdType point : model.Quads[quad])
        nodes.push_back(static_cast<std::size_t>(point) + 1);
    }
    gmsh::model::mesh::addElementsByType(surfaces[k], quadrangle, elements, nodes);
    const int group = gmsh::model::addPhysicalGroup(2, { surfaces[k] }, model.PatchIds[k] + 1);
    gmsh::model::setPhysicalName(2, group, vtkQuadMeshFEMModel::PatchSetName(model.PatchIds[k]));
  }
  const int allTag = model.PatchIds.back() + 2; // after every patch's tag
  gmsh::model::addPhysicalGroup(2, surfaces, allTag);
  gmsh::model::setPhysicalName(2, allTag, vtkQuadMeshFEMModel::AllElementsSetName());

  std::size_t nextElement = model.Quads.size() + 1;
  for (std::size_t l = 0; l < model.BoundaryLoops.size(); ++l)
  {
    const std::vector<vtkIdType>& loop = model.BoundaryLoops[l];
    const int curve = gmsh::model::addDiscreteEntity(1, static_cast<int>(l) + 1);
    std::vector<std::size_t> elements, nodes;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      elements.push_back(nextElement++);
      nodes.push_back(static_cast<std::size_t>(loop[i]) + 1);
      nodes.push_back(static_cast<std::size_t>(loop[(i + 1) % loop.size()]) + 1);
    }
    gmsh::model::mesh::addElementsByType(curve, line, elements, nodes);
    const int group = gmsh::model::addPhysicalGroup(1, { curve }, static_cast<int>(l) + 1);
    gmsh::model::setPhysicalName(
      1, group, vtkQuadMeshFEMModel::BoundarySetName(static_cast<int>(l)));
  }
}
} // namespace

bool vtkQuadMeshWriteGmsh(const vtkQuadMeshFEMModel& model,
  double /*thickness: MSH has no sections*/,
  const std::string& path,
  std::string& error)
{
  try
  {
    GmshSession session;
    BuildModel(model);
    // The physical groups' elements (quads, boundary lines), ASCII MSH 4.1; an application's
    // own settings are put back afterwards.
    const std::vector<std::pair<std::string, double>> options{
      { "Mesh.MshFileVersion", 4.1 }, { "Mesh.Binary", 0.0 }, { "Mesh.SaveAll", 0.0 }
    };
    std::vector<double> previous(options.size());
    for (std::size_t i = 0; i < options.size(); ++i)
    {
      gmsh::option::getNumber(options[i].first, previous[i]);
      gmsh::option::setNumber(options[i].first, options[i].second);
    }
    gmsh::write(path);
    for (std::size_t i = 0; i < options.size(); ++i)
      gmsh::option::setNumber(options[i].first, previous[i]);
    return true;
  }
  catch (const std::string& message) // what Gmsh 4.8 throws
  {
    error = "Gmsh: " + message;
  }
  catch (const std::exception& e)
  {
    error = std::string("Gmsh: ") + e.what();
  }
  catch (...)
  {
    error = "Gmsh failed";
  }
  return false;
}
