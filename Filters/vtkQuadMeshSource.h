/**
 * @class   vtkQuadMeshSource
 * @brief   makes the small quad meshes QuadLayout uses as examples and default input
 *
 * A source (no input) producing one of the generated meshes of the core library
 * (ql::MeshGenerators.h) as polydata with double points and quad polygons:
 * - ShellPlate (default): a bent 24 × 12 shell plate with six staggered rectangular holes,
 *   the `quadlayout` default input; Resolution = quads per unit length (default 2).
 * - Cube: the surface of a cube subdivided Resolution × Resolution per side.
 * - Torus: a torus grid of 4·Resolution × 2·Resolution quads (no singularity).
 * - Grid: a Resolution × Resolution planar grid.
 * - GridWithHole: a 3·Resolution grid with a Resolution × Resolution hole in its centre.
 *
 * @sa vtkQuadMeshValidator
 */
#ifndef vtkQuadMeshSource_h
#define vtkQuadMeshSource_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkQuadLayoutFiltersModule.h"

class QUADLAYOUTFILTERS_EXPORT vtkQuadMeshSource : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshSource* New();
  vtkTypeMacro(vtkQuadMeshSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Shapes
  {
    ShellPlate = 0,
    Cube = 1,
    Torus = 2,
    Grid = 3,
    GridWithHole = 4
  };

  ///@{
  /// Which mesh to make (see the class description). Default ShellPlate.
  vtkSetClampMacro(Shape, int, ShellPlate, GridWithHole);
  vtkGetMacro(Shape, int);
  ///@}

  ///@{
  /// Size parameter of the shape (see the class description), 1 to 200. Default 2.
  vtkSetClampMacro(Resolution, int, 1, 200);
  vtkGetMacro(Resolution, int);
  ///@}

protected:
  vtkQuadMeshSource();
  ~vtkQuadMeshSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Shape = ShellPlate;
  int Resolution = 2;

private:
  vtkQuadMeshSource(const vtkQuadMeshSource&) = delete;
  void operator=(const vtkQuadMeshSource&) = delete;
};

#endif
