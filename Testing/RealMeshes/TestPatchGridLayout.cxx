// The layout check on B's patch grids (Layout/PatchGridLayout.h, DESIGN §10) against the check
// per face on the shared meshes: wherever B allows the grids, the same verdict for B, for every
// candidate swapped into B (invalid layouts with culprits) and for the optimum: the same
// patches, vertices and edges, the same problems with the same culprit lines (so the same
// no-good rows), the same overlapping lines. Without the grids (meshes whose B is no
// conforming grid layout) the test says why. Skips when the shared folder is absent (fails when
// QUADLAYOUT_REQUIRE_SHARED_DATA is on).
#include "FilterTestUtilities.h"

#include "Layout/LayoutCheck.h"
#include "Layout/OptimalLayout.h"
#include "Layout/PatchCount.h"
#include "Layout/PatchGridLayout.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraph.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <vector>

namespace
{
/// What the safety net reads from a check, independent of patch and node numbering.
struct Verdict
{
  bool valid = false;
  int patches = 0, vertices = 0, edges = 0;
  std::vector<std::pair<int, std::vector<int>>> problems; ///< (kind, culprit lines), sorted
  std::vector<std::pair<int, int>> overlapping;
  bool operator==(const Verdict& o) const
  {
    return valid == o.valid && patches == o.patches && vertices == o.vertices && edges == o.edges &&
      problems == o.problems && overlapping == o.overlapping;
  }
};

Verdict verdictOf(const ql::QuadMesh& mesh, const ql::Layout& layout)
{
  const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
  Verdict v;
  v.valid = check.isValid();
  v.patches = static_cast<int>(layout.patches.size());
  v.vertices = check.vertices;
  v.edges = check.edges;
  for (const ql::LayoutProblem& p : check.problems)
    v.problems.emplace_back(static_cast<int>(p.kind), p.lines);
  std::sort(v.problems.begin(), v.problems.end());
  v.overlapping = layout.overlappingLines;
  return v;
}

std::ostream& operator<<(std::ostream& out, const Verdict& v)
{
  out << (v.valid ? "valid" : "invalid") << ", " << v.patches << " patches, V " << v.vertices
      << ", E " << v.edges << ", " << v.problems.size() << " problems, " << v.overlapping.size()
      << " overlaps";
  return out;
}

/// Both checks of the selection `edges`; false when the grids could not take its lines.
bool compareChecks(const ql::QuadMesh& mesh,
  const ql::PortGraph& graph,
  const ql::PatchGrids& grids,
  const std::vector<int>& edges,
  const std::string& what)
{
  std::vector<ql::SelectedLine> gridLines;
  if (!ql::patchGridLines(grids, graph, edges, gridLines))
    return false;
  const Verdict fine = verdictOf(mesh, ql::buildLayout(mesh, ql::linesOfEdges(graph, edges)));
  const Verdict coarse =
    verdictOf(grids.mesh, ql::buildLayout(grids.mesh, gridLines, grids.faceSize));
  EXPECT_EQ(fine, coarse) << what;
  return true;
}

/// Returns whether the grids were available.
bool checkMesh(const std::string& path)
{
  SCOPED_TRACE(path);
  const ql::QuadMesh mesh = ql::toQuadMesh(ql::test::readMesh(path));
  ql::PortGraphOptions graphOptions;
  graphOptions.epsilon = 0.05;
  const ql::PortGraph graph = ql::buildPortGraph(mesh, graphOptions);
  const std::string name = path.substr(path.find_last_of('/') + 1);
  if (graph.numberOfPorts() == 0)
  {
    std::cout << "[ grids ] " << name << ": no port, nothing to check\n";
    return false;
  }
  const ql::PatchGrids grids = ql::makePatchGrids(mesh, graph);
  if (!grids.available)
  {
    std::cout << "[ grids ] " << name << ": per face (" << grids.why << ")\n";
    return false;
  }
  std::vector<int> base(graph.numberOfBaseEdges);
  for (int e = 0; e < graph.numberOfBaseEdges; ++e)
    base[e] = e;
  EXPECT_EQ(
    grids.mesh.numberOfFaces(), ql::countPatchesOfSideLines(mesh, ql::linesOfEdges(graph, base)));
  long cells = 0;
  for (const auto& size : grids.faceSize)
    cells += static_cast<long>(size[0]) * size[1];
  EXPECT_EQ(cells, mesh.numberOfFaces()) << "the grids tile the mesh";

  EXPECT_TRUE(compareChecks(mesh, graph, grids, base, "B"));
  // Every candidate (a sample on the larger meshes) in place of the B edges at its ports:
  // mostly invalid layouts, whose culprits are the no-good rows.
  const int candidates = static_cast<int>(graph.edges.size()) - graph.numberOfBaseEdges;
  const int step = std::max(1, candidates / 60);
  int compared = 0, refused = 0;
  for (int e = graph.numberOfBaseEdges; e < static_cast<int>(graph.edges.size()); e += step)
  {
    const ql::PortGraphEdge& c = graph.edges[e];
    std::vector<int> edges{ e };
    for (int b = 0; b < graph.numberOfBaseEdges; ++b)
    {
      const ql::PortGraphEdge& edge = graph.edges[b];
      if (edge.nodeA != c.nodeA && edge.nodeA != c.nodeB && edge.nodeB != c.nodeA &&
        edge.nodeB != c.nodeB)
        edges.push_back(b);
    }
    if (compareChecks(mesh, graph, grids, edges, "candidate " + std::to_string(e)))
      ++compared;
    else
      ++refused;
  }
  EXPECT_GT(compared, 0);
  // The optimum, found with either check: the same solves, the same result.
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 1e9;
  options.matching.maxNodes = 20000;
  const ql::OptimalLayoutResult perFace = ql::optimiseLayout(mesh, graph, options);
  options.perFaceLayout = false;
  const ql::OptimalLayoutResult onGrids = ql::optimiseLayout(mesh, graph, options);
  EXPECT_TRUE(onGrids.checkedOnPatchGrids);
  EXPECT_TRUE(onGrids.layout.polygons.empty());
  EXPECT_EQ(perFace.matching.selectedEdges, onGrids.matching.selectedEdges);
  EXPECT_EQ(perFace.matching.objective, onGrids.matching.objective);
  EXPECT_EQ(perFace.noGoodRounds, onGrids.noGoodRounds);
  EXPECT_EQ(perFace.fellBackToBaseComplex, onGrids.fellBackToBaseComplex);
  EXPECT_EQ(static_cast<int>(perFace.layout.patches.size()), onGrids.layoutPatches);
  EXPECT_EQ(perFace.check.isValid(), onGrids.check.isValid());
  compareChecks(mesh, graph, grids, perFace.matching.selectedEdges, "the optimum");
  std::cout << "[ grids ] " << name << ": " << mesh.numberOfFaces() << " faces on "
            << grids.mesh.numberOfFaces() << " patch grids, " << compared
            << " candidate swaps compared, " << refused << " per face\n";
  return true;
}

void checkFolder(const std::string& folder, const std::string& column)
{
  const auto rows = ql::test::meshTable(folder, column);
  ASSERT_FALSE(rows.empty());
  int available = 0;
  for (const auto& row : rows)
    available += checkMesh(folder + "/" + row.at("file")) ? 1 : 0;
  EXPECT_GT(available, 0) << "no mesh of " << folder << " has B as a layout of grids";
}
} // namespace

TEST(PatchGridLayout, RealMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  checkFolder(shared + "/data/real", "B patches");
}

TEST(PatchGridLayout, QuadriflowMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  checkFolder(shared + "/data/quadriflow", "patches");
}
