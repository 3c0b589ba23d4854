/**
 * @class   vtkQuadMeshWriter
 * @brief   writes a vtkPolyData in the format its file name's extension names
 *
 * The extension decides, ignoring case: `.vtp` vtkXMLPolyDataWriter (binary, inline:
 * readable by ParaView's VTK 9.2 with any Debian 12 expat),
 * `.vtk` vtkPolyDataWriter (legacy, binary, so that coordinates survive exactly), `.obj`
 * vtkOBJWriter (polygons of any size, shortest round-trip coordinates), `.off`
 * vtkQuadMeshOFFWriter. Written with vtkQuadMeshReader in mind: reading the file back gives the
 * same points (bit for bit) and polygons in the same order. The finite-element formats `.exo`
 * `.e` (Exodus II), `.inp` (Abaqus), `.bdf` `.nas` (Nastran), `.msh` (Gmsh) go to
 * vtkQuadMeshFEMWriter with its defaults (sets from `PatchId`, no shell section).
 *
 * Input (port 0): vtkPolyData.
 *
 * Errors (vtkErrorMacro naming the file; Write() returns 0; GetErrorCode() is set): no
 * FileName, no input, an unsupported extension (the message lists the supported ones; `.stl`
 * says why it is not one), and any failure of the format's writer, e.g. an unwritable path (its
 * messages are repeated once, not printed twice).
 *
 * Parameter: FileName (no default).
 *
 * The last box of DESIGN §1 ("... ─▶ writer / ParaView").
 *
 * @sa vtkQuadMeshReader vtkQuadMeshOFFWriter vtkQuadMeshFEMWriter
 */
#ifndef vtkQuadMeshWriter_h
#define vtkQuadMeshWriter_h

#include "vtkQuadLayoutReadersModule.h"
#include "vtkQuadMeshPolyDataWriter.h"

class QUADLAYOUTREADERS_EXPORT vtkQuadMeshWriter : public vtkQuadMeshPolyDataWriter
{
public:
  static vtkQuadMeshWriter* New();
  vtkTypeMacro(vtkQuadMeshWriter, vtkQuadMeshPolyDataWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write; its extension selects the format. Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * The extensions this writer accepts, as ".obj .off .vtk .vtp, and for finite-element
   * solvers .bdf .e .exo .inp .msh .nas".
   */
  static const char* GetSupportedExtensions();

protected:
  vtkQuadMeshWriter();
  ~vtkQuadMeshWriter() override;

  void WriteData() override;

private:
  vtkQuadMeshWriter(const vtkQuadMeshWriter&) = delete;
  void operator=(const vtkQuadMeshWriter&) = delete;
};

#endif
