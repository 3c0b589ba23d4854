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
  // on a 68 k-quad mesh). Stored by rows: per point the blocks of its edges, in edge order and
  // turned to the point (T_iᵀ T_j for point i, its transpose for point j), so that a product
  // sums each entry in registers and writes it once. Each entry's terms are those an edge-by-edge
  // product subtracts, in the same order (edge order; within an edge, the other point's
  // directions in order), so the result is the same bit for bit; the edge-by-edge product with
  // its read-modify-writes of both points took 19 % of torus_f30000's run (profile), ~2× this.
  struct Row
  {
    int column;         ///< the other point's first unknown
    int size;           ///< its number of directions
    double block[2][2]; ///< block[a][b]: coefficient of its unknown b in this point's unknown a
  };
  std::vector<double> diagonal(n, damping);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
  std::vector<int> rowStart(n + 1, 0);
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
    ++rowStart[i + 1];
    ++rowStart[j + 1];
  }
  for (int i = 0; i < n; ++i)
    rowStart[i + 1] += rowStart[i];
  std::vector<Row> rows(rowStart[n]);
  {
    std::vector<int> fill(rowStart.begin(), rowStart.end() - 1);
    for (const auto& [i, j] : edges)
    {
      if (frames[i].directions == 0 || frames[j].directions == 0)
        continue;
      Row& ofI = rows[fill[i]++];
      Row& ofJ = rows[fill[j]++];
      ofI = { first[j], frames[j].directions, { { 0, 0 }, { 0, 0 } } };
      ofJ = { first[i], frames[i].directions, { { 0, 0 }, { 0, 0 } } };
      for (int a = 0; a < frames[i].directions; ++a)
        for (int b = 0; b < frames[j].directions; ++b)
          ofI.block[a][b] = ofJ.block[b][a] = direction(frames[i], a).dot(direction(frames[j], b));
    }
  }
  // The product on up to `threads` threads, each owning a contiguous range of points: every
  // entry is the same sum in the same order whatever the thread count. Below a few thousand
  // points a thread costs more than it saves.
  const int parts = n >= 4096 ? std::max(1, std::min(threads, 8)) : 1;
  const auto multiplyPart = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y, int part)
  {
    for (int i = int(long(n) * part / parts); i < int(long(n) * (part + 1) / parts); ++i)
    {
      const int u = first[i], size = first[i + 1] - u;
      if (size == 0)
        continue;
      double y0 = diagonal[i] * x[u], y1 = size == 2 ? diagonal[i] * x[u + 1] : 0;
      for (int k = rowStart[i]; k < rowStart[i + 1]; ++k)
      {
        const Row& r = rows[k];
        const double x0 = x[r.column];
        if (r.size == 2)
        {
          const double x1 = x[r.column + 1];
          y0 -= r.block[0][0] * x0;
          y0 -= r.block[0][1] * x1;
          y1 -= r.block[1][0] * x0;
          y1 -= r.block[1][1] * x1;
        }
        else
        {
          y0 -= r.block[0][0] * x0;
          y1 -= r.block[1][0] * x0;
        }
      }
      y[u] = y0;
      if (size == 2)
        y[u + 1] = y1;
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
    // d += αp, r -= αq, z = M⁻¹r in one pass (elementwise: the same values as three).
    for (int u = 0; u < unknowns; ++u)
    {
      d[u] += alpha * p[u];
      r[u] -= alpha * q[u];
      z[u] = inverseDiagonal[u] * r[u];
    }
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
