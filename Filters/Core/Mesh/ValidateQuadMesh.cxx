#include "Mesh/ValidateQuadMesh.h"

#include "Common/UnionFind.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>
#include <tuple>
#include <utility>

namespace ql
{

namespace
{
constexpr int numberOfProblemKinds = static_cast<int>(ProblemKind::NonFiniteCoordinate) + 1;

/// A polygon side, keyed by its undirected edge. 16 bytes (was 24 with both corner slots: 32 MB
/// of the validation's peak at 1 M quads, issue 12): the slots follow from the side's index in
/// its face and the face's first slot (cornerSlot).
struct SideUse
{
  int low, high; ///< point ids, low < high
  int face;
  int sideAndDirection; ///< 2 · (index i of the side, from corner i to i + 1) + (runs low -> high)
  bool forward() const { return (sideAndDirection & 1) != 0; }
  int side() const { return sideAndDirection >> 1; }
  bool operator<(const SideUse& o) const
  {
    return std::make_tuple(low, high, face, forward()) <
      std::make_tuple(o.low, o.high, o.face, o.forward());
  }
};

/// Corner slots (running over the usable faces' corners, face by face) of a side's two ends:
/// the one at its low point and the one at its high point.
std::pair<int, int> cornerSlots(const SideUse& s,
  const PolygonMesh& mesh,
  const std::vector<int>& firstSlot)
{
  const int size = static_cast<int>(mesh.polygons[s.face].size());
  const int from = firstSlot[s.face] + s.side(), to = firstSlot[s.face] + (s.side() + 1) % size;
  return s.forward() ? std::make_pair(from, to) : std::make_pair(to, from);
}

class ReportBuilder
{
public:
  ReportBuilder(ValidationReport& report, int maximumPerKind)
    : report_(report)
    , maximumPerKind_(maximumPerKind)
  {
    report_.problemCounts.assign(numberOfProblemKinds, 0);
  }

  void add(ProblemKind kind, ElementKind element, int id, int otherId, const std::string& message)
  {
    if (report_.problemCounts[static_cast<int>(kind)]++ < maximumPerKind_)
      report_.problems.push_back({ kind, element, id, otherId, message });
  }

private:
  ValidationReport& report_;
  int maximumPerKind_;
};

std::string edgeName(int a, int b)
{
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

double squaredBoundingBoxDiagonal(const PolygonMesh& mesh)
{
  Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
  for (const Vec3& p : mesh.points)
    if (p.allFinite())
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  return (lo.array() <= hi.array()).all() ? (hi - lo).squaredNorm() : 0.0;
}

// The steps of validateQuadMesh, in the order it runs them. Each appends what it finds to the
// report; later steps use only faces the earlier ones found usable.

/// Points: finite coordinates. Returns finite[p].
std::vector<char> checkPoints(const PolygonMesh& mesh, ReportBuilder& problems)
{
  std::vector<char> finite(mesh.points.size(), 1);
  for (size_t p = 0; p < mesh.points.size(); ++p)
    if (!mesh.points[p].allFinite())
    {
      finite[p] = 0;
      std::ostringstream out;
      out << "point " << p << " has a non-finite coordinate (" << mesh.points[p].x() << ", "
          << mesh.points[p].y() << ", " << mesh.points[p].z() << ")";
      problems.add(
        ProblemKind::NonFiniteCoordinate, ElementKind::Point, static_cast<int>(p), -1, out.str());
    }
  return finite;
}

/// What the face-by-face check leaves for the later steps.
struct FaceScan
{
  std::vector<int> uses;    ///< per point, how many face corners use it
  std::vector<char> usable; ///< per face: ids valid and distinct, so it may take part in edges
};

/// Checks one face's size and point ids. Returns false when the face cannot take part in edges.
bool checkFaceIds(const PolygonMesh& mesh,
  int f,
  std::vector<int>& uses,
  ValidationReport& report,
  ReportBuilder& problems)
{
  const std::vector<int>& polygon = mesh.polygons[f];
  const int size = static_cast<int>(polygon.size());
  const int numberOfPoints = static_cast<int>(mesh.points.size());
  // Named only when a problem is found (a string per face showed at 1 M quads).
  const auto face = [f] { return "face " + std::to_string(f); };
  if (size != 4)
  {
    report.faceValidity[f] |= FaceIsNotQuad;
    problems.add(ProblemKind::NonQuadFace,
      ElementKind::Face,
      f,
      size,
      face() + " has " + std::to_string(size) + " corners, expected 4");
  }
  bool idsInRange = size >= 3;
  for (int id : polygon)
    if (id < 0 || id >= numberOfPoints)
    {
      idsInRange = false;
      report.faceValidity[f] |= FaceHasPointOutOfRange;
      problems.add(ProblemKind::PointIdOutOfRange,
        ElementKind::Face,
        f,
        id,
        face() + " uses point id " + std::to_string(id) + ", but there are " +
          std::to_string(numberOfPoints) + " points");
    }
    else
      ++uses[id];
  if (!idsInRange)
    return false;
  // A repeated id, found without a heap copy for the usual small polygon (one per face showed in
  // the profile at 1 M quads).
  int small[8];
  std::vector<int> large;
  int* const first =
    size <= 8 ? small : (large.assign(polygon.begin(), polygon.end()), large.data());
  if (size <= 8)
    std::copy(polygon.begin(), polygon.end(), small);
  std::sort(first, first + size);
  const int* const repeat = std::adjacent_find(first, first + size);
  if (repeat == first + size)
    return true;
  report.faceValidity[f] |= FaceRepeatsVertex | FaceIsDegenerate;
  problems.add(ProblemKind::RepeatedVertex,
    ElementKind::Face,
    f,
    *repeat,
    face() + " lists point " + std::to_string(*repeat) + " twice");
  return false;
}

/// Marks a face of (almost) zero area, or one with a non-finite corner.
void checkFaceArea(const PolygonMesh& mesh,
  int f,
  const std::vector<char>& finite,
  double areaTolerance,
  ValidationReport& report,
  ReportBuilder& problems)
{
  const std::vector<int>& polygon = mesh.polygons[f];
  const int size = static_cast<int>(polygon.size());
  bool allFinite = true;
  Vec3 vectorArea = Vec3::Zero(); // Newell's formula: exact for planar, robust for bent quads
  for (int i = 0; i < size; ++i)
  {
    const int a = polygon[i], b = polygon[(i + 1) % size];
    allFinite = allFinite && finite[a];
    vectorArea += mesh.points[a].cross(mesh.points[b]);
  }
  if (!allFinite)
    report.faceValidity[f] |= FaceHasNonFinitePoint;
  else if (0.5 * vectorArea.norm() <= areaTolerance)
  {
    report.faceValidity[f] |= FaceIsDegenerate;
    problems.add(ProblemKind::DegenerateFace,
      ElementKind::Face,
      f,
      -1,
      "face " + std::to_string(f) + " has zero area (degenerate)");
  }
}

/// Faces one by one: size, ids, repeats, area.
FaceScan checkFaces(const PolygonMesh& mesh,
  const std::vector<char>& finite,
  const ValidationOptions& options,
  ValidationReport& report,
  ReportBuilder& problems)
{
  const double areaTolerance =
    options.degenerateAreaTolerance * std::max(squaredBoundingBoxDiagonal(mesh), 1e-300);
  FaceScan scan;
  scan.uses.assign(mesh.points.size(), 0);
  scan.usable.assign(mesh.polygons.size(), 1);
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
  {
    scan.usable[f] = checkFaceIds(mesh, f, scan.uses, report, problems);
    if (scan.usable[f])
      checkFaceArea(mesh, f, finite, areaTolerance, report, problems);
  }
  return scan;
}

void reportUnusedPoints(const std::vector<int>& uses, ReportBuilder& problems)
{
  for (int p = 0; p < static_cast<int>(uses.size()); ++p)
    if (uses[p] == 0)
      problems.add(ProblemKind::UnusedPoint,
        ElementKind::Point,
        p,
        -1,
        "point " + std::to_string(p) + " is used by no face");
}

/// What the edge check leaves for the fan and orientation steps.
/// Per face, its neighbours across manifold edges and whether both traverse the edge the same
/// way, in one flat array (compressed rows): a vector per face cost a few allocations per face,
/// the validation's largest cost at a million quads (issue 12).
struct FaceNeighbours
{
  using Item = std::pair<int, bool>;
  struct Range
  {
    const Item* first;
    const Item* last;
    const Item* begin() const { return first; }
    const Item* end() const { return last; }
  };
  std::vector<int> offsets{ 0 }; ///< face f's items are items[offsets[f] .. offsets[f + 1])
  std::vector<Item> items;

  size_t size() const { return offsets.size() - 1; }
  Range operator[](int f) const
  {
    return { items.data() + offsets[f], items.data() + offsets[f + 1] };
  }
  /// From manifold edges (face, face, same direction), each listed in both faces in edge order.
  static FaceNeighbours fromEdges(int numberOfFaces,
    const std::vector<std::tuple<int, int, bool>>& edges)
  {
    FaceNeighbours n;
    n.offsets.assign(numberOfFaces + 1, 0);
    for (const auto& [f, g, same] : edges)
    {
      ++n.offsets[f + 1];
      ++n.offsets[g + 1];
    }
    for (int f = 0; f < numberOfFaces; ++f)
      n.offsets[f + 1] += n.offsets[f];
    n.items.resize(n.offsets.back());
    std::vector<int> next(n.offsets.begin(), n.offsets.end() - 1);
    for (const auto& [f, g, same] : edges)
    {
      n.items[next[f]++] = { g, same };
      n.items[next[g]++] = { f, same };
    }
    return n;
  }
};

struct EdgeScan
{
  FaceNeighbours neighbours;
  /// The usable corners grouped by point: point p's corner slots (see sortedSides) are
  /// slotsByPoint[pointStart[p] .. pointStart[p + 1]), faces ascending. Slots, not (point, face)
  /// pairs and no slot-to-pair map: 8 bytes a corner less (34 MB at 1 M quads, issue 12).
  std::vector<int> pointStart, slotsByPoint;
  std::vector<int> firstSlot; ///< per face: its first corner slot, -1 for an unusable face
  UnionFind fans{ 0 };        ///< over corner slots: corners joined across manifold edges
};

/// The sides of the usable faces, sorted so that the uses of one edge are adjacent. Corner slots
/// number the usable faces' corners face by face, in the order of sortedCorners' input.
/// A counting sort on the low point, then each point's few sides sorted in place: the order of
/// std::sort (the keys are distinct: a usable face has distinct points, so distinct sides) in
/// linear time; std::sort of the whole list was the validation's largest cost at 1 M quads.
std::vector<SideUse> sortedSides(const PolygonMesh& mesh,
  const std::vector<char>& usable,
  std::vector<int>& firstSlot)
{
  const int numberOfFaces = static_cast<int>(mesh.polygons.size());
  std::vector<int> start(mesh.points.size() + 1, 0);
  for (int f = 0; f < numberOfFaces; ++f)
  {
    if (!usable[f])
      continue;
    const std::vector<int>& polygon = mesh.polygons[f];
    const int size = static_cast<int>(polygon.size());
    for (int i = 0; i < size; ++i)
      ++start[std::min(polygon[i], polygon[(i + 1) % size]) + 1];
  }
  for (size_t p = 1; p < start.size(); ++p)
    start[p] += start[p - 1];
  std::vector<SideUse> sides(start.back());
  firstSlot.assign(numberOfFaces, -1);
  int slot = 0;
  for (int f = 0; f < numberOfFaces; ++f)
  {
    if (!usable[f])
      continue;
    const std::vector<int>& polygon = mesh.polygons[f];
    const int size = static_cast<int>(polygon.size());
    firstSlot[f] = slot;
    for (int i = 0; i < size; ++i)
    {
      const int a = polygon[i], b = polygon[(i + 1) % size];
      sides[start[std::min(a, b)]++] = { std::min(a, b), std::max(a, b), f, 2 * i + (a < b) };
    }
    slot += size;
  }
  // start[p] is now the end of point p's bucket, which begins at start[p - 1] (0 for p = 0).
  for (size_t p = 0; p + 1 < start.size(); ++p)
  {
    const int first = p == 0 ? 0 : start[p - 1], last = start[p];
    // Insertion sort: a bucket holds a few sides. Indices, not pointers: `first + 1` of an empty
    // bucket would point past the end (or off a null data() when no face is usable: UB).
    for (int s = first + 1; s < last; ++s)
      for (int t = s; t > first && sides[t] < sides[t - 1]; --t)
        std::swap(sides[t], sides[t - 1]);
  }
  return sides;
}

/// The usable corners' slots grouped by point (EdgeScan::pointStart, slotsByPoint) by a counting
/// sort over the points: faces are visited in order, so each point's faces come out ascending.
void cornersByPoint(const PolygonMesh& mesh, const std::vector<char>& usable, EdgeScan& scan)
{
  std::vector<int>& start = scan.pointStart;
  start.assign(mesh.points.size() + 1, 0);
  int slots = 0;
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
    if (usable[f])
      for (int id : mesh.polygons[f])
      {
        ++start[id + 1];
        ++slots;
      }
  for (size_t p = 1; p < start.size(); ++p)
    start[p] += start[p - 1];
  scan.slotsByPoint.resize(slots);
  std::vector<int> next(start.begin(), start.end() - 1);
  int slot = 0;
  for (int f = 0; f < static_cast<int>(mesh.polygons.size()); ++f)
    if (usable[f])
      for (int id : mesh.polygons[f])
        scan.slotsByPoint[next[id]++] = slot++;
}

/// Reports an edge used by more than two faces.
void reportNonManifoldEdge(const SideUse* first,
  const SideUse* last,
  ValidationReport& report,
  ReportBuilder& problems)
{
  std::string faces;
  for (const SideUse* s = first; s != last; ++s)
  {
    report.faceValidity[s->face] |= FaceHasNonManifoldEdge;
    faces += (s == first ? "" : ", ") + std::to_string(s->face);
  }
  problems.add(ProblemKind::NonManifoldEdge,
    ElementKind::Edge,
    first->low,
    first->high,
    edgeName(first->low, first->high) + " is shared by " + std::to_string(last - first) +
      " faces (" + faces + ")");
}

/// Edges: manifoldness, orientation, and the connected components of faces.
EdgeScan checkEdges(const PolygonMesh& mesh,
  const std::vector<char>& usable,
  ValidationReport& report,
  ReportBuilder& problems,
  const ProgressCallback& progress)
{
  // The validation's longest step: progress between its parts, as [0.3, 0.7] of the whole.
  const int numberOfFaces = static_cast<int>(mesh.polygons.size());
  EdgeScan scan;
  std::vector<int>& firstSlot = scan.firstSlot;
  std::vector<SideUse> sides = sortedSides(mesh, usable, firstSlot);
  reportProgress(progress, 0.4);
  std::vector<std::tuple<int, int, bool>> manifoldEdges;
  manifoldEdges.reserve(sides.size() / 2);
  cornersByPoint(mesh, usable, scan);
  reportProgress(progress, 0.5);
  scan.fans = UnionFind(static_cast<int>(scan.slotsByPoint.size()));
  UnionFind components(numberOfFaces);
  for (size_t k = 0; k < sides.size();)
  {
    size_t end = k + 1;
    while (end < sides.size() && sides[end].low == sides[k].low && sides[end].high == sides[k].high)
      ++end;
    for (size_t j = k + 1; j < end; ++j)
      components.unite(sides[k].face, sides[j].face);
    if (end - k > 2)
      reportNonManifoldEdge(&sides[k], &sides[0] + end, report, problems);
    else if (end - k == 2)
    {
      const SideUse& s = sides[k];
      const SideUse& t = sides[k + 1];
      const int a = s.low, b = s.high;
      const auto [sLow, sHigh] = cornerSlots(s, mesh, firstSlot);
      const auto [tLow, tHigh] = cornerSlots(t, mesh, firstSlot);
      scan.fans.unite(sLow, tLow);
      scan.fans.unite(sHigh, tHigh);
      const bool sameDirection = s.forward() == t.forward();
      manifoldEdges.emplace_back(s.face, t.face, sameDirection);
      if (sameDirection)
      {
        report.faceValidity[s.face] |= FaceIsInconsistentlyOriented;
        report.faceValidity[t.face] |= FaceIsInconsistentlyOriented;
        problems.add(ProblemKind::InconsistentOrientation,
          ElementKind::Edge,
          a,
          b,
          edgeName(a, b) + ": faces " + std::to_string(s.face) + " and " + std::to_string(t.face) +
            " traverse it in the same direction (inconsistent orientation)");
      }
    }
    k = end;
  }
  reportProgress(progress, 0.6);
  std::vector<SideUse>().swap(sides); // not needed any more: lower the peak
  scan.neighbours = FaceNeighbours::fromEdges(numberOfFaces, manifoldEdges);
  reportProgress(progress, 0.65);
  std::vector<int> componentOfFace;
  report.connectedComponents = components.label(componentOfFace);
  for (int f = 0; f < numberOfFaces; ++f)
    if (!usable[f])
      --report.connectedComponents; // a face that takes part in no edge is no component
  report.connectedComponents = std::max(report.connectedComponents, 0);
  return scan;
}

/// Fans: a manifold point has one fan of faces.
void checkFans(const PolygonMesh& mesh,
  EdgeScan& scan,
  ValidationReport& report,
  ReportBuilder& problems)
{
  std::vector<int> roots; // reused: one vector per point was a million allocations
  std::vector<int> faceOfSlot;
  const std::vector<int>& slots = scan.slotsByPoint;
  for (int p = 0; p + 1 < static_cast<int>(scan.pointStart.size()); ++p)
  {
    const int first = scan.pointStart[p], end = scan.pointStart[p + 1];
    if (first == end)
      continue;
    roots.clear();
    for (int j = first; j < end; ++j)
      roots.push_back(scan.fans.find(slots[j]));
    std::sort(roots.begin(), roots.end());
    const int fanCount = static_cast<int>(std::unique(roots.begin(), roots.end()) - roots.begin());
    if (fanCount > 1)
    {
      if (faceOfSlot.empty()) // a bad mesh only: the faces of the slots, once
      {
        faceOfSlot.resize(slots.size());
        for (int f = 0; f < static_cast<int>(scan.firstSlot.size()); ++f)
          if (scan.firstSlot[f] >= 0)
            for (size_t k = 0; k < mesh.polygons[f].size(); ++k)
              faceOfSlot[scan.firstSlot[f] + k] = f;
      }
      for (int j = first; j < end; ++j)
        report.faceValidity[faceOfSlot[slots[j]]] |= FaceHasNonManifoldVertex;
      problems.add(ProblemKind::NonManifoldVertex,
        ElementKind::Point,
        p,
        fanCount,
        "point " + std::to_string(p) + " is non-manifold: its faces form " +
          std::to_string(fanCount) + " separate fans");
    }
  }
}

/// Orientation: propagates from the lowest face id of each component (breadth first, so the
/// result is deterministic); a contradiction means the component is not orientable. Returns
/// flip[f]: 1 when face f must be reversed to agree with its component's seed.
std::vector<int> orientComponents(const FaceNeighbours& neighbours,
  const std::vector<char>& usable,
  ReportBuilder& problems)
{
  const int numberOfFaces = static_cast<int>(neighbours.size());
  std::vector<int> flip(numberOfFaces, -1);
  for (int seed = 0; seed < numberOfFaces; ++seed)
  {
    if (flip[seed] >= 0 || !usable[seed])
      continue;
    flip[seed] = 0;
    bool orientable = true;
    std::deque<int> queue{ seed };
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop_front();
      for (const auto& [g, sameDirection] : neighbours[f])
      {
        const int wanted = flip[f] ^ (sameDirection ? 1 : 0);
        if (flip[g] < 0)
        {
          flip[g] = wanted;
          queue.push_back(g);
        }
        else if (flip[g] != wanted)
          orientable = false;
      }
    }
    if (!orientable)
      problems.add(ProblemKind::NonOrientable,
        ElementKind::Face,
        seed,
        -1,
        "the component containing face " + std::to_string(seed) +
          " is not orientable (Möbius-like): no consistent orientation exists");
  }
  return flip;
}

void applyFlips(const std::vector<int>& flip, ValidationReport& report)
{
  for (size_t f = 0; f < flip.size(); ++f)
    if (flip[f] == 1)
    {
      std::reverse(report.repaired.polygons[f].begin(), report.repaired.polygons[f].end());
      ++report.flippedFaces;
    }
}

/// Removes the points no face uses from `report.repaired`, renumbering the rest.
void dropUnusedPoints(const PolygonMesh& mesh,
  const std::vector<int>& uses,
  ValidationReport& report)
{
  const int numberOfPoints = static_cast<int>(mesh.points.size());
  std::vector<int> newId(numberOfPoints, -1);
  report.repairedToInputPoint.clear();
  report.repaired.points.clear();
  for (int p = 0; p < numberOfPoints; ++p)
    if (uses[p] > 0)
    {
      newId[p] = static_cast<int>(report.repaired.points.size());
      report.repaired.points.push_back(mesh.points[p]);
      report.repairedToInputPoint.push_back(p);
    }
  for (auto& polygon : report.repaired.polygons)
    for (int& id : polygon)
      id = newId[id];
  report.droppedPoints = numberOfPoints - static_cast<int>(report.repaired.points.size());
}

/// Harmless findings last, so that the first lines of a summary say why a mesh is invalid.
void putHarmlessFindingsLast(ValidationReport& report)
{
  std::stable_partition(report.problems.begin(),
    report.problems.end(),
    [&](const ValidationProblem& p)
    {
      return p.kind != ProblemKind::UnusedPoint &&
        (p.kind != ProblemKind::DegenerateFace || report.degenerateFacesAreErrors);
    });
}
} // namespace

//------------------------------------------------------------------------------
const char* problemKindName(ProblemKind kind)
{
  switch (kind)
  {
    case ProblemKind::EmptyMesh:
      return "empty mesh";
    case ProblemKind::NonQuadFace:
      return "non-quad face";
    case ProblemKind::PointIdOutOfRange:
      return "point id out of range";
    case ProblemKind::RepeatedVertex:
      return "repeated vertex in a face";
    case ProblemKind::DegenerateFace:
      return "degenerate face";
    case ProblemKind::NonManifoldEdge:
      return "non-manifold edge";
    case ProblemKind::NonManifoldVertex:
      return "non-manifold vertex";
    case ProblemKind::InconsistentOrientation:
      return "inconsistent orientation";
    case ProblemKind::NonOrientable:
      return "non-orientable component";
    case ProblemKind::UnusedPoint:
      return "unused point";
    case ProblemKind::NonFiniteCoordinate:
      return "non-finite coordinate";
  }
  return "unknown problem";
}

//------------------------------------------------------------------------------
bool ValidationReport::isValid() const
{
  for (int k = 0; k < numberOfProblemKinds; ++k)
  {
    const auto kind = static_cast<ProblemKind>(k);
    if (kind == ProblemKind::UnusedPoint)
      continue; // harmless: an unused point has valence 0 and is never singular
    if (kind == ProblemKind::DegenerateFace && !degenerateFacesAreErrors)
      continue; // harmless for the combinatorial method
    if (kind == ProblemKind::InconsistentOrientation && flippedFaces > 0 &&
      count(ProblemKind::NonOrientable) == 0)
      continue; // repaired
    if (problemCounts[k] > 0)
      return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string ValidationReport::summary(int maximumLines) const
{
  std::ostringstream out;
  int shown = 0;
  for (const ValidationProblem& p : problems)
  {
    if (shown == maximumLines)
      break;
    out << (shown++ == 0 ? "  " : "\n  ") << p.message;
  }
  const int total = std::accumulate(problemCounts.begin(), problemCounts.end(), 0);
  if (total > shown)
    out << "\n  ... (" << total - shown << " more)";
  return out.str();
}

//------------------------------------------------------------------------------
ValidationReport validateQuadMesh(const PolygonMesh& mesh, const ValidationOptions& options)
{
  ValidationReport report;
  ReportBuilder problems(report, options.maximumProblemsPerKind);
  report.faceValidity.assign(mesh.polygons.size(), 0);
  report.degenerateFacesAreErrors = options.degenerateFacesAreErrors;
  // A copy of the input only when a repair may change it (80 MB at 1 M quads otherwise).
  if (options.repairOrientation || options.dropUnusedPoints)
    report.repaired = mesh;
  if (mesh.points.empty() || mesh.polygons.empty())
  {
    problems.add(ProblemKind::EmptyMesh,
      ElementKind::Mesh,
      -1,
      -1,
      "the mesh is empty (" + std::to_string(mesh.points.size()) + " points, " +
        std::to_string(mesh.polygons.size()) + " faces)");
    return report;
  }
  // Between the steps (each well under 0.5 s at 1 M quads): progress, and a stop when asked.
  reportProgress(options.progress, 0.0);
  const std::vector<char> finite = checkPoints(mesh, problems);
  reportProgress(options.progress, 0.1);
  const FaceScan faces = checkFaces(mesh, finite, options, report, problems);
  reportUnusedPoints(faces.uses, problems);
  reportProgress(options.progress, 0.3);
  EdgeScan edges = checkEdges(mesh, faces.usable, report, problems, options.progress);
  reportProgress(options.progress, 0.7);
  checkFans(mesh, edges, report, problems);
  reportProgress(options.progress, 0.8);
  const std::vector<int> flip = orientComponents(edges.neighbours, faces.usable, problems);
  reportProgress(options.progress, 0.9);
  if (options.repairOrientation && report.count(ProblemKind::NonOrientable) == 0)
    applyFlips(flip, report);
  report.repairedToInputPoint.resize(mesh.points.size());
  std::iota(report.repairedToInputPoint.begin(), report.repairedToInputPoint.end(), 0);
  if (options.dropUnusedPoints && report.count(ProblemKind::UnusedPoint) > 0 &&
    report.count(ProblemKind::PointIdOutOfRange) == 0)
    dropUnusedPoints(mesh, faces.uses, report);
  putHarmlessFindingsLast(report);
  return report;
}

//------------------------------------------------------------------------------
QuadMesh toQuadMesh(const PolygonMesh& mesh)
{
  const ValidationReport report = validateQuadMesh(mesh);
  if (!report.isValid())
    throw InvalidMeshError(report.summary());
  std::vector<std::array<Vertex, 4>> faces(mesh.polygons.size());
  for (size_t f = 0; f < faces.size(); ++f)
    std::copy(mesh.polygons[f].begin(), mesh.polygons[f].end(), faces[f].begin());
  return QuadMesh(static_cast<int>(mesh.points.size()), std::move(faces));
}

} // namespace ql
