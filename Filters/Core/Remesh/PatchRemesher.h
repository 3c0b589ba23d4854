#ifndef QL_PATCH_REMESHER_H
#define QL_PATCH_REMESHER_H

#include "Common/Progress.h"
#include "Layout/LayoutCheck.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/QuadMesh.h"
#include "Remesh/SurfacePoint.h"
#include "Remesh/SurfaceSmoothing.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace ql
{

struct FeatureGlue;
struct GluePieces;
struct GlueBand;
struct Chords;

/// How remeshLayout sizes the patches.
enum class RemeshSizing
{
  UniformGrid,      ///< every patch a K×K grid, bilinear in its chart (DESIGN §6, the paper)
  TargetEdgeLength, ///< chord sizing with element size h (DESIGN §7), then smoothing
  TargetFaceCount   ///< chord sizing with the h that gives about N faces, then smoothing
};

/// Options of remeshLayout (DESIGN §6, §7).
struct RemeshOptions
{
  RemeshSizing sizing = RemeshSizing::TargetEdgeLength;
  int resolution = 9; ///< K of UniformGrid; K >= 1
  /// h of TargetEdgeLength; <= 0: the h whose face count is closest to area / h0², h0 the
  /// input's mean edge length (a plain h0 can miss that count by a third through rounding)
  double targetEdgeLength = 0;
  long long targetFaces = 0;  ///< N of TargetFaceCount; > 0
  SmoothingOptions smoothing; ///< the sized modes only; UniformGrid is never smoothed
  /// Singular vertices removed by the layout (DESIGN §9), sorted: a patch holding some of them
  /// (and no other) is remeshed through PatchParametrisation instead of its flat chart.
  std::vector<Vertex> removedSingularities;
  /// The input's feature edges (dihedral angle above this, degrees; findFeatureCurves) are kept
  /// by the smoothing: points on a feature curve slide along it, feature corners stay, no point
  /// crosses a feature edge (DESIGN §8). 0 (or less): off. A mesh without feature edges is
  /// smoothed exactly as with 0.
  double featureAngleDegrees = 35.0;
  /// The user's feature edges (point pairs of the input, e.g. OBJ `l` lines), kept by the
  /// smoothing as the dihedral ones are, also at featureAngleDegrees 0 and however short their
  /// curve. A pair that is no mesh edge throws InvalidFeatureEdgeError. Not used with `glue`.
  std::vector<std::array<Vertex, 2>> userFeatureEdges;
  /// Feature curves shorter than this many element sizes h are not kept (withoutShortCurves).
  double minimumFeatureCurveElements = 4.0;
  /// Before smoothing, points placed near a kept feature curve move onto it
  /// (snapToFeatureCurves), so that rows of the remesh along a crease follow it.
  bool snapToFeatureCurves = true;
  /// The mesh to remesh is the input cut open along its feature curves (FeatureCut.h) and the
  /// layout was optimised on it: glue the two sides of every curve back (DESIGN §8, FeatureGlue.h).
  /// Both sides of a curve piece get one segment count and the same samples, welded into one
  /// point (at the input's curve vertices where the count allows), so the output is a mesh of
  /// the uncut surface whose feature curves are rows of edges. Those curve points stay where they
  /// are placed during smoothing (those on curve edges at or below featureAngleDegrees slide
  /// along their curve unless pinSmoothCurvePoints), the rest smooths on the uncut mesh with the
  /// glue's curves as barriers, and the curve edges sharper than featureAngleDegrees stay so
  /// (SharpEdgeGuard.h); after it, the quads beside a curve edge on an input crease sharper than
  /// the angle but not sharp in the output move until it is (CreaseSharpening.h);
  /// minimumFeatureCurveElements and snapToFeatureCurves are not used. Sized modes only. Not owned;
  /// null: no glue.
  const FeatureGlue* glue = nullptr;
  /// With the glue: curved crease pieces cost more below their edge count and skip their
  /// straightest vertices (setPieceCosts); false: the same cost 2 either way for every piece and
  /// equal arc-length vertex picking (vtkQuadLayoutRemesher::KeepCurvedCreaseVertices).
  bool keepCurvedCreaseVertices = true;
  /// With the glue: a chord across an input quad that keeps a crease (arcsAcrossCreaseQuads: a
  /// one-edge arc beside a crease that half that quad would blunt) whose longest arc is shorter
  /// than maximumHeldChordElements h is wanted at 1 segment; false: at its sizing
  /// (vtkQuadLayoutRemesher::KeepCreaseQuadsWhole).
  bool keepCreaseQuadsWhole = true;
  /// keepCreaseQuadsWhole holds a chord at 1 segment only while its longest arc L < this × h:
  /// L < 2.5 h is what the sizing (round(L / h)) gives 1 or 2 segments, so the element held is no
  /// longer than one of 2 would be. Held whatever their length (crane_blub_quad's chords of 3
  /// segments, up to 2.8 h, taken to 1), crane_blub_quad went from 100 to 99.7 % kept and area
  /// p99/p1 28.7 -> 31.1; held below 2.5 h it is unchanged.
  double maximumHeldChordElements = 2.5;
  /// With the glue: the points on curve edges at or below featureAngleDegrees (a cut curve
  /// continued over smooth edges) stay where placed like those on sharp edges; false: they
  /// slide along their curve (vtkQuadLayoutRemesher::PinSmoothCurvePoints).
  bool pinSmoothCurvePoints = false;
  /// With the glue: called with every count program the remesh solves (its pieces, chords with
  /// their sized counts, and bands), before it is solved; for tests that check the solve on the
  /// programs of real meshes (TestFeatureRemesh.cxx). Empty: not called.
  std::function<void(const GluePieces&, const Chords&, const std::vector<GlueBand>&)>
    glueProgramObserver;
  /// Progress between the steps of remeshLayout (the smoothing reports nothing inside); a
  /// false from it stops the remesh (OperationAborted).
  ProgressCallback progress;
};

/// What remeshLayout did.
enum class RemeshStatus
{
  Remeshed,      ///< every patch of a component with singular vertices became a K×K grid
  PassedThrough, ///< the mesh has no singular vertex: nothing to optimise, output = input
  InvalidLayout  ///< a patch to remesh is not valid (see checkLayout); output left empty
};

/// The remeshed surface. Faces of components without singular vertex are passed through, but
/// for regular annuli of a glued cut (griddedBands, BandGrid.h).
struct RemeshResult
{
  RemeshStatus status = RemeshStatus::InvalidLayout;
  PolygonMesh mesh;                     ///< quads, counter-clockwise like the input
  std::vector<int> patchOfFace;         ///< per output face: layout patch, -1 if passed through
  std::vector<Eigen::Vector2d> patchUv; ///< per output point: (i/n1, j/n2) in the patch that made
                                        ///< it (before smoothing)
  std::vector<SurfacePoint> surfacePoints;    ///< per output point: where it lies on the input
  std::vector<std::pair<int, int>> patchGrid; ///< per layout patch: n1 × n2 (0 × 0 if not remeshed)
  int numberOfChords = 0;                     ///< sized modes: chords of the remeshed patches
  std::vector<int> chordOfArc;    ///< sized modes: per layout arc its chord, -1 if not sized
  std::vector<double> arcLength;  ///< sized modes: per layout arc its surface length
  std::vector<int> segmentsOfArc; ///< per layout arc: its number of segments
  double edgeLength = 0;          ///< sized modes: the element size h used
  double targetFaces = 0; ///< the face count asked for: N, surface area / h², or patches × K²
  SmoothingResult smoothing;
  double remeshSeconds = 0, smoothingSeconds = 0; ///< wall time of the meshing and smoothing
  /// CPU time of the process (all its threads) during the meshing and smoothing together: on a
  /// machine shared with other work the wall time says more about the others.
  double remeshCpuSeconds = 0;
  int remeshedPatches = 0;
  /// Glue: components without singular vertex remeshed as band grids (BandGrid.h) instead of
  /// passed through; their faces have the layout patch of their first input face.
  int griddedBands = 0;
  int passedThroughFaces = 0;
  std::string message; ///< why, when status != Remeshed
  /// Glue whose counts are infeasible: the feature edges (input point pairs) of the pieces on
  /// the arcs that cannot agree; cut without them, the layout may glue.
  std::vector<std::array<int, 2>> ungluedFeatureEdges;
};

/// Remeshes every valid patch of `layout` (DESIGN §6, §7). UniformGrid: a K×K grid per patch,
/// exactly the paper's remesh described below. Sized modes: a patch is an n(c1) × n(c2) grid of
/// its two chords (ChordSizing.h), arcs are sampled by surface arc length, the interior filled by
/// Coons interpolation in the flat chart, and the whole mesh is then smoothed on the surface
/// (SurfaceSmoothing.h); the face count is Σ n(c1) n(c2) + passed-through faces (+ the glue's
/// band grids, n_around × n_across each; targetFaces counts them at the sizing).
/// UniformGrid: develops the patch into
/// its flat integer-grid chart (a rigid transform per polygon: a quarter-turn rotation plus an
/// integer translation), maps the unit square's K×K grid bilinearly onto the chart
/// quadrilateral of its 4 corners, and each chart point back onto the surface by bilinear
/// interpolation of `positions` inside the mesh quad containing it. Nodes are shared by all
/// patches around them and arcs are sampled once and shared by both patches beside them, so
/// the output is conforming and watertight where the input is; it has patches × K² quads,
/// keeps every singular vertex with its valence, χ and the boundary loops.
/// Preconditions: `layout` was built on `mesh`; positions has one entry per vertex.
/// Cost: O(F + output points × smoothing sweeps) with a hash-free cell lookup per patch.
RemeshResult remeshLayout(const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  const Layout& layout,
  const RemeshOptions& options = {});

} // namespace ql

#endif
