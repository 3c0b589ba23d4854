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

/// The system of relaxInTangentPlanes, matrix-free: (degree_i + damping) on the diagonal and
/// -T_iᵀ T_j per edge, so an edge's 2×2 block is all a product needs (assembling a sparse matrix
/// cost twice the solve on a 68 k-quad mesh). Stored by rows: per point the blocks of its edges,
/// in edge order and turned to the point (T_iᵀ T_j for point i, its transpose for point j), so
/// that a product sums each entry in registers and writes it once. Each entry's terms are those
/// an edge-by-edge product subtracts, in the same order (edge order; within an edge, the other
/// point's directions in order), so the result is the same bit for bit; the edge-by-edge product
/// with its read-modify-writes of both points took 19 % of torus_f30000's run (profile), ~2×
/// this.
class TangentSystem
{
public:
  /// The system at `points`; its arrays are reused from the last call (same sizes: no
  /// allocation).
  void assemble(const std::vector<Vec3>& points,
    const std::vector<std::pair<int, int>>& edges,
    const std::vector<TangentFrame>& frames,
    double damping,
    int storedBlocksBelow)
  {
    n_ = static_cast<int>(points.size());
    frames_ = &frames;
    first_.assign(n_ + 1, 0);
    for (int i = 0; i < n_; ++i)
      first_[i + 1] = first_[i] + frames[i].directions;
    diagonal_.assign(n_, damping);
    rhs_.setZero(first_[n_]);
    countRows(points, edges, frames);
    fillRows(edges, frames, storedBlocksBelow);
  }

  int unknowns() const { return first_[n_]; }
  int firstUnknown(int i) const { return first_[i]; }
  const Eigen::VectorXd& rhs() const { return rhs_; }

  /// Per unknown 1 / its diagonal entry: the preconditioner.
  void inverseDiagonal(Eigen::VectorXd& inverse) const
  {
    inverse.resize(unknowns());
    for (int i = 0; i < n_; ++i)
      for (int u = first_[i]; u < first_[i + 1]; ++u)
        inverse[u] = 1 / diagonal_[i];
  }

  /// y = A x over the points of `part` of `parts` (contiguous ranges, so that every entry is
  /// the same sum in the same order whatever the number of parts).
  void multiply(const double* x, double* y, int part, int parts) const
  {
    if (rows_.empty())
      multiplyRange<false>(x, y, part, parts);
    else
      multiplyRange<true>(x, y, part, parts);
  }

private:
  /// Two points at a time: their sums are independent chains of subtractions, which the core
  /// overlaps (one point's chain alone waits on each subtraction's latency: the product was 14 %
  /// of quadwild_joint_fine's uncut run); each entry's terms stay in their order, so the result
  /// is the same.
  template<bool Stored>
  void multiplyRange(const double* x, double* y, int part, int parts) const
  {
    const int from = int(long(n_) * part / parts), to = int(long(n_) * (part + 1) / parts);
    int i = from;
    for (; i + 1 < to; i += 2)
    {
      double a0, a1, b0, b1;
      startEntry(i, x, a0, a1);
      startEntry(i + 1, x, b0, b1);
      int ka = rowStart_[i], kb = rowStart_[i + 1];
      const int endA = rowStart_[i + 1], endB = rowStart_[i + 2];
      const TangentFrame &fa = (*frames_)[i], &fb = (*frames_)[i + 1];
      for (; ka < endA && kb < endB; ++ka, ++kb)
      {
        subtractRow<Stored>(fa, ka, x, a0, a1);
        subtractRow<Stored>(fb, kb, x, b0, b1);
      }
      for (; ka < endA; ++ka)
        subtractRow<Stored>(fa, ka, x, a0, a1);
      for (; kb < endB; ++kb)
        subtractRow<Stored>(fb, kb, x, b0, b1);
      storeEntry(i, a0, a1, y);
      storeEntry(i + 1, b0, b1, y);
    }
    if (i < to)
    {
      double a0, a1;
      startEntry(i, x, a0, a1);
      for (int k = rowStart_[i]; k < rowStart_[i + 1]; ++k)
        subtractRow<Stored>((*frames_)[i], k, x, a0, a1);
      storeEntry(i, a0, a1, y);
    }
  }

private:
  /// The diagonal, the right-hand side -L p in the frames, and the rows per point.
  void countRows(const std::vector<Vec3>& points,
    const std::vector<std::pair<int, int>>& edges,
    const std::vector<TangentFrame>& frames)
  {
    rowStart_.assign(n_ + 1, 0);
    for (const auto& [i, j] : edges)
    {
      diagonal_[i] += 1;
      diagonal_[j] += 1;
      const Vec3 ij = points[j] - points[i];
      for (int a = 0; a < frames[i].directions; ++a)
        rhs_[first_[i] + a] += direction(frames[i], a).dot(ij);
      for (int b = 0; b < frames[j].directions; ++b)
        rhs_[first_[j] + b] -= direction(frames[j], b).dot(ij);
      if (frames[i].directions == 0 || frames[j].directions == 0)
        continue;
      ++rowStart_[i + 1];
      ++rowStart_[j + 1];
    }
    for (int i = 0; i < n_; ++i)
      rowStart_[i + 1] += rowStart_[i];
  }

  /// Per point its rows, one per edge neighbour with directions, in edge order (the order of
  /// each entry's terms): below `storedBlocksBelow` points with their blocks T_iᵀ T_j (turned to
  /// the point), from there on the neighbour alone.
  void fillRows(const std::vector<std::pair<int, int>>& edges,
    const std::vector<TangentFrame>& frames,
    int storedBlocksBelow)
  {
    const bool stored = n_ < storedBlocksBelow;
    rows_.resize(stored ? rowStart_[n_] : 0); // every row is written below
    neighbours_.resize(stored ? 0 : rowStart_[n_]);
    fill_.assign(rowStart_.begin(), rowStart_.end() - 1);
    for (const auto& [i, j] : edges)
    {
      if (frames[i].directions == 0 || frames[j].directions == 0)
        continue;
      const int ofI = fill_[i]++, ofJ = fill_[j]++;
      if (!stored)
      {
        neighbours_[ofI] = j;
        neighbours_[ofJ] = i;
        continue;
      }
      Row& rowOfI = rows_[ofI];
      Row& rowOfJ = rows_[ofJ];
      rowOfI = { first_[j], frames[j].directions, { { 0, 0 }, { 0, 0 } } };
      rowOfJ = { first_[i], frames[i].directions, { { 0, 0 }, { 0, 0 } } };
      for (int a = 0; a < frames[i].directions; ++a)
        for (int b = 0; b < frames[j].directions; ++b)
          rowOfI.block[a][b] = rowOfJ.block[b][a] =
            direction(frames[i], a).dot(direction(frames[j], b));
    }
  }

  void startEntry(int i, const double* x, double& y0, double& y1) const
  {
    const int u = first_[i], size = first_[i + 1] - u;
    y0 = size > 0 ? diagonal_[i] * x[u] : 0;
    y1 = size == 2 ? diagonal_[i] * x[u + 1] : 0;
  }

  /// The terms of row k in point i's entries: its block T_iᵀ T_j, stored or computed here from
  /// the frames (a dot product's value does not depend on which side it is taken from, so these
  /// are the values a stored block holds).
  template<bool Stored>
  void subtractRow(const TangentFrame& fi, int k, const double* x, double& y0, double& y1) const
  {
    if constexpr (Stored)
    {
      const Row& r = rows_[k];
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
    else
    {
      const int j = neighbours_[k];
      const TangentFrame& fj = (*frames_)[j];
      const double x0 = x[first_[j]];
      if (fj.directions == 2)
      {
        const double x1 = x[first_[j] + 1];
        y0 -= fi.first.dot(fj.first) * x0;
        y0 -= fi.first.dot(fj.second) * x1;
        y1 -= fi.second.dot(fj.first) * x0;
        y1 -= fi.second.dot(fj.second) * x1;
      }
      else
      {
        y0 -= fi.first.dot(fj.first) * x0;
        y1 -= fi.second.dot(fj.first) * x0;
      }
    }
  }

  void storeEntry(int i, double y0, double y1, double* y) const
  {
    const int u = first_[i], size = first_[i + 1] - u;
    if (size > 0)
      y[u] = y0;
    if (size == 2)
      y[u + 1] = y1;
  }

  int n_ = 0;
  std::vector<int> first_; ///< unknowns of point i: first_[i] .. first_[i + 1] - 1
  std::vector<double> diagonal_;
  Eigen::VectorXd rhs_;
  const std::vector<TangentFrame>* frames_ = nullptr; ///< the caller's, during a solve
  std::vector<int> rowStart_, fill_;
  /// A stored row (below TangentRelaxer's storedBlocksBelow points). From there on the rows are
  /// the neighbours alone and the blocks are computed in each product from the frames: the
  /// rows' 40 bytes are then memory traffic that costs more than four dot products (1 M points:
  /// 1.42 -> 0.97 CPU s per solve, 122 k: 0.135 -> 0.113; at 62 k stored is faster, 0.177
  /// against 0.204), and 168 MB at a million points. (Blocks in their own array beside the
  /// neighbours, 36 bytes a row, made quadwild_joint_fine's uncut smoothing ~5 % slower.)
  struct Row
  {
    int column;         ///< the other point's first unknown
    int size;           ///< its number of directions
    double block[2][2]; ///< block[a][b]: coefficient of its unknown b in this point's unknown a
  };
  std::vector<Row> rows_;
  std::vector<int> neighbours_; ///< per row its point, when the rows are not stored
};

/// The solver's vectors, kept between solves.
struct SolverVectors
{
  Eigen::VectorXd d, r, z, p, q, inverseDiagonal;
};

/// d += αp, r -= αq, z = M⁻¹r in one pass (elementwise: the same values as three). The vectors
/// are distinct, and saying so lets the compiler use packed arithmetic (scalar, this loop was
/// the largest part of the solve's time outside the products in a profile of
/// quadwild_joint_fine); each element is the same operations in the same order either way, so
/// the values are the same.
void updateIterate(double alpha,
  int unknowns,
  const double* __restrict p,
  const double* __restrict q,
  const double* __restrict inverseDiagonal,
  double* __restrict d,
  double* __restrict r,
  double* __restrict z)
{
  for (int u = 0; u < unknowns; ++u)
  {
    d[u] += alpha * p[u];
    r[u] -= alpha * q[u];
    z[u] = inverseDiagonal[u] * r[u];
  }
}

/// Conjugate gradients on `system`, preconditioned by the diagonal, from d = 0, to a residual of
/// `tolerance` × the right-hand side's (TangentRelaxer::relax). The products on the `parts`
/// threads of `pool`, each owning a contiguous range of points. The solution in v.d.
void conjugateGradients(const TangentSystem& system,
  WorkerPool& pool,
  int parts,
  double tolerance,
  SolverVectors& v)
{
  const int unknowns = system.unknowns();
  const auto multiply = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y)
  { pool.run(parts, [&](int part) { system.multiply(x.data(), y.data(), part, parts); }); };
  system.inverseDiagonal(v.inverseDiagonal);
  const Eigen::VectorXd& inverseDiagonal = v.inverseDiagonal;
  const Eigen::VectorXd& rhs = system.rhs();
  Eigen::VectorXd &d = v.d, &r = v.r, &z = v.z, &p = v.p, &q = v.q;
  d.setZero(unknowns);
  r = rhs;
  q.resize(unknowns);
  z = inverseDiagonal.cwiseProduct(r);
  p = z;
  double rz = r.dot(z);
  const double stop = tolerance * tolerance * rhs.squaredNorm();
  for (int iteration = 0; iteration < 500 && r.squaredNorm() > stop; ++iteration)
  {
    multiply(p, q);
    const double alpha = rz / p.dot(q);
    updateIterate(
      alpha, unknowns, p.data(), q.data(), inverseDiagonal.data(), d.data(), r.data(), z.data());
    const double next = r.dot(z);
    p = z + (next / rz) * p;
    rz = next;
  }
}
} // namespace

//------------------------------------------------------------------------------
struct TangentRelaxer::Workspace
{
  Workspace(int threads, int storedBlocksBelow, WorkerPool* borrowed)
    : threads(borrowed ? borrowed->threads() : std::max(1, std::min(threads, 8)))
    , storedBlocksBelow(storedBlocksBelow)
    , borrowed(borrowed)
  {
  }

  /// The pool for `parts` threads: the calling thread alone, the borrowed pool, or else the
  /// threads started at the first solve that splits its products (a small mesh starts none).
  WorkerPool& poolFor(int parts)
  {
    if (parts <= 1)
      return alone;
    if (borrowed)
      return *borrowed;
    if (!pool)
      pool = std::make_unique<WorkerPool>(threads);
    return *pool;
  }

  const int threads, storedBlocksBelow;
  WorkerPool* const borrowed;
  WorkerPool alone{ 1 };
  std::unique_ptr<WorkerPool> pool;
  TangentSystem system;
  SolverVectors vectors;
};

//------------------------------------------------------------------------------
TangentRelaxer::TangentRelaxer(int threads, int storedBlocksBelow)
  : workspace_(std::make_unique<Workspace>(threads, storedBlocksBelow, nullptr))
{
}

//------------------------------------------------------------------------------
TangentRelaxer::TangentRelaxer(WorkerPool& pool, int storedBlocksBelow)
  : workspace_(std::make_unique<Workspace>(pool.threads(), storedBlocksBelow, &pool))
{
}

//------------------------------------------------------------------------------
TangentRelaxer::~TangentRelaxer() = default;

//------------------------------------------------------------------------------
std::vector<Vec3> TangentRelaxer::relax(const std::vector<Vec3>& points,
  const std::vector<std::pair<int, int>>& edges,
  const std::vector<TangentFrame>& frames,
  double damping,
  double tolerance)
{
  QL_ASSERT(frames.size() == points.size(), "one tangent frame per point expected");
  QL_ASSERT(damping > 0, "the damping must be positive");
  QL_ASSERT(tolerance > 0, "the tolerance must be positive (the solve compares its square)");
  std::vector<Vec3> result = points;
  TangentSystem& system = workspace_->system;
  system.assemble(points, edges, frames, damping, workspace_->storedBlocksBelow);
  if (system.unknowns() == 0)
    return result;
  // Below a few thousand points a thread costs more than it saves.
  const int parts = points.size() >= 4096 ? workspace_->threads : 1;
  conjugateGradients(system, workspace_->poolFor(parts), parts, tolerance, workspace_->vectors);
  const Eigen::VectorXd& d = workspace_->vectors.d;
  for (size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < frames[i].directions; ++a)
      result[i] += d[system.firstUnknown(static_cast<int>(i)) + a] * direction(frames[i], a);
  // A large system is not kept: the caller's arrays of the step come on top of it (kept, the
  // smoothing of garg1m, 1 M quads, peaked 208 MB higher), and filling its arrays again costs
  // little beside its solve there.
  if (static_cast<int>(points.size()) >= workspace_->storedBlocksBelow)
  {
    system = TangentSystem();
    workspace_->vectors = SolverVectors();
  }
  return result;
}

//------------------------------------------------------------------------------
std::vector<Vec3> relaxInTangentPlanes(const std::vector<Vec3>& points,
  const std::vector<std::pair<int, int>>& edges,
  const std::vector<TangentFrame>& frames,
  double damping,
  int threads)
{
  // relax splits its products only from 4096 points on; below, no thread is started.
  return TangentRelaxer(threads).relax(points, edges, frames, damping);
}

} // namespace ql
