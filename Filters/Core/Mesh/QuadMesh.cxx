#include "Mesh/QuadMesh.h"

#include <algorithm>
#include <sstream>
#include <tuple>

namespace ql
{

namespace
{
[[noreturn]] void fail(const std::string& what)
{
  throw InvalidMeshError("  " + what);
}
} // namespace

//------------------------------------------------------------------------------
QuadMesh::QuadMesh(int numberOfVertices, std::vector<std::array<Vertex, 4>> faces)
  : faces_(std::move(faces))
{
  if (numberOfVertices < 0)
    fail("negative number of vertices");
  valence_.assign(numberOfVertices, 0);
  isBoundaryVertex_.assign(numberOfVertices, 0);
  someOutgoing_.assign(numberOfVertices, invalidIndex);
  opposite_.assign(4 * faces_.size(), invalidIndex);
  checkFacesAndCountValences();
  pairHalfedges();
  markBoundaryAndPickOutgoing();
  checkOneFanPerVertex();
}

//------------------------------------------------------------------------------
void QuadMesh::checkFacesAndCountValences()
{
  const int numberOfVertices = this->numberOfVertices();
  for (Face f = 0; f < numberOfFaces(); ++f)
  {
    const auto& q = faces_[f];
    for (int i = 0; i < 4; ++i)
    {
      if (q[i] < 0 || q[i] >= numberOfVertices)
      {
        std::ostringstream out;
        out << "face " << f << " uses point id " << q[i] << ", out of range [0, "
            << numberOfVertices << ")";
        fail(out.str());
      }
      for (int j = 0; j < i; ++j)
        if (q[i] == q[j])
          fail("face " + std::to_string(f) + " repeats point " + std::to_string(q[i]));
    }
    for (int i = 0; i < 4; ++i)
      ++valence_[q[i]];
  }
}

//------------------------------------------------------------------------------
void QuadMesh::pairHalfedges()
{
  const int numberOfVertices = this->numberOfVertices();
  // Pair halfedges by sorting them on their undirected edge; a directed edge met twice is an
  // orientation flip or a non-manifold edge, three halfedges on one edge are non-manifold.
  // A counting sort on the low vertex, then each vertex's few halfedges sorted in place: the
  // order std::sort gives (the keys are distinct), in linear time (issue 12: the sort was most
  // of this constructor at 1 M quads).
  std::vector<int> start(static_cast<size_t>(numberOfVertices) + 1, 0);
  for (Halfedge h = 0; h < numberOfHalfedges(); ++h)
    ++start[std::min(tail(h), tip(h)) + 1];
  for (int v = 0; v < numberOfVertices; ++v)
    start[v + 1] += start[v];
  std::vector<std::tuple<Vertex, Vertex, Halfedge>> keyed(opposite_.size());
  for (Halfedge h = 0; h < numberOfHalfedges(); ++h)
  {
    const Vertex a = tail(h), b = tip(h);
    keyed[start[std::min(a, b)]++] = { std::min(a, b), std::max(a, b), h };
  }
  for (int v = 0; v < numberOfVertices; ++v) // bucket v is [start[v - 1], start[v]) now
  {
    auto* const first = keyed.data() + (v == 0 ? 0 : start[v - 1]);
    auto* const last = keyed.data() + start[v];
    for (auto* k = first + 1; k < last; ++k)
      for (auto* t = k; t > first && *t < *(t - 1); --t)
        std::swap(*t, *(t - 1));
  }
  std::vector<int>().swap(start);
  numberOfEdges_ = 0;
  for (size_t k = 0; k < keyed.size();)
  {
    size_t end = k + 1;
    while (end < keyed.size() && std::get<0>(keyed[end]) == std::get<0>(keyed[k]) &&
      std::get<1>(keyed[end]) == std::get<1>(keyed[k]))
      ++end;
    const Vertex a = std::get<0>(keyed[k]), b = std::get<1>(keyed[k]);
    // Named only on failure: two strings per edge were a visible share of the constructor.
    const auto edgeName = [a, b]
    { return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")"; };
    if (end - k > 2)
      fail(edgeName() + " is shared by " + std::to_string(end - k) + " faces (non-manifold)");
    if (end - k == 2)
    {
      const Halfedge h = std::get<2>(keyed[k]), g = std::get<2>(keyed[k + 1]);
      if (tail(h) == tail(g))
        fail(edgeName() + ": faces " + std::to_string(faceOf(h)) + " and " +
          std::to_string(faceOf(g)) + " have inconsistent orientation");
      opposite_[h] = g;
      opposite_[g] = h;
    }
    ++numberOfEdges_;
    k = end;
  }
}

//------------------------------------------------------------------------------
void QuadMesh::markBoundaryAndPickOutgoing()
{
  for (Halfedge h = 0; h < numberOfHalfedges(); ++h)
  {
    const Vertex v = tail(h);
    if (opposite_[h] == invalidIndex)
    {
      isBoundaryVertex_[v] = 1;
      isBoundaryVertex_[tip(h)] = 1;
      if (someOutgoing_[v] != invalidIndex && opposite_[someOutgoing_[v]] == invalidIndex)
        fail("point " + std::to_string(v) + " is non-manifold: two boundary edges leave it");
      someOutgoing_[v] = h;
    }
    else if (someOutgoing_[v] == invalidIndex)
      someOutgoing_[v] = h;
  }
}

//------------------------------------------------------------------------------
void QuadMesh::checkOneFanPerVertex() const
{
  // Vertex manifoldness: one fan of faces per vertex.
  for (Vertex v = 0; v < numberOfVertices(); ++v)
  {
    if (valence_[v] == 0)
      continue;
    // outgoing(v) without its vector (one allocation per vertex showed at 1 M quads).
    int reached = 0;
    const Halfedge first = someOutgoing_[v];
    for (Halfedge g = first; g != invalidIndex && reached <= valence_[v];)
    {
      ++reached;
      g = nextOutgoingCcw(g);
      if (g == first)
        break;
    }
    if (reached != valence_[v])
      fail("point " + std::to_string(v) + " is non-manifold: its " + std::to_string(valence_[v]) +
        " faces form more than one fan");
  }
}

//------------------------------------------------------------------------------
std::vector<Halfedge> QuadMesh::outgoing(Vertex v) const
{
  std::vector<Halfedge> result;
  const Halfedge first = someOutgoing_[v];
  if (first == invalidIndex)
    return result;
  Halfedge g = first;
  do
  {
    result.push_back(g);
    g = nextOutgoingCcw(g);
    if (static_cast<int>(result.size()) > valence_[v])
      break; // only reachable while the constructor is still checking manifoldness
  } while (g != invalidIndex && g != first);
  return result;
}

//------------------------------------------------------------------------------
std::vector<std::vector<Halfedge>> QuadMesh::boundaryLoops() const
{
  std::vector<std::vector<Halfedge>> loops;
  std::vector<char> visited(opposite_.size(), 0);
  for (Halfedge start = 0; start < numberOfHalfedges(); ++start)
  {
    if (opposite_[start] != invalidIndex || visited[start])
      continue;
    std::vector<Halfedge> loop;
    Halfedge h = start;
    while (!visited[h])
    {
      visited[h] = 1;
      loop.push_back(h);
      // The boundary halfedge leaving tip(h) is the first outgoing one of that vertex.
      h = someOutgoing_[tip(h)];
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

//------------------------------------------------------------------------------
int QuadMesh::numberOfUsedVertices() const
{
  return static_cast<int>(
    std::count_if(valence_.begin(), valence_.end(), [](int k) { return k > 0; }));
}

//------------------------------------------------------------------------------
int QuadMesh::eulerCharacteristic() const
{
  return numberOfUsedVertices() - numberOfEdges_ + numberOfFaces();
}

} // namespace ql
