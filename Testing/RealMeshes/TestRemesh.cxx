// The whole chain on every shared mesh (real and QuadriFlow): the optimised layout remeshed,
// checked against the invariants of DESIGN §6 — pure quads, manifold, oriented, the input's χ,
// boundary loops and singular valences, patches × K² faces, on the input surface — with the
// K×K grid and with the default chord sizing and smoothing (DESIGN §7), whose element quality
// (Verdict, through vtkMeshQuality) must meet issue 10's bounds against the input's.
#include "BaseComplexChecks.h"
#include "ElementQuality.h"
#include "FilterTestUtilities.h"
#include "SurfaceDistance.h"

#include "BaseComplex/BaseComplex.h"
#include "Layout/OptimalLayout.h"
#include "Matching/MatchingCheck.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraphProblem.h"
#include "Remesh/ChordTaper.h"
#include "Remesh/PatchRemesher.h"

#include <vtkPolyData.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace
{
/// Bounds a mesh cannot meet because of its layout, each with the reason (issue 10 asks for an
/// explicit, explained list rather than weaker bounds). Keys: file name; values: bound names
/// as used in checkSizedRemesh.
const std::map<std::string, std::set<std::string>>& knownLayoutLimits()
{
  // Every entry below has one cause, checked by checkSizedRemesh: the layout has chords whose
  // arcs differ in length by 4× or more (thin sliver patches between near-miss separatrices,
  // and chords running from wide patches into narrow ones), so at any segment count n(c) the
  // elements of the narrow end are that much smaller or thinner; the smoothing moves nodes and
  // arcs (and its aspect and area guards keep it from trading size and shape away: botijo_miq
  // 228 -> 11), and its global steps widen sliver chords by several element widths where a
  // tangent-plane Laplacian step does not make elements poor (torus_f2000_s3 168 -> 8.4, its
  // aspect now met), but where it would (it folds elements at the narrow end of a strongly
  // tapered chord) the step is held back there or refused; or (area) a
  // patch whose chord is shorter than h / 2, so its single element row is small whatever n(c).
  // "inverted":
  // fandisk's one element at scaled Jacobian -0.2 sits in a patch with a chord taper of 253,
  // produced by the Coons fill and not improvable by a guarded move. Measured figures: the
  // closing note of issue 10.
  static const std::map<std::string, std::set<std::string>> limits = {
    { "qex_botijo_miq.obj", { "area", "aspect" } },
    { "qex_botijo_quadcover.obj", { "area", "aspect" } },
    { "qex_bunny.obj", { "area" } },
    // Issue 15: its coarse surface has feature curves of 4+ elements whose nearby rows are
    // snapped onto them and then kept there, so the tapered chords (8.7) next to them stretch a
    // little more: aspect p99 2.60 against a bound of 2.54.
    { "qex_duck_miq8.obj", { "area", "aspect" } },
    { "qex_fandisk.obj", { "area", "aspect", "inverted" } },
    { "quadriflow_gargoyle.obj", { "area", "aspect" } },
    { "quadwild_joint_fine.obj", { "area", "aspect" } },
    // Its area p99/p1 sits at the bound (16.9 against 16.8, 14.9 with another move order): the
    // smallest elements are in a 1×1 patch whose shorter chord is h / 2. Its aspect p99 since the
    // smoothing's area guard is 2.5 (was 3): 2.48 -> 2.58 against 2.5, the most stretched 1 % in
    // patch 139 (1×2), chord taper 10.4.
    { "suzanne_subdiv_f500_s0.obj", { "area", "aspect" } },
    { "suzanne_noeyes_f2000_s0.obj", { "area" } },
    { "torus_f2000_s3.obj", { "area" } },
    { "fandisk_like_f8000_s0.obj", { "area", "aspect" } },
    // Its optimal layout (reached when the 3 s limit does not strike) has patches whose chord
    // taper is infinite: the input has 35 edges of zero length (coincident points), and layout
    // arcs along them have zero length too.
    { "suzanne_subdiv_f8000_s0.obj", { "area" } },
  };
  return limits;
}

double bboxDiagonal(const ql::PolygonMesh& input)
{
  Eigen::Vector3d lo = input.points[0], hi = input.points[0];
  for (const auto& p : input.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

/// The patch holding most of the worst 1 % of the elements (smallest area, or largest aspect
/// ratio when `byAspect`), and its chord taper: the largest ratio of two arc lengths within one
/// of its two chords. A chord whose arcs differ by that ratio has elements that differ by it,
/// whatever its segment count: a property of the layout, not of the sizing.
struct TailPatch
{
  int patch = 0;
  double taper = 1;
  double shortestChord = 0; ///< the shorter of its two chords' lengths L(c), over h
};

enum class Tail
{
  SmallestArea,
  LargestAspectRatio,
  WorstScaledJacobian
};

TailPatch tailPatch(const ql::RemeshResult& remeshed, const ql::Layout& layout, Tail by)
{
  std::vector<std::pair<double, int>> values;
  for (size_t f = 0; f < remeshed.mesh.polygons.size(); ++f)
  {
    const auto& q = remeshed.mesh.polygons[f];
    const auto& p = remeshed.mesh.points;
    const double area = 0.5 * (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]).norm();
    double shortest = 1e300, longest = 0;
    for (int k = 0; k < 4; ++k)
    {
      const double e = (p[q[(k + 1) % 4]] - p[q[k]]).norm();
      shortest = std::min(shortest, e);
      longest = std::max(longest, e);
    }
    const double value = by == Tail::SmallestArea ? area
      : by == Tail::LargestAspectRatio            ? -longest / shortest
                                       : ql::quadScaledJacobian(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
    values.emplace_back(value, static_cast<int>(f));
  }
  std::sort(values.begin(), values.end());
  std::map<int, int> count;
  for (size_t i = 0; i <= (by == Tail::WorstScaledJacobian ? 0 : values.size() / 100); ++i)
    ++count[remeshed.patchOfFace[values[i].second]];
  TailPatch tail;
  int most = 0;
  for (const auto& [patch, n] : count)
    if (patch >= 0 && n > most)
    {
      most = n;
      tail.patch = patch;
    }
  const ql::PatchChords chords = ql::measureChordTapers(layout, remeshed)[tail.patch];
  tail.taper = chords.taper;
  tail.shortestChord = chords.shortestChord;
  return tail;
}

/// The default sizing (chords, h = the input's mean edge length, smoothing): the invariants of
/// the K×K case but the face count, and issue 10's quality bounds against the input.
void checkSizedRemesh(const std::string& path,
  const ql::PolygonMesh& input,
  const ql::QuadMesh& mesh,
  const ql::Layout& layout)
{
  const ql::RemeshResult remeshed = ql::remeshLayout(mesh, input.points, layout);
  ASSERT_EQ(remeshed.status, ql::RemeshStatus::Remeshed) << remeshed.message;
  const ql::ValidationReport report = ql::validateQuadMesh(remeshed.mesh);
  ASSERT_TRUE(report.isValid()) << report.summary();
  const ql::QuadMesh out = ql::toQuadMesh(remeshed.mesh);
  EXPECT_EQ(out.eulerCharacteristic(), mesh.eulerCharacteristic());
  EXPECT_EQ(out.boundaryLoops().size(), mesh.boundaryLoops().size());
  EXPECT_EQ(ql::test::singularValenceHistogram(out), ql::test::singularValenceHistogram(mesh));
  EXPECT_EQ(ql::extractBaseComplex(out).patches.size(), layout.patches.size())
    << "smoothing keeps the patch structure";
  long long gridFaces = 0;
  for (const auto& [n1, n2] : remeshed.patchGrid)
    gridFaces += static_cast<long long>(n1) * n2;
  EXPECT_EQ(static_cast<long long>(remeshed.mesh.polygons.size()), gridFaces);
  EXPECT_LE(ql::test::maximumDistanceToBilinearSurface(input, remeshed.mesh.points),
    1e-9 * bboxDiagonal(input));

  const ql::test::QualityFigures in = ql::test::measureQuality(input);
  const ql::test::QualityFigures q = ql::test::measureQuality(remeshed.mesh);
  const std::string file = path.substr(path.find_last_of('/') + 1);
  std::printf("[quality] %s | target %.0f | in: %s | out: %s\n",
    file.c_str(),
    remeshed.targetFaces,
    ql::test::describe(in).c_str(),
    ql::test::describe(q).c_str());
  const TailPatch small = tailPatch(remeshed, layout, Tail::SmallestArea);
  const TailPatch stretched = tailPatch(remeshed, layout, Tail::LargestAspectRatio);
  const TailPatch worst = tailPatch(remeshed, layout, Tail::WorstScaledJacobian);
  const auto show = [&](const char* what, const TailPatch& t)
  {
    std::printf("[quality]   %s: patch %d (%dx%d, chord taper %.3g, shorter chord %.2g h)\n",
      what,
      t.patch,
      remeshed.patchGrid[t.patch].first,
      remeshed.patchGrid[t.patch].second,
      t.taper,
      t.shortestChord);
  };
  show("smallest 1 % of the elements mostly in", small);
  show("most stretched 1 % mostly in", stretched);
  show("worst scaled Jacobian in", worst);
  // The count's granularity: the fewest faces one more (or one less) segment of any chord
  // adds (removes) — Σ over the patches the chord crosses of their other count.
  long long smallestStep = -1;
  {
    std::map<int, long long> step;
    for (size_t p = 0; p < layout.patches.size(); ++p)
    {
      const auto& cycle = layout.patches[p].boundaryCycles.front();
      step[remeshed.chordOfArc[layout.halfArcs[cycle[0]].arc]] += remeshed.patchGrid[p].second;
      step[remeshed.chordOfArc[layout.halfArcs[cycle[1]].arc]] += remeshed.patchGrid[p].first;
    }
    for (const auto& [chord, faces] : step)
      smallestStep = smallestStep < 0 ? faces : std::min(smallestStep, faces);
  }
  // An excused bound must have its stated cause in the layout: a tapered chord (arcs of one
  // chord differing by 4× or more) at the offending patch, a chord shorter than h / 2 (one
  // element, necessarily small), or chords too short for the target.
  const auto limits = knownLayoutLimits().find(file);
  const auto check = [&](const char* name, bool met, const std::string& what)
  {
    if (met)
      return;
    if (limits == knownLayoutLimits().end() || !limits->second.count(name))
    {
      ADD_FAILURE() << what;
      return;
    }
    const std::string bound = name;
    if (bound == "area")
      EXPECT_TRUE(small.taper >= 4.0 || small.shortestChord < 0.5)
        << "area excused, but its patch's chords neither taper nor are shorter than h / 2";
    else if (bound == "aspect")
      EXPECT_GE(stretched.taper, 4.0) << "aspect excused, but its patch's chords do not taper";
    else if (bound == "inverted")
      EXPECT_GE(worst.taper, 4.0) << "inversion excused, but its patch's chords do not taper";
    else if (bound == "faces")
      EXPECT_GT(double(smallestStep), 0.25 * remeshed.targetFaces)
        << "face count excused, but a chord could change the count by less than the tolerance";
    std::printf("[quality]   %s excused (%s): a limit of the layout, see knownLayoutLimits\n",
      name,
      what.c_str());
  };
  std::printf("[quality]   smallest count step %lld faces\n", smallestStep);
  check("poor", q.poorFraction <= in.poorFraction + 0.002, "scaled Jacobian < 0.2");
  check("inverted", q.inverted == 0 || q.inverted <= in.inverted, "inverted elements");
  check("area", q.areaSpread <= std::max(1.5 * in.areaSpread, 6.0), "area p99/p1");
  check("aspect", q.aspectRatioP99 <= std::max(1.25 * in.aspectRatioP99, 2.5), "aspect ratio p99");
  check("faces",
    std::abs(double(q.quads) - remeshed.targetFaces) <= 0.25 * remeshed.targetFaces,
    "face count within 25 % of the target");
  EXPECT_GE(remeshed.smoothing.worstQualityAfter, remeshed.smoothing.worstQualityBefore)
    << "smoothing never lowers the worst element";
}

void checkWholeChain(const std::string& path)
{
  SCOPED_TRACE(path);
  const ql::PolygonMesh input = ql::test::readMesh(path);
  const ql::QuadMesh mesh = ql::toQuadMesh(input);

  ql::PortGraphOptions graphOptions;
  graphOptions.epsilon = 0.05;
  const ql::PortGraph graph = ql::buildPortGraph(mesh, graphOptions);
  ql::OptimalLayoutOptions options;
  options.matching.timeLimitSeconds = 3; // a TimeLimit layout must be just as valid
  const ql::OptimalLayoutResult result = ql::optimiseLayout(mesh, graph, options);
  ASSERT_NE(result.matching.status, ql::SolveStatus::Failed) << result.matching.message;
  // A TimeLimit result too: never worse than B, its bound and gap consistent.
  EXPECT_EQ(
    ql::checkMatchingResult(ql::makeMatchingProblem(mesh, graph, 10.0), result.matching), "");
  if (result.nothingToOptimise)
    return;
  EXPECT_TRUE(result.check.isValid());
  for (const ql::LayoutPatch& patch : result.layout.patches)
    ASSERT_TRUE(patch.isValid());
  const int patches = static_cast<int>(result.layout.patches.size());
  EXPECT_LE(patches, static_cast<int>(ql::extractBaseComplex(mesh).patches.size()));

  const int k = 3;
  ql::RemeshOptions remeshOptions;
  remeshOptions.sizing = ql::RemeshSizing::UniformGrid;
  remeshOptions.resolution = k;
  const ql::RemeshResult remeshed =
    ql::remeshLayout(mesh, input.points, result.layout, remeshOptions);
  ASSERT_EQ(remeshed.status, ql::RemeshStatus::Remeshed) << remeshed.message;
  EXPECT_EQ(static_cast<int>(remeshed.mesh.polygons.size()), patches * k * k);
  const ql::ValidationReport report = ql::validateQuadMesh(remeshed.mesh);
  ASSERT_TRUE(report.isValid()) << report.summary();
  const ql::QuadMesh out = ql::toQuadMesh(remeshed.mesh);
  EXPECT_EQ(out.eulerCharacteristic(), mesh.eulerCharacteristic());
  EXPECT_EQ(out.boundaryLoops().size(), mesh.boundaryLoops().size());
  EXPECT_EQ(ql::test::singularValenceHistogram(out), ql::test::singularValenceHistogram(mesh));
  EXPECT_EQ(static_cast<int>(ql::extractBaseComplex(out).patches.size()), patches)
    << "the remeshed mesh's own base complex is the layout";

  EXPECT_LE(ql::test::maximumDistanceToBilinearSurface(input, remeshed.mesh.points),
    1e-9 * bboxDiagonal(input));

  checkSizedRemesh(path, input, mesh, result.layout);
}
} // namespace

TEST(RemeshSharedMeshes, RealMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const auto& row : ql::test::meshTable(shared + "/data/real", "B patches"))
    checkWholeChain(shared + "/data/real/" + row.at("file"));
}

TEST(RemeshSharedMeshes, QuadriflowMeshes)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const auto& row : ql::test::meshTable(shared + "/data/quadriflow", "patches"))
    checkWholeChain(shared + "/data/quadriflow/" + row.at("file"));
}

TEST(RemeshSharedMeshes, SurfaceDistanceCheckerSeesOffSurfacePoints)
{
  const ql::PolygonMesh grid = ql::makeSubdividedCube(2);
  const std::vector<ql::Vec3> onSurface = { { 0.5, 1.25, 0 }, { 2, 0.3, 1.7 }, { 1, 1, 2 } };
  EXPECT_LT(ql::test::maximumDistanceToBilinearSurface(grid, onSurface), 1e-12);
  const std::vector<ql::Vec3> off = { { 0.5, 1.25, -0.01 } };
  EXPECT_NEAR(ql::test::maximumDistanceToBilinearSurface(grid, off), 0.01, 1e-9);
}
