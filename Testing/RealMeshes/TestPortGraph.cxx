// The port graph and its conflicts on the shared real meshes (../shared/data/real): invariants
// on every mesh, and the reference prototype's figures (DESIGN "Reference results") on six.
// Skips when the shared folder is absent
// (fails when QUADLAYOUT_REQUIRE_SHARED_DATA is on).
#include "FilterTestUtilities.h"

#include "Layout/LayoutCheck.h"
#include "Matching/ConstrainedMatching.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/Conflicts.h"
#include "PortGraph/PortGraph.h"
#include "PortGraph/PortGraphProblem.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <numeric>

namespace
{
ql::QuadMesh load(const std::string& path)
{
  const ql::PolygonMesh polygons = ql::test::readMesh(path);
  return ql::toQuadMesh(polygons);
}

struct Figures
{
  int singular, edges, baseEdges, disjoint, diagonal, flat;
};

/// At ε = 0. |S|, |E_G|, |B|, |C_disj|, |C_diag| are the prototype's (reference/run_reference.py;
/// its C_disj is per face: our crossings exactly at a regular vertex are left out to compare)
/// except botijo's C_disj: 7 of its port pairs have two candidates with the same base (a helix
/// on each side); the prototype keeps whichever its traversal meets first, we keep the smaller
/// offset, then the left side, which gives 4439 instead of 4483 (with the prototype's choices
/// substituted, 4483 exactly). C_flat is ours (the prototype has no C_flat rows).
const std::map<std::string, Figures> reference = {
  { "qex_duck_miq28.obj", { 13, 48, 22, 8, 7, 6 } },
  { "qex_duck_miq8.obj", { 28, 351, 52, 2436, 18, 10 } },
  { "qex_fandisk.obj", { 28, 292, 52, 2126, 10, 6 } },
  { "qm_aquadom_quad.obj", { 8, 35, 22, 5, 1, 0 } },
  { "quadwild_pattern_patch5.obj", { 8, 12, 11, 0, 0, 0 } },
  { "qex_botijo_quadcover.obj", { 70, 891, 156, 4439, 85, 89 } },
};
} // namespace

TEST(PortGraphSharedMeshes, InvariantsAndReferenceFigures)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  int checkedReference = 0;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(shared + "/data/real"))
    if (entry.is_regular_file() && entry.path().extension() == ".obj")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 6u);
  for (const auto& file : files)
  {
    const std::string name = file.filename().string();
    SCOPED_TRACE(name);
    const ql::QuadMesh mesh = load(file.string());
    const ql::PortGraph graph = ql::buildPortGraph(mesh);
    ASSERT_NO_THROW(ql::checkPortGraph(mesh, graph));
    const ql::ConflictSets sets = ql::enumerateConflicts(mesh, graph);
    const ql::ConflictIndex index(mesh, graph);
    EXPECT_EQ(index.allConflicts(), sets.all());
    std::vector<int> base(graph.numberOfBaseEdges);
    std::iota(base.begin(), base.end(), 0);
    EXPECT_TRUE(index.conflictsAmong(base).empty()) << "B has a conflict";
    EXPECT_EQ(graph.statistics.droppedOther, 0);
    const auto it = reference.find(name);
    if (it == reference.end())
      continue;
    ++checkedReference;
    int singular = 0;
    for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
      singular += mesh.isSingular(v);
    const Figures& f = it->second;
    EXPECT_EQ(singular, f.singular);
    EXPECT_EQ(static_cast<int>(graph.edges.size()), f.edges);
    EXPECT_EQ(graph.numberOfBaseEdges, f.baseEdges);
    // The prototype tests pieces per face only; our C_disj also has the same-family candidates
    // that cross exactly at a regular vertex (no common face, Conflicts.h): compare without them.
    std::vector<std::vector<ql::Face>> faces(graph.edges.size());
    for (size_t e = 0; e < graph.edges.size(); ++e)
    {
      for (const ql::SeparatrixPiece& piece : graph.edges[e].pieces)
        faces[e].push_back(piece.face);
      std::sort(faces[e].begin(), faces[e].end());
    }
    int atVerticesOnly = 0;
    for (const auto& [e, g] : sets.disjoint)
    {
      std::vector<ql::Face> common;
      std::set_intersection(faces[e].begin(),
        faces[e].end(),
        faces[g].begin(),
        faces[g].end(),
        std::back_inserter(common));
      atVerticesOnly += common.empty();
    }
    EXPECT_EQ(static_cast<int>(sets.disjoint.size()) - atVerticesOnly, f.disjoint);
    RecordProperty(name + "_crossingsAtVertices", atVerticesOnly);
    EXPECT_EQ(static_cast<int>(sets.diagonal.size()), f.diagonal);
    EXPECT_EQ(static_cast<int>(sets.flat.size()), f.flat);
  }
  EXPECT_EQ(checkedReference, 6);
}

/// The rule for same-family candidates crossing exactly at a regular vertex (Conflicts.h), with
/// the layout check as the oracle on a real mesh: the best matching that contains both of such
/// a pair (their weights lowered by far more than any layout weighs) and respects every per-face,
/// diagonal and flat conflict either cannot hold both (other conflicts forbid it), or holds both
/// and gives an invalid layout whose invalid patches are bounded by both lines. Measured on
/// duck_miq8 / botijo: 2 / 15 such pairs can be selected together, every one gives an invalid
/// layout; so they must conflict, or the safety net would need no-good rounds for them.
TEST(PortGraphSharedMeshes, CrossingsAtAVertexMakeInvalidLayouts)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const ql::QuadMesh mesh = load(shared + "/data/real/qex_duck_miq8.obj");
  const ql::PortGraph graph = ql::buildPortGraph(mesh);
  const ql::ConflictSets sets = ql::enumerateConflicts(mesh, graph);
  std::vector<std::vector<ql::Face>> faces(graph.edges.size());
  for (size_t e = 0; e < graph.edges.size(); ++e)
  {
    for (const ql::SeparatrixPiece& piece : graph.edges[e].pieces)
      faces[e].push_back(piece.face);
    std::sort(faces[e].begin(), faces[e].end());
  }
  const auto shareAFace = [&](int e, int f)
  {
    std::vector<ql::Face> common;
    std::set_intersection(faces[e].begin(),
      faces[e].end(),
      faces[f].begin(),
      faces[f].end(),
      std::back_inserter(common));
    return !common.empty();
  };
  ql::ConflictPairs withoutVertexRule, atVertices;
  for (const auto& pair : sets.all())
  {
    const bool other = std::binary_search(sets.diagonal.begin(), sets.diagonal.end(), pair) ||
      std::binary_search(sets.flat.begin(), sets.flat.end(), pair);
    (other || shareAFace(pair.first, pair.second) ? withoutVertexRule : atVertices).push_back(pair);
  }
  ASSERT_FALSE(atVertices.empty());
  int selectedTogether = 0;
  for (const auto& [e, f] : atVertices)
  {
    SCOPED_TRACE(std::to_string(e) + ", " + std::to_string(f));
    ql::MatchingProblem problem = ql::makeMatchingProblem(mesh, graph, 10.0);
    problem.allConflicts = [withoutVertexRule]() { return withoutVertexRule; };
    problem.conflictsAmong = [withoutVertexRule](const std::vector<int>& selected)
    {
      ql::ConflictPairs found;
      for (const auto& [a, b] : withoutVertexRule)
        if (std::binary_search(selected.begin(), selected.end(), a) &&
          std::binary_search(selected.begin(), selected.end(), b))
          found.emplace_back(a, b);
      return found;
    };
    problem.edges[e].weight -= 1e5;
    problem.edges[f].weight -= 1e5;
    ql::MatchingOptions options;
    options.timeLimitSeconds = 1e9; // stops on work, not on the clock
    options.maxNodes = 100000;
    const ql::MatchingResult result = ql::solveConstrainedMatching(problem, options);
    ASSERT_EQ(result.status, ql::SolveStatus::Optimal) << result.message;
    const auto& chosen = result.selectedEdges;
    const auto at = [&](int edge)
    { return std::lower_bound(chosen.begin(), chosen.end(), edge) - chosen.begin(); };
    if (!std::binary_search(chosen.begin(), chosen.end(), e) ||
      !std::binary_search(chosen.begin(), chosen.end(), f))
      continue; // other conflicts keep them apart
    ++selectedTogether;
    std::vector<ql::SelectedLine> lines;
    for (const int k : chosen)
      lines.push_back(ql::selectedLineOfPieces(graph.edges[k].pieces));
    const ql::Layout layout = ql::buildLayout(mesh, lines);
    const ql::LayoutCheck check = ql::checkLayout(mesh, layout);
    EXPECT_FALSE(check.isValid());
    int boundedByBoth = 0;
    for (const int patch : check.invalidPatches)
    {
      const std::vector<int> bounding = ql::linesBoundingPatch(layout, patch);
      boundedByBoth += std::binary_search(bounding.begin(), bounding.end(), at(e)) &&
        std::binary_search(bounding.begin(), bounding.end(), at(f));
    }
    EXPECT_GT(boundedByBoth, 0);
  }
  EXPECT_GT(selectedTogether, 0);
}

TEST(PortGraphSharedMeshes, ProbingAndRootFirstKeepTheOptimum)
{
  // suzanne_subdiv_f8000 at ε = 0.05: probing removes about half of the edges, the one component
  // its tree leaves open goes to CBC's defaults, whose root alone leaves a gap, so the
  // preprocessed solve follows. The optimum is the one without probing and root-first solve.
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  const ql::QuadMesh mesh = load(shared + "/data/quadriflow/suzanne_subdiv_f8000_s0.obj");
  ql::PortGraphOptions graphOptions;
  graphOptions.epsilon = 0.05;
  const ql::PortGraph graph = ql::buildPortGraph(mesh, graphOptions);
  const ql::MatchingProblem problem = ql::makeMatchingProblem(mesh, graph, 10.0);
  ql::MatchingOptions options;
  options.timeLimitSeconds = 1e9; // stops on work, not on the clock
  options.maxNodes = 100000;
  const ql::MatchingResult probed = ql::solveConstrainedMatching(problem, options);
  options.probing = false;
  options.rootCutPassesBeforePreprocessing = 0;
  const ql::MatchingResult plain = ql::solveConstrainedMatching(problem, options);
  ASSERT_EQ(probed.status, ql::SolveStatus::Optimal) << probed.message;
  ASSERT_EQ(plain.status, ql::SolveStatus::Optimal) << plain.message;
  EXPECT_DOUBLE_EQ(probed.objective, plain.objective);
  EXPECT_DOUBLE_EQ(probed.lowerBound, plain.lowerBound);
  EXPECT_NE(probed.message.find("probing removed"), std::string::npos) << probed.message;
  EXPECT_NE(probed.message.find("root first, then preprocessed"), std::string::npos)
    << probed.message;
  EXPECT_EQ(plain.message.find("root first"), std::string::npos) << plain.message;
}
