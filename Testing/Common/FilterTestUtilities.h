#ifndef QL_FILTER_TEST_UTILITIES_H
#define QL_FILTER_TEST_UTILITIES_H

#include "Mesh/PolygonMesh.h"
#include "SharedData.h"

#include <vtkSmartPointer.h>

#include <map>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkPolyData;

namespace ql
{
namespace test
{

/// A core mesh as polydata (point ids kept).
vtkSmartPointer<vtkPolyData> toPolyData(const PolygonMesh& mesh);

/// Runs `algorithm->Update()` and collects what it reported: the filter's own error
/// message and whether the executive saw a failure.
struct UpdateOutcome
{
  std::string filterError;     ///< last vtkErrorMacro text of the filter, empty when none
  bool executiveError = false; ///< "... returned failure for request"
  std::string warning;
};
UpdateOutcome updateAndCollectErrors(vtkAlgorithm* algorithm);

/// Reads a mesh file with vtkQuadMeshReader into a PolygonMesh (point ids kept); a read error
/// is a test failure (ADD_FAILURE naming the file) and gives an empty mesh.
PolygonMesh readMesh(const std::string& path);

/// The single value of an integer field-data array, or -1 when absent.
long long fieldValue(vtkPolyData* data, const char* name);

/// The shared folder of the team (../shared), or empty when absent.
std::string sharedDirectory();

/// The shared meshes with sharp feature edges (CAD parts: creases and fillets along mesh
/// lines), in the folders' README tables; the feature tests (issue 15) run on these.
inline constexpr const char* sharpFeatureMeshes[] = { "qex_fandisk.obj",
  "qm_rockerarm.obj",
  "quadwild_joint.obj",
  "quadwild_joint_fine.obj",
  "qm_aquadom_quad.obj" };

/// One row of a README table of shared meshes: column name -> cell text.
using TableRow = std::map<std::string, std::string>;
/// Parses the markdown table number `occurrence` (0 = first) in `readme` among those with a
/// column named `keyColumn`.
std::vector<TableRow> readMarkdownTable(const std::string& readme,
  const std::string& keyColumn,
  int occurrence = 0);
/// Leading integer of a table cell ("61 [40/16/0/5]" -> 61); a cell that does not start with
/// one is a test failure naming it (and gives -1).
int leadingInteger(const std::string& cell);

/// The mesh table of `folder`/README.md (table `occurrence` among those with `keyColumn`),
/// checked before any test loops over it: a table that is absent or does not parse, a row
/// without a `file` or without a column of the header, a listed mesh that is absent, or a row
/// count different from the number of .obj files in `folder`/`subfolder` (every mesh of the
/// folder is listed, once) is a test failure (ADD_FAILURE naming the problem).
std::vector<TableRow> meshTable(const std::string& folder,
  const std::string& keyColumn,
  int occurrence = 0,
  const std::string& subfolder = "");

} // namespace test
} // namespace ql

#endif
