#include "FoldedPlateChecks.h"

#include "FilterTestUtilities.h"
#include "StageChain.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace ql
{
namespace test
{

void expectFoldedPlateGluedBack(vtkPolyData* opened, int fold, int ny)
{
  StageChain chain(opened);
  const auto outcome = updateAndCollectErrors(chain.remesher);
  ASSERT_TRUE(outcome.filterError.empty()) << outcome.filterError;
  vtkPolyData* remeshed = chain.remesher->GetOutput();
  const auto onCrease = [&](vtkIdType p)
  {
    double x[3];
    remeshed->GetPoint(p, x);
    return std::abs(x[0] - fold) < 1e-9 && std::abs(x[2]) < 1e-9;
  };
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  for (vtkIdType c = 0; c < remeshed->GetNumberOfCells(); ++c)
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    remeshed->GetCellPoints(c, npts, pts);
    ASSERT_EQ(npts, 4);
    for (int k = 0; k < 4; ++k)
      ++edges[{ std::min(pts[k], pts[(k + 1) % 4]), std::max(pts[k], pts[(k + 1) % 4]) }];
  }
  int creasePoints = 0, creaseEdges = 0;
  for (vtkIdType p = 0; p < remeshed->GetNumberOfPoints(); ++p)
    creasePoints += onCrease(p);
  for (const auto& [edge, faces] : edges)
    if (onCrease(edge.first) && onCrease(edge.second))
    {
      ++creaseEdges;
      EXPECT_EQ(faces, 2) << "a crease edge is on the boundary: the cut was not glued";
    }
  EXPECT_EQ(creasePoints, ny + 1); // the input's crease vertices, once each
  EXPECT_EQ(creaseEdges, ny);
  EXPECT_EQ(remeshed->GetNumberOfPoints() - static_cast<vtkIdType>(edges.size()) +
      remeshed->GetNumberOfCells(),
    1);
}

} // namespace test
} // namespace ql
