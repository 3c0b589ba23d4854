#include "Remesh/BandGrid.h"

#include <algorithm>
#include <cmath>

namespace ql
{

namespace
{
Halfedge inFace(Halfedge h, int turn)
{
  return QuadMesh::halfedge(QuadMesh::faceOf(h), QuadMesh::cornerOf(h) + turn);
}

double length(const QuadMesh& mesh, const std::vector<Vec3>& positions, Halfedge h)
{
  return (positions[mesh.tip(h)] - positions[mesh.tail(h)]).norm();
}
} // namespace

//------------------------------------------------------------------------------
bool findBand(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  Halfedge start,
  int faces,
  Band& band)
{
  band = Band{};
  if (!mesh.isBoundaryHalfedge(start))
    return false;
  // Row 0: its faces' outer sides walk start's boundary loop; the next face of the row is across
  // the right side, and there the side after the shared one is the outer one again.
  std::vector<Halfedge> row;
  Halfedge bottom = start;
  do
  {
    if (!mesh.isBoundaryHalfedge(bottom) || static_cast<int>(row.size()) >= faces)
      return false;
    row.push_back(bottom);
    const Halfedge right = inFace(bottom, 1);
    if (mesh.isBoundaryHalfedge(right))
      return false; // a strip with ends, not an annulus
    bottom = inFace(mesh.opposite(right), 1);
  } while (bottom != start);
  const int around = static_cast<int>(row.size());
  if (around < 3)
    return false;
  std::vector<char> seen(mesh.numberOfFaces(), 0);
  for (int r = 0;; ++r)
  {
    int outer = 0;
    for (int u = 0; u < around; ++u)
    {
      const Face f = QuadMesh::faceOf(row[u]);
      // Each face once, and the row closes the same way in every row (a regular grid).
      if (seen[f] || static_cast<int>(band.faces.size()) >= faces ||
        mesh.opposite(inFace(row[u], 1)) != inFace(row[(u + 1) % around], 3))
        return false;
      seen[f] = 1;
      band.faces.push_back(f);
      band.bottomCorner.push_back(QuadMesh::cornerOf(row[u]));
      outer += mesh.isBoundaryHalfedge(inFace(row[u], 2)) ? 1 : 0;
    }
    if (outer == around)
    {
      band.across = r + 1;
      break;
    }
    if (outer != 0)
      return false; // a row partly on the boundary: no rim-to-rim grid
    for (int u = 0; u < around; ++u)
      row[u] = mesh.opposite(inFace(row[u], 2));
  }
  if (static_cast<int>(band.faces.size()) != faces)
    return false;
  band.around = around;
  const size_t top = static_cast<size_t>(band.across - 1) * around;
  for (int u = 0; u < around; ++u)
  {
    band.rim[0].push_back(QuadMesh::halfedge(band.faces[u], band.bottomCorner[u]));
    const int w = around - 1 - u; // rim 1 in its boundary order runs -u
    band.rim[1].push_back(QuadMesh::halfedge(band.faces[top + w], band.bottomCorner[top + w] + 2));
  }
  for (int side = 0; side < 2; ++side)
    for (const Halfedge h : band.rim[side])
      band.aroundLength += 0.5 * length(mesh, positions, h);
  for (size_t k = 0; k < band.faces.size(); ++k)
    band.acrossLength +=
      length(mesh, positions, QuadMesh::halfedge(band.faces[k], band.bottomCorner[k] + 3)) / around;
  return true;
}

//------------------------------------------------------------------------------
SurfacePoint Band::point(double u, double v) const
{
  static const double cx[4] = { 0, 1, 1, 0 }, cy[4] = { 0, 0, 1, 1 };
  u = std::fmod(u, double(around));
  if (u < 0)
    u += around;
  v = std::min(std::max(v, 0.0), double(across));
  const int c = std::min(static_cast<int>(std::floor(u)), around - 1);
  const int r = std::min(static_cast<int>(std::floor(v)), across - 1);
  const double s = u - c, t = v - r;
  const size_t k = static_cast<size_t>(r) * around + c;
  const int b = bottomCorner[k];
  // The chart square of a face is its own unit square turned so that corner b is at (0, 0).
  const double w[4] = { (1 - s) * (1 - t), s * (1 - t), s * t, (1 - s) * t };
  Eigen::Vector2d local = Eigen::Vector2d::Zero();
  for (int i = 0; i < 4; ++i)
    local += w[i] * Eigen::Vector2d(cx[(b + i) & 3], cy[(b + i) & 3]);
  return { faces[k], local };
}

double Band::rimU(int side, Halfedge h, double fraction) const
{
  const auto at = std::find(rim[side].begin(), rim[side].end(), h);
  if (at == rim[side].end())
    return -1;
  const int k = static_cast<int>(at - rim[side].begin());
  // Rim 1's k-th halfedge is the top of column around - 1 - k, running from u + 1 to u.
  return side == 0 ? k + fraction : (around - 1 - k) + (1 - fraction);
}

//------------------------------------------------------------------------------
std::vector<double> pairRimSamples(const std::vector<double>& u0,
  const std::vector<double>& u1,
  int around,
  int& shift)
{
  const int n = static_cast<int>(u0.size());
  std::vector<double> best(n), candidate(n);
  double bestCost = -1;
  shift = 0;
  for (int s = 0; s < n; ++s)
  {
    // Rim 1's samples from s on, unwrapped to increase, then moved by whole turns to sit over
    // rim 0's on average.
    double offset = 0;
    for (int i = 0; i < n; ++i)
    {
      candidate[i] = u1[(i + s) % n] + double(around) * ((i + s) / n);
      offset += u0[i] - candidate[i];
    }
    const double turns = std::round(offset / n / around);
    double cost = 0;
    for (int i = 0; i < n; ++i)
    {
      candidate[i] += turns * around;
      cost += std::abs(candidate[i] - u0[i]);
    }
    if (bestCost < 0 || cost < bestCost - 1e-9)
    {
      bestCost = cost;
      best = candidate;
      shift = s;
    }
  }
  return best;
}

} // namespace ql
