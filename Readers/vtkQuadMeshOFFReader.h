/**
 * @class   vtkQuadMeshOFFReader
 * @brief   reads an ASCII Object File Format (.off) surface, keeping its polygons as they are
 *
 * Reads the Geomview OFF family: the header `[ST][C][N][4][n]OFF` (`OFF`, `NOFF`, `COFF`,
 * `CNOFF`, `STOFF`, `4OFF`, `nOFF` with its dimension, ...), its prefix letters in any order and
 * together or apart (`N OFF`, `ST C OFF`, `4 OFF`), alone on its line or followed by the counts
 * `NVertices NFaces [NEdges]`, then one vertex per line and one face `n i0 ... i(n-1)` per line.
 * A vertex line holds its coordinates, then with N a normal (3 numbers), with C a colour (r g b
 * or r g b a), with ST texture coordinates (2 numbers); a line with fewer numbers than its
 * header announces is an error naming the line. `#` starts a comment anywhere; blank lines are
 * skipped; a UTF-8 byte-order mark is skipped. Only the first three coordinates of a vertex are
 * kept (normals, colours, texture coordinates and a fourth coordinate are checked, not kept);
 * colour values after a face's indices are ignored. The file is read line by line: memory grows
 * with the mesh, not the file. Polygons of
 * any size are kept (no triangulation), point ids follow the file order, and NaN or infinite
 * coordinates are read as they are (vtkQuadMeshValidator reports them).
 *
 * Output (port 0): vtkPolyData with double-precision points and one polygon per face; no
 * point or cell arrays.
 *
 * Errors (vtkErrorMacro, output empty, RequestData returns 0) name the file and the line, e.g.
 * "cube.off, line 12: face 3 uses vertex 9, but there are 8 vertices": missing file, empty
 * file, missing or unknown header, binary OFF ("binary OFF is not supported") or binary data
 * (a NUL byte), a line longer than 16 MiB, a vertex line short of what the header announces,
 * missing,
 * non-integer or negative counts, truncated vertex or face lists, non-numeric tokens, a face
 * with fewer than 3 vertices or fewer indices than it declares, and a vertex index out of
 * range. GetErrorCode() is set too (vtkErrorCode::FileFormatError and friends).
 *
 * Parameter: FileName (no default).
 *
 * DESIGN §1 (`Readers/`: OFF).
 *
 * @sa vtkQuadMeshReader vtkQuadMeshOBJReader vtkQuadMeshOFFWriter
 */
#ifndef vtkQuadMeshOFFReader_h
#define vtkQuadMeshOFFReader_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutReadersModule.h"

class QUADLAYOUTREADERS_EXPORT vtkQuadMeshOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshOFFReader* New();
  vtkTypeMacro(vtkQuadMeshOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .off file to read. Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkQuadMeshOFFReader();
  ~vtkQuadMeshOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkQuadMeshOFFReader(const vtkQuadMeshOFFReader&) = delete;
  void operator=(const vtkQuadMeshOFFReader&) = delete;
};

#endif
