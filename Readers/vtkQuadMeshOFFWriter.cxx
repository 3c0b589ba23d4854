#include "vtkQuadMeshOFFWriter.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkNumberToString.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

vtkStandardNewMacro(vtkQuadMeshOFFWriter);

//------------------------------------------------------------------------------
vtkQuadMeshOFFWriter::vtkQuadMeshOFFWriter() = default;

//------------------------------------------------------------------------------
vtkQuadMeshOFFWriter::~vtkQuadMeshOFFWriter() = default;

//------------------------------------------------------------------------------
void vtkQuadMeshOFFWriter::WriteData()
{
  vtkPolyData* input = this->GetInputToWrite();
  if (!input)
  {
    return;
  }
  errno = 0;
  std::ofstream out(this->FileName, std::ios::out | std::ios::trunc);
  if (!out)
  {
    vtkErrorMacro(<< this->FileName << ": cannot open for writing: "
                  << (errno ? std::strerror(errno) : "unknown error"));
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }

  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  vtkCellArray* polygons = input->GetPolys();
  const vtkIdType numberOfPolygons = polygons ? polygons->GetNumberOfCells() : 0;
  out << "OFF\n" << numberOfPoints << " " << numberOfPolygons << " 0\n";
  const vtkNumberToString shortest;
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    out << shortest(p[0]) << " " << shortest(p[1]) << " " << shortest(p[2]) << "\n";
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < numberOfPolygons; ++cell)
  {
    polygons->GetCellAtId(cell, ids);
    out << ids->GetNumberOfIds();
    for (vtkIdType id : *ids)
    {
      out << " " << id;
    }
    out << "\n";
  }
  out.close();
  if (!out)
  {
    vtkErrorMacro(<< this->FileName << ": writing failed (disk full?); the file was removed.");
    std::remove(this->FileName);
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return;
  }

  const vtkIdType skipped =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips();
  if (skipped > 0)
  {
    vtkWarningMacro(<< this->FileName << ": OFF holds polygons only; skipped " << skipped
                    << " vertex, line and strip cells.");
  }
}

//------------------------------------------------------------------------------
void vtkQuadMeshOFFWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
