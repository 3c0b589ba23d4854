#include "Mesh/ValidateQuadMesh.h"

#include "Common/UnionFind.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace ql
{

namespace
{
constexpr int numberOfProblemKinds = static_cast<int>(ProblemKind::NonFiniteCoordinate) + 1;

/// A polygon side, keyed by its undirected edge.
struct SideUse
{
  int low, high; ///< point ids, low < high
  int face;
  bool forward; ///< runs low -> high in the face
  bool operator<(const SideUse& o) const
  {
    return std::tie(low, high, face, forward) < std::tie(o.low, o.high, o.face, o.forward);
  }
};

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
  int lines = 0;
  for (const ValidationProblem& p : problems)
  {
    if (p.kind == ProblemKind::UnusedPoint)
      continue;
    if (lines++ == maximumLines)
    {
      out << "...\n";
      break;
    }
    out << p.message << "\n";
  }
  bool first = true;
  for (int k = 0; k < numberOfProblemKinds; ++k)
  {
    if (problemCounts[k] == 0)
      continue;
    out << (first ? "totals: " : ", ") << problemCounts[k] << " "
        << problemKindName(static_cast<ProblemKind>(k));
    first = false;
  }
  return out.str();
}

//------------------------------------------------------------------------------
ValidationReport validateQuadMesh(const PolygonMesh& mesh, const ValidationOptions& options)
{
  ValidationReport report;
  ReportBuilder problems(report, options.maximumProblemsPerKind);
  const int numberOfPoints = static_cast<int>(mesh.points.size());
  const int numberOfFaces = static_cast<int>(mesh.polygons.size());
  report.faceValidity.assign(numberOfFaces, 0);
  report.degenerateFacesAreErrors = options.degenerateFacesAreErrors;
  report.repaired = mesh;

  if (numberOfPoints == 0 || numberOfFaces == 0)
  {
    problems.add(ProblemKind::EmptyMesh,
      ElementKind::Mesh,
      -1,
      -1,
      "the mesh is empty (" + std::to_string(numberOfPoints) + " points, " +
        std::to_string(numberOfFaces) + " faces)");
    return report;
  }

  // --- Points: finite coordinates, use counts.
  std::vector<char> finite(numberOfPoints, 1);
  for (int p = 0; p < numberOfPoints; ++p)
    if (!mesh.points[p].allFinite())
    {
      finite[p] = 0;
      std::ostringstream out;
      out << "point " << p << " has a non-finite coordinate (" << mesh.points[p].x() << ", "
          << mesh.points[p].y() << ", " << mesh.points[p].z() << ")";
      problems.add(ProblemKind::NonFiniteCoordinate, ElementKind::Point, p, -1, out.str());
    }

  // --- Faces one by one: size, ids, repeats, area.
  const double areaTolerance =
    options.degenerateAreaTolerance * std::max(squaredBoundingBoxDiagonal(mesh), 1e-300);
  std::vector<int> uses(numberOfPoints, 0);
  std::vector<char> usable(numberOfFaces, 1); // ids valid and distinct: may take part in edges
  for (int f = 0; f < numberOfFaces; ++f)
  {
    const std::vector<int>& polygon = mesh.polygons[f];
    const int size = static_cast<int>(polygon.size());
    const std::string face = "face " + std::to_string(f);
    if (size != 4)
    {
      report.faceValidity[f] |= FaceIsNotQuad;
      problems.add(ProblemKind::NonQuadFace,
        ElementKind::Face,
        f,
        size,
        face + " has " + std::to_string(size) + " corners, expected 4");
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
          face + " uses point id " + std::to_string(id) + ", but there are " +
            std::to_string(numberOfPoints) + " points");
      }
      else
        ++uses[id];
    if (!idsInRange)
    {
      usable[f] = 0;
      continue;
    }
    std::vector<int> sorted = polygon;
    std::sort(sorted.begin(), sorted.end());
    const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
    if (repeat != sorted.end())
    {
      usable[f] = 0;
      report.faceValidity[f] |= FaceRepeatsVertex | FaceIsDegenerate;
      problems.add(ProblemKind::RepeatedVertex,
        ElementKind::Face,
        f,
        *repeat,
        face + " lists point " + std::to_string(*repeat) + " twice");
      continue;
    }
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
        face + " has zero area (degenerate)");
    }
  }
  for (int p = 0; p < numberOfPoints; ++p)
    if (uses[p] == 0)
      problems.add(ProblemKind::UnusedPoint,
        ElementKind::Point,
        p,
        -1,
        "point " + std::to_string(p) + " is used by no face");

  // --- Edges: manifoldness and orientation.
  std::vector<SideUse> sides;
  for (int f = 0; f < numberOfFaces; ++f)
  {
    if (!usable[f])
      continue;
    const std::vector<int>& polygon = mesh.polygons[f];
    const int size = static_cast<int>(polygon.size());
    for (int i = 0; i < size; ++i)
    {
      const int a = polygon[i], b = polygon[(i + 1) % size];
      sides.push_back({ std::min(a, b), std::max(a, b), f, a < b });
    }
  }
  std::sort(sides.begin(), sides.end());
  std::vector<std::vector<std::pair<int, bool>>> neighbours(numberOfFaces); // (face, same dir)
  // corner (point, face) union-find for the fans around each point
  std::vector<std::pair<int, int>> cornerKeys;
  for (int f = 0; f < numberOfFaces; ++f)
    if (usable[f])
      for (int id : mesh.polygons[f])
        cornerKeys.emplace_back(id, f);
  std::sort(cornerKeys.begin(), cornerKeys.end());
  const auto cornerIndex = [&](int point, int face)
  {
    return static_cast<int>(
      std::lower_bound(cornerKeys.begin(), cornerKeys.end(), std::make_pair(point, face)) -
      cornerKeys.begin());
  };
  UnionFind fans(static_cast<int>(cornerKeys.size()));
  UnionFind components(numberOfFaces);
  for (size_t k = 0; k < sides.size();)
  {
    size_t end = k + 1;
    while (end < sides.size() && sides[end].low == sides[k].low && sides[end].high == sides[k].high)
      ++end;
    const int a = sides[k].low, b = sides[k].high;
    const int count = static_cast<int>(end - k);
    for (size_t j = k + 1; j < end; ++j)
      components.unite(sides[k].face, sides[j].face);
    if (count > 2)
    {
      std::string faces;
      for (size_t j = k; j < end; ++j)
      {
        report.faceValidity[sides[j].face] |= FaceHasNonManifoldEdge;
        faces += (j == k ? "" : ", ") + std::to_string(sides[j].face);
      }
      problems.add(ProblemKind::NonManifoldEdge,
        ElementKind::Edge,
        a,
        b,
        edgeName(a, b) + " is shared by " + std::to_string(count) + " faces (" + faces + ")");
    }
    else if (count == 2)
    {
      const SideUse& s = sides[k];
      const SideUse& t = sides[k + 1];
      fans.unite(cornerIndex(a, s.face), cornerIndex(a, t.face));
      fans.unite(cornerIndex(b, s.face), cornerIndex(b, t.face));
      const bool sameDirection = s.forward == t.forward;
      neighbours[s.face].emplace_back(t.face, sameDirection);
      neighbours[t.face].emplace_back(s.face, sameDirection);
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
  std::vector<int> componentOfFace;
  report.connectedComponents = components.label(componentOfFace);
  for (int f = 0; f < numberOfFaces; ++f)
    if (!usable[f])
      --report.connectedComponents; // a face that takes part in no edge is no component
  report.connectedComponents = std::max(report.connectedComponents, 0);

  // --- Fans: a manifold point has one fan of faces.
  for (size_t c = 0; c < cornerKeys.size();)
  {
    size_t end = c + 1;
    while (end < cornerKeys.size() && cornerKeys[end].first == cornerKeys[c].first)
      ++end;
    std::vector<int> roots;
    for (size_t j = c; j < end; ++j)
      roots.push_back(fans.find(static_cast<int>(j)));
    std::sort(roots.begin(), roots.end());
    const int fanCount = static_cast<int>(std::unique(roots.begin(), roots.end()) - roots.begin());
    if (fanCount > 1)
    {
      const int p = cornerKeys[c].first;
      for (size_t j = c; j < end; ++j)
        report.faceValidity[cornerKeys[j].second] |= FaceHasNonManifoldVertex;
      problems.add(ProblemKind::NonManifoldVertex,
        ElementKind::Point,
        p,
        fanCount,
        "point " + std::to_string(p) + " is non-manifold: its faces form " +
          std::to_string(fanCount) + " separate fans");
    }
    c = end;
  }

  // --- Orientation: propagate from the lowest face id of each component (breadth first, so
  // the result is deterministic); a contradiction means the component is not orientable.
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
  if (options.repairOrientation && report.count(ProblemKind::NonOrientable) == 0)
    for (int f = 0; f < numberOfFaces; ++f)
      if (flip[f] == 1)
      {
        std::reverse(report.repaired.polygons[f].begin(), report.repaired.polygons[f].end());
        ++report.flippedFaces;
      }

  // --- Unused points.
  report.repairedToInputPoint.resize(numberOfPoints);
  std::iota(report.repairedToInputPoint.begin(), report.repairedToInputPoint.end(), 0);
  if (options.dropUnusedPoints && report.count(ProblemKind::UnusedPoint) > 0 &&
    report.count(ProblemKind::PointIdOutOfRange) == 0)
  {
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
  // Harmless findings last, so that the first lines of a summary say why a mesh is invalid.
  std::stable_partition(report.problems.begin(),
    report.problems.end(),
    [&](const ValidationProblem& p)
    {
      return p.kind != ProblemKind::UnusedPoint &&
        (p.kind != ProblemKind::DegenerateFace || options.degenerateFacesAreErrors);
    });
  return report;
}

//------------------------------------------------------------------------------
QuadMesh toQuadMesh(const PolygonMesh& mesh)
{
  const ValidationReport report = validateQuadMesh(mesh);
  if (!report.isValid())
    throw InvalidMeshError("not a valid quad mesh: " + report.summary(3));
  std::vector<std::array<Vertex, 4>> faces(mesh.polygons.size());
  for (size_t f = 0; f < faces.size(); ++f)
    std::copy(mesh.polygons[f].begin(), mesh.polygons[f].end(), faces[f].begin());
  return QuadMesh(static_cast<int>(mesh.points.size()), std::move(faces));
}

} // namespace ql
