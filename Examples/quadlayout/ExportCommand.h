#ifndef QL_CLI_EXPORT_COMMAND_H
#define QL_CLI_EXPORT_COMMAND_H

#include <string>
#include <vector>

class vtkPolyData;

namespace qlcli
{

/// The formats of `run --export`: "exo,inp,bdf,msh" -> {"exo", "inp", "bdf", "msh"} (in the
/// order given, each once). An unknown or empty name throws InputError (exit code 1), so that
/// `run` stops before computing anything.
std::vector<std::string> parseExportFormats(const std::string& list);

/// Writes `directory`/remeshed.<format> for every format through vtkQuadMeshFEMWriter (sets from
/// PatchId and the boundary loops; a shell section when `thickness` > 0) and prints one line per
/// file on stderr. A failed write throws InputError with the writer's reason; the writer never
/// leaves a partial file under the final name.
void exportRemeshed(vtkPolyData* remeshed,
  const std::string& directory,
  const std::vector<std::string>& formats,
  double thickness);

} // namespace qlcli

#endif
