// Issue 10's element-quality bounds on the output of `quadlayout run` as users run it (the
// default path: features cut at 35° and glued back, re-cut rounds, uncut fallback and the
// inverted-element guard all as the CLI does them), read back from its remeshed.vtp:
//
//   CheckRemeshBounds INPUT_MESH RUN_OUTPUT_DIR
//
// Bounds against the input: fraction of scaled Jacobian < 0.2 at most the input's + 0.2 %; no
// scaled Jacobian <= 0 unless the input has as many; area p99/p1 <= max(1.5 × input, 6); aspect
// ratio p99 <= max(1.25 × input, 2.5); faces within 25 % of the target. A bound a mesh misses is
// a failure unless `knownLayoutLimits` below names it with its cause, and then the cause must be
// measured at the patch holding the offending elements (PatchChordTaper, PatchShortestChord,
// PatchId = -1 for faces kept as the input's): an excuse that no longer has its cause fails.
// Prints one line per bound with the figures and, for a miss, the patch and its chord figures.
// The run's ε (its stats.json's "epsilon": 0 as the CLI's default, 0.05 in the tests of the
// reduced port graph) picks the excuses measured at it: the layouts, hence the causes, differ.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkQuadMeshReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace
{
/// Why a bound is missed on the default path, per mesh file and bound. Every cause is checked
/// against the output (see `causeHolds`), so an entry cannot outlive its reason; the figures are
/// in issue 10's closing note.
///   taper: the offending elements lie mostly in a patch with a chord whose arcs differ in
///     length by 4× or more (n(c) is shared along the chord, so the narrow end's elements are that
///     much smaller or thinner; the smoothing folds them if it widens them) or, for area, a chord
///     shorter than h / 2 (one element row, small whatever n(c));
///   kept: mostly in faces kept at the input's resolution (PatchId -1: bands without singular
///     vertex passed through by the feature glue, DESIGN §8), which the sizing does not touch;
///   passed: the face count is off because of those kept faces: the sized faces alone are within
///     25 % of the target (target_faces leaves the kept faces out);
///   rows: (area) at least half of the smallest 1 % lie in patches with a chord shorter than
///     1.25 h, a single element row as wide as the chord (n(c) = round(L/h) = 1), so rounding alone
///     spreads element sizes 0.5-1.5 h per direction on a layout of such chords;
///   curve: (area) at least half of the smallest and largest 1 % together have a corner on one of
///     the input's sharp edges (dihedral angle > 35°, an endpoint within 1e-4 × the diagonal): the
///     glue keeps a crease's samples at the input's curve vertices (issue 15), so the elements
///     along it are sized by the input's curve edges rather than by h;
///   fold: (inverted) every output element of scaled Jacobian <= 0 has its centre within one mean
///     input edge length of the centre of an input face of scaled Jacobian <= 0: the remesh
///     samples the input's own folds, more finely than the input where its elements are smaller;
///   coarse: (faces) the output keeps the input's face count within 10 % while the target is below
///     3/4 of it: a coarse control mesh whose curve pieces the glue keeps at their edge counts, its
///     surface area / h² under its face count (faces of very different sizes).
/// Keyed by mesh file (an excuse at every ε) or by "file@ε" (measured at that ε only).
const std::map<std::string, std::map<std::string, std::string>>& knownLayoutLimits()
{
  static const std::map<std::string, std::map<std::string, std::string>> limits = {
    // Without sharp edges, so uncut: at ε = 0.05 all its 43 patches (2539 elements) lie on one
    // chord tapered 27.7; the smallest 1 % in patches 25, 10, 20 (0.18-0.9 of the mean area), the
    // largest in 16, 8, 0 (1.8-3.3 ×); the global steps took its p99 / p1 from 168 to 8.4 by
    // moving that chord's arcs (RealMeshes' TestRemesh excuses it too). At ε = 0: 10.2, the
    // smallest mostly in patch 17, chord taper 23.8.
    { "torus_f2000_s3.obj", { { "area", "taper" } } },
    // ε = 0 only (at ε = 0.05 its layout meets every bound: 3.44): uncut, area p99/p1 9.79
    // against 6, the smallest 1 % mostly in patch 19, on a chord of 108 arcs from 0.15 to 19 h
    // long (taper 128) that winds round the torus: its n(c) = 5 splits the 0.15 h arcs into
    // elements of 0.03 h. No count fits both ends; sizing that chord by the element-weighted
    // geometric mean of its arcs instead of their mean (tried) gives 8.21, still over.
    { "torus_f2000_s0.obj@0", { { "area", "taper" } } },
    // ε = 0 only (at ε = 0.05 the guard takes the uncut layout, which meets every bound: 4.38,
    // 1.69): the glued layout, cut along the noise creases (> 35° edges around the input's
    // folded quads), runs its chords along those curves: area p99/p1 11.6 (6), the smallest 1 %
    // mostly in patch 99 (chord taper 65.7), aspect p99 3.9 (2.5), the thinnest in patch 37,
    // faces -12 % (run's first glued remesh, a skip on a curved crease costing at most 12 in the
    // glue's count program, FeatureGlue.h; at most 8 it was 33 and 5.88, and points on the smooth
    // curve edges pinned were needed to reach 21.2 and 4.99). Its 7 elements of scaled Jacobian
    // <= 0 (the input 3) all lie on the input's fold of two inverted faces (25715, 25761, scaled
    // Jacobian -0.39 and -0.25), which the glued curves pass through: the remesh samples that
    // fold with elements smaller than the input's. Cut again without the fold's 4 feature edges
    // it has 2, but its layout (129 patches, objective 4999, was 109 and 4891) has a chord 0.25 h
    // short: area p99/p1 509, aspect 4.0, faces -15 %; run's graded comparison (RemeshGrade: the
    // factors by which the bounds are missed, multiplied) keeps the glued one (6.04 against 136).
    // The uncut layout at ε = 0 is worse (a chord tapered 835: area 8090, aspect 25.3, 12
    // inverted). (Sizing by the element-weighted geometric mean: area 21.7, aspect 4.88, tried
    // before the fold re-cut.)
    { "torus_f30000_s0.obj@0",
      { { "inverted", "fold" }, { "area", "taper" }, { "aspect", "taper" } } },
    // Glued 6.39 against 6 (uncut 11.3, with aspect 3.9 against 2.5): its 1171 faces' smallest
    // 1 % have edges of 0.13-0.5 h, in strips of 1-2 element rows (7×1, 1×7, 5×2, 14×2, 2×13)
    // whose shorter chord is 0.8-1.9 h and tapers 1.7-3.9: a count of 1 or 2 on such a chord
    // leaves element sides between 0.4 and 1.5 h, and their products spread the areas.
    { "qex_botijo_miq.obj", { { "area", "rows" } } },
    // Glued (99.6 % of the sharp-edge samples kept) poor 2.34 against 2.25 % and aspect 9.21
    // against 9.09, so run takes the uncut layout: 107 of the glued remesh's 163 poor elements and
    // 53 of its 69 thinnest are input faces reproduced at the crease vertices (among them the
    // input's 35 boundary triangles written as quads, an edge of zero length each: 1×1 patches of
    // infinite taper), and 46 of the other 48 poor lie next to a poor input face. The uncut
    // layout has chords with those zero-length arcs (taper infinite): the smallest elements (area
    // 0) are those arcs' segments in patch 389 at ε = 0.05 (262 at
    // ε = 0, area p99/p1 49), the largest in 228 (3-3.8 × the mean), both on
    // chords of infinite taper.
    { "suzanne_subdiv_f8000_s0.obj", { { "area", "taper" } } },
    // A Catmull-Clark control mesh of 32 faces whose creases the glue keeps at their edge
    // counts: 16 faces kept at the input's resolution, 32 in all against a target of 16 (uncut
    // it has nothing to optimise).
    { "osd_catmark_torus.obj", { { "faces", "coarse" } } },
  };
  return limits;
}

double field(vtkFieldData* fields, const std::string& name, int component = 0)
{
  vtkDataArray* a = fields->GetArray(name.c_str());
  return a ? a->GetComponent(0, component) : std::nan("");
}

/// The patch holding most of the cells given, -1 (kept faces) included.
int majorityPatch(const std::vector<vtkIdType>& cells, vtkDataArray* patchId)
{
  std::map<int, int> count;
  for (const vtkIdType c : cells)
    ++count[static_cast<int>(patchId->GetTuple1(c))];
  int best = -1, most = 0;
  for (const auto& [patch, n] : count)
    if (n > most)
    {
      most = n;
      best = patch;
    }
  return best;
}

/// The endpoints of `mesh`'s interior edges whose faces' normals differ by more than 35°
/// (issue 15's criterion, as sharp_edges_kept.py applies it).
std::vector<std::array<double, 3>> sharpEdgeEnds(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<std::array<double, 3>>> normals;
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polygons = mesh->GetPolys();
  for (polygons->InitTraversal(); polygons->GetNextCell(size, ids);)
  {
    std::array<double, 3> n{ 0, 0, 0 }; // Newell's normal
    for (vtkIdType k = 0; k < size; ++k)
    {
      double a[3], b[3];
      mesh->GetPoint(ids[k], a);
      mesh->GetPoint(ids[(k + 1) % size], b);
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    for (vtkIdType k = 0; k < size; ++k)
      normals[std::minmax(ids[k], ids[(k + 1) % size])].push_back(n);
  }
  std::set<vtkIdType> ends;
  const double limit = std::cos(35.0 * 3.14159265358979323846 / 180.0);
  for (const auto& [edge, faceNormals] : normals)
  {
    if (faceNormals.size() != 2)
      continue;
    const auto& a = faceNormals[0];
    const auto& b = faceNormals[1];
    const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if (na > 0 && nb > 0 && (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb) < limit)
    {
      ends.insert(edge.first);
      ends.insert(edge.second);
    }
  }
  std::vector<std::array<double, 3>> points;
  for (const vtkIdType v : ends)
  {
    std::array<double, 3> x;
    mesh->GetPoint(v, x.data());
    points.push_back(x);
  }
  return points;
}

/// How many of `cells` have a corner within `tolerance` of one of `points`.
int cellsTouching(vtkPolyData* mesh,
  const std::vector<vtkIdType>& cells,
  const std::vector<std::array<double, 3>>& points,
  double tolerance)
{
  int touching = 0;
  for (const vtkIdType c : cells)
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(c, size, ids);
    bool near = false;
    for (vtkIdType k = 0; k < size && !near; ++k)
    {
      double x[3];
      mesh->GetPoint(ids[k], x);
      for (const auto& p : points)
        near = near || std::hypot(x[0] - p[0], x[1] - p[1], x[2] - p[2]) <= tolerance;
    }
    touching += near;
  }
  return touching;
}

/// The centres of `mesh`'s cells (all of them, or those of scaled Jacobian <= 0 when `folded`).
std::vector<std::array<double, 3>> cellCentres(vtkPolyData* mesh, bool folded)
{
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(mesh);
  quality->SetQuadQualityMeasureToScaledJacobian();
  quality->SetTriangleQualityMeasureToScaledJacobian();
  quality->Update();
  vtkDataArray* jacobian = quality->GetOutput()->GetCellData()->GetArray("Quality");
  std::vector<std::array<double, 3>> centres;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (folded && jacobian->GetTuple1(c) > 0)
      continue;
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(c, size, ids);
    std::array<double, 3> centre{ 0, 0, 0 };
    for (vtkIdType k = 0; k < size; ++k)
    {
      double x[3];
      mesh->GetPoint(ids[k], x);
      for (int i = 0; i < 3; ++i)
        centre[i] += x[i] / double(size);
    }
    centres.push_back(centre);
  }
  return centres;
}

/// The mean length of `mesh`'s cell sides (interior edges counted twice).
double meanEdgeLength(vtkPolyData* mesh)
{
  double sum = 0;
  long long count = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(c, size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      double x[3], y[3];
      mesh->GetPoint(ids[k], x);
      mesh->GetPoint(ids[(k + 1) % size], y);
      sum += std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]);
      ++count;
    }
  }
  return count ? sum / double(count) : 0.0;
}

/// The 1 % of cells with the smallest `measure` (largest when `largest`).
std::vector<vtkIdType> tail(vtkDataArray* measure, bool largest)
{
  std::vector<vtkIdType> cells(static_cast<size_t>(measure->GetNumberOfTuples()));
  std::iota(cells.begin(), cells.end(), 0);
  const size_t n = std::max<size_t>(1, cells.size() / 100);
  std::partial_sort(cells.begin(),
    cells.begin() + static_cast<std::ptrdiff_t>(n),
    cells.end(),
    [&](vtkIdType a, vtkIdType b)
    {
      const double x = measure->GetTuple1(a), y = measure->GetTuple1(b);
      return largest ? x > y : x < y;
    });
  cells.resize(n);
  return cells;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: CheckRemeshBounds INPUT_MESH RUN_OUTPUT_DIR\n");
    return 2;
  }
  const std::string inputPath = argv[1];
  const std::string file = inputPath.substr(inputPath.find_last_of('/') + 1);
  vtkNew<vtkQuadMeshReader> input;
  input->SetFileName(argv[1]);
  input->Update();
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(argv[2]) + "/remeshed.vtp").c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  vtkFieldData* fields = out->GetFieldData();
  vtkCellData* cells = out->GetCellData();
  vtkDataArray* patchId = cells->GetArray("PatchId");
  vtkDataArray* area = cells->GetArray("Area");
  vtkDataArray* aspect = cells->GetArray("AspectRatio");
  vtkDataArray* jacobian = cells->GetArray("ScaledJacobian");
  vtkDataArray* taper = fields->GetArray("PatchChordTaper");
  vtkDataArray* shortest = fields->GetArray("PatchShortestChord");
  const vtkIdType inputFaces = input->GetOutput()->GetNumberOfPolys();
  if (!patchId || !area || !aspect || !jacobian || !taper || !shortest || inputFaces == 0 ||
    out->GetNumberOfPolys() == 0)
  {
    std::printf(
      "FAILED: %s/remeshed.vtp lacks the remesher's arrays, or a mesh is empty\n", argv[2]);
    return 1;
  }
  if (fields->GetArray("TargetFaces") == nullptr || !(field(fields, "TargetFaces") > 0))
  {
    std::printf("PASSED: %s has nothing to optimise (output = input)\n", file.c_str());
    return 0;
  }

  const double faces = static_cast<double>(out->GetNumberOfPolys());
  const double target = field(fields, "TargetFaces");
  const auto spread = [&](const std::string& prefix)
  {
    return field(fields, prefix + "AreaElementStatistics", 3) /
      field(fields, prefix + "AreaElementStatistics", 1);
  };
  const double areaBound = std::max(1.5 * spread("Input"), 6.0);
  const double aspectBound =
    std::max(1.25 * field(fields, "InputAspectRatioElementStatistics", 3), 2.5);
  const double poorIn = field(fields, "InputNumberOfPoorElements") / double(inputFaces);
  const double poorOut = field(fields, "NumberOfPoorElements") / faces;
  const double invertedIn = field(fields, "InputNumberOfInvertedElements");
  const double invertedOut = field(fields, "NumberOfInvertedElements");
  double kept = 0;
  for (vtkIdType c = 0; c < patchId->GetNumberOfTuples(); ++c)
    kept += patchId->GetTuple1(c) < 0;

  const std::vector<vtkIdType> smallest = tail(area, false), thinnest = tail(aspect, true);
  const std::vector<vtkIdType> worst = tail(jacobian, false);
  // The run's ε from its stats.json ("epsilon": 0.05); an excuse keyed "file@0.05" holds there.
  std::string epsilon;
  {
    std::ifstream stats(std::string(argv[2]) + "/stats.json");
    const std::string text{ std::istreambuf_iterator<char>(stats),
      std::istreambuf_iterator<char>() };
    const size_t key = text.find("\"epsilon\":");
    if (key == std::string::npos)
    {
      std::printf("FAILED: %s/stats.json has no \"epsilon\"\n", argv[2]);
      return 1;
    }
    char number[32];
    std::snprintf(number, sizeof number, "%g", std::strtod(text.c_str() + key + 10, nullptr));
    epsilon = number;
  }
  std::map<std::string, std::string> limits;
  for (const std::string& key : { file, file + "@" + epsilon })
    if (const auto found = knownLayoutLimits().find(key); found != knownLayoutLimits().end())
      limits.insert(found->second.begin(), found->second.end());
  std::printf("[bounds] %s at epsilon %s\n", file.c_str(), epsilon.c_str());
  int failures = 0;
  const auto check = [&](const std::string& bound,
                       bool met,
                       const std::string& figures,
                       const std::vector<vtkIdType>& offending)
  {
    const bool excused = limits.count(bound) > 0;
    std::string where;
    bool tapered = false, shortChord = false, keptFaces = false, singleRows = false;
    if (!offending.empty())
    {
      const int p = majorityPatch(offending, patchId);
      char text[160];
      if (p < 0)
        std::snprintf(text, sizeof text, "faces kept at the input's resolution (PatchId -1)");
      else
        std::snprintf(text,
          sizeof text,
          "patch %d, chord taper %.3g, shorter chord %.2g h",
          p,
          taper->GetTuple1(p),
          shortest->GetTuple1(p));
      where = text;
      keptFaces = p < 0;
      int inRows = 0;
      for (const vtkIdType c : offending)
      {
        const int q = static_cast<int>(patchId->GetTuple1(c));
        inRows += q >= 0 && shortest->GetTuple1(q) > 0 && shortest->GetTuple1(q) < 1.25;
      }
      singleRows = 2 * inRows >= static_cast<int>(offending.size());
      tapered = p >= 0 && taper->GetTuple1(p) >= 4.0;
      shortChord = p >= 0 && shortest->GetTuple1(p) > 0 && shortest->GetTuple1(p) < 0.5;
    }
    std::printf("[bounds] %s %s: %s %s%s%s\n",
      file.c_str(),
      bound.c_str(),
      figures.c_str(),
      met         ? "met"
        : excused ? "MISSED, excused"
                  : "MISSED",
      where.empty() || met ? "" : ": mostly in ",
      met ? "" : where.c_str());
    if (met)
    {
      if (excused)
        std::printf("[bounds]   (excuse no longer needed on this run's layout)\n");
      return;
    }
    if (!excused)
    {
      ++failures;
      return;
    }
    const std::string& cause = limits.at(bound);
    bool holds = false;
    if (cause == "taper")
      holds = tapered || (bound == "area" && shortChord);
    else if (cause == "kept")
      holds = keptFaces;
    else if (cause == "passed")
      holds = kept > 0 && std::abs(faces - kept - target) <= 0.25 * target;
    else if (cause == "rows")
      holds = singleRows;
    else if (cause == "curve")
    {
      std::vector<vtkIdType> extremes = smallest;
      const std::vector<vtkIdType> largest = tail(area, true);
      extremes.insert(extremes.end(), largest.begin(), largest.end());
      double bounds[6];
      input->GetOutput()->GetBounds(bounds);
      const double diagonal =
        std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]);
      const int along =
        cellsTouching(out, extremes, sharpEdgeEnds(input->GetOutput()), 1e-4 * diagonal);
      std::printf("[bounds]   %d of the %zu smallest and largest touch a sharp edge\n",
        along,
        extremes.size());
      holds = bound == "area" && 2 * along >= static_cast<int>(extremes.size());
    }
    else if (cause == "fold")
    {
      const std::vector<std::array<double, 3>> folds = cellCentres(input->GetOutput(), true);
      const double near = meanEdgeLength(input->GetOutput());
      int onFolds = 0, inverted = 0;
      for (const auto& c : cellCentres(out, true))
      {
        ++inverted;
        bool on = false;
        for (const auto& f : folds)
          on = on || std::hypot(c[0] - f[0], c[1] - f[1], c[2] - f[2]) <= near;
        onFolds += on;
      }
      std::printf("[bounds]   %d of the %d inverted elements lie on the input's %zu folded faces\n",
        onFolds,
        inverted,
        folds.size());
      holds = bound == "inverted" && inverted > 0 && onFolds == inverted;
    }
    else if (cause == "coarse")
      holds = std::abs(faces - double(inputFaces)) <= 0.1 * double(inputFaces) &&
        target < 0.75 * double(inputFaces);
    std::printf("[bounds]   excused by its layout (%s): cause %s\n",
      cause.c_str(),
      holds ? "measured" : "NOT FOUND");
    failures += !holds;
  };
  char text[200];
  std::snprintf(text, sizeof text, "%.3f %% (input %.3f %% + 0.2 %%)", 100 * poorOut, 100 * poorIn);
  check("poor", poorOut <= poorIn + 0.002, text, worst);
  std::snprintf(text, sizeof text, "%.0f (input %.0f)", invertedOut, invertedIn);
  check("inverted", invertedOut == 0 || invertedOut <= invertedIn, text, { worst.front() });
  std::snprintf(text, sizeof text, "area p99/p1 %.3g (bound %.3g)", spread(""), areaBound);
  check("area", spread("") <= areaBound, text, smallest);
  std::snprintf(text,
    sizeof text,
    "aspect p99 %.3g (bound %.3g)",
    field(fields, "AspectRatioElementStatistics", 3),
    aspectBound);
  check("aspect", field(fields, "AspectRatioElementStatistics", 3) <= aspectBound, text, thinnest);
  std::snprintf(text,
    sizeof text,
    "%.0f faces, target %.0f (%+.0f %%), %.0f kept at the input's resolution",
    faces,
    target,
    100 * (faces - target) / target,
    kept);
  check("faces", std::abs(faces - target) <= 0.25 * target, text, {});
  std::printf("%s: %s\n", failures ? "FAILED" : "PASSED", file.c_str());
  return failures ? 1 : 0;
}
