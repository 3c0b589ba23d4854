#include "BaseComplex/BaseComplex.h"

#include "Common/UnionFind.h"

#include <algorithm>

namespace ql
{

namespace
{
/// The face to the right of the one whose bottom side is b, as its bottom halfedge; -1 at B.
Halfedge rightOf(const QuadMesh& mesh, const std::vector<char>& cut, Halfedge b)
{
  const Halfedge side = QuadMesh::next(b);
  return cut[side] ? invalidIndex : QuadMesh::next(mesh.opposite(side));
}

/// The face above the one whose bottom side is b, as its bottom halfedge; -1 at B.
Halfedge aboveOf(const QuadMesh& mesh, const std::vector<char>& cut, Halfedge b)
{
  const Halfedge side = QuadMesh::next(QuadMesh::next(b));
  return cut[side] ? invalidIndex : mesh.opposite(side);
}
} // namespace

//------------------------------------------------------------------------------
std::pair<int, int> measureGridPatch(const QuadMesh& mesh,
  const std::vector<char>& edgeInB,
  const std::vector<int>& patchOfFace,
  const std::vector<Face>& patch)
{
  const std::pair<int, int> notAGrid{ 0, 0 };
  // A grid corner: a face whose sides i-1 and i are both on B.
  Halfedge origin = invalidIndex;
  for (Face f : patch)
  {
    for (int i = 0; i < 4 && origin == invalidIndex; ++i)
    {
      const Halfedge h = QuadMesh::halfedge(f, i);
      if (edgeInB[h] && edgeInB[QuadMesh::prev(h)])
        origin = h;
    }
    if (origin != invalidIndex)
      break;
  }
  if (origin == invalidIndex)
    return notAGrid;

  std::vector<Halfedge> bottomRow{ origin };
  for (Halfedge b = rightOf(mesh, edgeInB, origin); b != invalidIndex;
       b = rightOf(mesh, edgeInB, b))
  {
    if (static_cast<int>(bottomRow.size()) >= static_cast<int>(patch.size()))
      return notAGrid; // wrapped around: an annulus, not a grid
    bottomRow.push_back(b);
  }
  const int columns = static_cast<int>(bottomRow.size());
  std::vector<std::vector<Halfedge>> grid(columns);
  std::vector<char> seen(mesh.numberOfFaces(), 0);
  size_t visited = 0;
  for (int c = 0; c < columns; ++c)
  {
    for (Halfedge b = bottomRow[c]; b != invalidIndex; b = aboveOf(mesh, edgeInB, b))
    {
      const Face f = QuadMesh::faceOf(b);
      if (seen[f] || patchOfFace[f] != patchOfFace[QuadMesh::faceOf(origin)])
        return notAGrid;
      seen[f] = 1;
      ++visited;
      grid[c].push_back(b);
    }
    if (grid[c].size() != grid[0].size() || !edgeInB[bottomRow[c]])
      return notAGrid;
  }
  const int rows = static_cast<int>(grid[0].size());
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < rows; ++r)
    {
      const Halfedge b = grid[c][r];
      const Halfedge right = rightOf(mesh, edgeInB, b);
      if ((c + 1 < columns) ? right != grid[c + 1][r] : right != invalidIndex)
        return notAGrid;
      if (c == 0 && !edgeInB[QuadMesh::prev(b)])
        return notAGrid;
    }
  if (visited != patch.size())
    return notAGrid;
  return { rows, columns };
}

//------------------------------------------------------------------------------
int SingularityCensus::interior() const
{
  int count = 0;
  for (const auto& [valence, n] : interiorByValence)
    count += n;
  return count;
}

//------------------------------------------------------------------------------
int SingularityCensus::onBoundary() const
{
  return total - interior();
}

//------------------------------------------------------------------------------
SingularityCensus countSingularities(const QuadMesh& mesh)
{
  SingularityCensus census;
  for (Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    if (mesh.isSingular(v))
    {
      ++census.total;
      auto& histogram =
        mesh.isBoundaryVertex(v) ? census.boundaryByValence : census.interiorByValence;
      ++histogram[mesh.valence(v)];
    }
  return census;
}

//------------------------------------------------------------------------------
BaseComplex extractBaseComplex(const QuadMesh& mesh)
{
  BaseComplex bc;
  bc.traces = traceSeparatrices(mesh);
  bc.edgeInB = baseComplexEdges(mesh, bc.traces);
  bc.separatrices = bc.traces.uniqueSeparatrices();
  for (int t : bc.separatrices)
    bc.longestSeparatrix = std::max(bc.longestSeparatrix, bc.traces.traces[t].length());

  SingularityCensus census = countSingularities(mesh);
  bc.numberOfSingularities = census.total;
  bc.interiorSingularitiesByValence = std::move(census.interiorByValence);
  bc.boundarySingularitiesByValence = std::move(census.boundaryByValence);

  UnionFind faces(mesh.numberOfFaces());
  for (Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (!bc.edgeInB[h])
      faces.unite(QuadMesh::faceOf(h), QuadMesh::faceOf(mesh.opposite(h)));
  const int numberOfPatches = faces.label(bc.patchOfFace);
  bc.patches.resize(numberOfPatches);
  for (Face f = 0; f < mesh.numberOfFaces(); ++f)
    bc.patches[bc.patchOfFace[f]].faces.push_back(f);
  for (BaseComplexPatch& patch : bc.patches)
  {
    std::tie(patch.rows, patch.columns) =
      measureGridPatch(mesh, bc.edgeInB, bc.patchOfFace, patch.faces);
    bc.gridPatches += patch.isGrid() ? 1 : 0;
  }
  return bc;
}

} // namespace ql
