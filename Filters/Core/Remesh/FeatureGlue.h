#ifndef QL_FEATURE_GLUE_H
#define QL_FEATURE_GLUE_H

#include "Layout/Layout.h"
#include "Matching/MipSolver.h"
#include "Mesh/FeatureCurves.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"
#include "Remesh/ChordSizing.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ql
{

/// What a remesh of a mesh cut along its feature curves needs to glue its two sides back
/// (DESIGN §8): the uncut mesh (the same faces, in the same order, so a halfedge id and a surface
/// point mean the same in both), its positions, the curves the cut opened and the vertex map.
struct FeatureGlue
{
  QuadMesh input;
  std::vector<Vec3> positions;     ///< per input vertex
  FeatureCurves features;          ///< on `input`: exactly the edges the cut opened
  std::vector<Vertex> inputVertex; ///< per cut vertex, the input vertex it copies
  std::vector<char> onCurve;       ///< per input vertex: on a feature curve
};

/// The glue of the cut mesh `cut` (positions `cutPositions`, `inputVertex` its map onto the
/// uncut vertices, as FeatureCut gives): the uncut mesh rebuilt by merging the copies, and as its
/// feature curves exactly the edges that are boundary in the cut but interior in the uncut mesh
/// (so user-given feature edges come back too, and nothing the cut did not open).
/// `cornerAngleDegrees` as in FeatureOptions. Throws std::invalid_argument when the map does not
/// fit the cut mesh. Cost: O(V + F log F).
FeatureGlue glueOfCut(const QuadMesh& cut,
  const std::vector<Vec3>& cutPositions,
  const std::vector<Vertex>& inputVertex,
  double cornerAngleDegrees = 35.0);

/// The boundary of the cut mesh split into pieces at every layout node and feature corner: a
/// piece of a feature curve is seen by the patches on both sides (as halfedges running opposite
/// ways), a piece of the input's boundary by one; every boundary arc of a remeshed patch is a
/// sequence of whole pieces. Both sides of a piece must get one segment count (DESIGN §8).
struct GluePiece
{
  std::vector<Halfedge> halfedges; ///< in order, as the first arc that walks it runs
  bool onCurve = false;            ///< feature edges (two sides), else the input's boundary
  bool atInputVertices = false;    ///< a side is passed through: its count is its edge count
  /// The count program's view of a curve piece's shape (setPieceCosts): curved where one of its
  /// vertices lies farther than the tolerance from the chord of its two neighbours.
  bool curved = false;
  /// Cost per segment below / above its edge count (below: on a straight piece); the same for
  /// every piece.
  static constexpr double segmentCost = 2;
  /// Curved: the cost of each vertex skipped, in skipOrder's order (non-decreasing, so that the
  /// count program skips them in that order, as samplesOfPiece does).
  std::vector<double> skipCosts;
  /// How many of the first vertices of skipOrder cost no more than a segment (segmentCost, the
  /// skips within the tolerance): the leading entries of skipCosts at segmentCost.
  int skippable() const
  {
    int count = 0;
    while (size_t(count) < skipCosts.size() && skipCosts[size_t(count)] == segmentCost)
      ++count;
    return count;
  }
};

/// The order in which fewer segments than edges skip the interior vertices 1 .. edges - 1 of the
/// curve `halfedges` (its vertex k is the tail of halfedge k), each with its deviation: the
/// largest distance of an input vertex the merged output edge skips from that edge. Greedy: next
/// the vertex whose skip stays within `tolerance` and merges the shortest span, else the one of
/// least deviation (lowest index on ties). Cost: O(edges²).
std::vector<std::pair<int, double>> skipOrder(const std::vector<Halfedge>& halfedges,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  double tolerance);

/// Sets a curve piece's `curved` and `skipCosts` for the count program: fewer segments
/// skip input vertices, which cuts a curved crease by the skip's deviation (skipOrder). A skip
/// within `tolerance` costs 2 (a straight crease loses nothing); beyond it the merged output edge
/// misses the skipped vertex's sample, and beyond twice the tolerance the middles of the two
/// input edges too: 2 + 2 per tolerance of deviation beyond the first, at most 12 (6 tolerances;
/// skipCosts). (At most 8, suzanne_subdiv_f2000_s0's count program skipped OBJ vertex 1114, 6.5
/// tolerances off, at 152 against 154 with it kept: 98.8 % kept; at most 12 it keeps it, 99.0 %,
/// and crane_blub_quad 99.7 -> 100 %, fandisk_like_f8000_s0 99.3 -> 99.6 %, torus_f30000_s0 90.0
/// -> 100 %, no bound newly missed on the 28 default-path meshes.) One cost of 6 for every skip
/// beyond the tolerance (at 4 the chords of qex_bunny took fewer segments on 13 curved pieces: 97.4
/// % kept, 99.0 % at 6 on its layout of 281 patches, 98.4 % on that of 287) spent as much on a
/// vertex just off the crease as on one far off: graded, qex_bunny keeps 99.4 %. A single cost of 7
/// or more lost other glues (qm_neptune, crane_blub_quad at 10). More segments split input edges:
/// 2, the new quads beside the crease change its dihedral angle a little, which a crease near the
/// feature angle does not survive.
void setPieceCosts(GluePiece& piece,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  double tolerance);

struct GluePieces
{
  std::vector<GluePiece> pieces;
  /// Per layout arc: its pieces in order along the arc's left half-arc, each with `true` when
  /// walked as the piece's own order; empty for arcs that are no boundary of a remeshed patch.
  std::vector<std::vector<std::pair<int, bool>>> ofArc;
  /// Per layout arc: its halfedges in order (boundary arcs of remeshed patches only).
  std::vector<std::vector<Halfedge>> halfedgesOfArc;
  /// Per closed loop given to findGluePieces (a gridded band's rim, BandGrid.h): its pieces in
  /// order, like ofArc, and its halfedges, turned to start at a piece end.
  std::vector<std::vector<std::pair<int, bool>>> ofLoop;
  std::vector<std::vector<Halfedge>> halfedgesOfLoop;
  /// How far a curve sample may lie off the input's crease (1e-4 of the bounding box diagonal,
  /// issue 15's criterion): setPieceCosts and samplesOfPiece read it.
  double tolerance = 0;
};

/// Finds the pieces of the boundary arcs of the remeshed patches (`remeshed` per patch) of
/// `layout` (on the cut mesh) and of the closed boundary `loops` of the cut mesh (halfedges in
/// boundary order: the rims of gridded bands, whose faces count as remeshed). A loop on which
/// no piece would end (a curve between two bands) is split at its smallest input vertex, the
/// same on both sides. Throws std::runtime_error when an arc's boundary edge is only partly a
/// polygon edge (a layout the glue cannot read). Cost: O(boundary edges).
GluePieces findGluePieces(const QuadMesh& cut,
  const Layout& layout,
  const FeatureGlue& glue,
  const std::vector<char>& remeshed,
  const std::vector<std::vector<Halfedge>>& loops = {});

/// Per halfedge of `glue.input`: 1 on a crease halfedge k (a feature edge whose two faces'
/// normals, by their diagonals, are more than `featureAngleDegrees` apart) whose face F keeps it
/// only whole: the half of F beside k (F cut at the middles of its two sides across k, on its
/// bilinear surface) is not sharper than the angle against the face across. All 0 for
/// `featureAngleDegrees` <= 0. Cost: O(halfedges).
std::vector<char> creasesKeptByWholeQuads(const FeatureGlue& glue, double featureAngleDegrees);

/// The arcs of `layout` (on the cut mesh of `glue`) whose chord should not split the input quad
/// beside a crease into rows: an arc that is one whole input edge, a side of an input quad F
/// whose neighbouring side (at either end of the arc) is a crease edge e, where F and the face G
/// across e are sharper than `featureAngleDegrees` (normals by the quads' diagonals, as issue
/// 15's criterion measures) but the half of F beside e (F cut at the middles of its two sides
/// across e, on its bilinear surface) is not. The output quad beside such a crease has F's
/// normal only when it is F whole: a narrower row of a bent F is flatter, and the crease
/// sharpening does not always bring it back. crane_spot_quad's two mirrored one-edge creases of
/// 35.03° (OBJ vertices 759-762, 1888-1889) lie beside quads bent 51° between their triangles,
/// whose sides from the crease (1 input edge, 2.05 h) were sized to 2 segments: output dihedrals
/// 30.1° and 31.0°, its 6 lost samples (98.4 % kept; 100 % with those chords at 1). The remesher
/// wants the chords of these arcs at 1 segment where they are short enough (their longest arc
/// below RemeshOptions::maximumHeldChordElements h). Empty for `featureAngleDegrees` <= 0 or a
/// layout on patch grids (faceSize). Cost: O(arcs).
std::vector<int> arcsAcrossCreaseQuads(const Layout& layout,
  const FeatureGlue& glue,
  double featureAngleDegrees);

/// The count program's costs per segment off a wanted count (solveGlueCounts; GlueClasses.cxx
/// solves the same program merged, so both read them here): a chord's, and a band's, which only
/// breaks ties (below a curve piece's GluePiece::segmentCost or skip cost).
struct GlueCosts
{
  static constexpr double chord = 1;
  static constexpr double band = 0.25;
  /// The wall-clock limit of one CBC search of the program (the whole program's, each of its
  /// LPs' too). Hit, the search ends without proof, and what follows depends on the machine's
  /// load: the glue's counts are deterministic only while its searches end within it (the
  /// programs of the 28 default-path meshes end in milliseconds).
  static constexpr double timeLimitSeconds = 20;
};

/// A gridded band in the count program: the sums of the pieces on its two rims (loops of
/// GluePieces) are one count n_around >= 3, wanted near `wanted` (its sizing); `segments` gets it.
struct GlueBand
{
  int loops[2] = { -1, -1 };
  int wanted = 3;
  int segments = 0;
};

/// Segment counts that glue: one count n_p >= 1 per piece, the count of every chord the sum of
/// its arcs' pieces (each arc), a piece with a passed-through side exactly its edge count.
/// Minimises Σ_c |n_c - chords.segments[c]| + Σ_{curve pieces} cost_p × |n_p - edges(p)|
/// (cost_p: GluePiece::segmentCost either way; below its edge count on a curved piece skipCosts):
/// the chord sizing as far as the glue allows, and curve pieces preferably at the input's
/// resolution, so that they can be sampled at the input's curve vertices (a resampled curved crease
/// misses the crease between its samples), and on a curved crease rather with more segments than
/// fewer. A small integer program (CBC). On success, `chords.segments` holds the new counts and
/// `pieceSegments` one per piece; false (with `why`) when no counts glue; then `why` names up to
/// three arcs that cannot agree (by the input vertices of their pieces on `input`, the uncut mesh),
/// found by a second program whose sums may be violated. `conflictingPieces` (when given) gets the
/// pieces of all those arcs, sorted. `bands` (when given): each band's rims sum to its n_around,
/// which costs |n_around - wanted| like a chord, so that the neighbours' chords decide the rim
/// pieces instead of the band's input edges. Cost: one MIP of (chords + pieces + bands) × 2 columns
/// (two when infeasible). `lpStart` (when given): the whole LP starts from the basis it holds
/// (MipSolver::setLinearStart; the last call's, for the same pieces with other wanted counts)
/// and gets this call's.
bool solveGlueCounts(const GluePieces& pieces,
  const QuadMesh& input,
  Chords& chords,
  std::vector<int>& pieceSegments,
  std::string& why,
  std::vector<int>* conflictingPieces = nullptr,
  std::vector<GlueBand>* bands = nullptr,
  std::shared_ptr<const LinearBasis>* lpStart = nullptr);

/// The counts of solveGlueCounts' program, per piece, chord and band.
struct GlueCounts
{
  MipStatus status = MipStatus::Failed;
  double objective = 0; ///< the program's: Σ chords |n_c - wanted| + Σ piece costs + bands'
  std::vector<int> pieceSegments; ///< per piece
  std::vector<int> chordSegments; ///< per chord; -1 for a chord on no arc with pieces
  std::vector<int> bandSegments;  ///< per band
};

/// An LP optimum of the whole program: per piece, chord (NaN where it has no column), band.
struct GlueRelaxation
{
  std::vector<double> pieces, chords, bands;
};

/// solveGlueCounts' whole program as one CBC search (what it solves when its LP is fractional
/// and solveGlueClasses, GlueClasses.h, does not end optimal; tests compare the two optima).
/// Status Optimal or Feasible (stopped by its limit) with the counts and the objective CBC
/// reports, else the status alone. Cost: one MIP of (chords + pieces + bands) × 2 columns.
GlueCounts solveWholeGlueProgram(const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands);

/// The LP relaxation of solveGlueCounts' whole program (Clp): its optimum, for tests (empty
/// vectors when it has none).
GlueRelaxation relaxWholeGlueProgram(const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands);

/// Where the samples m = 1 .. n-1 of a piece with `n` segments lie along it: (edge index, fraction
/// in [0, 1)) in the piece's own order, so that the output's edges lie on the input's: at the
/// input vertices (fraction 0) when n equals its edge count; with more segments at every input
/// vertex and splitting the input edges into equal parts (longest parts split first); with fewer
/// at the input vertices nearest to equal arc-length positions, or on a curved piece at those
/// skipOrder keeps (`tolerance` its argument). Cost: O(n × edges), O(edges²) curved.
std::vector<std::pair<int, double>> samplesOfPiece(const GluePiece& piece,
  int n,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  double tolerance = 0);

} // namespace ql

#endif
