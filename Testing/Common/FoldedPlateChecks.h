#ifndef QL_FOLDED_PLATE_CHECKS_H
#define QL_FOLDED_PLATE_CHECKS_H

class vtkPolyData;

namespace ql
{
namespace test
{

/// Remeshes `opened` — a makeFoldedPlate(nx, ny, fold, ...) cut along its crease by
/// vtkFeatureCut — through builder, matching and the sized remesher (which glues the cut back,
/// DESIGN §8), and expects the crease kept: each of its ny + 1 input vertices (x = fold, z = 0)
/// is one output point, its ny edges are output edges with a quad on either side (a boundary
/// crease edge means the cut was not glued), and the output is one disk (χ = 1).
void expectFoldedPlateGluedBack(vtkPolyData* opened, int fold, int ny);

} // namespace test
} // namespace ql

#endif
