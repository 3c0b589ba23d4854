#include "PairFigures.h"

#include "PipelineFigures.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

namespace qlcli
{

namespace
{
/// Singular vertices of a polygon mesh, counted from its faces alone.
long long countSingularVertices(vtkPolyData* mesh)
{
  std::vector<int> valence(mesh->GetNumberOfPoints(), 0);
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUses;
  vtkCellArray* polys = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % ids->GetNumberOfIds());
      ++valence[a];
      ++edgeUses[{ std::min(a, b), std::max(a, b) }];
    }
  std::vector<char> onBoundary(valence.size(), 0);
  for (const auto& [edge, uses] : edgeUses)
    if (uses == 1)
      onBoundary[edge.first] = onBoundary[edge.second] = 1;
  long long singular = 0;
  for (size_t v = 0; v < valence.size(); ++v)
    if (valence[v] > 0 && valence[v] != (onBoundary[v] ? 2 : 4))
      ++singular;
  return singular;
}
} // namespace

//------------------------------------------------------------------------------
void configurePairRemoval(const Arguments& arguments, vtkConstrainedMatching* matcher)
{
  const bool remove = arguments.has("remove-singularity-pairs");
  if (!remove && (arguments.has("max-pair-size") || arguments.has("pair-weight")))
    throw UsageError("--max-pair-size and --pair-weight need --remove-singularity-pairs");
  matcher->SetRemoveSingularityPairs(remove);
  matcher->SetMaximumPairSize(arguments.integer("max-pair-size", 8, 1, 100000));
  matcher->SetPairWeight(arguments.number("pair-weight", 100.0, 0.0, 1.0e12));
}

//------------------------------------------------------------------------------
JsonObject pairRemovalFigures(vtkConstrainedMatching* matcher, vtkPolyData* remeshed)
{
  vtkPolyData* selection = matcher->GetOutput(0);
  JsonObject json;
  json.add("removable_pairs", field(selection, vtkQuadLayoutArrays::RemovablePairs));
  json.add(
    "removed_singularity_pairs", field(selection, vtkQuadLayoutArrays::RemovedSingularityPairs));
  json.add("output_singularities", countSingularVertices(remeshed));
  return json;
}

} // namespace qlcli
