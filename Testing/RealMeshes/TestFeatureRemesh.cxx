// The default remesh keeps the creases of the shared CAD meshes (DESIGN §8, issue 15): on the
// optimal layout of the uncut mesh (what `quadlayout run` remeshes), the smoothing with feature
// curves keeps every remeshed point that the placement put exactly on a kept feature curve (one
// of at least RemeshOptions::minimumFeatureCurveElements elements) on a crease, and
// keeps at least as many of the input's sharp-edge samples as the smoothing without them
// (issue 15's criterion, as Testing/RealMeshes/sharp_edges_kept.py: an input edge with a
// dihedral angle above 35° sampled at its ends and middle, kept when a sharp output edge lies
// within 1e-4 of the bounding-box diagonal).
#include "FilterTestUtilities.h"

#include "ElementQuality.h"
#include "Layout/OptimalLayout.h"
#include "Mesh/FeatureCurves.h"
#include "Mesh/FeatureCut.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraphProblem.h"
#include "Remesh/FeatureGlue.h"
#include "Remesh/GlueClasses.h"
#include "Remesh/PatchRemesher.h"
#include "Remesh/SlidingLines.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace
{
using Segment = std::pair<ql::Vec3, ql::Vec3>;

double degreesBetween(const ql::Vec3& a, const ql::Vec3& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

/// The interior edges whose two quads' normals (cross product of the diagonals) differ by more
/// than 35°: the criterion's sharp edges, computed independently of findFeatureCurves.
std::vector<Segment> sharpEdges(const ql::PolygonMesh& mesh)
{
  std::map<std::pair<int, int>, std::vector<int>> faces;
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
    for (int k = 0; k < 4; ++k)
    {
      const int a = mesh.polygons[f][k], b = mesh.polygons[f][(k + 1) % 4];
      faces[{ std::min(a, b), std::max(a, b) }].push_back(f);
    }
  const auto normal = [&](int f)
  {
    const auto& q = mesh.polygons[f];
    const auto& p = mesh.points;
    return ql::Vec3((p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]));
  };
  std::vector<Segment> sharp;
  for (const auto& [edge, fs] : faces)
    if (fs.size() == 2 && degreesBetween(normal(fs[0]), normal(fs[1])) > 35.0)
      sharp.push_back({ mesh.points[edge.first], mesh.points[edge.second] });
  return sharp;
}

double distanceToSegment(const ql::Vec3& p, const Segment& s)
{
  const ql::Vec3 ab = s.second - s.first;
  const double d = ab.squaredNorm();
  const double t = d > 0 ? std::clamp((p - s.first).dot(ab) / d, 0.0, 1.0) : 0.0;
  return (p - (s.first + t * ab)).norm();
}

double nearest(const ql::Vec3& p, const std::vector<Segment>& segments)
{
  double best = 1e300;
  for (const Segment& s : segments)
    best = std::min(best, distanceToSegment(p, s));
  return best;
}

double bboxDiagonal(const ql::PolygonMesh& mesh)
{
  ql::Vec3 lo = mesh.points[0], hi = mesh.points[0];
  for (const ql::Vec3& p : mesh.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

/// Issue 15's criterion: input sharp-edge samples (ends and middle) near a sharp output edge.
int keptSamples(const std::vector<Segment>& inputSharp,
  const ql::PolygonMesh& output,
  double tolerance)
{
  const std::vector<Segment> outputSharp = sharpEdges(output);
  int kept = 0;
  for (const Segment& s : inputSharp)
    for (const ql::Vec3& p : { s.first, s.second, ql::Vec3(0.5 * (s.first + s.second)) })
      kept += nearest(p, outputSharp) <= tolerance;
  return kept;
}

/// A mesh read from `path`, cut along its feature curves (dangling ends extended) as run's cut
/// path does, the optimal layout of the cut mesh (stopped on work, 200 000 nodes, not on the
/// clock) and the glue of its two sides.
struct CutOfMesh
{
  ql::PolygonMesh input;
  ql::QuadMesh mesh;
  ql::FeatureCut cut;
  ql::QuadMesh cutMesh;
  std::vector<ql::Vec3> cutPoints;
  ql::OptimalLayoutResult layout;
  ql::FeatureGlue glue;

  explicit CutOfMesh(const std::string& path)
    : input(ql::test::readMesh(path))
    , mesh(ql::toQuadMesh(input))
    , cut(ql::cutAlongFeatureCurves(mesh,
        ql::withDanglingEndsExtended(mesh,
          input.points,
          ql::findFeatureCurves(mesh, input.points))))
    , cutMesh(cut.mesh())
    , cutPoints(cut.carry(input.points))
    , layout(ql::optimiseLayout(cutMesh, ql::buildPortGraph(cutMesh), layoutOptions()))
    , glue(ql::glueOfCut(cutMesh, cutPoints, cut.inputVertex))
  {
  }
  CutOfMesh(const CutOfMesh&) = delete;
  CutOfMesh& operator=(const CutOfMesh&) = delete;

private:
  static ql::OptimalLayoutOptions layoutOptions()
  {
    ql::OptimalLayoutOptions options;
    options.matching.timeLimitSeconds = 1e9;
    options.matching.maxNodes = 200000;
    return options;
  }
};
} // namespace

TEST(FeatureRemeshSharedMeshes, SmoothingKeepsTheCreases)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  int keptWith = 0, keptWithout = 0;
  for (const char* file : ql::test::sharpFeatureMeshes)
  {
    SCOPED_TRACE(file);
    const ql::PolygonMesh input = ql::test::readMesh(shared + "/data/real/" + file);
    const ql::QuadMesh mesh = ql::toQuadMesh(input);
    ql::OptimalLayoutOptions layoutOptions;
    layoutOptions.matching.timeLimitSeconds = 1e9; // stop on work, not on the clock
    layoutOptions.matching.maxNodes = 200000;
    const ql::OptimalLayoutResult layout =
      ql::optimiseLayout(mesh, ql::buildPortGraph(mesh), layoutOptions);
    ASSERT_TRUE(layout.check.isValid()) << layout.message;

    ql::RemeshOptions unsmoothed, withFeatures, withoutFeatures;
    unsmoothed.smoothing.sweeps = 0;
    withoutFeatures.featureAngleDegrees = 0;
    const ql::RemeshResult placed = ql::remeshLayout(mesh, input.points, layout.layout, unsmoothed);
    const ql::RemeshResult kept = ql::remeshLayout(mesh, input.points, layout.layout, withFeatures);
    const ql::RemeshResult free =
      ql::remeshLayout(mesh, input.points, layout.layout, withoutFeatures);
    ASSERT_EQ(placed.status, ql::RemeshStatus::Remeshed) << placed.message;
    ASSERT_EQ(kept.mesh.polygons, placed.mesh.polygons); // smoothing never changes connectivity

    // Points the placement put exactly on a kept curve (arc samples of arcs along it, nodes at
    // its vertices) are still on a crease after smoothing (within rounding).
    const double diagonal = bboxDiagonal(input);
    const std::vector<Segment> creases = sharpEdges(input);
    ASSERT_FALSE(creases.empty());
    const ql::FeatureCurves curves = ql::withoutShortCurves(mesh,
      input.points,
      ql::findFeatureCurves(mesh, input.points),
      withFeatures.minimumFeatureCurveElements * kept.edgeLength);
    // On a curve by its surface point (a side or vertex of a curve edge): a folded input can put
    // other edges on top of a curve geometrically.
    const ql::SlidingLines lines = ql::buildSlidingLines(mesh, &curves);
    int onCrease = 0;
    for (size_t v = 0; v < placed.mesh.points.size(); ++v)
      if (ql::featurePointOf(mesh, lines, placed.surfacePoints[v], 1e-12).halfedge !=
          ql::invalidIndex ||
        ql::featureVertexAt(mesh, lines, placed.surfacePoints[v], 1e-12) != ql::invalidIndex)
      {
        ++onCrease;
        EXPECT_LE(nearest(kept.mesh.points[v], creases), 1e-10 * diagonal)
          << "remeshed point " << v << " left its crease";
      }
    EXPECT_GT(onCrease, 0);

    const double tolerance = 1e-4 * diagonal;
    const int samples = 3 * static_cast<int>(creases.size());
    const int keptPlaced = keptSamples(creases, placed.mesh, tolerance);
    const int keptSmoothed = keptSamples(creases, kept.mesh, tolerance);
    const int keptFree = keptSamples(creases, free.mesh, tolerance);
    EXPECT_GE(keptSmoothed, keptFree);
    keptWith += keptSmoothed;
    keptWithout += keptFree;
    std::cout << file << ": sharp-edge samples kept of " << samples << ": placement " << keptPlaced
              << ", smoothed with features " << keptSmoothed << ", without " << keptFree << "; "
              << onCrease << " remeshed points on creases; worst scaled Jacobian "
              << kept.smoothing.worstQualityAfter << " (without features "
              << free.smoothing.worstQualityAfter << ")\n";
  }
  EXPECT_GT(keptWith, keptWithout);
}

// What `quadlayout run` does with features on (DESIGN §8): the layout optimised on the mesh cut
// along its feature curves (dangling ends continued), remeshed and glued back. On every shared
// CAD mesh it keeps at least 99 % of the input's sharp-edge samples (the criterion above, at
// 1e-4 of the diagonal), the output is one quad mesh of the uncut surface with the input's χ,
// boundary loops and singular valences, and issue 10's element-quality bounds hold against the
// input (as in TestRemesh.cxx: SJ < 0.2 at most 0.2 points more, no inverted quad beyond the
// input's, area p99/p1 within max(1.5 × input, 6), aspect p99 within max(1.25 × input, 2.5)).
TEST(FeatureRemeshSharedMeshes, GluedCutLayoutKeepsTheCreases)
{
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  for (const char* file : ql::test::sharpFeatureMeshes)
  {
    SCOPED_TRACE(file);
    const CutOfMesh cutOf(shared + "/data/real/" + file);
    const ql::PolygonMesh& input = cutOf.input;
    const ql::QuadMesh& mesh = cutOf.mesh;
    const ql::QuadMesh& cutMesh = cutOf.cutMesh;
    const std::vector<ql::Vec3>& cutPoints = cutOf.cutPoints;
    const ql::OptimalLayoutResult& layout = cutOf.layout;
    // The layout check is global: a cut component without singular vertex (a fillet band
    // between two closed curves: qm_rockerarm) has no valid layout and is passed through by the
    // remesh (DESIGN §6), which refuses any invalid patch elsewhere.
    const ql::FeatureGlue& glue = cutOf.glue;
    ql::RemeshOptions options;
    options.glue = &glue;
    const ql::RemeshResult glued = ql::remeshLayout(cutMesh, cutPoints, layout.layout, options);
    ASSERT_EQ(glued.status, ql::RemeshStatus::Remeshed) << glued.message;

    const ql::QuadMesh out = ql::toQuadMesh(glued.mesh);
    EXPECT_EQ(out.eulerCharacteristic(), mesh.eulerCharacteristic());
    EXPECT_EQ(out.boundaryLoops().size(), mesh.boundaryLoops().size());
    std::vector<int> in, outValences;
    for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
      if (mesh.valence(v) > 0 && mesh.isSingular(v))
        in.push_back(mesh.valence(v) + (mesh.isBoundaryVertex(v) ? 100 : 0));
    for (ql::Vertex v = 0; v < out.numberOfVertices(); ++v)
      if (out.valence(v) > 0 && out.isSingular(v))
        outValences.push_back(out.valence(v) + (out.isBoundaryVertex(v) ? 100 : 0));
    std::sort(in.begin(), in.end());
    std::sort(outValences.begin(), outValences.end());
    EXPECT_EQ(outValences, in) << "the glue added or lost a singular vertex";

    const std::vector<Segment> creases = sharpEdges(input);
    const int samples = 3 * static_cast<int>(creases.size());
    const int kept = keptSamples(creases, glued.mesh, 1e-4 * bboxDiagonal(input));
    EXPECT_GE(kept, 0.99 * samples) << kept << " of " << samples << " sharp-edge samples kept";

    const ql::test::QualityFigures before = ql::test::measureQuality(input);
    const ql::test::QualityFigures q = ql::test::measureQuality(glued.mesh);
    EXPECT_LE(q.poorFraction, before.poorFraction + 0.002);
    EXPECT_LE(q.inverted, before.inverted);
    EXPECT_LE(q.areaSpread, std::max(1.5 * before.areaSpread, 6.0));
    EXPECT_LE(q.aspectRatioP99, std::max(1.25 * before.aspectRatioP99, 2.5));
    std::cout << file << ": cut layout " << layout.layout.patches.size() << " patches ("
              << glued.passedThroughFaces << " input faces passed through); " << kept << " of "
              << samples << " sharp-edge samples kept; " << ql::test::describe(q) << " (input "
              << ql::test::describe(before) << ")\n";
  }
}

TEST(FeatureRemeshSharedMeshes, GlueClassesSolveTheWholeCountProgram)
{
  // solveGlueCounts solves its program merged into classes of equal counts by components
  // (GlueClasses.h) where the whole program's LP is fractional. On the count programs the remesh
  // of real cut layouts builds (meshes whose LP is fractional on the default path), the merged
  // solve must reach the whole program's optimum (CBC on every column), from the whole LP's
  // optimum as solveGlueCounts gives it and from its own LP, and its counts must glue: every arc
  // the sum of its pieces, every band's rims its count.
  const std::string shared = ql::test::sharedDirectory();
  if (shared.empty())
    QL_SHARED_DATA_MISSING() << "shared data folder " << QL_SHARED_DIR << "/data not found";
  int programs = 0, fractional = 0, infeasible = 0, searchedPrograms = 0, largeSearched = 0;
  for (const char* file : { "real/qex_duck_miq28.obj",
         "real/qex_fandisk.obj",
         "real/qex_botijo_miq.obj",
         "real/qex_botijo_quadcover.obj",
         "real/quadriflow_gargoyle.obj",
         "quadriflow/suzanne_subdiv_f500_s0.obj",
         "quadriflow/fandisk_like_f8000_s0.obj",
         "large/qm_hedgehog_spikes.obj" })
  {
    SCOPED_TRACE(file);
    const CutOfMesh cutOf(shared + "/data/" + file);
    ql::RemeshOptions options;
    options.glue = &cutOf.glue;
    options.glueProgramObserver = [&](const ql::GluePieces& pieces,
                                    const ql::Chords& chords,
                                    const std::vector<ql::GlueBand>& bands)
    {
      ++programs;
      const ql::GlueCounts whole = ql::solveWholeGlueProgram(pieces, chords, &bands);
      const ql::GlueRelaxation relaxation = ql::relaxWholeGlueProgram(pieces, chords, &bands);
      const ql::GlueCounts fromWholeLp = ql::solveGlueClasses(pieces, chords, &bands, &relaxation);
      const ql::GlueCounts fromOwnLp = ql::solveGlueClasses(pieces, chords, &bands);
      // What solveGlueCounts tries first, without the whole LP: the exact search on components
      // of a few dozen classes, the classes' LP and CBC on larger ones; NoSolution when a small
      // component is not settled by the search, else the same optimum.
      const ql::GlueCounts searched = ql::solveGlueClasses(pieces, chords, &bands, nullptr, true);
      if (searched.status != ql::MipStatus::NoSolution)
        ++searchedPrograms;
      // qm_hedgehog_spikes' 23 212 counts: its large components by the classes' LP.
      if (searched.status == ql::MipStatus::Optimal &&
        pieces.pieces.size() + chords.segments.size() > 10000)
        ++largeSearched;
      if (whole.status == ql::MipStatus::Infeasible)
      {
        // No counts glue (qex_botijo_quadcover's first cut, which run cuts again): nor merged.
        ++infeasible;
        EXPECT_EQ(fromWholeLp.status, ql::MipStatus::Infeasible);
        EXPECT_EQ(fromOwnLp.status, ql::MipStatus::Infeasible);
        EXPECT_NE(searched.status, ql::MipStatus::Optimal);
        return;
      }
      ASSERT_EQ(whole.status, ql::MipStatus::Optimal);
      ASSERT_EQ(fromWholeLp.status, ql::MipStatus::Optimal);
      ASSERT_EQ(fromOwnLp.status, ql::MipStatus::Optimal);
      bool integral = true;
      for (const std::vector<double>* values :
        { &relaxation.pieces, &relaxation.chords, &relaxation.bands })
        for (const double x : *values)
          integral = integral && (std::isnan(x) || std::abs(x - std::round(x)) <= 1e-9);
      fractional += integral ? 0 : 1;
      // The objective as this file recomputes it from the counts is CBC's for the whole program
      // (to 1e-4: CBC proves optimality to its cutoff increment, 1e-5, and skip costs are reals).
      EXPECT_NEAR(ql::glueObjective(whole, pieces, chords, &bands), whole.objective, 1e-4);
      if (searched.status != ql::MipStatus::NoSolution)
        ASSERT_EQ(searched.status, ql::MipStatus::Optimal);
      for (const ql::GlueCounts* counts : { &fromWholeLp, &fromOwnLp, &searched })
      {
        if (counts->status != ql::MipStatus::Optimal)
          continue;
        EXPECT_NEAR(counts->objective, whole.objective, 1e-4);
        for (size_t a = 0; a < pieces.ofArc.size(); ++a)
        {
          if (pieces.ofArc[a].empty())
            continue;
          int sum = 0;
          for (const auto& [piece, forward] : pieces.ofArc[a])
          {
            (void)forward;
            sum += counts->pieceSegments[piece];
          }
          EXPECT_EQ(sum, counts->chordSegments[chords.chordOfArc[a]]) << "arc " << a;
        }
        for (size_t b = 0; b < bands.size(); ++b)
          for (const int loop : bands[b].loops)
          {
            int sum = 0;
            for (const auto& [piece, forward] : pieces.ofLoop[loop])
            {
              (void)forward;
              sum += counts->pieceSegments[piece];
            }
            EXPECT_EQ(sum, counts->bandSegments[b]) << "band " << b;
          }
        for (size_t p = 0; p < pieces.pieces.size(); ++p)
          if (pieces.pieces[p].atInputVertices)
            EXPECT_EQ(counts->pieceSegments[p], int(pieces.pieces[p].halfedges.size()));
          else
            EXPECT_GE(counts->pieceSegments[p], 1);
      }
    };
    ql::remeshLayout(cutOf.cutMesh, cutOf.cutPoints, cutOf.layout.layout, options);
  }
  std::cout << programs << " count programs, " << fractional << " with a fractional LP, "
            << infeasible << " infeasible\n";
  EXPECT_GT(fractional, 0) << "no program took the integer path: the test checks nothing there";
  EXPECT_GE(searchedPrograms, 2) << "the exact search settled too few programs to be checked";
  EXPECT_GE(largeSearched, 1) << "no program was large enough for the classes' LP to be checked";
}
