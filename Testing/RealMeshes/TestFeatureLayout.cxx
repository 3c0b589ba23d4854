// Sharp features as internal boundaries (DESIGN §8, issue 15) on the shared CAD-like meshes:
// the mesh cut open along its feature curves is a valid quad mesh whose curves are boundary
// loops, the curves' inner points stay regular on both sides (so gluing adds no singular
// vertex), and the optimal layout of the cut mesh is valid, so no arc crosses a curve and every
// curve is made of arcs. With features off the cut is the identity and the layout is today's.
#include "FilterTestUtilities.h"

#include "Common/UnionFind.h"
#include "Layout/OptimalLayout.h"
#include "Mesh/FeatureCurves.h"
#include "Mesh/FeatureCut.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraphProblem.h"

#include <gtest/gtest.h>

#include <iostream>
#include <vector>

namespace
{
ql::OptimalLayoutOptions budgeted()
{
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 1e9; // stop on work, not on the clock
  options.matching.maxNodes = 200000;
  return options;
}

/// Per face: whether its connected component has no singular vertex.
std::vector<char> singularityFreeFaces(const ql::QuadMesh& mesh)
{
  ql::UnionFind components(mesh.numberOfFaces());
  for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    if (!mesh.isBoundaryHalfedge(h))
      components.unite(ql::QuadMesh::faceOf(h), ql::QuadMesh::faceOf(mesh.opposite(h)));
  std::vector<char> hasSingular(mesh.numberOfFaces(), 0);
  for (ql::Face f = 0; f < mesh.numberOfFaces(); ++f)
    for (ql::Vertex v : mesh.face(f))
      if (mesh.isSingular(v))
        hasSingular[components.find(f)] = 1;
  std::vector<char> free(mesh.numberOfFaces());
  for (ql::Face f = 0; f < mesh.numberOfFaces(); ++f)
    free[f] = !hasSingular[components.find(f)];
  return free;
}

} // namespace

TEST(FeatureLayoutSharedMeshes, CutMeshGivesAValidLayoutAlongTheCurves)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const char* file : ql::test::sharpFeatureMeshes)
  {
    SCOPED_TRACE(file);
    const ql::PolygonMesh input = ql::test::readMesh(shared + "/data/real/" + file);
    const ql::QuadMesh mesh = ql::toQuadMesh(input);
    const ql::FeatureCurves features = ql::findFeatureCurves(mesh, input.points);
    ASSERT_GT(features.numberOfFeatureEdges, 0) << "a CAD mesh with no sharp edge at 35°?";
    const ql::FeatureCut cut = ql::cutAlongFeatureCurves(mesh, features);
    const ql::QuadMesh cutMesh = cut.mesh();

    // Each opened feature edge becomes two boundary edges, each copy one more vertex (an
    // isolated feature edge, one edge between two dangling ends, cannot be opened).
    const int opened = features.numberOfFeatureEdges - cut.numberOfUncutFeatureEdges;
    EXPECT_EQ(cutMesh.eulerCharacteristic(),
      mesh.eulerCharacteristic() + cut.numberOfAddedVertices - opened);
    int boundaryHalfedges = 0, inputBoundaryHalfedges = 0;
    for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
    {
      boundaryHalfedges += cutMesh.isBoundaryHalfedge(h);
      inputBoundaryHalfedges += mesh.isBoundaryHalfedge(h);
    }
    EXPECT_EQ(boundaryHalfedges, inputBoundaryHalfedges + 2 * opened);
    // A curve point that is no corner is regular on both sides of the cut: after gluing it has
    // valence 4 again, and its copies are no layout node.
    for (ql::Vertex v = 0; v < cutMesh.numberOfVertices(); ++v)
    {
      const ql::Vertex original = cut.inputVertex[v];
      if (!features.isCorner[original] && cutMesh.isBoundaryVertex(v) &&
        !mesh.isBoundaryVertex(original))
        EXPECT_FALSE(cutMesh.isSingular(v))
          << "cut vertex " << v << " of input vertex " << original;
    }

    const ql::PortGraph graph = ql::buildPortGraph(cutMesh);
    const ql::OptimalLayoutResult result = ql::optimiseLayout(cutMesh, graph, budgeted());
    ASSERT_EQ(result.matching.status, ql::SolveStatus::Optimal) << result.matching.message;
    // A component of the cut mesh without singular vertex (a fillet band between two closed,
    // corner-free curves) has no layout made of separatrices: the remesher passes it through
    // (DESIGN §6). Every other patch must be valid, and those are the only invalid ones.
    const std::vector<char> free = singularityFreeFaces(cutMesh);
    int freePatches = 0;
    for (size_t p = 0; p < result.layout.patches.size(); ++p)
    {
      const ql::LayoutPatch& patch = result.layout.patches[p];
      const bool inFreeComponent = free[result.layout.polygons[patch.polygons[0]].face];
      freePatches += inFreeComponent;
      EXPECT_EQ(patch.isValid(), !inFreeComponent) << "patch " << p;
    }
    if (freePatches == 0)
      EXPECT_TRUE(result.check.isValid());
    EXPECT_FALSE(result.fellBackToBaseComplex) << result.message;
    EXPECT_LE(result.matching.objective, result.matching.baseComplexObjective + 1e-9);
    EXPECT_LE(result.matching.lowerBound, result.matching.objective + 1e-9);
    EXPECT_LE(result.layout.patches.size(), static_cast<size_t>(result.baseComplexPatches));
    // DESIGN §8's gluing: plain union-find of the chords on both sides of a curve suffices
    // when no layout node sits on one side of a curve only; count the curve points where one
    // does (those need the small integer program).
    std::vector<char> isNode(cutMesh.numberOfVertices(), 0);
    for (const ql::LayoutNode& node : result.layout.nodes)
      if (node.vertex != ql::invalidIndex)
        isNode[node.vertex] = 1;
    std::vector<int> nodeCopies(mesh.numberOfVertices(), 0), copies(mesh.numberOfVertices(), 0);
    for (ql::Vertex v = 0; v < cutMesh.numberOfVertices(); ++v)
    {
      ++copies[cut.inputVertex[v]];
      nodeCopies[cut.inputVertex[v]] += isNode[v];
    }
    int oneSided = 0;
    for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
      oneSided += copies[v] > 1 && nodeCopies[v] > 0 && nodeCopies[v] < copies[v];
    std::cout << file << ": " << oneSided << " curve points with a node on one side only; "
              << features.numberOfFeatureEdges << " feature edges, " << features.curves.size()
              << " curves, " << features.numberOfCorners << " corners, "
              << cut.numberOfUncutFeatureEdges << " isolated edges, " << freePatches
              << " singularity-free bands; cut layout " << result.layout.patches.size()
              << " patches (B " << result.baseComplexPatches << "), objective "
              << result.matching.objective << "\n";
  }
}

TEST(FeatureLayoutSharedMeshes, FeaturesOffGiveTodaysLayout)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const ql::PolygonMesh input = ql::test::readMesh(shared + "/data/real/qex_fandisk.obj");
  const ql::QuadMesh mesh = ql::toQuadMesh(input);
  ql::FeatureOptions off;
  off.featureAngleDegrees = 0;
  const ql::FeatureCut cut =
    ql::cutAlongFeatureCurves(mesh, ql::findFeatureCurves(mesh, input.points, off));
  EXPECT_EQ(cut.numberOfAddedVertices, 0);
  EXPECT_EQ(cut.faces, mesh.faces());
  const ql::QuadMesh same = cut.mesh();
  const ql::OptimalLayoutResult result =
    ql::optimiseLayout(same, ql::buildPortGraph(same), budgeted());
  EXPECT_EQ(result.matching.objective, 675); // DESIGN "Reference results"
  EXPECT_EQ(result.layout.patches.size(), 94u);
}
