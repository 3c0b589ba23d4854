/**
 * @class   vtkQuadMeshFEMWriter
 * @brief   writes a remeshed quad surface as a finite-element shell model (Exodus II, Abaqus,
 * Nastran, Gmsh)
 *
 * For shell analysts: the output of vtkQuadLayoutRemesher as an analysis mesh, in the format
 * the file name's extension (or Format) names:
 * - `.exo` / `.e`: Exodus II (MOOSE, Sierra, Cubit, ParaView). One SHELL4 element block per
 *   layout patch (id patch + 1, named PATCH_<id>), one node set per boundary loop (id loop + 1,
 *   BOUNDARY_<l>), the element set ALL_ELEMENTS (id 1), the element number map = cell id + 1;
 *   with a thickness, one block attribute THICKNESS.
 * - `.inp`: Abaqus. *NODE, *ELEMENT TYPE=S4R (ELSET=ALL_ELEMENTS), *ELSET PATCH_<id>,
 *   *NSET BOUNDARY_<l>; with a thickness, *SHELL SECTION on ALL_ELEMENTS and the material.
 * - `.bdf` / `.nas`: Nastran bulk data. GRID* (large field, 16 characters: at least 12
 *   significant digits), CQUAD4 with property id PID = patch + 1 (the patch's element set; the
 *   names are in comments, bulk data has none), SET1 BOUNDARY_<l> (id l + 1) and SET1
 *   ALL_ELEMENTS (id loops + 1); with a thickness, PSHELL per patch and MAT1.
 * - `.msh`: Gmsh MSH 4.1 (Gmsh, FEniCS/dolfinx, GetDP). One discrete surface per
 *   patch; physical surfaces PATCH_<id> (tag patch + 1) and ALL_ELEMENTS; per boundary loop a
 *   curve of 2-node line elements, physical curve BOUNDARY_<l> (tag l + 1): its nodes are the
 *   node set. MSH has no section, so the thickness is not written there.
 *
 * Everywhere: 4-node shell elements in the input's point order (normals as the input's), node
 * id = point id + 1, element id = cell id + 1, coordinates in the units of the input (the
 * writer never scales). The placeholder material is PLACEHOLDER_MATERIAL with E = 1, nu = 0.3:
 * a stand-in to be replaced, not a material. Exodus has no materials; only the thickness goes
 * there.
 *
 * Input (port 0): vtkPolyData of quads (no verts, lines or strips), manifold edges, with the
 * cell array PatchIdArrayName (default `PatchId`). Without that array every quad is put in
 * PATCH_0 (warning).
 *
 * Errors (vtkErrorMacro naming the file; Write() returns 0; GetErrorCode() is set): no
 * FileName, an unknown extension, a cell that is not a quad (its id), a negative or fractional
 * patch id (the cell), a non-manifold edge (its points), a file that cannot be created (the
 * system's reason). The file is written under a temporary name in the same directory and
 * renamed at the end, so a failed write never leaves a partial file under FileName.
 *
 * Thread safety: the `.msh` writer drives Gmsh, whose API is one global state per process. Gmsh
 * writes are serialised by a process-wide mutex; Gmsh is initialised for the write and
 * finalised after it unless the application had initialised it (then its models are left as
 * they were). Other code using Gmsh concurrently in the same process is not protected.
 *
 * @sa vtkQuadMeshWriter vtkQuadLayoutRemesher
 */
#ifndef vtkQuadMeshFEMWriter_h
#define vtkQuadMeshFEMWriter_h

#include "vtkQuadLayoutReadersModule.h"
#include "vtkQuadMeshPolyDataWriter.h"

class QUADLAYOUTREADERS_EXPORT vtkQuadMeshFEMWriter : public vtkQuadMeshPolyDataWriter
{
public:
  static vtkQuadMeshFEMWriter* New();
  vtkTypeMacro(vtkQuadMeshFEMWriter, vtkQuadMeshPolyDataWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The formats; FromExtension (the default) picks one by the file name's extension.
  enum FormatType
  {
    FromExtension = 0,
    Exodus = 1,
    Abaqus = 2,
    Nastran = 3,
    Gmsh = 4
  };

  ///@{
  /**
   * The format. Default FromExtension.
   */
  vtkSetClampMacro(Format, int, FromExtension, Gmsh);
  vtkGetMacro(Format, int);
  ///@}

  ///@{
  /**
   * Shell thickness in the input's length unit; > 0 writes the shell section (Abaqus *SHELL
   * SECTION, Nastran PSHELL, Exodus attribute THICKNESS) with the placeholder material. Default
   * 0: no section.
   */
  vtkSetClampMacro(ShellThickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShellThickness, double);
  ///@}

  ///@{
  /**
   * The integer cell array that numbers the patches (element sets). Default "PatchId".
   */
  vtkSetStringMacro(PatchIdArrayName);
  vtkGetStringMacro(PatchIdArrayName);
  ///@}

  /**
   * The extensions this writer accepts, as ".bdf .e .exo .inp .msh .nas".
   */
  static const char* GetSupportedExtensions();

  /**
   * The format an extension (lower case, with the dot) selects, or FromExtension when none.
   */
  static int FormatOfExtension(const char* extension);

protected:
  vtkQuadMeshFEMWriter();
  ~vtkQuadMeshFEMWriter() override;

  void WriteData() override;

  int Format = FromExtension;
  double ShellThickness = 0.0;
  char* PatchIdArrayName = nullptr;

private:
  vtkQuadMeshFEMWriter(const vtkQuadMeshFEMWriter&) = delete;
  void operator=(const vtkQuadMeshFEMWriter&) = delete;
};

#endif
