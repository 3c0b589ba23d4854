#include "vtkQuadMeshFEMModel.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <utility>

namespace
{
using Edge = std::pair<vtkIdType, vtkIdType>; // (smaller, larger) point id

/// Reads the quads and their patch ids; false with `error` naming the first bad cell.
bool ReadQuads(vtkPolyData* input,
  vtkDataArray* patchIds,
  vtkQuadMeshFEMModel& model,
  std::string& error)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  auto cells = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    const vtkIdType cell = cells->GetCurrentCellId();
    vtkIdType size;
    const vtkIdType* ids;
    cells->GetCurrentCell(size, ids);
    std::ostringstream why;
    if (size != 4)
      why << "cell " << cell << " has " << size
          << " points; finite-element export writes 4-node shells (quads) only";
    else if (std::any_of(ids, ids + 4, [&](vtkIdType p) { return p < 0 || p >= numberOfPoints; }))
      why << "cell " << cell << " refers to a point outside [0, " << numberOfPoints << ")";
    else if (std::set<vtkIdType>(ids, ids + 4).size() != 4)
      why << "cell " << cell << " repeats a point (" << ids[0] << ", " << ids[1] << ", " << ids[2]
          << ", " << ids[3] << "): a degenerate quad is no shell element";
    double patch = 0.0;
    if (why.str().empty() && patchIds)
    {
      patch = patchIds->GetComponent(cell, 0);
      if (!(patch >= 0.0 && patch <= INT_MAX - 2 && patch == std::floor(patch))) // id + 2 fits
        why << "cell " << cell << " has " << patchIds->GetName() << " " << patch
            << "; set names need a non-negative integer";
    }
    if (!why.str().empty())
    {
      error = why.str();
      return false;
    }
    model.Quads.push_back({ ids[0], ids[1], ids[2], ids[3] });
    model.PatchOfQuad.push_back(static_cast<int>(patch));
  }
  return true;
}

/// Groups the quads by patch id (ascending ids, members in cell order).
void GroupPatches(vtkQuadMeshFEMModel& model)
{
  std::map<int, std::vector<vtkIdType>> members;
  for (std::size_t q = 0; q < model.PatchOfQuad.size(); ++q)
    members[model.PatchOfQuad[q]].push_back(static_cast<vtkIdType>(q));
  for (auto& entry : members)
  {
    model.PatchIds.push_back(entry.first);
    model.PatchMembers.push_back(std::move(entry.second));
  }
}

/// The edges used by exactly one quad, sorted; false when an edge has more than two quads.
bool BoundaryEdges(const vtkQuadMeshFEMModel& model,
  std::vector<Edge>& boundary,
  std::string& error)
{
  std::vector<Edge> edges;
  edges.reserve(4 * model.Quads.size());
  for (const auto& quad : model.Quads)
    for (int k = 0; k < 4; ++k)
      edges.push_back(std::minmax(quad[k], quad[(k + 1) % 4]));
  std::sort(edges.begin(), edges.end());
  for (std::size_t first = 0; first < edges.size();)
  {
    std::size_t last = first;
    while (last < edges.size() && edges[last] == edges[first])
      ++last;
    if (last - first == 1)
      boundary.push_back(edges[first]);
    else if (last - first > 2)
    {
      error = "the edge between points " + std::to_string(edges[first].first) + " and " +
        std::to_string(edges[first].second) + " is shared by " + std::to_string(last - first) +
        " quads (non-manifold): boundary loops are undefined";
      return false;
    }
    first = last;
  }
  return true;
}

/// Chains the boundary edges into closed loops. Every boundary point of a manifold mesh has an
/// even number of boundary edges, so a walk always comes back to where it started; at a point
/// where two loops touch, the walk takes the unused edge with the smallest index (deterministic).
bool ChainLoops(const std::vector<Edge>& boundary,
  vtkIdType numberOfPoints,
  vtkQuadMeshFEMModel& model,
  std::string& error)
{
  std::vector<std::vector<std::size_t>> edgesAt(static_cast<std::size_t>(numberOfPoints));
  for (std::size_t e = 0; e < boundary.size(); ++e)
  {
    edgesAt[boundary[e].first].push_back(e);
    edgesAt[boundary[e].second].push_back(e);
  }
  std::vector<bool> used(boundary.size(), false);
  std::vector<int> loopOfPoint(static_cast<std::size_t>(numberOfPoints), -1);
  for (std::size_t start = 0; start < boundary.size(); ++start)
  {
    if (used[start])
      continue;
    const int loop = static_cast<int>(model.BoundaryLoops.size());
    std::vector<vtkIdType> points{ boundary[start].first };
    loopOfPoint[boundary[start].first] = loop;
    used[start] = true;
    vtkIdType current = boundary[start].second;
    while (current != boundary[start].first)
    {
      if (loopOfPoint[current] != loop)
      {
        points.push_back(current);
        loopOfPoint[current] = loop;
      }
      const auto& candidates = edgesAt[current];
      const auto next =
        std::find_if(candidates.begin(), candidates.end(), [&](std::size_t e) { return !used[e]; });
      if (next == candidates.end())
      {
        error = "the boundary is not closed at point " + std::to_string(current);
        return false;
      }
      used[*next] = true;
      current = boundary[*next].first == current ? boundary[*next].second : boundary[*next].first;
    }
    model.BoundaryLoops.push_back(std::move(points));
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkQuadMeshFEMModel::Build(vtkPolyData* input,
  const char* patchIdArrayName,
  vtkQuadMeshFEMModel& model,
  std::string& error)
{
  model = vtkQuadMeshFEMModel();
  if (!input->GetPoints() || input->GetNumberOfPolys() == 0)
  {
    error = "the mesh has no quads";
    return false;
  }
  const vtkIdType others =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips();
  if (others > 0)
  {
    error = "the mesh has " + std::to_string(others) +
      " vertex, line or strip cells; finite-element export writes quads only";
    return false;
  }
  vtkDataArray* patchIds =
    patchIdArrayName ? input->GetCellData()->GetArray(patchIdArrayName) : nullptr;
  if (patchIds && patchIds->GetNumberOfComponents() != 1)
  {
    error = std::string("the cell array ") + patchIdArrayName + " has " +
      std::to_string(patchIds->GetNumberOfComponents()) + " components, expected 1";
    return false;
  }
  if (patchIds && patchIds->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    error = std::string("the cell array ") + patchIdArrayName + " has " +
      std::to_string(patchIds->GetNumberOfTuples()) + " values for " +
      std::to_string(input->GetNumberOfCells()) + " cells";
    return false;
  }
  model.PatchIdsMissing = patchIds == nullptr;

  const vtkIdType n = input->GetNumberOfPoints();
  model.Points.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
    input->GetPoint(i, model.Points[i].data());
  if (!ReadQuads(input, patchIds, model, error))
    return false;
  GroupPatches(model);
  std::vector<Edge> boundary;
  return BoundaryEdges(model, boundary, error) && ChainLoops(boundary, n, model, error);
}
