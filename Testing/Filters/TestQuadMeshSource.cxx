// vtkQuadMeshSource: every shape is a valid quad mesh with the topology its documentation
// states (Euler characteristic, boundary loops, size), checked by the validator and the
// singularity extractor rather than by counts copied from a run.
#include "FilterTestUtilities.h"
#include "vtkQuadLayoutArrays.h"

#include "vtkQuadMeshSource.h"
#include "vtkQuadMeshValidator.h"
#include "vtkSingularityExtractor.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace arrays = vtkQuadLayoutArrays;

namespace
{
struct Expected
{
  int shape;
  int resolution;
  long long eulerCharacteristic;
  long long boundaryLoops;
  long long faces; ///< -1: not stated by the documentation
};
} // namespace

TEST(vtkQuadMeshSource, EveryShapeIsTheDocumentedValidQuadMesh)
{
  const int r = 3;
  const Expected cases[] = {
    { vtkQuadMeshSource::ShellPlate, 1, 1 - 6, 7, -1 }, // a disk with six holes, any resolution
    { vtkQuadMeshSource::ShellPlate, 2, 1 - 6, 7, -1 },
    { vtkQuadMeshSource::ShellPlate, r, 1 - 6, 7, -1 },
    { vtkQuadMeshSource::Cube, r, 2, 0, 6 * r * r },
    { vtkQuadMeshSource::Torus, r, 0, 0, 4 * r * 2 * r },
    { vtkQuadMeshSource::Grid, r, 1, 1, r * r },
    { vtkQuadMeshSource::GridWithHole, r, 0, 2, 9 * r * r - r * r },
  };
  for (const Expected& c : cases)
  {
    SCOPED_TRACE(
      "shape " + std::to_string(c.shape) + ", resolution " + std::to_string(c.resolution));
    vtkNew<vtkQuadMeshSource> source;
    source->SetShape(c.shape);
    source->SetResolution(c.resolution);
    vtkNew<vtkQuadMeshValidator> validator;
    validator->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkSingularityExtractor> extractor;
    extractor->SetInputConnection(validator->GetOutputPort());
    const auto outcome = ql::test::updateAndCollectErrors(extractor);
    ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
    EXPECT_TRUE(validator->GetIsValid()) << validator->GetProblemSummary();
    EXPECT_STREQ(validator->GetProblemSummary(), "");
    vtkPolyData* mesh = extractor->GetOutput(0);
    EXPECT_EQ(ql::test::fieldValue(mesh, arrays::EulerCharacteristic), c.eulerCharacteristic);
    EXPECT_EQ(ql::test::fieldValue(mesh, arrays::NumberOfBoundaryLoops), c.boundaryLoops);
    if (c.faces >= 0)
      EXPECT_EQ(mesh->GetNumberOfPolys(), c.faces);
  }
}
