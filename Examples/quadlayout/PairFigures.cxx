#include "PairFigures.h"

#include "PipelineFigures.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMath.h>

#include <algorithm>
#include <cmath>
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
  if (vtkDataArray* a = selection->GetFieldData()->GetArray(vtkQuadLayoutArrays::PairAttempts))
    json.add("pair_attempts",
      JsonObject()
        .add("attempts", static_cast<long long>(a->GetTuple1(0)))
        .add("unmatched_port", static_cast<long long>(a->GetTuple1(1)))
        .add("invalid_layout", static_cast<long long>(a->GetTuple1(2)))
        .add("too_dear", static_cast<long long>(a->GetTuple1(3)))
        .add("nodes", static_cast<long long>(a->GetTuple1(4)))
        .add("node_budget", static_cast<long long>(a->GetTuple1(7)))
        .add("crossing_edges", static_cast<long long>(a->GetTuple1(5)))
        .add("crossing_edges_selected", static_cast<long long>(a->GetTuple1(6))));
  json.add("refused_pairs", static_cast<long long>(matcher->GetNumberOfRefusedPairs()));
  return json;
}

//------------------------------------------------------------------------------
std::vector<std::array<double, 3>> invertedElementCentres(vtkPolyData* remeshed)
{
  return elementCentresBelow(remeshed, 0.0, true);
}

//------------------------------------------------------------------------------
std::vector<std::array<double, 3>> elementCentresBelow(vtkPolyData* remeshed,
  double jacobianBound,
  bool inclusive)
{
  std::vector<std::array<double, 3>> centres;
  vtkDataArray* jacobian = remeshed->GetCellData()->GetArray(vtkQuadLayoutArrays::ScaledJacobian);
  if (!jacobian)
    return centres;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < remeshed->GetNumberOfCells(); ++c)
  {
    const double sj = jacobian->GetTuple1(c);
    if (!(inclusive ? sj <= jacobianBound : sj < jacobianBound))
      continue;
    remeshed->GetCellPoints(c, ids);
    std::array<double, 3> centre = { 0, 0, 0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double x[3];
      remeshed->GetPoint(ids->GetId(k), x);
      for (int i = 0; i < 3; ++i)
        centre[i] += x[i] / static_cast<double>(ids->GetNumberOfIds());
    }
    centres.push_back(centre);
  }
  return centres;
}

//------------------------------------------------------------------------------
int refusePairsOfInvertedElements(vtkConstrainedMatching* matcher,
  vtkPolyData* remeshed,
  const std::vector<std::array<double, 3>>& invertedWithout)
{
  vtkFieldData* fields = matcher->GetOutput(0)->GetFieldData();
  vtkDataArray* vertices = fields->GetArray(vtkQuadLayoutArrays::RemovedSingularities);
  vtkDataArray* patches = fields->GetArray(vtkQuadLayoutArrays::RemovedPairPatches);
  vtkDataArray* jacobian = remeshed->GetCellData()->GetArray(vtkQuadLayoutArrays::ScaledJacobian);
  vtkDataArray* patchIds = remeshed->GetCellData()->GetArray(vtkQuadLayoutArrays::PatchId);
  vtkPolyData* input = vtkPolyData::SafeDownCast(matcher->GetInput(0));
  if (!vertices || !patches || !jacobian || !patchIds || !input ||
    patches->GetNumberOfTuples() == 0 || remeshed->GetNumberOfCells() == 0)
    return 0;
  // An element counts as new when no inverted element of the run without removal lies within a
  // few element sizes of it (the layouts differ, so the same fold moves a little).
  double length = 0;
  vtkIdType edges = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < remeshed->GetNumberOfCells(); ++c)
  {
    remeshed->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k, ++edges)
    {
      double a[3], b[3];
      remeshed->GetPoint(ids->GetId(k), a);
      remeshed->GetPoint(ids->GetId((k + 1) % ids->GetNumberOfIds()), b);
      length += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
  }
  const double near = 3.0 * length / static_cast<double>(std::max<vtkIdType>(edges, 1));
  const std::vector<std::array<double, 3>> with = invertedElementCentres(remeshed);
  std::vector<char> refused(patches->GetNumberOfTuples(), 0);
  // Two passes: first only the folds far from every old fold; when there is none, each old fold
  // explains at most one fold (two new folds next to one old one). One pass with the second
  // rule alone refused more pairs at once and ended worse: suzanne_noeyes_f2000_s0 5 refused in
  // 4 rounds, 3 inverted against 1, where the first rule refuses 1 and reaches 1.
  for (int pass = 0; pass < 2 && std::find(refused.begin(), refused.end(), 1) == refused.end();
       ++pass)
  {
    std::vector<char> explained(invertedWithout.size(), 0); // one old fold explains one new
    for (vtkIdType c = 0, k = 0; c < remeshed->GetNumberOfCells(); ++c)
    {
      if (!(jacobian->GetTuple1(c) <= 0))
        continue;
      const std::array<double, 3>& centre = with[k++];
      int old = -1;
      double oldDistance = near * near;
      for (size_t i = 0; i < invertedWithout.size(); ++i)
      {
        const double d = vtkMath::Distance2BetweenPoints(invertedWithout[i].data(), centre.data());
        if ((pass == 0 || !explained[i]) && d <= oldDistance)
        {
          old = static_cast<int>(i);
          oldDistance = d;
        }
      }
      if (old >= 0)
      {
        explained[old] = 1;
        continue;
      }
      // The removed pair of its own patch (whose grid is mapped across the pair) first, the
      // nearest of them; else the nearest removed pair at all (its chords changed this patch).
      const int patch = static_cast<int>(patchIds->GetTuple1(c));
      int nearest = -1;
      bool nearestInPatch = false;
      double best = 0;
      for (vtkIdType p = 0; p < patches->GetNumberOfTuples(); ++p)
      {
        const bool inPatch = static_cast<int>(patches->GetTuple1(p)) == patch;
        double x[3];
        input->GetPoint(static_cast<vtkIdType>(vertices->GetTuple1(2 * p)), x);
        const double d = vtkMath::Distance2BetweenPoints(x, centre.data());
        if (nearest < 0 || (inPatch && !nearestInPatch) || (inPatch == nearestInPatch && d < best))
        {
          nearest = static_cast<int>(p);
          nearestInPatch = inPatch;
          best = d;
        }
      }
      refused[nearest] = 1;
    }
  }
  int count = 0;
  for (size_t p = 0; p < refused.size(); ++p)
    if (refused[p])
    {
      matcher->AddRefusedPair(static_cast<vtkIdType>(vertices->GetTuple1(2 * p)),
        static_cast<vtkIdType>(vertices->GetTuple1(2 * p + 1)));
      ++count;
    }
  return count;
}

} // namespace qlcli
