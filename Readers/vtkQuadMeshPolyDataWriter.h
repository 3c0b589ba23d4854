/**
 * @class   vtkQuadMeshPolyDataWriter
 * @brief   abstract base of QuadLayout's polydata writers: the file name, the input and the
 *          checks every write starts with
 *
 * vtkQuadMeshWriter, vtkQuadMeshOFFWriter and vtkQuadMeshFEMWriter take one vtkPolyData and
 * one FileName, and refuse to write without either in the same words and with the same error
 * codes. This class holds that part once; a subclass implements WriteData() and starts it with
 * GetInputToWrite().
 *
 * Parameter: FileName (no default).
 */
#ifndef vtkQuadMeshPolyDataWriter_h
#define vtkQuadMeshPolyDataWriter_h

#include "vtkQuadLayoutReadersModule.h"
#include "vtkWriter.h"

class vtkPolyData;

class QUADLAYOUTREADERS_EXPORT vtkQuadMeshPolyDataWriter : public vtkWriter
{
public:
  vtkTypeMacro(vtkQuadMeshPolyDataWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write. Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * The polydata to write.
   */
  vtkPolyData* GetInput();

protected:
  vtkQuadMeshPolyDataWriter();
  ~vtkQuadMeshPolyDataWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /**
   * The input when there is one and FileName is set; otherwise reports which is missing
   * (vtkErrorMacro, and the error code UnknownError or NoFileNameError) and returns nullptr.
   */
  vtkPolyData* GetInputToWrite();

  char* FileName = nullptr;

private:
  vtkQuadMeshPolyDataWriter(const vtkQuadMeshPolyDataWriter&) = delete;
  void operator=(const vtkQuadMeshPolyDataWriter&) = delete;
};

#endif
