#include "Remesh/PatchRemesher.h"

#include "Common/Assert.h"
#include "Common/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ql
{

namespace
{
using Vec2 = Eigen::Vector2d;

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

/// Builds the output: shared node vertices, shared arc samples, one grid per patch.
class Remesher
{
public:
  Remesher(const QuadMesh& mesh, const std::vector<Vec3>& positions, const Layout& layout, int k)
    : mesh_(mesh)
    , positions_(positions)
    , layout_(layout)
    , k_(k)
  {
  }

  RemeshResult run()
  {
    QL_ASSERT(static_cast<int>(positions_.size()) == mesh_.numberOfVertices(),
      "one position per vertex expected");
    QL_ASSERT(k_ >= 1, "the grid resolution K must be at least 1");
    findComponentsToRemesh();
    if (!anySingular_)
    {
      result_.mesh.points = positions_;
      result_.patchUv.assign(positions_.size(), Vec2::Zero());
      for (const auto& q : mesh_.faces())
        result_.mesh.polygons.push_back({ q[0], q[1], q[2], q[3] });
      result_.patchOfFace = layout_.patchOfFace;
      result_.passedThroughFaces = mesh_.numberOfFaces();
      result_.status = RemeshStatus::PassedThrough;
      result_.message = "no singular vertex: nothing to optimise, mesh passed through (DESIGN §6)";
      return std::move(result_);
    }
    for (int p = 0; p < static_cast<int>(layout_.patches.size()); ++p)
      if (remeshPatch(p) && !layout_.patches[p].isValid())
      {
        RemeshResult failed;
        failed.status = RemeshStatus::InvalidLayout;
        failed.message = "patch " + std::to_string(p) + " is not a valid patch (run checkLayout)";
        return failed;
      }
    nodeVertex_.assign(layout_.nodes.size(), -1);
    arcSamples_.assign(layout_.arcs.size() * static_cast<size_t>(std::max(k_ - 1, 0)), -1);
    transform_.assign(layout_.polygons.size(), ChartTransform{});
    developed_.assign(layout_.polygons.size(), 0);
    for (int p = 0; p < static_cast<int>(layout_.patches.size()); ++p)
      if (remeshPatch(p))
      {
        std::string why;
        if (!gridPatch(p, why))
        {
          RemeshResult failed;
          failed.status = RemeshStatus::InvalidLayout;
          failed.message = why;
          return failed;
        }
        ++result_.remeshedPatches;
      }
    passThroughComponentsWithoutSingularity();
    result_.status = RemeshStatus::Remeshed;
    return std::move(result_);
  }

private:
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
      if (componentHasSingular_[componentOfFace_[f]])
        continue;
      std::vector<int> ids;
      for (Vertex v : mesh_.face(f))
      {
        if (vertexOut[v] < 0)
          vertexOut[v] = addPoint(positions_[v], Vec2::Zero());
        ids.push_back(vertexOut[v]);
      }
      result_.mesh.polygons.push_back(std::move(ids));
      result_.patchOfFace.push_back(-1);
      ++result_.passedThroughFaces;
    }
  }

  int addPoint(const Vec3& position, const Vec2& uv)
  {
    result_.mesh.points.push_back(position);
    result_.patchUv.push_back(uv);
    return static_cast<int>(result_.mesh.points.size()) - 1;
  }

  Vec3 evaluate(Face f, Vec2 local) const
  {
    const double x = std::min(1.0, std::max(0.0, local.x()));
    const double y = std::min(1.0, std::max(0.0, local.y()));
    const auto& q = mesh_.face(f);
    return ((1 - x) * (1 - y)) * positions_[q[0]] + (x * (1 - y)) * positions_[q[1]] +
      (x * y) * positions_[q[2]] + ((1 - x) * y) * positions_[q[3]];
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
  Vec3 locate(const Vec2& x) const
  {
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
    return evaluate(bestFace, bestLocal);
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
    if (nodeVertex_[node] < 0)
    {
      const int point = layout_.nodes[node].point;
      nodeVertex_[node] =
        addPoint(evaluate(layout_.pointFace[point], toVec2(layout_.pointPosition[point])), uv);
    }
    return nodeVertex_[node];
  }

  bool gridPatch(int p, std::string& why)
  {
    if (!develop(p, why))
      return false;
    const LayoutPatch& patch = layout_.patches[p];
    const std::vector<int>& cycle = patch.boundaryCycles.front();
    Vec2 corner[4];
    for (int i = 0; i < 4; ++i)
    {
      const int c = layout_.wedges[patch.visits[i]].firstCorner;
      corner[i] =
        apply(transform_[layout_.polygonOfCorner[c]], toVec2(layout_.corners[c].position));
    }
    const int n = k_ + 1;
    grid_.assign(static_cast<size_t>(n) * n, -1);
    const auto at = [&](int i, int j) -> int& { return grid_[static_cast<size_t>(j) * n + i]; };
    const auto uvOf = [&](int i, int j) { return Vec2(double(i) / k_, double(j) / k_); };
    const int cornerIJ[4][2] = { { 0, 0 }, { k_, 0 }, { k_, k_ }, { 0, k_ } };
    for (int i = 0; i < 4; ++i)
      at(cornerIJ[i][0], cornerIJ[i][1]) =
        nodeVertex(layout_.wedges[patch.visits[i]].node, uvOf(cornerIJ[i][0], cornerIJ[i][1]));
    // Sides: half-arc cycle[s] runs from visit s to visit s + 1; samples shared per arc.
    for (int s = 0; s < 4; ++s)
    {
      const LayoutHalfArc& half = layout_.halfArcs[cycle[s]];
      for (int m = 1; m < k_; ++m)
      {
        const int i = s == 0 ? m : s == 1 ? k_ : s == 2 ? k_ - m : 0;
        const int j = s == 0 ? 0 : s == 1 ? m : s == 2 ? k_ : k_ - m;
        const int sample = half.forward ? m : k_ - m;
        int& id = arcSamples_[static_cast<size_t>(half.arc) * (k_ - 1) + (sample - 1)];
        if (id < 0)
        {
          const double t = double(m) / k_;
          id = addPoint(locate((1 - t) * corner[s] + t * corner[(s + 1) % 4]), uvOf(i, j));
        }
        at(i, j) = id;
      }
    }
    for (int j = 1; j < k_; ++j)
      for (int i = 1; i < k_; ++i)
      {
        const double u = double(i) / k_, v = double(j) / k_;
        const Vec2 x = ((1 - u) * (1 - v)) * corner[0] + (u * (1 - v)) * corner[1] +
          (u * v) * corner[2] + ((1 - u) * v) * corner[3];
        at(i, j) = addPoint(locate(x), uvOf(i, j));
      }
    for (int j = 0; j < k_; ++j)
      for (int i = 0; i < k_; ++i)
      {
        result_.mesh.polygons.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) });
        result_.patchOfFace.push_back(p);
      }
    for (int polygon : patch.polygons)
      developed_[polygon] = 0;
    return true;
  }

  const QuadMesh& mesh_;
  const std::vector<Vec3>& positions_;
  const Layout& layout_;
  const int k_;
  RemeshResult result_;
  std::vector<int> componentOfFace_;
  std::vector<char> componentHasSingular_;
  bool anySingular_ = false;
  std::vector<int> nodeVertex_, arcSamples_, grid_;
  std::vector<ChartTransform> transform_;
  std::vector<char> developed_;
  std::vector<std::tuple<int, int, int>> cells_; ///< (chart cell x, y, polygon), sorted
};
} // namespace

//------------------------------------------------------------------------------
RemeshResult remeshLayout(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const Layout& layout,
  const RemeshOptions& options)
{
  return Remesher(mesh, positions, layout, options.resolution).run();
}

} // namespace ql
