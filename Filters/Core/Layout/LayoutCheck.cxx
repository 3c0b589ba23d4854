#include "Layout/LayoutCheck.h"

#include <algorithm>
#include <sstream>

namespace ql
{

namespace
{
const char* angleName(CornerAngle a)
{
  switch (a)
  {
    case CornerAngle::Convex:
      return "convex";
    case CornerAngle::Flat:
      return "flat";
    default:
      return "reflex";
  }
}

/// Sorts `lines` and drops repeats: the culprit lines of a problem, once each.
void sortUnique(std::vector<int>& lines)
{
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
}

std::vector<int> linesOfWedge(const LayoutWedge& wedge)
{
  std::vector<int> lines;
  for (int l : { wedge.lineAtStart, wedge.lineAtEnd })
    if (l >= 0)
      lines.push_back(l);
  sortUnique(lines);
  return lines;
}

void addProblem(LayoutCheck& check,
  LayoutProblemKind kind,
  int patch,
  int node,
  std::vector<int> lines,
  const std::string& message)
{
  check.problems.push_back({ kind, patch, node, std::move(lines), message });
}

/// The vertices of the removed singularity pairs, accepted inside a patch (only there: a
/// removed vertex with line ends would be a wedge node, i.e. not inside, and stays a problem
/// elsewhere).
class RemovedVertices
{
public:
  explicit RemovedVertices(const std::vector<std::pair<Vertex, Vertex>>& removedPairs)
  {
    for (const auto& [v3, v5] : removedPairs)
      this->vertices.insert(this->vertices.end(), { v3, v5 });
    std::sort(this->vertices.begin(), this->vertices.end());
  }

  bool holds(const Layout& layout, int node) const
  {
    return std::binary_search(
      this->vertices.begin(), this->vertices.end(), layout.nodes[node].vertex);
  }

private:
  std::vector<Vertex> vertices; ///< sorted
};

/// The conditions of a valid patch (DESIGN §6).
bool isValidPatch(const Layout& layout, const LayoutPatch& patch, const RemovedVertices& removed)
{
  return patch.boundaryCycles.size() == 1 && patch.visits.size() == 4 && patch.convexCorners == 4 &&
    !patch.hasNodelessBoundary &&
    std::all_of(patch.innerSingularNodes.begin(),
      patch.innerSingularNodes.end(),
      [&](int node) { return removed.holds(layout, node); });
}

/// The problems of invalid patch p, one per condition it breaks.
void checkInvalidPatch(const Layout& layout,
  int p,
  const RemovedVertices& removed,
  LayoutCheck& check)
{
  const LayoutPatch& patch = layout.patches[p];
  const std::vector<int> bounding = linesBoundingPatch(layout, p);
  const std::string name = "patch " + std::to_string(p);
  for (int w : patch.visits)
  {
    const LayoutWedge& wedge = layout.wedges[w];
    if (wedge.angle == CornerAngle::Convex)
      continue;
    std::ostringstream out;
    out << name << " has a " << angleName(wedge.angle) << " visit at node " << wedge.node
        << " (between lines " << wedge.lineAtStart << " and " << wedge.lineAtEnd << ")";
    addProblem(check,
      wedge.angle == CornerAngle::Flat ? LayoutProblemKind::FlatVisit
                                       : LayoutProblemKind::ReflexVisit,
      p,
      wedge.node,
      wedge.angle == CornerAngle::Flat ? linesOfWedge(wedge) : bounding,
      out.str());
  }
  for (int node : patch.innerSingularNodes)
    if (!removed.holds(layout, node))
      addProblem(check,
        LayoutProblemKind::SingularVertexInside,
        p,
        node,
        bounding,
        name + " holds singular vertex " + std::to_string(layout.nodes[node].vertex) + " inside");
  if (patch.boundaryCycles.size() != 1 || patch.hasNodelessBoundary)
    addProblem(check,
      LayoutProblemKind::NotADisk,
      p,
      -1,
      bounding,
      name + " is not a disk bounded by arcs: " + std::to_string(patch.boundaryCycles.size()) +
        " boundary cycles" + (patch.hasNodelessBoundary ? ", one without node" : ""));
  if (patch.convexCorners != 4 || patch.visits.size() != 4)
  {
    std::ostringstream out;
    out << name << " has " << patch.convexCorners << " convex corners in " << patch.visits.size()
        << " visits (" << patch.flatVisits << " flat, " << patch.reflexVisits
        << " reflex), expected 4 convex corners";
    addProblem(check, LayoutProblemKind::WrongCornerCount, p, -1, bounding, out.str());
  }
}

/// Each removed pair must lie inside one patch; returns how many removed vertices lie inside
/// a patch (nodes without arcs there, not layout vertices).
int checkRemovedPairs(const QuadMesh& mesh,
  const Layout& layout,
  const std::vector<std::pair<Vertex, Vertex>>& removedPairs,
  const RemovedVertices& removed,
  LayoutCheck& check)
{
  int removedInside = 0;
  std::vector<int> patchOfRemoved(mesh.numberOfVertices(), -1);
  for (int p = 0; p < static_cast<int>(layout.patches.size()); ++p)
    for (int node : layout.patches[p].innerSingularNodes)
      if (removed.holds(layout, node))
      {
        ++removedInside;
        patchOfRemoved[layout.nodes[node].vertex] = p;
      }
  for (const auto& [v3, v5] : removedPairs)
    if (patchOfRemoved[v3] < 0 || patchOfRemoved[v3] != patchOfRemoved[v5])
    {
      std::vector<int> lines;
      for (const int p : { patchOfRemoved[v3], patchOfRemoved[v5] })
        if (p >= 0)
        {
          const std::vector<int> bounding = linesBoundingPatch(layout, p);
          lines.insert(lines.end(), bounding.begin(), bounding.end());
        }
      sortUnique(lines);
      addProblem(check,
        LayoutProblemKind::SeparatedPair,
        patchOfRemoved[v3],
        -1,
        lines,
        "removed pair (" + std::to_string(v3) + ", " + std::to_string(v5) +
          ") is not inside one patch");
    }
  return removedInside;
}

/// The Euler check: V = nodes (less the removed ones inside patches), E = (Σ wedges + boundary
/// nodes) / 2, F = patches.
void checkEulerCharacteristic(const QuadMesh& mesh,
  const Layout& layout,
  int removedInside,
  LayoutCheck& check)
{
  int boundaryNodes = 0;
  for (const LayoutNode& node : layout.nodes)
    boundaryNodes += node.onBoundary ? 1 : 0;
  const int twiceEdges = static_cast<int>(layout.wedges.size()) + boundaryNodes;
  check.vertices = static_cast<int>(layout.nodes.size()) - removedInside;
  check.edges = twiceEdges / 2;
  check.faces = static_cast<int>(layout.patches.size());
  check.eulerCharacteristic = check.vertices - check.edges + check.faces;
  check.expectedEulerCharacteristic = mesh.eulerCharacteristic();
  if (twiceEdges % 2 != 0 || check.eulerCharacteristic != check.expectedEulerCharacteristic)
  {
    std::ostringstream out;
    out << "Euler check fails: V - E + F = " << check.vertices << " - " << twiceEdges << "/2 + "
        << check.faces << " != χ(M) = " << check.expectedEulerCharacteristic;
    addProblem(check, LayoutProblemKind::EulerCharacteristic, -1, -1, {}, out.str());
  }
}
} // namespace

//------------------------------------------------------------------------------
std::vector<int> linesBoundingPatch(const Layout& layout, int patch)
{
  std::vector<int> lines;
  for (const auto& cycle : layout.patches[patch].boundaryCycles)
    for (int h : cycle)
    {
      const int line = layout.arcs[layout.halfArcs[h].arc].line;
      if (line >= 0)
        lines.push_back(line);
    }
  sortUnique(lines);
  return lines;
}

//------------------------------------------------------------------------------
LayoutCheck checkLayout(const QuadMesh& mesh, const Layout& layout)
{
  return checkLayout(mesh, layout, {});
}

//------------------------------------------------------------------------------
LayoutCheck checkLayout(const QuadMesh& mesh,
  const Layout& layout,
  const std::vector<std::pair<Vertex, Vertex>>& removedPairs)
{
  LayoutCheck check;
  const RemovedVertices removed(removedPairs);
  for (int p = 0; p < static_cast<int>(layout.patches.size()); ++p)
    if (!isValidPatch(layout, layout.patches[p], removed))
    {
      check.invalidPatches.push_back(p);
      checkInvalidPatch(layout, p, removed, check);
    }
  for (const auto& [a, b] : layout.overlappingLines)
    addProblem(check,
      LayoutProblemKind::OverlappingLines,
      -1,
      -1,
      { a, b },
      "lines " + std::to_string(a) + " and " + std::to_string(b) + " share a segment");
  const int removedInside = checkRemovedPairs(mesh, layout, removedPairs, removed, check);
  checkEulerCharacteristic(mesh, layout, removedInside, check);
  return check;
}

} // namespace ql
