#ifndef QL_TANGENT_RELAXATION_H
#define QL_TANGENT_RELAXATION_H

#include "Mesh/PolygonMesh.h"

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace ql
{

class WorkerPool;

/// The directions a point may move in during a global relaxation step: none (a fixed point),
/// one (a point sliding along a boundary loop or a feature curve) or two (an interior point, in
/// the tangent plane of the surface). Unit vectors; two directions are orthogonal.
struct TangentFrame
{
  int directions = 0;
  Vec3 first = Vec3::Zero(), second = Vec3::Zero();
};

/// One implicit (backward Euler) step of the uniform graph Laplacian flow restricted to the
/// frames: the displacements d (d_i = a_i first_i + b_i second_i) minimising
///   Σ_{edges ij} |p_i + d_i - p_j - d_j|² + damping Σ_i |d_i|²,
/// returned as p_i + d_i per point (p_i for fixed points). Why a global solve: a tapered chord
/// (DESIGN §7) needs its arcs to move several element widths, which local Gauss-Seidel moves
/// towards a neighbourhood mean achieve only in O(width²) sweeps; one solve spreads a thin row's
/// deficit over a neighbourhood of about 1 / sqrt(damping) elements. The uniform weights make
/// edge lengths, and so element sizes, even out along every grid line of the mesh. The result is
/// in the tangent planes, not on the surface: project it. Conjugate gradients with a diagonal
/// preconditioner (the system is well conditioned for damping of order 0.01 and more);
/// deterministic: the same result on any number of `threads` (the products split by rows).
/// Cost: O(iterations × edges).
std::vector<Vec3> relaxInTangentPlanes(const std::vector<Vec3>& points,
  const std::vector<std::pair<int, int>>& edges,
  const std::vector<TangentFrame>& frames,
  double damping,
  int threads = 1);

/// relaxInTangentPlanes for a caller that solves many times on one mesh (the global steps of
/// the smoothing): its system's rows, the solver's vectors and its threads are kept from one
/// solve to the next instead of allocated, page-faulted in and freed each time (on a 25 k-point
/// grid ~20 % of a solve's CPU time went to zero-filling fresh rows), below
/// `storedBlocksBelow` points (above, a kept system would add to the caller's peak memory).
/// The same results.
class TangentRelaxer
{
public:
  /// Below `storedBlocksBelow` points the system's 2×2 blocks are stored per edge end (40-byte
  /// rows, read faster than computed while they fit the caches); from there on they are computed in
  /// each product from the frames (150 MB less at a million points, and faster: the product is
  /// memory-bound there). The results are the same bit for bit either way.
  static constexpr int defaultStoredBlocksBelow = 100000;
  explicit TangentRelaxer(int threads = 1, int storedBlocksBelow = defaultStoredBlocksBelow);
  /// Splits its products over the threads of `pool` (the caller's, kept alive and not running
  /// a job while relax runs) instead of starting its own.
  explicit TangentRelaxer(WorkerPool& pool, int storedBlocksBelow = defaultStoredBlocksBelow);
  ~TangentRelaxer();
  TangentRelaxer(const TangentRelaxer&) = delete;
  TangentRelaxer& operator=(const TangentRelaxer&) = delete;

  /// `tolerance`: the solve stops at a residual of this × the right-hand side's. 1e-4 (the
  /// default, relaxInTangentPlanes') is far below a visible fraction of an element; the
  /// smoothing's global steps ask for less (SmoothingOptions::globalTolerance).
  std::vector<Vec3> relax(const std::vector<Vec3>& points,
    const std::vector<std::pair<int, int>>& edges,
    const std::vector<TangentFrame>& frames,
    double damping,
    double tolerance = 1e-4);

private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

} // namespace ql

#endif
