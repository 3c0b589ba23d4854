#ifndef QL_BAND_GRID_H
#define QL_BAND_GRID_H

#include "Mesh/QuadMesh.h"
#include "Remesh/SurfacePoint.h"

#include <utility>
#include <vector>

namespace ql
{

/// A component of the cut mesh without singular vertex that is a regular annulus (issue 15): a
/// fillet band or tube between two closed feature curves. It has no separatrix layout, so the
/// remesher cannot size it by chords; instead it is remeshed in its own grid chart, u around
/// (periodic, `around` input edges on each rim) and v across (`across` input rows), rim 0 at
/// v = 0 and rim 1 at v = across. Rule (DESIGN §8 is silent; written here and in
/// PatchRemesher): a band is an n_around × n_across grid whose rims are sampled where the glue
/// puts the neighbours' samples (the sums of the pieces on the two rims are equal, n_around), rim
/// sample i joined to rim sample i by a straight line of the chart, n_across rows between.
struct Band
{
  int around = 0, across = 0;
  std::vector<Face> faces;       ///< row-major: faces[r * around + u]
  std::vector<int> bottomCorner; ///< per entry of `faces`: the corner of its halfedge towards v = r
  std::vector<Halfedge> rim[2];  ///< boundary loops in their own (boundary) order: rim[0] runs
                                 ///< +u along v = 0, rim[1] runs -u along v = across
  double aroundLength = 0;       ///< mean surface length of the two rims
  double acrossLength = 0;       ///< mean length of the columns from rim to rim

  /// The surface point at chart point (u, v), u taken modulo `around`, v clamped to [0, across].
  SurfacePoint point(double u, double v) const;
  /// The chart u of the point `fraction` along rim halfedge `h` (of rim `side`); -1 if `h` is
  /// not on that rim.
  double rimU(int side, Halfedge h, double fraction) const;
};

/// The band of the component holding boundary halfedge `start` of `mesh`, when that component
/// (`faces` faces) is a regular annulus grid: every row of faces closes after the same number
/// (>= 3) of steps around, the first row's outer sides are `start`'s boundary loop, the last
/// row's another, and the rows cover the component exactly. False otherwise (a disk, a strip
/// with ends, a Möbius band, a torus has no boundary). Cost: O(faces).
bool findBand(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  Halfedge start,
  int faces,
  Band& band);

/// Pairs the samples of rim 0 (chart u, increasing in [0, around)) with those of rim 1 (the same
/// number, increasing): the shift s and the unwrapped u of rim 1's sample (i + s) mod n for each
/// i, chosen so that Σ |u1 - u0| is smallest: the rows between run as straight as the samples
/// allow, and sample order is kept (no quad folds over). Cost: O(n²).
std::vector<double> pairRimSamples(const std::vector<double>& u0,
  const std::vector<double>& u1,
  int around,
  int& shift);

} // namespace ql

#endif
