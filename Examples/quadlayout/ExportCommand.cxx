#include "ExportCommand.h"

#include "StagePipeline.h" // InputError

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkQuadMeshFEMWriter.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace qlcli
{

namespace
{
const std::vector<std::string> knownFormats{ "exo", "inp", "bdf", "msh" };

/// The text of the writer's last error, without VTK's "ERROR: In file, line" prefix.
void keepErrorText(vtkObject*, unsigned long, void* clientData, void* callData)
{
  std::string text = callData ? static_cast<const char*>(callData) : "";
  const std::size_t sender = text.find("): ");
  if (sender != std::string::npos)
    text = text.substr(sender + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  *static_cast<std::string*>(clientData) = text;
}
} // namespace

//------------------------------------------------------------------------------
std::vector<std::string> parseExportFormats(const std::string& list)
{
  std::vector<std::string> formats;
  std::stringstream stream(list);
  std::string name;
  while (std::getline(stream, name, ','))
  {
    if (std::find(knownFormats.begin(), knownFormats.end(), name) == knownFormats.end())
      throw InputError("--export: unknown format '" + name +
        "'; known: exo (Exodus II), inp (Abaqus), bdf (Nastran), msh (Gmsh 4.1)");
    if (std::find(formats.begin(), formats.end(), name) == formats.end())
      formats.push_back(name);
  }
  if (formats.empty() || list.back() == ',')
    throw InputError("--export: empty format name in '" + list + "'");
  return formats;
}

//------------------------------------------------------------------------------
void exportRemeshed(vtkPolyData* remeshed,
  const std::string& directory,
  const std::vector<std::string>& formats,
  double thickness)
{
  for (const std::string& format : formats)
  {
    const std::string path = directory + "/remeshed." + format;
    std::string error;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(keepErrorText);
    observer->SetClientData(&error);
    vtkNew<vtkQuadMeshFEMWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, observer);
    writer->SetFileName(path.c_str());
    writer->SetShellThickness(thickness);
    writer->SetInputData(remeshed);
    if (!writer->Write())
      throw InputError(error.empty() ? "cannot write " + path : error);
    std::cerr << "quadlayout: exported " << path << std::endl;
  }
}

} // namespace qlcli
