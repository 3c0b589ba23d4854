#ifndef QL_SURFACE_SMOOTHING_H
#define QL_SURFACE_SMOOTHING_H

#include "Mesh/FeatureCurves.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"
#include "Remesh/SurfacePoint.h"

#include <vector>

namespace ql
{

/// Options of smoothOnSurface.
struct SmoothingOptions
{
  int sweeps = 30;         ///< Gauss-Seidel sweeps over the moving points at most; 0: none
  double relaxation = 0.8; ///< fraction of the way to the smoothing target per move
  /// A move may lower the worst scaled Jacobian of the quads around a point only while all of
  /// them stay at or above max(acceptedQuality, the mesh's worst element): so the worst element
  /// of the mesh never gets worse and no element is inverted by a move.
  double acceptedQuality = 0.5;
  /// Likewise for the largest aspect ratio (Verdict's) and the largest area deviation
  /// max(A / Ā, Ā / A) from the mean element area Ā around a point: a move may worsen them
  /// only while they stay within these bounds, so long runs cannot trade size and shape away
  /// for the scaled Jacobian (unguarded, 300 sweeps took botijo_miq's area p99/p1 from 228 to
  /// 25 700; guarded, 30 sweeps bring it to 11). A move around an element below
  /// acceptedQuality is a repair: only its scaled Jacobian counts. The area deviation's bound is
  /// what the smallest elements end at (at 3, botijo_quadcover's p1 was 0.35 of the mean area):
  /// 3 -> 2.5 took the default path's area p99 / p1 on botijo_quadcover 6.89 -> 6.24 (its bound
  /// 6.88), suzanne_noeyes 6.82 -> 6.40, the aspect-ratio p99s within 0.02 but gargoyle's 4.72
  /// -> 4.83; 2 did better on the default path (botijo_quadcover 5.64) but took the uncut
  /// suzanne_subdiv_f500's aspect p99 to 2.63, 1.5 let torus_f30000's glued remesh (faces
  /// -42 %) pass the quality guard of `run`.
  double acceptedAspectRatio = 2.0;
  double acceptedAreaDeviation = 2.5;
  /// A point is tried again only after a point of its faces moved more than this × the mean
  /// edge length; the sweeps stop when none did.
  double convergence = 1e-2;
  /// The first sweeps stop early once `stallSweeps` sweeps in a row have not made the spread
  /// (area p99 / p1, aspect-ratio p99) `stallImprovement` smaller (relative) since the last
  /// sweep that did, nor raised the worst scaled Jacobian, nor repaired an element below
  /// acceptedQuality; the global steps take over from there. The local moves shrink a tapered
  /// chord's spread only a few per cent a sweep, where one global step does most of it
  /// (torus_f2000_s0: 30 sweeps took area p99 / p1 from 133 to 27.6, the first global step then
  /// to 11.0). Where a cycle of global steps takes none, the sweeps go on to `sweeps` and the
  /// cycles start again: what the global steps cannot do is left to the sweeps as before. 0 (the
  /// default): the count alone. At 1 (and 5 %) the default path's 28 meshes met their bounds as
  /// before (torus_f2000_s0's area p99 / p1 9.79 -> 9.45, the largest change within a bound
  /// osd_catmark_pawn's 6.67 -> 7.01 of 12.6) and the smoothing's CPU time fell up to a third
  /// (torus_f2000_s3, cylinder_f1500_s0 uncut), but `run --remove-singularity-pairs` refused
  /// every removal on suzanne_noeyes_f2000_s0: its remesh without removal, which the removals'
  /// remeshes are held to, had no inverted element (1 at the count), theirs 1-5.
  int stallSweeps = 0;
  double stallImprovement = 0.05;
  /// A refused move next to an inverted element also tries the parallelogram corner of each
  /// incident quad (SurfaceSmoothing.cxx, repairMove): the smoothing goal does not untangle the
  /// sheared grid of a patch mapped across a removed singularity pair (cylinder_f1500 with
  /// removal: 4 -> 1 inverted elements). Off by default: elsewhere it costs aspect ratio
  /// (fandisk_like_f2000's aspect p99 3.78 -> 4.04).
  bool untangle = false;
  /// Global steps after the sweeps (TangentRelaxation.h): an implicit uniform-Laplacian step
  /// of every movable point in its tangent plane (or along its line), projected onto the
  /// surface, held back around elements it would make too poor, and taken only when it
  /// narrows the mesh's spread of areas and aspect ratios. They move arcs several element
  /// widths, which the local sweeps cannot (a tapered chord, DESIGN §7): torus_f2000_s3's area
  /// p99 / p1 168 -> 8.4. They stop at the first refused step. 0: none.
  int globalSteps = 8;
  /// Damping of those steps, about 1 / (reach in elements)²: 0.1 reaches ~3 elements per step.
  /// (0.01 and 0.003, farther, are refused more often: on torus_f30000 the area p99 / p1 ends
  /// at 30 and 49 against 14.6.)
  double globalDamping = 0.1;
  /// Their solves stop at a residual of this × the right-hand side's (TangentRelaxer::relax):
  /// 1e-3 against 1e-4 took quadwild_joint_fine's uncut solves from 42.5 to 32.4 conjugate-
  /// gradient iterations, with the same figures (area p99 / p1 5.920, aspect p99 1.862 against
  /// 1.863): the steps are held back and judged by figures that the last digits of a
  /// displacement do not change.
  double globalTolerance = 1e-3;
  /// A global step starts at the fraction of the last step taken (1, 1/2, 1/4: see
  /// SurfaceSmoothing.cxx, relaxGlobally), never higher again. Where the larger fractions failed
  /// once they kept failing: starting again at twice the last fraction, or at 1 in every cycle,
  /// left the remeshes of all 28 default-path meshes (ctest -R RemeshDefault) byte-identical and
  /// took the remesh's CPU time per 100 k quads (`bench --until run --cut-features`) of
  /// torus_f30000_s0 from 1.27 s to 1.42 and 1.45 s, torus_f2000_s0's from 1.33 to 1.34 and
  /// 1.43 s. false: every step starts at 1 (the same steps where the larger ones fail again).
  bool globalStartAtLastFraction = true;
  /// Local sweeps after the global steps (when one was taken), kept only if they do not widen
  /// the spread (area p99 / p1, aspect-ratio p99) again.
  int polishSweeps = 10;
  /// Rounds of (global steps until one is refused, polish sweeps) at most; a round whose polish
  /// was not kept, or that took no step, is the last.
  int globalCycles = 3;
  /// A global step may lower an element's scaled Jacobian only while it stays at or above
  /// max(this, the mesh's worst element); it is not taken at all when it makes the area
  /// p99 / p1 or the aspect-ratio p99 of the mesh worse.
  double globalAcceptedQuality = 0.35;
  /// Edges between two points that stay (`movable` 0: the glue's curve points) whose dihedral
  /// angle is above this (degrees) as placed are kept sharp (SharpEdgeGuard.h): no move takes
  /// one below min(its angle as placed, this + 1°). 0: none.
  double sharpEdgeAngle = 0;
  /// Where the projection of a moved interior point onto the input surface stops
  /// (projectOntoSurface's tolerance, in input-face uv units; every point lies on the surface
  /// whatever it is; the walk stops on its step, the distance left is about as small). A try of
  /// the sweeps took ~4 Gauss-Newton steps at 1e-10, the last ones moving the landing by less
  /// than 1e-5 of an input face, far below what the guard and the convergence test (1e-3 and
  /// 1e-2 of an element) can see while output elements are not much smaller than input faces
  /// (the default sizing: the input's mean edge length; a far finer --target-faces would want a
  /// tolerance scaled by the element over the input face): at 1e-5 the 28 default-path
  /// remeshes keep their quality figures to 3 digits (ctest -R RemeshDefault, stats.json) and
  /// the smoothing costs ~10 % less CPU (torus_f2000_s0, crane_blub_quad, quadwild_joint_fine);
  /// at 1e-4 figures start to move (torus_f2000_s3's aspect-ratio p99 1.96 -> 1.98).
  double projectionTolerance = 1e-5;
  /// Threads for the moves of one colour (blocks of points sharing no face); the result does
  /// not depend on it.
  int threads = 2;
};

/// What smoothOnSurface did.
struct SmoothingResult
{
  int sweeps = 0;
  long long moves = 0, rejectedMoves = 0;
  double worstQualityBefore = 0, worstQualityAfter = 0; ///< minimum scaled Jacobian
  long long globalRounds = 0; ///< trial placements of the global steps (all their rounds)
};

/// Verdict's quad scaled Jacobian (the definition vtkMeshQuality reports): at each corner the
/// cross product of its two edges, divided by their lengths, projected on the unit normal of
/// the quad's principal axes; the minimum over the corners. 1 for a square, <= 0 inverted.
double quadScaledJacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Smooths the quad mesh `mesh` on the input surface (DESIGN §7), every point at once: interior
/// points move towards the mean of a Laplacian and a parallelogram target (the position that
/// makes each incident quad a parallelogram) and are projected back onto the input's bilinear
/// surface by walking from their current `where`; boundary points slide along their boundary
/// loop towards the midpoint of their two boundary neighbours; points with `movable` 0,
/// boundary corners (boundary valence != 2) and points that do not lie on a boundary side of
/// the input although they are on the output's boundary stay. A move that would lower the
/// worst quality around the point below the bound of SmoothingOptions::acceptedQuality, or
/// worsen its aspect ratio or area past their bounds, is not taken. Points are moved by
/// colour, in blocks of consecutive points that share no face with the other blocks of their
/// colour, and only while their faces still move (SmoothingOptions::convergence). Connectivity
/// never changes, so valences, χ and boundary loops are kept. Then the global steps
/// (SmoothingOptions::globalSteps) and, if one was taken, the polish sweeps. `mesh.points` and
/// `where` are updated together (points[i] = evaluateSurface(where[i]) for moved points).
/// Deterministic, whatever the thread count. Cost: O(sweeps × points × faces walked per
/// projection). With `features` (findFeatureCurves on `input`), the feature curves are kept (DESIGN
/// §8, SlidingLines.h): a point on a curve slides along it only (towards the midpoint of its two
/// output neighbours on the same curve, or its interior target when it has not exactly two),
/// a point at a feature corner stays, and no other point crosses a feature edge. Without feature
/// edges the result is exactly that of no `features`.
SmoothingResult smoothOnSurface(const QuadMesh& input,
  const std::vector<Vec3>& positions,
  PolygonMesh& mesh,
  std::vector<SurfacePoint>& where,
  const std::vector<char>& movable,
  const SmoothingOptions& options,
  const FeatureCurves* features = nullptr);

} // namespace ql

#endif
