/**
 * @class   vtkQuadMeshOBJReader
 * @brief   reads the vertices and faces of a Wavefront .obj file, keeping point ids and polygons
 *
 * Written because vtkOBJReader gives every face with `vt`/`vn` indices its own copies of its
 * vertices (the connectivity is lost) and drops faces that mix index forms. This reader keeps
 * one point per `v x y z [w]` line, in file order (w and vertex colours are ignored), and one
 * polygon per `f` line, in file order and of any size. Face vertices may be written `i`, `i/t`,
 * `i//n` or `i/t/n`, forms may be mixed, and negative indices count back from the last vertex
 * read so far. `vt`, `vn`, `vp`, `g`, `o`, `s`, `usemtl`, `mtllib` and the other OBJ statements
 * are ignored; `p` elements are counted and reported in one warning. A line element
 * `l v1 v2 ... vn` (indices as for faces, `i` or `i/t`) is one polyline: feature edges given by
 * the user, which vtkFeatureCurveExtractor and vtkFeatureCut keep at any FeatureAngle (each
 * segment must be an edge of the mesh; they report one that is not). `#` starts a
 * comment, a trailing `\` (spaces after it allowed) continues a line, a UTF-8 byte-order mark
 * is skipped and a last line without a newline is read. Polygons with more than four corners are
 * kept as they are (vtkQuadMeshValidator reports them: "face 7 has 5 corners, expected 4"). The
 * file is read line by line: memory grows with the mesh, not with the file, so a huge file of
 * garbage is rejected at its first bad line.
 *
 * Output (port 0): vtkPolyData with double-precision points and one polygon per face; no
 * point arrays. With `l` elements, one line cell per element too (lines come before polygons in
 * VTK's cell numbering) and the cell array `FeatureEdge` (unsigned char: 1 on the lines, 0 on
 * the polygons); without, no cell arrays.
 *
 * Errors (vtkErrorMacro, output empty, RequestData returns 0) name the file and the line, e.g.
 * "mesh.obj, line 12: face uses vertex 9, but there are 8 vertices": missing file, empty file or
 * no vertices, a bad number, a vertex index of 0 or out of range, a face with fewer than 3
 * vertices, a line element with fewer than 2, binary data (a NUL byte, or a keyword of
 * non-printable bytes) and a line (or a statement continued with `\`) longer than 16 MiB.
 * GetErrorCode() is set too (vtkErrorCode::FileFormatError and friends).
 *
 * Parameter: FileName (no default).
 *
 * @sa vtkQuadMeshReader vtkQuadMeshOFFReader
 */
#ifndef vtkQuadMeshOBJReader_h
#define vtkQuadMeshOBJReader_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutReadersModule.h"

class QUADLAYOUTREADERS_EXPORT vtkQuadMeshOBJReader : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshOBJReader* New();
  vtkTypeMacro(vtkQuadMeshOBJReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .obj file to read. Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkQuadMeshOBJReader();
  ~vtkQuadMeshOBJReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkQuadMeshOBJReader(const vtkQuadMeshOBJReader&) = delete;
  void operator=(const vtkQuadMeshOBJReader&) = delete;
};

#endif
