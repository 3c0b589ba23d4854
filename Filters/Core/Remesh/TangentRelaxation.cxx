#include "Remesh/TangentRelaxation.h"

#include "Common/Assert.h"

#include <Eigen/Core>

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
  double damping)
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
  // on a 68 k-quad mesh).
  struct Coupling
  {
    int i, j;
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
    Coupling c{ i, j, { { 0, 0 }, { 0, 0 } } };
    for (int a = 0; a < frames[i].directions; ++a)
      for (int b = 0; b < frames[j].directions; ++b)
        c.block[a][b] = direction(frames[i], a).dot(direction(frames[j], b));
    couplings.push_back(c);
  }
  const auto multiply = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y)
  {
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < frames[i].directions; ++a)
        y[first[i] + a] = diagonal[i] * x[first[i] + a];
    for (const Coupling& c : couplings)
      for (int a = 0; a < frames[c.i].directions; ++a)
        for (int b = 0; b < frames[c.j].directions; ++b)
        {
          y[first[c.i] + a] -= c.block[a][b] * x[first[c.j] + b];
          y[first[c.j] + b] -= c.block[a][b] * x[first[c.i] + a];
        }
  };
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
