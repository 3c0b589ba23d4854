#include "RunRemesh.h"

#include "PairFigures.h"
#include "PipelineFigures.h"
#include "RemeshFigures.h"
#include "RemeshSnapshot.h"
#include "vtkQuadLayoutArrays.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFeatureCut.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace qlcli
{

namespace
{
/// How often run cuts again without the feature curves a glue could not count before it
/// remeshes the uncut layout (each round optimises the layout once more).
constexpr int maximumUncutRounds = 4;
/// Below this share of the input's feature edges still cut, run remeshes the uncut layout.
constexpr double minimumGluedShare = 0.5;

/// "area, aspect"
std::string joined(const std::vector<std::string>& names)
{
  std::string text;
  for (const std::string& name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// The feature edges the pipeline's cut cuts now.
double cutFeatureEdges(StagePipeline& pipeline)
{
  return realField(pipeline.featureCut()->GetOutput(), vtkQuadLayoutArrays::NumberOfFeatureEdges);
}

/// The candidates of run's remesh, graded (RemeshGrade): the one in the pipeline now, and the
/// uncut layout's once it has been made (it depends on neither the cut nor the glue's options, so
/// one remesh of it serves every guard below).
class RemeshCandidates
{
public:
  RemeshCandidates(StagePipeline& pipeline, double featureAngle, double epsilon)
    : pipeline_(pipeline)
    , featureAngle_(featureAngle)
    , epsilon_(epsilon)
    , inputFaces_(pipeline.remesher()->GetOutput(2)->GetNumberOfPolys())
  {
  }

  /// The grade of the remesh in the pipeline now.
  RemeshGrade grade() const
  {
    return gradeRemesh(pipeline_.remesher()->GetOutput(0),
      inputFaces_,
      pipeline_.cutsFeatures() ? cutFeatureEdges(pipeline_) : 0.0);
  }

  /// Prints `name`'s grade (the remesh in the pipeline now), and returns it.
  RemeshGrade report(const std::string& name) const
  {
    const RemeshGrade g = grade();
    std::cerr << "quadlayout: remesh candidate " << name << ": " << g.describe() << std::endl;
    return g;
  }

  /// With the glued remesh in the pipeline bad (its problem in words: `gluedProblem`), the uncut
  /// layout is remeshed and kept when it grades better; else (or when its remesh fails) the
  /// glued one is restored (RemeshSnapshot). True when the uncut layout is kept.
  bool keepUncutIfBetter(const std::string& gluedProblem)
  {
    const RemeshGrade glued = grade();
    if (uncut_ && !uncut_->betterThan(glued))
      return false; // made before and worse than the glued remesh is now (or failed)
    std::cerr << "quadlayout: warning: the glued remesh " << gluedProblem
              << "; trying the uncut layout" << std::endl;
    const RemeshSnapshot gluedRemesh(pipeline_);
    pipeline_.renewLayoutStages();
    pipeline_.setFeatures(featureAngle_, false);
    try
    {
      pipeline_.runRemesh(epsilon_);
      uncut_ = report("uncut layout");
      if (uncut_->betterThan(glued))
        return true;
      std::cerr << "quadlayout: warning: the uncut layout grades worse; keeping the glued remesh"
                << std::endl;
    }
    catch (const InputError& e)
    {
      // a good glued remesh exists: a failed trial must not fail the run (nor be tried again)
      uncut_ = RemeshGrade{ { "failed" }, std::numeric_limits<double>::infinity(), 0, {} };
      std::cerr << "quadlayout: warning: " << e.what() << "; keeping the glued remesh" << std::endl;
    }
    gluedRemesh.restore(pipeline_);
    return false;
  }

private:
  StagePipeline& pipeline_;
  double featureAngle_, epsilon_;
  long long inputFaces_;
  std::optional<RemeshGrade> uncut_;
};

/// The remesh, cut again without the curve pieces a glue cannot count. A glue without counts
/// names the curve pieces that cannot agree: cut without them (their creases left to the
/// smoothing) and optimise again, a few times, before giving up the cut (InputError). When those
/// pieces held most of the feature edges, the uncut layout's smoothing keeps more
/// (cylinder_f1500_s0 with whole curves left uncut: cut along the 7 of 94 feature edges left,
/// 11.7 % of the sharp-edge samples were kept, uncut 19.1 %), so that gives up too.
void remeshRecuttingUngluedPieces(StagePipeline& pipeline, double epsilon)
{
  double featureEdges = 0;
  for (int round = 0;; ++round)
    try
    {
      pipeline.runRemesh(epsilon);
      if (round > 0 && cutFeatureEdges(pipeline) < minimumGluedShare * featureEdges)
        throw InputError("the feature curves that glue hold only " +
          std::to_string(std::llround(cutFeatureEdges(pipeline))) + " of the " +
          std::to_string(std::llround(featureEdges)) + " feature edges");
      return;
    }
    catch (const InputError& e)
    {
      vtkQuadLayoutRemesher* remesher = pipeline.remesher();
      const vtkIdType unglued = remesher->GetNumberOfUngluedFeatureEdges();
      if (!pipeline.cutsFeatures() || unglued == 0 || round == maximumUncutRounds)
        throw;
      if (round == 0)
        featureEdges = cutFeatureEdges(pipeline);
      std::cerr << "quadlayout: warning: " << e.what() << "; cutting again without the " << unglued
                << " feature edges of those pieces" << std::endl;
      for (vtkIdType i = 0; i < unglued; ++i)
        pipeline.featureCut()->AddExcludedEdge(
          remesher->GetUngluedFeatureEdgePoint(i, 0), remesher->GetUngluedFeatureEdgePoint(i, 1));
    }
}

using PointPair = StagePipeline::PointPair;

/// The point pairs of the input faces `faces` (the cut ignores pairs that are no feature edge).
std::vector<PointPair> edgesOfFaces(vtkPolyData* input, const std::vector<vtkIdType>& faces)
{
  std::vector<PointPair> edges;
  for (const vtkIdType f : faces)
  {
    const vtkIdType* ids = nullptr;
    vtkIdType size = 0;
    input->GetCellPoints(f, size, ids);
    for (vtkIdType k = 0; k < size; ++k)
      edges.push_back({ ids[k], ids[(k + 1) % size] });
  }
  return edges;
}

/// Excludes `edges` from the cut too, remeshes and keeps that when it grades better (RemeshGrade:
/// how far the bounds are missed, then the feature edges glued); else (or when that cut's glue has
/// no counts) the cut before and its remesh are restored (RemeshSnapshot). Nothing is done,
/// and the pipeline not touched, when none of `edges` is cut; `problem` words what the glued
/// remesh misses, `why` where the edges come from. True when the new cut is kept.
bool cutAgainWithout(StagePipeline& pipeline,
  const RemeshCandidates& candidates,
  double epsilon,
  const std::vector<PointPair>& edges,
  const std::string& problem,
  const std::string& why)
{
  vtkFeatureCut* cut = pipeline.featureCut();
  // The cut without them too, on a new cut (the pipeline's cut keeps its output, for the restore
  // below or when that changes nothing).
  const vtkSmartPointer<vtkFeatureCut> probe = pipeline.renewedFeatureCut(edges);
  probe->Update();
  cut->Update();
  const long long left = field(cut->GetOutput(), vtkQuadLayoutArrays::NumberOfFeatureEdges) -
    field(probe->GetOutput(), vtkQuadLayoutArrays::NumberOfFeatureEdges);
  if (left <= 0)
    return false;
  const RemeshGrade glued = candidates.grade();
  std::cerr << "quadlayout: warning: the glued remesh " << problem << "; cutting again without the "
            << left << " feature edges of " << why << std::endl;
  const RemeshSnapshot before(pipeline);
  pipeline.renewLayoutStages();
  pipeline.setFeatureCut(probe);
  try
  {
    remeshRecuttingUngluedPieces(pipeline, epsilon);
    if (candidates.report("re-cut").betterThan(glued))
      return true;
    std::cerr << "quadlayout: warning: that cut grades no better; back to the first" << std::endl;
  }
  catch (const InputError& e)
  {
    std::cerr << "quadlayout: warning: " << e.what() << "; back to the first cut" << std::endl;
  }
  before.restore(pipeline);
  return false;
}

/// Cuts again without the feature edges of the input's faces with scaled Jacobian <= 0 (see
/// cutAgainWithout), kept when it grades better.
void cutAgainWithoutFolds(StagePipeline& pipeline,
  const RemeshCandidates& candidates,
  double epsilon,
  long long inverted)
{
  vtkDataArray* jacobian =
    pipeline.remesher()->GetOutput(2)->GetCellData()->GetArray(vtkQuadLayoutArrays::ScaledJacobian);
  vtkPolyData* input = pipeline.validator()->GetOutput();
  if (!jacobian || jacobian->GetNumberOfTuples() != input->GetNumberOfCells())
    return;
  std::vector<vtkIdType> folded;
  for (vtkIdType f = 0; f < jacobian->GetNumberOfTuples(); ++f)
    if (jacobian->GetTuple1(f) <= 0)
      folded.push_back(f);
  cutAgainWithout(pipeline,
    candidates,
    epsilon,
    edgesOfFaces(input, folded),
    "has " + std::to_string(inverted) + " inverted elements",
    "the input's " + std::to_string(folded.size()) + " inverted faces");
}

/// The input faces nearest to the remesh's poor elements (scaled Jacobian < 0.2, issue 10's
/// "poor"), found with a cell locator on the input.
std::vector<vtkIdType> inputFacesAroundPoorElements(StagePipeline& pipeline)
{
  vtkPolyData* remeshed = pipeline.remesher()->GetOutput(0);
  vtkPolyData* input = pipeline.validator()->GetOutput();
  const std::vector<std::array<double, 3>> poor =
    elementCentresBelow(remeshed, vtkQuadLayoutArrays::PoorScaledJacobian, false);
  if (poor.empty())
    return {};
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(input);
  locator->BuildLocator();
  std::vector<vtkIdType> faces;
  for (const std::array<double, 3>& c : poor)
  {
    double closest[3], distance2 = 0;
    vtkIdType cell = -1;
    int subId = 0;
    locator->FindClosestPoint(c.data(), closest, cell, subId, distance2);
    if (cell >= 0)
      faces.push_back(cell);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

/// After the inverted-element guard, the same for issue 10's other quality bounds (but the face
/// count): a glued remesh that misses some gives way to the uncut layout where that one grades
/// better (RemeshGrade: by how much the bounds are missed, not how many). The
/// cut's count program keeps curve pieces near their edge counts and its chords run between curves,
/// so on a smooth surface whose > 35° edges are noise (torus_f30000_s0: one tangle of 10 edges
/// around the input's folded quads, continued by 391 edges around the torus;
/// suzanne_subdiv_f8000_s0's many short sets) the cut layout's chords taper and collapse
/// (torus_f30000: area p99/p1 23.9, aspect p99 3.60, faces -42 %; uncut 4.4, 1.69, +1 %). The CAD
/// meshes meet the bounds glued, so they keep their cut. (No rule on the curves alone separates the
/// two: rockerarm's real creases have sets of 1-3 edges at 36-43° whose continuations run 300-900
/// edges, longer than torus_f30000's.)
void guardQualityBounds(StagePipeline& pipeline, RemeshCandidates& candidates, double epsilon)
{
  RemeshGrade glued = candidates.grade();
  // First the glue with curved creases sampled as the chords' sizing asks (today's counts before
  // issue 15's curved-crease costs): keeping every vertex of a curved crease can push its
  // chords above their sizing into a tapered patch (qex_botijo_quadcover: area p99/p1 7.98
  // against 6.88; 6.33 so, with 98.5 against 99.1 % of the sharp-edge samples kept).
  vtkQuadLayoutRemesher* remesher = pipeline.remesher();
  // One more remesh with a variant of the glue turned on: kept when it grades better, else (or
  // when that remesh fails) the variant is turned off again and the remesh before it restored
  // (RemeshSnapshot), so that the pipeline's outputs are always those of `glued`.
  const auto tryVariant = [&](const char* label, const std::function<void()>& turnOn)
  {
    const RemeshSnapshot before(pipeline);
    turnOn();
    try
    {
      pipeline.runRemesh(epsilon);
      const RemeshGrade trial = candidates.report(label);
      if (trial.betterThan(glued))
      {
        glued = trial;
        return;
      }
    }
    catch (const InputError& e)
    {
      std::cerr << "quadlayout: warning: " << e.what() << "; back to the glue before" << std::endl;
    }
    before.restore(pipeline);
  };
  if (!glued.missed.empty() && remesher->GetKeepCurvedCreaseVertices())
  {
    std::cerr << "quadlayout: warning: the glued remesh misses the quality bounds ("
              << joined(glued.missed) << "); trying it with curved creases sampled by the sizing"
              << std::endl;
    tryVariant("curved creases sampled by the sizing",
      [remesher]() { remesher->KeepCurvedCreaseVerticesOff(); });
  }
  // Then the glue's points on smooth curve edges pinned like those on creases: on a smooth
  // surface whose > 35° edges are noise, sliding along the cut curves continuing them can spread
  // the areas (torus_f30000_s0 with a curved crease's skip costing at most 8: area p99/p1 32
  // sliding, 15.4 pinned).
  if (!glued.missed.empty() && !remesher->GetPinSmoothCurvePoints())
    tryVariant(
      "points on smooth curve edges pinned", [remesher]() { remesher->PinSmoothCurvePointsOn(); });
  // A glued remesh with too many poor elements may have them in patches squeezed between
  // creases (crane_blub_quad at ε = 0, while the glue pinned its points on non-sharp curve edges
  // too: 23 skewed quads, skew 0.97, in two mirrored patches): cutting again without the creases
  // nearest to them keeps the others glued.
  if (std::find(glued.missed.begin(), glued.missed.end(), "poor") != glued.missed.end())
  {
    vtkPolyData* input = pipeline.validator()->GetOutput();
    const std::vector<vtkIdType> faces = inputFacesAroundPoorElements(pipeline);
    if (cutAgainWithout(pipeline,
          candidates,
          epsilon,
          edgesOfFaces(input, faces),
          "misses the quality bounds (" + joined(glued.missed) + ")",
          "the " + std::to_string(faces.size()) + " input faces around its poor elements"))
      glued = candidates.grade();
  }
  if (!glued.missed.empty())
    candidates.keepUncutIfBetter("misses the quality bounds (" + joined(glued.missed) + ")");
}

/// The remesh of `run`: on the mesh cut along its features when the pipeline cuts them (with
/// the fallbacks below), else on the uncut layout.
void remeshKeepingFeatures(StagePipeline& pipeline, double featureAngle, double epsilon)
{
  // (the quality guard below may turn them off and on)
  pipeline.remesher()->KeepCurvedCreaseVerticesOn();
  pipeline.remesher()->PinSmoothCurvePointsOff();
  try
  {
    remeshRecuttingUngluedPieces(pipeline, epsilon);
  }
  catch (const InputError& e)
  {
    if (!pipeline.cutsFeatures())
      throw;
    // A cut layout the glue cannot read (DESIGN §8 gives no counts for it): the uncut layout,
    // whose smoothing still keeps the creases as far as it can.
    std::cerr << "quadlayout: warning: " << e.what()
              << "; remeshing the uncut layout instead (creases kept by the smoothing only)"
              << std::endl;
    pipeline.setFeatures(featureAngle, false);
    pipeline.runRemesh(epsilon);
  }
  // A shell solver refuses inverted elements. Where the glued remesh has more elements of scaled
  // Jacobian <= 0 than the input (the input's quads kept along the curves, or a cut-open tube:
  // cylinder_f1500_s0 4 against the input's 2), the uncut layout is tried and kept when it grades
  // better (RemeshGrade, which weighs an extra inverted element against the other bounds: on
  // torus_f30000_s0 the glued remesh has 7 against the input's 3 with area p99/p1 11.6, the
  // uncut layout 12 with 8090).
  const auto inverted = [&pipeline](const std::string& prefix)
  {
    return field(pipeline.remesher()->GetOutput(0),
      (prefix + vtkQuadLayoutArrays::NumberOfInvertedElements).c_str());
  };
  // (A cut with no feature edge is the input itself: its uncut layout is the same one.)
  // The input's own inverted faces are folds whose edges are sharp (quadriflow_gargoyle: 13 of
  // its 1458 feature edges, at 107-120°); the glue keeps such a fold as the input has it, and
  // splitting one of its curve edges makes two inverted elements of one (gargoyle: 6 against the
  // input's 5). So first the cut without those edges, left to the smoothing like the curves a
  // glue cannot count; it is kept when it grades better: not on torus_f30000_s0, whose cut
  // without its fold's 4 feature edges has 2 inverted elements but a chord 0.25 h short (area
  // p99/p1 509 against 11.6 glued, aspect 4.0 against 3.9: a factor 136 against 6.04 in all).
  const auto stillCut = [&pipeline]()
  { return pipeline.cutsFeatures() && cutFeatureEdges(pipeline) > 0; };
  const auto invertsMore = [&inverted]()
  { return inverted("") > inverted(vtkQuadLayoutArrays::InputPrefix); };
  RemeshCandidates candidates(pipeline, featureAngle, epsilon);
  if (stillCut())
    candidates.report("glued");
  if (stillCut() && invertsMore())
    cutAgainWithoutFolds(pipeline, candidates, epsilon, inverted(""));
  if (stillCut() && invertsMore())
    candidates.keepUncutIfBetter("has " + std::to_string(inverted("")) +
      " inverted elements (the input " +
      std::to_string(inverted(vtkQuadLayoutArrays::InputPrefix)) + ")");
  if (stillCut())
    guardQualityBounds(pipeline, candidates, epsilon);
}

/// Warns of the input's edges of zero length (coincident points joined by an edge, as in
/// suzanne_subdiv_f8000_s0: 35 boundary triangles written as quads with a repeated point), naming
/// the first few point pairs. The input stays as it is (quadcheck compares χ, boundary loops and
/// singular valences, which a weld would change), so the faces on them stay degenerate in the
/// remesh: copied as they are where the glue passes a crease through them, else chords with an
/// arc of zero length (PatchChordTaper infinite) whose elements there have no area.
void warnOfZeroLengthEdges(vtkPolyData* input)
{
  std::vector<std::pair<vtkIdType, vtkIdType>> zero;
  vtkCellArray* polygons = input->GetPolys();
  const vtkIdType* ids = nullptr;
  vtkIdType size = 0;
  for (polygons->InitTraversal(); polygons->GetNextCell(size, ids);)
    for (vtkIdType k = 0; k < size; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % size];
      double x[3], y[3];
      input->GetPoint(a, x);
      input->GetPoint(b, y);
      if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) // boundary edges are walked once
        zero.push_back(std::minmax(a, b));
    }
  if (zero.empty())
    return;
  std::sort(zero.begin(), zero.end());
  zero.erase(std::unique(zero.begin(), zero.end()), zero.end());
  constexpr size_t named = 5;
  std::cerr << "quadlayout: warning: the input has " << zero.size()
            << (zero.size() == 1 ? " edge" : " edges") << " of zero length (coincident points";
  for (size_t i = 0; i < std::min(named, zero.size()); ++i)
    std::cerr << (i ? ", " : " ") << zero[i].first << " = " << zero[i].second;
  std::cerr << (zero.size() > named ? ", ..." : "")
            << "): their faces are degenerate and stay so in the remesh" << std::endl;
}

/// How often run refuses the pairs of a remesh's inverted elements and optimises again.
constexpr int maximumRefusalRounds = 4;

/// The remesh with --remove-singularity-pairs (issue 16): a removal must not add elements of
/// scaled Jacobian <= 0 to the run without it, and only the remesh shows whether the grid mapped
/// across a pair folds, or whether the chords a removal changed taper into folds next to it. So
/// the run without removal is remeshed first for its count and where its folds are; while the
/// remesh with removal has more, each of its folds far from those refuses the removed pair
/// nearest to it, and the pairs are chosen again (deterministic: the choice is a counted budget;
/// suzanne_subdiv_f8000_s0: 58 inverted against 51, one pair refused, 51). Without removal,
/// remeshKeepingFeatures alone. The matcher is taken from the pipeline at each use: a kept re-cut
/// or uncut layout (renewLayoutStages) replaces it, and the one before is freed with its snapshot
/// (quadriflow_gargoyle kept its re-cut and crashed on the freed matcher).
void remeshRemovingPairs(StagePipeline& pipeline, double featureAngle, double epsilon)
{
  if (!pipeline.matcher()->GetRemoveSingularityPairs())
  {
    remeshKeepingFeatures(pipeline, featureAngle, epsilon);
    return;
  }
  const auto inverted = [&pipeline]() {
    return field(pipeline.remesher()->GetOutput(0), vtkQuadLayoutArrays::NumberOfInvertedElements);
  };
  pipeline.matcher()->SetRemoveSingularityPairs(false);
  remeshKeepingFeatures(pipeline, featureAngle, epsilon);
  const long long without = inverted();
  const std::vector<std::array<double, 3>> invertedWithout =
    invertedElementCentres(pipeline.remesher()->GetOutput(0));
  pipeline.matcher()->SetRemoveSingularityPairs(true);
  for (int round = 0;; ++round)
  {
    remeshKeepingFeatures(pipeline, featureAngle, epsilon);
    if (inverted() <= without)
      return;
    const long long with = inverted();
    const int refused = round == maximumRefusalRounds
      ? 0
      : refusePairsOfInvertedElements(
          pipeline.matcher(), pipeline.remesher()->GetOutput(0), invertedWithout);
    std::cerr << "quadlayout: warning: the remesh with removed pairs has " << with
              << " inverted elements, without removal " << without;
    if (refused == 0)
    {
      // The rule holds whatever the rounds gave: the layout without removal.
      std::cerr << "; none of them is new (or the rounds ran out): remeshing without removal"
                << std::endl;
      pipeline.matcher()->SetRemoveSingularityPairs(false);
      remeshKeepingFeatures(pipeline, featureAngle, epsilon);
      return;
    }
    std::cerr << "; refusing the " << refused << " removed pairs nearest to the new ones ("
              << pipeline.matcher()->GetNumberOfRefusedPairs()
              << " refused in all) and choosing again" << std::endl;
  }
}

} // namespace

//------------------------------------------------------------------------------
void remeshAsRun(StagePipeline& pipeline, double featureAngle, double epsilon)
{
  remeshRemovingPairs(pipeline, featureAngle, epsilon);
  warnOfZeroLengthEdges(pipeline.validator()->GetOutput());
}

} // namespace qlcli
