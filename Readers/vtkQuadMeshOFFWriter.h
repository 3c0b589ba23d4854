/**
 * @class   vtkQuadMeshOFFWriter
 * @brief   writes the points and polygons of a vtkPolyData as an ASCII .off file
 *
 * Writes the header `OFF`, the counts `NVertices NFaces 0`, one vertex per line with every
 * coordinate in the shortest text that reads back to the same double, and one line
 * `n i0 ... i(n-1)` per polygon, in cell order and of any size (no triangulation). Vertex, line
 * and strip cells are not written (one warning says how many were skipped); point and cell
 * arrays are not written. vtkQuadMeshOFFReader reads the file back to identical points and
 * polygons.
 *
 * Input (port 0): vtkPolyData.
 *
 * Errors (vtkErrorMacro naming the file; Write() returns 0; GetErrorCode() is set): no
 * FileName, no input, a file that cannot be opened for writing, a failed write (the partial
 * file is removed).
 *
 * Parameter: FileName (no default).
 *
 * @sa vtkQuadMeshOFFReader vtkQuadMeshWriter
 */
#ifndef vtkQuadMeshOFFWriter_h
#define vtkQuadMeshOFFWriter_h

#include "vtkQuadLayoutReadersModule.h"
#include "vtkQuadMeshPolyDataWriter.h"

class QUADLAYOUTREADERS_EXPORT vtkQuadMeshOFFWriter : public vtkQuadMeshPolyDataWriter
{
public:
  static vtkQuadMeshOFFWriter* New();
  vtkTypeMacro(vtkQuadMeshOFFWriter, vtkQuadMeshPolyDataWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkQuadMeshOFFWriter();
  ~vtkQuadMeshOFFWriter() override;

  void WriteData() override;

private:
  vtkQuadMeshOFFWriter(const vtkQuadMeshOFFWriter&) = delete;
  void operator=(const vtkQuadMeshOFFWriter&) = delete;
};

#endif
