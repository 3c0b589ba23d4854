/**
 * @class   vtkQuadMeshReader
 * @brief   reads a polygonal surface from any file format QuadLayout accepts, chosen by extension
 *
 * The extension decides, ignoring case: `.obj` vtkQuadMeshOBJReader, `.off`
 * vtkQuadMeshOFFReader, `.ply` vtkPLYReader, `.vtk` vtkPolyDataReader (the legacy file must hold
 * polydata), `.vtp` vtkXMLPolyDataReader. `.stl` is refused: STL stores triangles only, and
 * QuadLayout needs a quad mesh. Polygons are kept as read and point ids follow the file.
 *
 * Output (port 0): the vtkPolyData the format's reader produced (for .ply/.vtk/.vtp with the
 * point and cell arrays the file holds; for .obj/.off double-precision points and polygons only).
 *
 * Errors (vtkErrorMacro naming the file, output empty, RequestData returns 0): no FileName, a
 * missing file or a directory, an unsupported extension (the message lists the supported ones),
 * STL, a legacy .vtk file that is not polydata, and any failure of the format's reader (its
 * messages are repeated, not printed twice). A VTK reader that reports nothing but produces no
 * points from a non-empty file counts as failed. GetErrorCode() is set too.
 *
 * Parameter: FileName (no default).
 *
 * The first box of DESIGN §1 ("reader ─▶ vtkQuadMeshValidator ─▶ ...").
 *
 * @sa vtkQuadMeshOFFReader vtkQuadMeshOBJReader vtkQuadMeshWriter vtkQuadMeshValidator
 */
#ifndef vtkQuadMeshReader_h
#define vtkQuadMeshReader_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutReadersModule.h"

class QUADLAYOUTREADERS_EXPORT vtkQuadMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshReader* New();
  vtkTypeMacro(vtkQuadMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read; its extension selects the format. Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * The extensions this reader accepts, as ".obj .off .ply .vtk .vtp".
   */
  static const char* GetSupportedExtensions();

  /**
   * 1 when `fileName` has an extension this reader accepts (the file is not opened).
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkQuadMeshReader();
  ~vtkQuadMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkQuadMeshReader(const vtkQuadMeshReader&) = delete;
  void operator=(const vtkQuadMeshReader&) = delete;
};

#endif
