#include "Remesh/TangentRelaxation.h"

#include "Common/Assert.h"
#include "Remesh/WorkerPool.h"

#include <Eigen/Core>

#include <algorithm>

namespace ql
{

namespace
{
Vec3 direction(const TangentFrame& frame, int k)
{
  return k == 0 ? frame.first : frame.second;
}
} // namespace

//------------------------------------------------------------------------------
std::vector<Vec3> relaxInTangentPlanes(const std::vector<Vec3>& points,
  const std::vector<std::pair<int, int>>& edges,
  const std::vector<TangentFrame>& frames,
  double damping,
  int threads)
{
  QL_ASSERT(frames.size() == points.size(), "one tangent frame per point expected");
  QL_ASSERT(damping > 0, "the damping must be positive");
  const int n = static_cast<int>(points.size());
  std::vector<int> first(n + 1, 0); // unknowns of point i: first[i] .. first[i + 1] - 1
  for (int i = 0; i < n; ++i)
    first[i + 1] = first[i] + frames[i].directions;
  const int unknowns = first[n];
  std::vector<Vec3> result = points;
  if (unknowns == 0)
    return result;

  // Matrix-free: the system is (degree_i + damping) on the diagonal and -T_iᵀ T_j per edge, so
  // an edge's 2×2 block is all a product needs (assembling a sparse matrix cost twice the solve
  // on a 68 k-quad mesh). Each coupling carries its points' unknowns, so that a product reads
  // nothing else.
  struct Coupling
  {
    int i, j;           ///< first unknowns of the edge's points
    int iSize, jSize;   ///< their numbers of directions
    double block[2][2]; ///< T_iᵀ T_j
  };
  std::vector<Coupling> couplings;
  couplings.reserve(edges.size());
  std::vector<double> diagonal(n, damping);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
  for (const auto& [i, j] : edges)
  {
    diagonal[i] += 1;
    diagonal[j] += 1;
    const Vec3 ij = points[j] - points[i];
    for (int a = 0; a < frames[i].directions; ++a)
      rhs[first[i] + a] += direction(frames[i], a).dot(ij);
    for (int b = 0; b < frames[j].directions; ++b)
      rhs[first[j] + b] -= direction(frames[j], b).dot(ij);
    if (frames[i].directions == 0 || frames[j].directions == 0)
      continue;
    Coupling c{
      first[i], first[j], frames[i].directions, frames[j].directions, { { 0, 0 }, { 0, 0 } }
    };
    for (int a = 0; a < frames[i].directions; ++a)
      for (int b = 0; b < frames[j].directions; ++b)
        c.block[a][b] = direction(frames[i], a).dot(direction(frames[j], b));
    couplings.push_back(c);
  }
  // The product on up to `threads` threads, each owning a contiguous range of unknowns: a thread
  // runs through the couplings that touch its range in their order and updates only its own
  // unknowns, so every entry sums the same terms in the same order whatever the thread count.
  // Below a few thousand points a thread costs more than it saves.
  const int parts = n >= 4096 ? std::max(1, std::min(threads, 8)) : 1;
  std::vector<int> partStart(parts + 1);
  for (int t = 0; t <= parts; ++t)
    partStart[t] = first[long(n) * t / parts]; // at a point's first unknown: none split
  std::vector<std::vector<int>> partCouplings(parts > 1 ? parts : 0);
  for (int c = 0; c < static_cast<int>(couplings.size()) && parts > 1; ++c)
  {
    const auto partOf = [&](int unknown)
    {
      return int(
               std::upper_bound(partStart.begin(), partStart.end(), unknown) - partStart.begin()) -
        1;
    };
    const int pi = partOf(couplings[c].i), pj = partOf(couplings[c].j);
    partCouplings[pi].push_back(c);
    if (pj != pi)
      partCouplings[pj].push_back(c);
  }
  const auto multiplyPart = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y, int part)
  {
    const int from = partStart[part], to = partStart[part + 1];
    for (int i = 0; i < n; ++i)
      for (int u = std::max(first[i], from); u < std::min(first[i + 1], to); ++u)
        y[u] = diagonal[i] * x[u];
    // One coupling's terms, a outer and b inner as written out for the 2 × 2 case (most of
    // them); the order of each entry's terms is what keeps the result bit for bit the same.
    const auto couple = [&](const Coupling& c, bool ownsI, bool ownsJ)
    {
      const double(&m)[2][2] = c.block;
      if (c.iSize == 2 && c.jSize == 2 && ownsI && ownsJ)
      {
        const double xi0 = x[c.i], xi1 = x[c.i + 1], xj0 = x[c.j], xj1 = x[c.j + 1];
        double yi0 = y[c.i], yi1 = y[c.i + 1], yj0 = y[c.j], yj1 = y[c.j + 1];
        yi0 -= m[0][0] * xj0;
        yj0 -= m[0][0] * xi0;
        yi0 -= m[0][1] * xj1;
        yj1 -= m[0][1] * xi0;
        yi1 -= m[1][0] * xj0;
        yj0 -= m[1][0] * xi1;
        yi1 -= m[1][1] * xj1;
        yj1 -= m[1][1] * xi1;
        y[c.i] = yi0;
        y[c.i + 1] = yi1;
        y[c.j] = yj0;
        y[c.j + 1] = yj1;
        return;
      }
      for (int a = 0; a < c.iSize; ++a)
        for (int b = 0; b < c.jSize; ++b)
        {
          if (ownsI)
            y[c.i + a] -= m[a][b] * x[c.j + b];
          if (ownsJ)
            y[c.j + b] -= m[a][b] * x[c.i + a];
        }
    };
    if (parts == 1)
      for (const Coupling& c : couplings)
        couple(c, true, true);
    else
      for (const int k : partCouplings[part])
      {
        const Coupling& c = couplings[k];
        couple(c, c.i >= from && c.i < to, c.j >= from && c.j < to);
      }
  };
  WorkerPool pool(parts);
  const auto multiply = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y)
  { pool.run(parts, [&](int part) { multiplyPart(x, y, part); }); };
  Eigen::VectorXd inverseDiagonal(unknowns);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < frames[i].directions; ++a)
      inverseDiagonal[first[i] + a] = 1 / diagonal[i];
  // Conjugate gradients, preconditioned by the diagonal, from d = 0, to a residual of 1e-4 of
  // the right-hand side's: far below a visible fraction of an element.
  Eigen::VectorXd d = Eigen::VectorXd::Zero(unknowns), r = rhs, z, p, q(unknowns);
  z = inverseDiagonal.cwiseProduct(r);
  p = z;
  double rz = r.dot(z);
  const double stop = 1e-8 * rhs.squaredNorm();
  for (int iteration = 0; iteration < 500 && r.squaredNorm() > stop; ++iteration)
  {
    multiply(p, q);
    const double alpha = rz / p.dot(q);
    d += alpha * p;
    r -= alpha * q;
    z = inverseDiagonal.cwiseProduct(r);
    const double next = r.dot(z);
    p = z + (next / rz) * p;
    rz = next;
  }
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < frames[i].directions; ++a)
      result[i] += d[first[i] + a] * direction(frames[i], a);
  return result;
}

} // namespace ql
