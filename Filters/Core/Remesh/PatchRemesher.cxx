#include "Remesh/PatchRemesher.h"

#include "Common/Assert.h"
#include "Common/UnionFind.h"
#include "Mesh/FeatureCurves.h"
#include "Remesh/BandGrid.h"
#include "Remesh/ChordSizing.h"
#include "Remesh/CreaseSharpening.h"
#include "Remesh/FeatureGlue.h"
#include "Remesh/FeatureSnapping.h"
#include "Remesh/PatchParametrisation.h"
#include "Remesh/SlidingLines.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <tuple>
#include <utility>

namespace ql
{

namespace
{
using Vec2 = Eigen::Vector2d;

/// Grid node (i, j) of the m-th sample of side s of an n1 × n2 patch grid, the sides running
/// counter-clockwise from corner s to corner s + 1 (side 0 along j = 0, side 1 along i = n1, ...).
std::pair<int, int> sideSampleNode(int s, int m, int n1, int n2)
{
  return { s == 0 ? m
      : s == 1    ? n1
      : s == 2    ? n1 - m
                  : 0,
    s == 0     ? 0
      : s == 1 ? m
      : s == 2 ? n2
               : n2 - m };
}

/// chart(p) = rotation^quarterTurns (p) + offset: a face's unit square in a patch's chart.
struct ChartTransform
{
  int quarterTurns = 0;
  int offsetX = 0, offsetY = 0;
  bool operator==(const ChartTransform& o) const
  {
    return quarterTurns == o.quarterTurns && offsetX == o.offsetX && offsetY == o.offsetY;
  }
};

Vec2 rotate(Vec2 p, int quarterTurns)
{
  for (int k = ((quarterTurns % 4) + 4) % 4; k > 0; --k)
    p = Vec2(-p.y(), p.x());
  return p;
}

std::pair<int, int> rotate(std::pair<int, int> p, int quarterTurns)
{
  for (int k = ((quarterTurns % 4) + 4) % 4; k > 0; --k)
    p = { -p.second, p.first };
  return p;
}

Vec2 apply(const ChartTransform& t, const Vec2& p)
{
  return rotate(p, t.quarterTurns) + Vec2(t.offsetX, t.offsetY);
}

Vec2 applyInverse(const ChartTransform& t, const Vec2& p)
{
  return rotate(p - Vec2(t.offsetX, t.offsetY), -t.quarterTurns);
}

Vec2 toVec2(const ExactPoint& p)
{
  return Vec2(double(p.x) / double(p.denominator), double(p.y) / double(p.denominator));
}

/// The transform of the face across side `s` of a face, whose matching side is `t`, relative
/// to the first face: rotation by s + 2 - t quarter turns about the centre, then a shift by the
/// outward normal of side s.
ChartTransform acrossSide(const ChartTransform& base, int s, int t)
{
  static const std::pair<int, int> normal[4] = { { 0, -1 }, { 1, 0 }, { 0, 1 }, { -1, 0 } };
  static const std::pair<int, int> centreShift[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  const int k = (((s + 2 - t) % 4) + 4) % 4;
  const std::pair<int, int> m{ centreShift[k].first + normal[s].first,
    centreShift[k].second + normal[s].second };
  const std::pair<int, int> r = rotate(m, base.quarterTurns);
  return { (base.quarterTurns + k) % 4, base.offsetX + r.first, base.offsetY + r.second };
}

/// A gridded band's n_across at output edge length `h`: round(acrossLength / h), at least 1
/// (gridBand grids it so, gluedFaceCount counts its faces so).
int acrossSegments(const Band& band, double h)
{
  return std::max(1, static_cast<int>(std::lround(band.acrossLength / h)));
}

/// Builds the output: shared node vertices, shared arc samples, one grid per patch.
class Remesher
{
public:
  Remesher(const QuadMesh& mesh,
    const std::vector<Vec3>& positions,
    const Layout& layout,
    const RemeshOptions& options)
    : mesh_(mesh)
    , positions_(positions)
    , layout_(layout)
    , options_(options)
    , uniform_(options.sizing == RemeshSizing::UniformGrid)
    , k_(options.resolution)
    , glue_(options.glue)
  {
  }

  RemeshResult run()
  {
    QL_ASSERT(static_cast<int>(positions_.size()) == mesh_.numberOfVertices(),
      "one position per vertex expected");
    QL_ASSERT(!uniform_ || k_ >= 1, "the grid resolution K must be at least 1");
    QL_ASSERT(options_.sizing != RemeshSizing::TargetFaceCount || options_.targetFaces > 0,
      "the target face count must be positive");
    QL_ASSERT(!glue_ || !uniform_, "the uniform grid cannot glue a feature cut");
    reportProgress(options_.progress, 0.0);
    findComponentsToRemesh();
    reportProgress(options_.progress, 0.1);
    if (!anySingular_)
      // Nothing to remesh: the input itself (glued, the uncut input).
      return passThroughWhole(glue_ ? glue_->input : mesh_, glue_ ? glue_->positions : positions_);
    for (int p = 0; p < static_cast<int>(layout_.patches.size()); ++p)
      if (remeshPatch(p) && !isValidWithRemovedInside(layout_, p, options_.removedSingularities))
        return invalidLayout(
          "patch " + std::to_string(p) + " is not a valid patch (run checkLayout)");
    nodeVertex_.assign(layout_.nodes.size(), -1);
    transform_.assign(layout_.polygons.size(), ChartTransform{});
    developed_.assign(layout_.polygons.size(), 0);
    reportProgress(options_.progress, 0.2);
    sizeArcs();
    reportProgress(options_.progress, 0.3);
    if (!glueFailure_.empty())
    {
      RemeshResult failed = invalidLayout(glueFailure_);
      failed.ungluedFeatureEdges = ungluedFeatureEdges_;
      return failed;
    }
    const std::vector<int> order = patchesFlatFirst();
    const ProgressTicker ticker(
      options_.progress, static_cast<long long>(order.size()), 0.3, 0.6, 64);
    for (size_t i = 0; i < order.size(); ++i)
    {
      const int p = order[i];
      ticker.tick(static_cast<long long>(i));
      if (remeshPatch(p))
      {
        std::string why;
        if (!gridPatch(p, why))
          return invalidLayout(why);
        ++result_.remeshedPatches;
      }
    }
    for (size_t b = 0; b < bands_.size(); ++b)
      gridBand(static_cast<int>(b));
    reportProgress(options_.progress, 0.6);
    passThroughComponentsWithoutSingularity();
    reportProgress(options_.progress, 0.7);
    const auto meshed = std::chrono::steady_clock::now();
    result_.remeshSeconds = std::chrono::duration<double>(meshed - start_).count();
    releaseSpareCapacity();
    if (!uniform_)
      smooth();
    result_.smoothingSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - meshed).count();
    result_.remeshCpuSeconds = double(std::clock() - startCpu_) / CLOCKS_PER_SEC;
    result_.status = RemeshStatus::Remeshed;
    return std::move(result_);
  }

private:
  /// A result that only says why the layout could not be remeshed.
  static RemeshResult invalidLayout(std::string why)
  {
    RemeshResult failed;
    failed.status = RemeshStatus::InvalidLayout;
    failed.message = std::move(why);
    return failed;
  }

  /// The mesh `whole` (the cut mesh, or the uncut input of a glue: the same faces) at `points`,
  /// unchanged: no singular vertex, nothing to optimise (DESIGN §6).
  RemeshResult passThroughWhole(const QuadMesh& whole, const std::vector<Vec3>& points)
  {
    result_.mesh.points = points;
    result_.patchUv.assign(points.size(), Vec2::Zero());
    result_.surfacePoints.assign(points.size(), SurfacePoint{});
    for (Face f = 0; f < whole.numberOfFaces(); ++f)
      for (int c = 0; c < 4; ++c)
        result_.surfacePoints[whole.face(f)[c]] = cornerPoint(f, c);
    for (const auto& q : whole.faces())
      result_.mesh.polygons.push_back({ q[0], q[1], q[2], q[3] });
    result_.patchOfFace = layout_.patchOfFace;
    result_.passedThroughFaces = mesh_.numberOfFaces();
    result_.status = RemeshStatus::PassedThrough;
    result_.message = "no singular vertex: nothing to optimise, mesh passed through (DESIGN §6)";
    return std::move(result_);
  }

  /// The output grew point by point and face by face, so its vectors hold up to twice their
  /// size; the smoothing's own arrays come on top (issue 12: ~115 MB of spare capacity at the
  /// remesh's peak for a million output quads). Values and order are unchanged.
  void releaseSpareCapacity()
  {
    result_.mesh.points.shrink_to_fit();
    result_.mesh.polygons.shrink_to_fit();
    result_.patchOfFace.shrink_to_fit();
    result_.patchUv.shrink_to_fit();
    result_.surfacePoints.shrink_to_fit();
  }

  // -- Components of faces; those without singular vertex are passed through.
  void findComponentsToRemesh()
  {
    UnionFind faces(mesh_.numberOfFaces());
    for (Halfedge h = 0; h < mesh_.numberOfHalfedges(); ++h)
      if (!mesh_.isBoundaryHalfedge(h))
        faces.unite(QuadMesh::faceOf(h), QuadMesh::faceOf(mesh_.opposite(h)));
    const int n = faces.label(componentOfFace_);
    componentHasSingular_.assign(n, 0);
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
      for (Vertex v : mesh_.face(f))
        if (mesh_.isSingular(v))
        {
          componentHasSingular_[componentOfFace_[f]] = 1;
          anySingular_ = true;
        }
    findBands(n);
  }

  /// The components without singular vertex that are regular annuli (BandGrid.h), when glued
  /// and sized: they are remeshed as grids of the sizing instead of passed through at the
  /// input's resolution, which fixed their rims at the input's edge counts (so the caps of
  /// cylinder_f1500_s0, whose chords run rim to rim over different edge counts, could not
  /// glue) and kept thousands of faces off the sizing (qm_rockerarm 3843, joint_fine 6804).
  /// A mesh without any singular vertex, cut or uncut, is still passed through as it was (the
  /// cut corners of osd_catmark_torus, a regular 4 × 8 torus, are singular, the torus is not).
  void findBands(int components)
  {
    componentBand_.assign(components, -1);
    if (!glue_ || uniform_ || !anySingular_)
      return;
    const QuadMesh& uncut = glue_->input;
    bool uncutSingular = false;
    for (Vertex v = 0; v < uncut.numberOfVertices() && !uncutSingular; ++v)
      uncutSingular = uncut.isSingular(v);
    if (!uncutSingular)
      return;
    std::vector<int> faces(components, 0);
    std::vector<Halfedge> boundary(components, invalidIndex);
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
    {
      ++faces[componentOfFace_[f]];
      for (int c = 0; c < 4; ++c)
        if (boundary[componentOfFace_[f]] == invalidIndex &&
          mesh_.isBoundaryHalfedge(QuadMesh::halfedge(f, c)))
          boundary[componentOfFace_[f]] = QuadMesh::halfedge(f, c);
    }
    for (int c = 0; c < components; ++c)
    {
      Band band;
      if (componentHasSingular_[c] || boundary[c] == invalidIndex ||
        !findBand(mesh_, positions_, boundary[c], faces[c], band))
        continue;
      componentBand_[c] = static_cast<int>(bands_.size());
      bands_.push_back(std::move(band));
    }
  }

  /// Flat patches first, so that a patch with removed singularities inside (no chart) finds the
  /// arcs it shares with them already sampled. The plain order when nothing was removed.
  std::vector<int> patchesFlatFirst() const
  {
    std::vector<int> order(layout_.patches.size());
    for (size_t p = 0; p < order.size(); ++p)
      order[p] = static_cast<int>(p);
    std::stable_partition(order.begin(),
      order.end(),
      [&](int p) { return layout_.patches[p].innerSingularNodes.empty(); });
    return order;
  }

  bool remeshPatch(int p) const
  {
    const int polygon = layout_.patches[p].polygons.front();
    return componentHasSingular_[componentOfFace_[layout_.polygons[polygon].face]] != 0;
  }

  void passThroughComponentsWithoutSingularity()
  {
    std::vector<int> vertexOut(mesh_.numberOfVertices(), -1);
    for (Face f = 0; f < mesh_.numberOfFaces(); ++f)
    {
      if (componentHasSingular_[componentOfFace_[f]] || componentBand_[componentOfFace_[f]] >= 0)
        continue;
      std::vector<int> ids;
      for (Vertex v : mesh_.face(f))
      {
        // Glued: one point per input vertex, shared with the remeshed side of a curve.
        int& out = glue_ ? vertexPoint_[glue_->inputVertex[v]] : vertexOut[v];
        if (out < 0)
        {
          const int c = static_cast<int>(
            std::find(mesh_.face(f).begin(), mesh_.face(f).end(), v) - mesh_.face(f).begin());
          out = addPoint(cornerPoint(f, c), Vec2::Zero());
        }
        ids.push_back(out);
      }
      result_.mesh.polygons.push_back(std::move(ids));
      result_.patchOfFace.push_back(-1);
      ++result_.passedThroughFaces;
    }
  }

  int addPoint(const SurfacePoint& where, const Vec2& uv, bool pinned = false)
  {
    pinned_.push_back(pinned ? 1 : 0);
    result_.mesh.points.push_back(evaluate(where));
    result_.patchUv.push_back(uv);
    result_.surfacePoints.push_back(where);
    return static_cast<int>(result_.mesh.points.size()) - 1;
  }

  static SurfacePoint cornerPoint(Face f, int corner)
  {
    static const double x[4] = { 0, 1, 1, 0 }, y[4] = { 0, 0, 1, 1 };
    return { f, Vec2(x[corner], y[corner]) };
  }

  static SurfacePoint clamped(Face f, Vec2 local)
  {
    return { f,
      Vec2(std::min(1.0, std::max(0.0, local.x())), std::min(1.0, std::max(0.0, local.y()))) };
  }

  Vec3 evaluate(const SurfacePoint& p) const { return evaluateSurface(mesh_, positions_, p); }

  // -- Sizing (DESIGN §7): arc lengths on the surface, chords, segments per arc.
  double surfaceLength(Face f, const Vec2& a, const Vec2& b) const
  {
    constexpr int pieces = 4; // a straight chart segment is curved on a bilinear face
    double length = 0;
    Vec3 last = evaluate(clamped(f, a));
    for (int i = 1; i <= pieces; ++i)
    {
      const Vec3 next = evaluate(clamped(f, a + (double(i) / pieces) * (b - a)));
      length += (next - last).norm();
      last = next;
    }
    return length;
  }

  double arcLength(const LayoutArc& arc) const
  {
    double length = 0;
    if (arc.leftHalfArc < 0)
      return 0;
    for (const int c : layout_.halfArcs[arc.leftHalfArc].edges)
      length += surfaceLength(layout_.polygons[layout_.polygonOfCorner[c]].face,
        toVec2(layout_.corners[c].position),
        toVec2(layout_.corners[layout_.nextCorner(c)].position));
    return length;
  }

  double meanInputEdgeLength() const
  {
    double sum = 0;
    long long count = 0;
    for (Halfedge h = 0; h < mesh_.numberOfHalfedges(); ++h)
      if (mesh_.isBoundaryHalfedge(h) || h < mesh_.opposite(h))
      {
        sum += (positions_[mesh_.tail(h)] - positions_[mesh_.tip(h)]).norm();
        ++count;
      }
    return count ? sum / count : 1;
  }

  /// Segments per arc: K for the uniform grid, n(chord) for the sized modes.
  void sizeArcs()
  {
    const int patches = static_cast<int>(layout_.patches.size());
    const int arcs = static_cast<int>(layout_.arcs.size());
    segmentsOfArc_.assign(arcs, k_);
    if (uniform_)
    {
      long long remeshed = 0;
      for (int p = 0; p < patches; ++p)
        remeshed += remeshPatch(p) ? 1 : 0;
      result_.targetFaces = double(remeshed) * k_ * k_;
    }
    else
    {
      std::vector<char> sized(patches, 0);
      for (int p = 0; p < patches; ++p)
        sized[p] = remeshPatch(p) ? 1 : 0;
      std::vector<double> lengths(arcs, 0);
      for (int a = 0; a < arcs; ++a)
        lengths[a] = arcLength(layout_.arcs[a]);
      Chords chords = findChords(layout_, lengths, sized);
      double area = 0;
      for (int p = 0; p < patches; ++p)
        if (sized[p])
          area += chords.length[chords.firstChordOfPatch[p]] *
            chords.length[chords.secondChordOfPatch[p]];
      long long calibrated = 0; // the patches' face count the sizing aims at (0: h is given)
      // Gridded bands are sized with the patches' h; the target counts them at that h too.
      double bandArea = 0;
      for (const Band& band : bands_)
        bandArea += band.aroundLength * band.acrossLength;
      if (options_.sizing == RemeshSizing::TargetFaceCount)
      {
        // The patches' share of N: the bands take theirs at the same h.
        const long long patchFaces = bandArea > 0
          ? std::max(1LL, std::llround(double(options_.targetFaces) * area / (area + bandArea)))
          : options_.targetFaces;
        result_.edgeLength = edgeLengthForFaceCount(chords, sized, patchFaces);
        result_.targetFaces = double(options_.targetFaces);
        calibrated = patchFaces;
      }
      else if (options_.targetEdgeLength > 0)
      {
        result_.edgeLength = options_.targetEdgeLength;
        sizeChords(chords, result_.edgeLength);
        result_.targetFaces = (area + bandArea) / (result_.edgeLength * result_.edgeLength);
      }
      else
      {
        // The default: elements of the input's mean edge length h0, i.e. about area / h0²
        // faces. Rounding n(c) on short chords (L ~ 1.4 h0 gives 1) can miss that count by a
        // third on meshes with many small patches, so h is calibrated to hit it.
        const double h0 = meanInputEdgeLength();
        result_.targetFaces = (area + bandArea) / (h0 * h0);
        calibrated = std::max(1LL, std::llround(area / (h0 * h0)));
        result_.edgeLength = edgeLengthForFaceCount(chords, sized, calibrated);
      }
      if (glue_)
        glueFollowingCount(chords, sized, calibrated, lengths);
      for (int a = 0; a < arcs; ++a)
        if (chords.chordOfArc[a] >= 0)
          segmentsOfArc_[a] = chords.segments[chords.chordOfArc[a]];
      result_.numberOfChords = static_cast<int>(chords.length.size());
      result_.chordOfArc = chords.chordOfArc;
      result_.arcLength = lengths;
    }
    arcSamples_.assign(arcs, {});
    arcSampleT_.assign(arcs, {});
    for (int a = 0; a < arcs; ++a)
    {
      arcSamples_[a].assign(std::max(segmentsOfArc_[a] - 1, 0), -1);
      arcSampleT_[a].assign(std::max(segmentsOfArc_[a] - 1, 0), 0.0);
    }
    result_.patchGrid.assign(patches, { 0, 0 });
    result_.segmentsOfArc = segmentsOfArc_;
    if (glue_ && glueFailure_.empty())
      presetOppositeSides();
  }

  /// Parameters t_m (m = 1..n-1) along the chart segment a→b of the patch being remeshed where
  /// the surface arc length is m/n of the whole: the segment is sampled densely, located and
  /// its polyline length inverted.
  std::vector<double> arcLengthParameters(const Vec2& a, const Vec2& b, int n) const
  {
    const int samples = std::max(8, 4 * static_cast<int>(std::ceil((b - a).norm())));
    std::vector<double> cumulative(samples + 1, 0.0);
    Vec3 last = evaluate(locate(a));
    for (int i = 1; i <= samples; ++i)
    {
      const Vec3 next = evaluate(locate(a + (double(i) / samples) * (b - a)));
      cumulative[i] = cumulative[i - 1] + (next - last).norm();
      last = next;
    }
    std::vector<double> t(std::max(n - 1, 0));
    int i = 0;
    for (int m = 1; m < n; ++m)
    {
      const double wanted = cumulative[samples] * double(m) / n;
      while (i < samples && cumulative[i + 1] < wanted)
        ++i;
      const double span = cumulative[std::min(i + 1, samples)] - cumulative[i];
      const double fraction = span > 0 ? (wanted - cumulative[i]) / span : 0.0;
      t[m - 1] = std::min(1.0, (i + std::min(1.0, std::max(0.0, fraction))) / samples);
    }
    return t;
  }

  /// The faces the glued counts give: the sized patches' and the gridded bands' (gridBand).
  long long gluedFaceCount(const Chords& chords, const std::vector<char>& sized) const
  {
    long long faces = sizedFaceCount(chords, sized);
    for (size_t b = 0; b < bands_.size(); ++b)
      faces += static_cast<long long>(glueBands_[b].segments) *
        acrossSegments(bands_[b], result_.edgeLength);
    return faces;
  }

  /// The glue's counts (glueCounts) for a sizing calibrated to `calibrated` patch faces, the
  /// whole remesh aiming at result_.targetFaces (`calibrated` 0: h is given, glued as sized).
  /// The glue holds curve pieces near their input edge counts, and where a chord's arcs lie on
  /// curves of few edges, or on curves split differently on their two sides, it pulls the whole
  /// chord far below its sizing (torus_f30000_s0 at ε = 0, whose cut layout runs along noise
  /// creases: chords 12 -> 2, 27 -> 16, 24 -> 15 segments; 27 223 sized faces glued to 19 321,
  /// -29 % against the target). So while the glued count misses the target by more than
  /// `tolerance`, the sizing is asked again for its count scaled by the miss: the chords the glue
  /// does not hold make up for those it holds. A few rounds; the closest is kept: its state is
  /// saved (GlueRound), not solved again (qm_hedgehog_spikes: 3 glue solves -> 2).
  void glueFollowingCount(Chords& chords,
    const std::vector<char>& sized,
    long long calibrated,
    const std::vector<double>& arcLengths)
  {
    // Acts only near issue 10's 25 %: within it the glue's counts stay as the curves want them
    // (qm_rockerarm +17 %, osd_catmark_pawn +11 %: their curve pieces at the input's edges).
    constexpr double tolerance = 0.2;
    constexpr int rounds = 4;
    const std::vector<HeldChord> held = chordsAcrossCreaseQuads(chords, arcLengths);
    glueLpStart_.reset(); // the rounds' programs differ in their wanted counts only
    glueCounts(chords, sized, held);
    const double target = result_.targetFaces;
    if (calibrated <= 0 || !(target > 0))
      return;
    // A glue that holds (nearly) every chord, its creases at their input edge counts, does not
    // follow the ask: qm_hedgehog_spikes +52 % whatever is asked, 4 glue solves for nothing (its
    // remesh 1.3 -> 3.1 CPU s per 100 k quads). A round whose glued count moved less than a
    // quarter of the ask's change ends the rounds.
    constexpr double minimumResponse = 0.25;
    long long asked = calibrated, bestAsked = calibrated;
    long long previousAsked = 0, previousGlued = 0;
    double bestMiss = std::numeric_limits<double>::infinity();
    GlueRound best;
    for (int round = 0; glueFailure_.empty(); ++round)
    {
      const long long glued = gluedFaceCount(chords, sized);
      const double miss = std::abs(double(glued) - target) / target;
      if (miss < bestMiss)
      {
        bestMiss = miss;
        bestAsked = asked;
      }
      const bool followsTheAsk = round == 0 ||
        std::abs(double(glued - previousGlued)) >=
          minimumResponse * std::abs(double(asked - previousAsked));
      if (miss <= tolerance || round + 1 == rounds || glued <= 0 || !followsTheAsk)
        break;
      // Saved only when the next round overwrites it: a copy in every round made
      // suzanne_subdiv_f500_s0's one-round remesh ~5 ms (25 %) slower, cause not pinned down
      // (more page faults and brk calls in its profile).
      if (bestAsked == asked)
        best = saveGlueRound(chords);
      previousAsked = asked;
      previousGlued = glued;
      asked = std::max(1LL, std::llround(double(asked) * target / double(glued)));
      result_.edgeLength = edgeLengthForFaceCount(chords, sized, asked);
      glueCounts(chords, sized, held);
    }
    if (glueFailure_.empty() && bestAsked != asked)
      restoreGlueRound(std::move(best), chords);
  }

  /// A chord glueCounts may hold at 1 segment, with the length of its longest arc.
  struct HeldChord
  {
    int chord = -1;
    double longestArc = 0;
  };

  /// With keepCreaseQuadsWhole, the chords of the arcs across input quads that keep a crease
  /// (arcsAcrossCreaseQuads), once per chord in increasing id; none otherwise. The layout, the
  /// chords and the arcs' lengths are those of every glue round, only h changes between them.
  std::vector<HeldChord> chordsAcrossCreaseQuads(const Chords& chords,
    const std::vector<double>& arcLengths) const
  {
    std::vector<HeldChord> held;
    if (!options_.keepCreaseQuadsWhole)
      return held;
    std::vector<char> wanted(chords.length.size(), 0);
    for (const int a : arcsAcrossCreaseQuads(layout_, *glue_, options_.featureAngleDegrees))
      if (chords.chordOfArc[a] >= 0)
        wanted[chords.chordOfArc[a]] = 1;
    std::vector<double> longest(chords.length.size(), 0);
    for (size_t a = 0; a < chords.chordOfArc.size(); ++a)
      if (chords.chordOfArc[a] >= 0)
        longest[chords.chordOfArc[a]] = std::max(longest[chords.chordOfArc[a]], arcLengths[a]);
    for (size_t c = 0; c < wanted.size(); ++c)
      if (wanted[c])
        held.push_back({ static_cast<int>(c), longest[c] });
    return held;
  }

  /// What one round of glueCounts leaves for the remesh (with the chords' counts and h); the
  /// rest it writes (vertexPoint_, the pieces) is the same in every round that does not fail.
  struct GlueRound
  {
    Chords chords;
    double edgeLength = 0;
    std::vector<GlueBand> bands;
    std::vector<int> pieceSegments;
    std::vector<std::vector<std::pair<int, double>>> pieceSamples;
    std::vector<std::vector<int>> pieceSampleIds;
  };

  GlueRound saveGlueRound(const Chords& chords) const
  {
    return {
      chords, result_.edgeLength, glueBands_, pieceSegments_, pieceSamples_, pieceSampleIds_
    };
  }

  void restoreGlueRound(GlueRound&& round, Chords& chords)
  {
    chords = std::move(round.chords);
    result_.edgeLength = round.edgeLength;
    glueBands_ = std::move(round.bands);
    pieceSegments_ = std::move(round.pieceSegments);
    pieceSamples_ = std::move(round.pieceSamples);
    pieceSampleIds_ = std::move(round.pieceSampleIds);
  }

  /// The glue's pieces and their one count per piece (DESIGN §8); the chords' counts follow.
  /// The `held` chords (chordsAcrossCreaseQuads) are wanted at 1 segment while their longest arc
  /// is shorter than maximumHeldChordElements h.
  void glueCounts(Chords& chords,
    const std::vector<char>& sized,
    const std::vector<HeldChord>& held)
  {
    vertexPoint_.assign(glue_->positions.size(), -1);
    // Each band's two rims are loops of pieces; its n_around is wanted at the sizing.
    std::vector<std::vector<Halfedge>> loops;
    glueBands_.assign(bands_.size(), GlueBand{});
    for (size_t b = 0; b < bands_.size(); ++b)
    {
      for (int side = 0; side < 2; ++side)
      {
        glueBands_[b].loops[side] = static_cast<int>(loops.size());
        loops.push_back(bands_[b].rim[side]);
      }
      glueBands_[b].wanted =
        std::max(3, static_cast<int>(std::lround(bands_[b].aroundLength / result_.edgeLength)));
    }
    try
    {
      pieces_ = findGluePieces(mesh_, layout_, *glue_, sized, loops);
      if (!options_.keepCurvedCreaseVertices)
        for (GluePiece& piece : pieces_.pieces)
        {
          piece.curved = false;
          piece.skipCosts.clear();
        }
    }
    catch (const std::runtime_error& e)
    {
      glueFailure_ = e.what();
      return;
    }
    // A chord across an input quad that keeps a crease (arcsAcrossCreaseQuads) is wanted at
    // that arc's one edge: sized to split the quad, it blunts the crease. Only a chord whose
    // longest arc is shorter than maximumHeldChordElements h (RemeshOptions), so that no element
    // held to 1 segment is longer than one the sizing's rounding would give 2 (the chord's mean
    // length could hide one arc far longer than the others).
    for (const HeldChord& c : held)
      if (c.longestArc < options_.maximumHeldChordElements * result_.edgeLength)
        chords.segments[c.chord] = 1;
    std::vector<int> conflicting;
    if (options_.glueProgramObserver)
      options_.glueProgramObserver(pieces_, chords, glueBands_);
    if (!solveGlueCounts(pieces_,
          glue_->input,
          chords,
          pieceSegments_,
          glueFailure_,
          &conflicting,
          &glueBands_,
          &glueLpStart_))
    {
      // The pieces' own edges, not their whole curves: the rest of a curve stays cut (its new
      // ends are slit ends). Whole curves (same session, sharp-edge samples kept):
      // cylinder_f1500_s0 11.7 % (7 of 94 feature edges left cut: falls back, 19.1 %) against
      // 65.2 % by pieces, crane_blub_quad 74.1 against 95.7 %, qex_botijo_quadcover 97.1 against
      // 92.9 %, qm_neptune 98.6 % both.
      for (const int p : conflicting)
        for (const Halfedge h : pieces_.pieces[p].halfedges)
          if (glue_->features.curveOfHalfedge[h] >= 0)
            ungluedFeatureEdges_.push_back({ glue_->input.tail(h), glue_->input.tip(h) });
      return;
    }
    pieceSamples_.assign(pieces_.pieces.size(), {});
    pieceSampleIds_.assign(pieces_.pieces.size(), {});
    for (size_t p = 0; p < pieces_.pieces.size(); ++p)
    {
      pieceSamples_[p] = samplesOfPiece(
        pieces_.pieces[p], pieceSegments_[p], glue_->input, glue_->positions, pieces_.tolerance);
      pieceSampleIds_[p].assign(pieceSamples_[p].size(), -1);
    }
  }

  /// The uncut smoothing's feature curves: the dihedral ones of at least
  /// minimumFeatureCurveElements h, and the user's edges whatever their length (a user who names
  /// a short crease wants it kept).
  FeatureCurves featureCurvesToKeep() const
  {
    const bool byAngle = options_.featureAngleDegrees > 0;
    if (options_.smoothing.sweeps <= 0 || (!byAngle && options_.userFeatureEdges.empty()))
      return {};
    FeatureOptions featureOptions;
    featureOptions.featureAngleDegrees = options_.featureAngleDegrees;
    FeatureCurves byDihedral = byAngle
      ? withoutShortCurves(mesh_,
          positions_,
          findFeatureCurves(mesh_, positions_, featureOptions),
          options_.minimumFeatureCurveElements * result_.edgeLength)
      : FeatureCurves{};
    if (options_.userFeatureEdges.empty())
      return byDihedral;
    // The kept dihedral curves' edges and the user's, chained again into curves and corners.
    featureOptions.featureAngleDegrees = 0;
    featureOptions.userEdges = options_.userFeatureEdges;
    for (const FeatureCurve& curve : byDihedral.curves)
    {
      const size_t n = curve.vertices.size();
      for (size_t i = 0; i + 1 < n; ++i)
        featureOptions.userEdges.push_back({ curve.vertices[i], curve.vertices[i + 1] });
      if (curve.closed && n > 1)
        featureOptions.userEdges.push_back({ curve.vertices[n - 1], curve.vertices[0] });
    }
    return findFeatureCurves(mesh_, positions_, featureOptions);
  }

  void smooth()
  {
    std::vector<char> movable(result_.mesh.points.size(), 0);
    for (size_t f = 0; f < result_.mesh.polygons.size(); ++f)
      if (result_.patchOfFace[f] >= 0)
        for (const int v : result_.mesh.polygons[f])
          movable[v] = 1;
    for (size_t f = 0; f < result_.mesh.polygons.size(); ++f)
      if (result_.patchOfFace[f] < 0)
        for (const int v : result_.mesh.polygons[f])
          movable[v] = 0; // passed-through faces keep their points
    if (glue_)
    {
      // Glued curve points lie on the input's curves (at its vertices where the counts allow):
      // they stay, so that the crease is kept exactly; the rest smooths on the uncut surface
      // and never crosses a curve.
      for (size_t v = 0; v < movable.size(); ++v)
        if (pinned_[v])
          movable[v] = 0;
      // The quads along a curve smooth like the others (held as placed, at the input's curve
      // vertices, they were suzanne_noeyes_f2000_s0's largest and smallest elements: area
      // p99 / p1 7.08 against its bound 7.02), but the curve's edges stay sharp: a crease just
      // above the feature angle could fall below it (qm_aquadom_quad's 35.1° edge: 98.6 % of
      // sharp-edge samples kept instead of 100 %), hence the guard of SharpEdgeGuard.h.
      SmoothingOptions smoothing = options_.smoothing;
      smoothing.sharpEdgeAngle = std::max(0.0, options_.featureAngleDegrees);
      result_.smoothing = smoothOnSurface(glue_->input,
        glue_->positions,
        result_.mesh,
        result_.surfacePoints,
        movable,
        smoothing,
        glue_->features.numberOfFeatureEdges > 0 ? &glue_->features : nullptr);
      // An edge on a crease can still fall below the angle where the quads beside it are shaped
      // otherwise than the input's: their free points move until it is sharp (CreaseSharpening.h).
      sharpenCreases(glue_->input,
        glue_->positions,
        glue_->features,
        { result_.mesh, result_.surfacePoints, movable },
        smoothing.sharpEdgeAngle);
      return;
    }
    const FeatureCurves features = featureCurvesToKeep();
    if (features.numberOfFeatureEdges > 0 && options_.snapToFeatureCurves)
      snapToFeatureCurves(mesh_,
        positions_,
        buildSlidingLines(mesh_, &features),
        { result_.mesh, result_.surfacePoints, movable },
        0.5,
        options_.smoothing.acceptedQuality);
    SmoothingOptions smoothing = options_.smoothing;
    smoothing.untangle = smoothing.untangle || !options_.removedSingularities.empty();
    result_.smoothing = smoothOnSurface(mesh_,
      positions_,
      result_.mesh,
      result_.surfacePoints,
      movable,
      smoothing,
      features.numberOfFeatureEdges > 0 ? &features : nullptr);
  }

  // -- Development: a rigid transform per polygon, walking glued edges (DESIGN §6).
  bool develop(int p, std::string& why)
  {
    const LayoutPatch& patch = layout_.patches[p];
    cells_.clear();
    std::vector<int> queue{ patch.polygons.front() };
    transform_[queue[0]] = ChartTransform{};
    developed_[queue[0]] = 1;
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const int polygon = queue[head];
      const LayoutPolygon& P = layout_.polygons[polygon];
      for (int c = P.firstCorner; c < P.firstCorner + P.numberOfCorners; ++c)
      {
        const int twin = layout_.corners[c].glued;
        if (twin < 0)
          continue;
        const int q = layout_.polygonOfCorner[twin];
        const ChartTransform t =
          acrossSide(transform_[polygon], layout_.corners[c].side, layout_.corners[twin].side);
        if (developed_[q])
        {
          if (!(transform_[q] == t))
          {
            why = "patch " + std::to_string(p) + " does not develop into a flat chart";
            return false;
          }
          continue;
        }
        transform_[q] = t;
        developed_[q] = 1;
        queue.push_back(q);
      }
    }
    for (int polygon : patch.polygons)
    {
      QL_ASSERT(developed_[polygon], "patch polygons are not glued together");
      const Vec2 a = apply(transform_[polygon], Vec2(0, 0)),
                 b = apply(transform_[polygon], Vec2(1, 1));
      cells_.emplace_back(static_cast<int>(std::lround(std::min(a.x(), b.x()))),
        static_cast<int>(std::lround(std::min(a.y(), b.y()))),
        polygon);
    }
    std::sort(cells_.begin(), cells_.end());
    return true;
  }

  /// The surface point at chart point x of the patch being remeshed: the polygon that contains
  /// it best (smallest violation), then bilinear interpolation in its face.
  SurfacePoint locate(const Vec2& x) const
  {
    if (curved_.bijective)
      return curved_.locate(x); // the patch's "chart" is its map onto the unit square
    constexpr double eps = 1e-9;
    double best = 1e300;
    Face bestFace = invalidIndex;
    Vec2 bestLocal(0, 0);
    for (int cx = int(std::floor(x.x() - eps)); cx <= int(std::floor(x.x() + eps)); ++cx)
      for (int cy = int(std::floor(x.y() - eps)); cy <= int(std::floor(x.y() + eps)); ++cy)
      {
        auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_tuple(cx, cy, -1));
        for (; it != cells_.end() && std::get<0>(*it) == cx && std::get<1>(*it) == cy; ++it)
        {
          const int polygon = std::get<2>(*it);
          const Vec2 local = applyInverse(transform_[polygon], x);
          const double violation = outside(polygon, local);
          if (violation < best)
          {
            best = violation;
            bestFace = layout_.polygons[polygon].face;
            bestLocal = local;
          }
        }
      }
    QL_ASSERT(bestFace != invalidIndex, "chart point outside its patch's cells");
    return clamped(bestFace, bestLocal);
  }

  /// How far `local` lies outside the convex polygon (0 inside).
  double outside(int polygon, const Vec2& local) const
  {
    const LayoutPolygon& P = layout_.polygons[polygon];
    double worst = 0;
    for (int c = P.firstCorner; c < P.firstCorner + P.numberOfCorners; ++c)
    {
      const Vec2 a = toVec2(layout_.corners[c].position);
      const Vec2 b = toVec2(layout_.corners[layout_.nextCorner(c)].position);
      const Vec2 e = b - a, d = local - a;
      const double distance = (e.y() * d.x() - e.x() * d.y()) / e.norm(); // > 0 on the right
      worst = std::max(worst, distance);
    }
    return worst;
  }

  int nodeVertex(int node, const Vec2& uv)
  {
    if (nodeVertex_[node] < 0 && glue_ && layout_.nodes[node].vertex != invalidIndex)
    {
      // One point per input vertex: the nodes on both sides of a curve are welded.
      const Vertex input = glue_->inputVertex[layout_.nodes[node].vertex];
      int& out = vertexPoint_[input];
      if (out < 0)
      {
        const int point = layout_.nodes[node].point;
        out = addPoint(clamped(layout_.pointFace[point], toVec2(layout_.pointPosition[point])),
          uv,
          glue_->onCurve[input] != 0);
      }
      nodeVertex_[node] = out;
    }
    if (nodeVertex_[node] < 0)
    {
      const int point = layout_.nodes[node].point;
      nodeVertex_[node] =
        addPoint(clamped(layout_.pointFace[point], toVec2(layout_.pointPosition[point])), uv);
    }
    return nodeVertex_[node];
  }

  /// Grid of patch p: n1 × n2 quads (K × K for the uniform grid). Corners are the shared node
  /// vertices, sides the shared arc samples, the interior bilinear (uniform) or Coons (sized)
  /// in the flat chart, every point located on the surface through the chart.
  bool gridPatch(int p, std::string& why)
  {
    const LayoutPatch& patch = layout_.patches[p];
    Vec2 corner[4] = { Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1) };
    curved_ = PatchParametrisation{};
    if (!patch.innerSingularNodes.empty()) // removed singularities inside: no flat chart
    {
      curved_ = parametrisePatch(mesh_, positions_, layout_, p);
      if (!curved_.bijective)
      {
        why = curved_.message;
        return false;
      }
    }
    else if (!develop(p, why))
      return false;
    const std::vector<int>& cycle = patch.boundaryCycles.front();
    for (int i = 0; i < 4 && !curved_.bijective; ++i)
    {
      const int c = layout_.wedges[patch.visits[i]].firstCorner;
      corner[i] =
        apply(transform_[layout_.polygonOfCorner[c]], toVec2(layout_.corners[c].position));
    }
    const int n1 = segmentsOfArc_[layout_.halfArcs[cycle[0]].arc];
    const int n2 = segmentsOfArc_[layout_.halfArcs[cycle[1]].arc];
    QL_ASSERT(segmentsOfArc_[layout_.halfArcs[cycle[2]].arc] == n1 &&
        segmentsOfArc_[layout_.halfArcs[cycle[3]].arc] == n2,
      "opposite sides of a patch must have equal segment counts");
    result_.patchGrid[p] = { n1, n2 };
    const int stride = n1 + 1;
    grid_.assign(static_cast<size_t>(n1 + 1) * (n2 + 1), -1);
    chart_.assign(grid_.size(), Vec2::Zero());
    const auto index = [&](int i, int j) { return static_cast<size_t>(j) * stride + i; };
    const auto uvOf = [&](int i, int j) { return Vec2(double(i) / n1, double(j) / n2); };
    const int cornerIJ[4][2] = { { 0, 0 }, { n1, 0 }, { n1, n2 }, { 0, n2 } };
    for (int i = 0; i < 4; ++i)
    {
      const size_t at = index(cornerIJ[i][0], cornerIJ[i][1]);
      grid_[at] =
        nodeVertex(layout_.wedges[patch.visits[i]].node, uvOf(cornerIJ[i][0], cornerIJ[i][1]));
      chart_[at] = corner[i];
    }
    for (int s = 0; s < 4; ++s)
      if (glue_ && !pieces_.ofArc[layout_.halfArcs[cycle[s]].arc].empty())
        sampleGluedSide(s, layout_.halfArcs[cycle[s]], corner, n1, n2, index, uvOf);
      else
        sampleSide(s, layout_.halfArcs[cycle[s]], corner, n1, n2, index, uvOf);
    for (int j = 1; j < n2; ++j)
      for (int i = 1; i < n1; ++i)
      {
        const double u = double(i) / n1, v = double(j) / n2;
        const Vec2 bilinear = ((1 - u) * (1 - v)) * corner[0] + (u * (1 - v)) * corner[1] +
          (u * v) * corner[2] + ((1 - u) * v) * corner[3];
        // Coons: the boundary curves blended in both directions minus the bilinear part.
        const Vec2 x = uniform_
          ? bilinear
          : Vec2((1 - v) * chart_[index(i, 0)] + v * chart_[index(i, n2)] +
              (1 - u) * chart_[index(0, j)] + u * chart_[index(n1, j)] - bilinear);
        grid_[index(i, j)] = addPoint(locate(x), uvOf(i, j));
      }
    for (int j = 0; j < n2; ++j)
      for (int i = 0; i < n1; ++i)
      {
        result_.mesh.polygons.push_back({ grid_[index(i, j)],
          grid_[index(i + 1, j)],
          grid_[index(i + 1, j + 1)],
          grid_[index(i, j + 1)] });
        result_.patchOfFace.push_back(p);
      }
    for (int polygon : patch.polygons)
      developed_[polygon] = 0;
    curved_ = PatchParametrisation{};
    return true;
  }

  /// Side s of the patch (half-arc `half`, from corner s to corner s + 1): its samples are
  /// shared per arc, made by the first patch that needs them, uniform in the chart (K×K) or by
  /// surface arc length (sized); their chart parameter is kept per arc so that the other patch
  /// knows where they lie in its own chart.
  template<class Index, class UvOf>
  void sampleSide(int s,
    const LayoutHalfArc& half,
    const Vec2 corner[4],
    int n1,
    int n2,
    const Index& index,
    const UvOf& uvOf)
  {
    const int n = s % 2 == 0 ? n1 : n2;
    std::vector<int>& ids = arcSamples_[half.arc];
    std::vector<double>& ts = arcSampleT_[half.arc];
    const Vec2 a = corner[s], b = corner[(s + 1) % 4];
    std::vector<double> along;
    if (!uniform_ && n > 1 && ids.front() < 0 && glue_ && presetArc_[half.arc])
    {
      along.resize(n - 1);
      for (int m = 1; m < n; ++m)
      {
        const int sample = half.forward ? m : n - m;
        along[m - 1] = half.forward ? ts[sample - 1] : 1 - ts[sample - 1];
      }
    }
    else if (!uniform_ && n > 1 && ids.front() < 0)
      along = arcLengthParameters(a, b, n);
    for (int m = 1; m < n; ++m)
    {
      const auto [i, j] = sideSampleNode(s, m, n1, n2);
      const int sample = half.forward ? m : n - m;
      int& id = ids[sample - 1];
      if (id < 0)
      {
        const double t = uniform_ ? double(m) / n : along[m - 1];
        ts[sample - 1] = half.forward ? t : 1 - t;
        id = addPoint(locate((1 - t) * a + t * b), uvOf(i, j));
      }
      const double t = half.forward ? ts[sample - 1] : 1 - ts[sample - 1];
      grid_[index(i, j)] = id;
      chart_[index(i, j)] = (1 - t) * a + t * b;
    }
  }

  /// Side s along a boundary arc of the cut mesh (glue): its samples are those of its pieces
  /// (samplesOfPiece), plus the piece ends inside the arc (nodes of the other side or corners),
  /// each at its exact place on a mesh edge and shared with the other side of the curve: by input
  /// vertex when at one, else by piece and sample.
  template<class Index, class UvOf>
  void sampleGluedSide(int s,
    const LayoutHalfArc& half,
    const Vec2 corner[4],
    int n1,
    int n2,
    const Index& index,
    const UvOf& uvOf)
  {
    QL_ASSERT(half.forward, "a boundary arc has only its left half-arc");
    const int n = s % 2 == 0 ? n1 : n2;
    const std::vector<Halfedge>& hs = pieces_.halfedgesOfArc[half.arc];
    const double edges = static_cast<double>(hs.size());
    const Vec2 a = corner[s], b = corner[(s + 1) % 4];
    int m = 0;
    // Sample m of the side at `position` edges from its start; `slot` its shared point id.
    const auto place = [&](double position, int& slot)
    {
      ++m;
      QL_ASSERT(m < n, "a glued side has more samples than segments");
      const auto [i, j] = sideSampleNode(s, m, n1, n2);
      const double t = position / edges;
      grid_[index(i, j)] = gluedPoint(hs, position, slot, uvOf(i, j));
      chart_[index(i, j)] = (1 - t) * a + t * b;
    };
    int unused = -1;
    for (const auto& [position, slot] : gluedSamples(half.arc))
      place(position, slot ? *slot : unused);
    QL_ASSERT(m == n - 1, "a glued side's pieces do not add up to its segment count");
  }

  /// The point of the glued sample `position` edges along the boundary halfedges `hs`, at its
  /// exact place on a mesh edge and shared with the other side of the curve: by input vertex
  /// when at one (pinned when on a curve), else by `slot` (the piece sample's id).
  int gluedPoint(const std::vector<Halfedge>& hs, double position, int& slot, const Vec2& uv)
  {
    static const double cu[4] = { 0, 1, 1, 0 }, cv[4] = { 0, 0, 1, 1 };
    const int k = static_cast<int>(std::floor(position));
    const double fraction = position - k;
    const Vertex inputVertex = glue_->inputVertex[mesh_.tail(hs[k])];
    int& id = fraction == 0 ? vertexPoint_[inputVertex] : slot;
    if (id < 0)
    {
      const int c = QuadMesh::cornerOf(hs[k]), d = (c + 1) & 3;
      const SurfacePoint where{ QuadMesh::faceOf(hs[k]),
        Vec2(
          (1 - fraction) * cu[c] + fraction * cu[d], (1 - fraction) * cv[c] + fraction * cv[d]) };
      // Curve samples stay where placed: at an input vertex, or on a curve edge (the part of a
      // split input edge), where sliding along the curve would cut the corner at a vertex. But
      // not on a curve whose edges there are not sharp (a cut curve continued over edges at or
      // below the feature angle): there no crease is lost, and pinned on both sides of a thin
      // strip the quads between cannot shear back (crane_blub_quad at ε = 0: 1 × 25 strips
      // between a crease and such a curve, rungs from vertex i to vertex i + 1, scaled
      // Jacobian down to 0.04: 23 poor elements, 0.33 % against 0.2 %; sliding, 12).
      const bool onCurve = fraction == 0 ? glue_->onCurve[inputVertex] != 0
                                         : glue_->features.isFeatureHalfedge[hs[k]] != 0;
      const bool sharp = fraction == 0 ? sharpCurveVertex(inputVertex) : sharpCurveEdge(hs[k]);
      id = addPoint(where, uv, onCurve && sharp);
    }
    return id;
  }

  /// Whether glued curve halfedge `h` (the cut's halfedge numbering, the glued input's too) is
  /// sharper than the feature angle; always when the user named feature edges (those stay
  /// exactly, whatever their angle), the angle is off or pinSmoothCurvePoints.
  bool sharpCurveEdge(Halfedge h) const
  {
    return options_.pinSmoothCurvePoints || options_.featureAngleDegrees <= 0 ||
      !options_.userFeatureEdges.empty() ||
      dihedralAngleDegrees(glue_->input, glue_->positions, h) > options_.featureAngleDegrees;
  }

  /// Whether glued input vertex `v` is a feature corner or an end of a sharp curve edge.
  bool sharpCurveVertex(Vertex v)
  {
    if (sharpCurveVertex_.empty())
    {
      const QuadMesh& glued = glue_->input;
      sharpCurveVertex_.assign(glued.numberOfVertices(), 0);
      for (Vertex u = 0; u < glued.numberOfVertices(); ++u)
        sharpCurveVertex_[u] = glue_->features.isCorner[u];
      for (Halfedge h = 0; h < glued.numberOfHalfedges(); ++h)
        if (glue_->features.isFeatureHalfedge[h] && sharpCurveEdge(h))
          sharpCurveVertex_[glued.tail(h)] = sharpCurveVertex_[glued.tip(h)] = 1;
    }
    return sharpCurveVertex_[v] != 0;
  }

  /// The samples of a glued arc along its left half-arc: position in edges from its start and
  /// the piece sample's point slot (null at a piece end, which is an input vertex).
  std::vector<std::pair<double, int*>> gluedSamples(int arc)
  {
    std::vector<std::pair<double, int*>> result;
    int offset = 0;
    const auto& ofArc = pieces_.ofArc[arc];
    for (size_t q = 0; q < ofArc.size(); ++q)
    {
      const int piece = ofArc[q].first;
      const bool forward = ofArc[q].second;
      const int e = static_cast<int>(pieces_.pieces[piece].halfedges.size());
      const auto& samples = pieceSamples_[piece];
      const int count = static_cast<int>(samples.size());
      for (int i = 0; i < count; ++i)
      {
        const int own = forward ? i : count - 1 - i;
        const double along = samples[own].first + samples[own].second;
        result.push_back({ offset + (forward ? along : e - along), &pieceSampleIds_[piece][own] });
      }
      offset += e;
      if (q + 1 < ofArc.size())
        result.push_back({ double(offset), nullptr });
    }
    return result;
  }

  /// The samples of a band's rim loop: every piece's start (an input vertex) and its samples,
  /// by position in edges along the loop's halfedges; Σ pieces' counts = n_around of them.
  std::vector<std::pair<double, int*>> gluedLoopSamples(int loop)
  {
    std::vector<std::pair<double, int*>> result;
    int offset = 0;
    for (const auto& [piece, forward] : pieces_.ofLoop[loop])
    {
      const int e = static_cast<int>(pieces_.pieces[piece].halfedges.size());
      const auto& samples = pieceSamples_[piece];
      const int count = static_cast<int>(samples.size());
      result.push_back({ double(offset), nullptr });
      for (int i = 0; i < count; ++i)
      {
        const int own = forward ? i : count - 1 - i;
        const double along = samples[own].first + samples[own].second;
        result.push_back({ offset + (forward ? along : e - along), &pieceSampleIds_[piece][own] });
      }
      offset += e;
    }
    return result;
  }

  /// Band b as an n_around × n_across grid (BandGrid.h): each rim's points are its glued samples
  /// (welded with the neighbour beyond the curve), rim 0's sample i is joined to rim 1's paired
  /// sample by a straight line of the band's chart and the n_across - 1 rows between lie on it at
  /// equal chart steps, located on the input surface through the chart; the usual smoothing
  /// follows. n_across: acrossSegments.
  void gridBand(int b)
  {
    const Band& band = bands_[b];
    const int n = glueBands_[b].segments;
    const int nAcross = acrossSegments(band, result_.edgeLength);
    const int patch = layout_.patchOfFace[band.faces.front()];
    // Per rim: (chart u, point id) of its samples, by increasing u.
    std::vector<std::pair<double, int>> rim[2];
    for (int side = 0; side < 2; ++side)
    {
      const int loop = glueBands_[b].loops[side];
      const std::vector<Halfedge>& hs = pieces_.halfedgesOfLoop[loop];
      int unused = -1;
      for (const auto& [position, slot] : gluedLoopSamples(loop))
      {
        const int k = static_cast<int>(std::floor(position));
        const double u = band.rimU(side, hs[k], position - k);
        QL_ASSERT(u >= 0, "a band's rim sample is not on its rim");
        rim[side].push_back({ std::fmod(u, double(band.around)),
          gluedPoint(hs, position, slot ? *slot : unused, Vec2(u / band.around, side)) });
      }
      QL_ASSERT(
        static_cast<int>(rim[side].size()) == n, "a band's rim does not have n_around samples");
      std::sort(rim[side].begin(), rim[side].end());
    }
    std::vector<double> u0(n), u1(n);
    for (int i = 0; i < n; ++i)
    {
      u0[i] = rim[0][i].first;
      u1[i] = rim[1][i].first;
    }
    int shift = 0;
    const std::vector<double> paired = pairRimSamples(u0, u1, band.around, shift);
    std::vector<int> row(static_cast<size_t>(n) * (nAcross + 1), -1);
    const auto at = [&](int i, int j) { return static_cast<size_t>(j) * n + (i % n); };
    for (int i = 0; i < n; ++i)
    {
      row[at(i, 0)] = rim[0][i].second;
      row[at(i, nAcross)] = rim[1][(i + shift) % n].second;
      for (int j = 1; j < nAcross; ++j)
      {
        const double t = double(j) / nAcross;
        row[at(i, j)] = addPoint(
          band.point((1 - t) * u0[i] + t * paired[i], t * band.across), Vec2(double(i) / n, t));
      }
    }
    for (int j = 0; j < nAcross; ++j)
      for (int i = 0; i < n; ++i)
      {
        result_.mesh.polygons.push_back(
          { row[at(i, j)], row[at(i + 1, j)], row[at(i + 1, j + 1)], row[at(i, j + 1)] });
        result_.patchOfFace.push_back(patch);
      }
    ++result_.griddedBands;
  }

  /// The side opposite a glued side in a patch is sampled at the same chart parameters (mirrored),
  /// not by its own arc length: a glued side follows the input's vertex spacing, and a thin
  /// strip along a crease (qm_rockerarm: 1 × 82 elements) with its two long sides sampled
  /// differently shears into inverted quads (52 in rockerarm's placement). The first patch to
  /// preset an arc wins; an arc already glued keeps its own samples.
  void presetOppositeSides()
  {
    presetArc_.assign(layout_.arcs.size(), 0);
    for (int p = 0; p < static_cast<int>(layout_.patches.size()); ++p)
    {
      if (!remeshPatch(p))
        continue;
      const std::vector<int>& cycle = layout_.patches[p].boundaryCycles.front();
      for (int s = 0; s < 4; ++s)
      {
        const int arc = layout_.halfArcs[cycle[s]].arc;
        const LayoutHalfArc& opposite = layout_.halfArcs[cycle[(s + 2) % 4]];
        const int n = segmentsOfArc_[arc];
        if (pieces_.ofArc[arc].empty() || !pieces_.ofArc[opposite.arc].empty() ||
          presetArc_[opposite.arc] || n < 2 || segmentsOfArc_[opposite.arc] != n)
          continue;
        const double edges = static_cast<double>(pieces_.halfedgesOfArc[arc].size());
        const std::vector<std::pair<double, int*>> samples = gluedSamples(arc);
        for (int m = 1; m < n; ++m)
        {
          // Sample m of the glued side faces sample n - m of the opposite one (sides run
          // opposite ways round the patch).
          const double t = 1 - samples[m - 1].first / edges;
          const int onOpposite = n - m;
          const int sample = opposite.forward ? onOpposite : n - onOpposite;
          arcSampleT_[opposite.arc][sample - 1] = opposite.forward ? t : 1 - t;
        }
        presetArc_[opposite.arc] = 1;
      }
    }
  }

  const QuadMesh& mesh_;
  const std::vector<Vec3>& positions_;
  const Layout& layout_;
  const RemeshOptions& options_;
  const bool uniform_;
  const int k_;
  const FeatureGlue* glue_;
  GluePieces pieces_;               ///< glue: the curve pieces
  std::vector<Band> bands_;         ///< glue: the components remeshed as band grids
  std::vector<int> componentBand_;  ///< per component: its band, or -1
  std::vector<GlueBand> glueBands_; ///< per band: its rim loops in pieces_ and n_around
  std::vector<int> pieceSegments_;  ///< glue: per piece its count
  std::vector<std::vector<std::pair<int, double>>> pieceSamples_; ///< glue: per piece
  std::vector<std::vector<int>> pieceSampleIds_;        ///< glue: per piece sample its point or -1
  std::vector<int> vertexPoint_;                        ///< glue: per input vertex its point or -1
  std::vector<std::array<int, 2>> ungluedFeatureEdges_; ///< glue failed: see RemeshResult
  std::vector<char> pinned_;                            ///< per point: a glued curve point (stays)
  std::vector<char> sharpCurveVertex_; ///< per glued input vertex (sharpCurveVertex), when asked
  std::vector<char> presetArc_; ///< glue: per arc, sampled at its glued opposite's parameters
  std::string glueFailure_;
  /// The last glue round's LP basis, the next round's start (solveGlueCounts' lpStart).
  std::shared_ptr<const LinearBasis> glueLpStart_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  const std::clock_t startCpu_ = std::clock(); ///< the process's CPU time, all threads
  std::vector<int> segmentsOfArc_;
  std::vector<std::vector<int>> arcSamples_;    ///< per arc: sample point ids, from → to
  std::vector<std::vector<double>> arcSampleT_; ///< per arc: chart parameters, from → to
  RemeshResult result_;
  std::vector<int> componentOfFace_;
  std::vector<char> componentHasSingular_;
  bool anySingular_ = false;
  std::vector<int> nodeVertex_, grid_;
  std::vector<Vec2> chart_; ///< chart position of every grid point of the patch being meshed
  std::vector<ChartTransform> transform_;
  std::vector<char> developed_;
  std::vector<std::tuple<int, int, int>> cells_; ///< (chart cell x, y, polygon), sorted
  PatchParametrisation curved_; ///< the map of the patch being meshed, when it has no chart
};
} // namespace

//------------------------------------------------------------------------------
RemeshResult remeshLayout(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const Layout& layout,
  const RemeshOptions& options)
{
  return Remesher(mesh, positions, layout, options).run();
}

} // namespace ql
