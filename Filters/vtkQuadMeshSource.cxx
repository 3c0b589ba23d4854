#include "vtkQuadMeshSource.h"

#include "vtkQuadMeshConversion.h"

#include "Mesh/MeshGenerators.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkQuadMeshSource);

//------------------------------------------------------------------------------
vtkQuadMeshSource::vtkQuadMeshSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkQuadMeshSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: " << this->Shape << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}

//------------------------------------------------------------------------------
int vtkQuadMeshSource::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector),
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const int r = this->Resolution;
  ql::PolygonMesh mesh;
  switch (this->Shape)
  {
    case Cube:
      mesh = ql::makeSubdividedCube(r);
      break;
    case Torus:
      mesh = ql::makeTorusGrid(4 * r, 2 * r);
      break;
    case Grid:
      mesh = ql::makeGrid(r, r);
      break;
    case GridWithHole:
      mesh = ql::makeGridWithSquareHole(3 * r, r);
      break;
    case ShellPlate:
    default:
      mesh = ql::makeShellPlateWithHoles(r);
      break;
  }
  vtkQuadMeshConversion::ToPolyData(mesh, output);
  return 1;
}
