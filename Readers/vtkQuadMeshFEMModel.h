/**
 * @class   vtkQuadMeshFEMModel
 * @brief   private: the analysis model vtkQuadMeshFEMWriter writes, in every format
 *
 * A quad surface as finite-element solvers want it: nodes (coordinates in double, node id =
 * point id + 1), 4-node shell elements (element id = cell id + 1), one element set per layout
 * patch (the `PatchId` cell array) and one node set per boundary loop. Built once from the
 * polydata and checked, so that the four format writers only format it. Not wrapped, not
 * installed.
 */
#ifndef vtkQuadMeshFEMModel_h
#define vtkQuadMeshFEMModel_h

#include <vtkType.h>

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

struct vtkQuadMeshFEMModel
{
  std::vector<std::array<double, 3>> Points;   ///< point i is node i + 1
  std::vector<std::array<vtkIdType, 4>> Quads; ///< 0-based point ids; cell i is element i + 1
  std::vector<int> PatchOfQuad;                ///< the PatchId of each quad (>= 0)
  /// The distinct patch ids, ascending; set k of every format is PATCH_<PatchIds[k]>.
  std::vector<int> PatchIds;
  /// PatchMembers[k]: the quads (0-based) of patch PatchIds[k], ascending.
  std::vector<std::vector<vtkIdType>> PatchMembers;
  /// BoundaryLoops[l]: the points (0-based) of boundary loop l in walking order, each once;
  /// BOUNDARY_<l>. Loops are numbered by their smallest boundary edge (deterministic).
  std::vector<std::vector<vtkIdType>> BoundaryLoops;
  /// Set when the input had no PatchId array: every quad is in patch 0.
  bool PatchIdsMissing = false;

  /// Names of the sets, the same in every format.
  static std::string PatchSetName(int patchId) { return "PATCH_" + std::to_string(patchId); }
  static std::string BoundarySetName(int loop) { return "BOUNDARY_" + std::to_string(loop); }
  static const char* AllElementsSetName() { return "ALL_ELEMENTS"; }
  static const char* PlaceholderMaterialName() { return "PLACEHOLDER_MATERIAL"; }

  /// Fills `model` from `input`: polygons only, each a quad with 4 distinct points; edges used
  /// by at most two quads; the int cell array `patchIdArrayName` (if present) with values >= 0.
  /// On failure returns false and says why in `error` (naming the cell or the points).
  static bool Build(vtkPolyData* input,
    const char* patchIdArrayName,
    vtkQuadMeshFEMModel& model,
    std::string& error);
};

#endif
