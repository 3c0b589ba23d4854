#ifndef QL_LAYOUT_H
#define QL_LAYOUT_H

#include "Common/Progress.h"
#include "Layout/LayoutCorners.h"
#include "Layout/SelectedLine.h"
#include "Mesh/QuadMesh.h"
#include "PortGraph/ExactGeometry.h"

#include <array>
#include <utility>
#include <vector>

namespace ql
{

/// Angle of a patch corner in the integer-grid metric (DESIGN §6).
enum class CornerAngle
{
  Convex, ///< < 180°: a corner
  Flat,   ///< exactly 180°: a T-junction-like visit (C_flat)
  Reflex  ///< > 180°
};

/// A node of the arrangement (DESIGN §6): a singular vertex, or a point where the number of
/// selected lines through it (a piece through it 1, a piece ending there ½, boundary edges
/// counting as lines) is neither 0 nor 1.
struct LayoutNode
{
  int point = -1;               ///< index into Layout::pointFace / pointPosition
  Vertex vertex = invalidIndex; ///< the mesh vertex when the node is one, else invalidIndex
  bool singular = false;        ///< at a singular vertex of the mesh
  bool onBoundary = false;      ///< on the mesh boundary
  int lineEnds = 0;             ///< arcs incident to the node (twice the multiplicity)
  std::vector<int> wedges;      ///< indices into Layout::wedges, counter-clockwise order not kept
};

/// A wedge: one visit of a patch to a node, between two consecutive arcs around the node.
struct LayoutWedge
{
  int node = -1;
  int patch = -1;
  CornerAngle angle = CornerAngle::Convex;
  int firstCorner = -1; ///< polygon corner (Layout::corners) where the wedge starts (CCW)
  int lastCorner = -1;  ///< polygon corner where it ends
  int lineAtStart = -1; ///< selected line bounding the wedge at its start, -1 for the boundary
  int lineAtEnd = -1;   ///< selected line bounding it at its end, -1 for the boundary
};

/// One side of an arc as seen from the patch on its left: polygon edges from node to node.
struct LayoutHalfArc
{
  int arc = -1;
  bool forward = true; ///< runs from arc.fromNode to arc.toNode
  int patch = -1;
  std::vector<int> edges; ///< polygon edges (indices into Layout::corners), in order
};

/// An arc: a piece of a selected line or of the boundary between two nodes (DESIGN §6).
struct LayoutArc
{
  int fromNode = -1; ///< -1 for a node-free closed loop
  int toNode = -1;
  int line = -1;         ///< selected line, -1 for a boundary arc
  int leftHalfArc = -1;  ///< the side seen from the patch on its left (from → to)
  int rightHalfArc = -1; ///< the other side (to → from); -1 for a boundary arc
};

/// A face of the arrangement.
struct LayoutPatch
{
  std::vector<int> polygons; ///< indices into Layout::polygons
  /// Boundary cycles, counter-clockwise (patch on the left), as half-arc indices. The wedge
  /// between consecutive half-arcs is at the node where the first ends.
  std::vector<std::vector<int>> boundaryCycles;
  std::vector<int> visits;             ///< wedges along the boundary cycles, in order
  std::vector<int> innerSingularNodes; ///< singular vertices strictly inside the patch
  int convexCorners = 0, flatVisits = 0, reflexVisits = 0;
  bool hasNodelessBoundary = false; ///< a boundary cycle without any node
  /// Valid (DESIGN §6): one boundary cycle with exactly 4 visits, all convex, nothing inside.
  bool isValid() const
  {
    return boundaryCycles.size() == 1 && visits.size() == 4 && convexCorners == 4 &&
      innerSingularNodes.empty() && !hasNodelessBoundary;
  }
};

/// A convex piece of a face's unit square cut by the selected chords.
struct LayoutPolygon
{
  Face face = invalidIndex;
  int firstCorner = 0;     ///< its corners are Layout::corners[firstCorner .. + numberOfCorners)
  int numberOfCorners = 0; ///< counter-clockwise
  int patch = -1;
};

/// The layout arrangement of a set of selected lines (DESIGN §6).
struct Layout
{
  std::vector<LayoutNode> nodes;
  std::vector<LayoutArc> arcs;
  std::vector<LayoutHalfArc> halfArcs;
  std::vector<LayoutWedge> wedges;
  std::vector<LayoutPatch> patches;
  std::vector<LayoutPolygon> polygons;
  LayoutCornerTable corners;          ///< read as LayoutCorner values (LayoutCorners.h)
  PolygonOfCorner polygonOfCorner;    ///< per corner: its polygon (LayoutCorners.h)
  std::vector<int> patchOfFace;       ///< the patch containing each face's centre (lowest polygon)
  std::vector<Face> pointFace;        ///< per arrangement point: a face containing it
  LayoutPointPositions pointPosition; ///< per point: its position in pointFace
  std::vector<int> nodeOfPoint;       ///< per point: node index or -1
  /// Pairs of selected lines that share a segment (identical or overlapping pieces).
  std::vector<std::pair<int, int>> overlappingLines;
  std::vector<ExactLine> chordSupports; ///< the line of each chord (LayoutCorner::chord)
  /// Per face: (width, height) of its rectangle [0, width] × [0, height] in the grid metric,
  /// for a layout on B's patch grids (buildPatchGridLayout); empty: every face a unit square.
  std::vector<std::array<int, 2>> faceSize;
  int numberOfLines = 0;

  /// The line corner c's outgoing edge lies on, in its face's unit square.
  ExactLine support(int c) const;

  int nextCorner(int c) const
  {
    const LayoutPolygon& p = polygons[polygonOfCorner[c]];
    return c + 1 == p.firstCorner + p.numberOfCorners ? p.firstCorner : c + 1;
  }
  int previousCorner(int c) const
  {
    const LayoutPolygon& p = polygons[polygonOfCorner[c]];
    return c == p.firstCorner ? p.firstCorner + p.numberOfCorners - 1 : c - 1;
  }
};

/// Builds the arrangement of `lines` on `mesh` (DESIGN §6): cuts every face's unit square by
/// its chords into exact convex polygons, glues them across mesh edges that are neither
/// selected nor boundary, finds nodes, wedges, arcs and patches and classifies each wedge by
/// its exact angle. Preconditions: pieces are side pieces covering whole sides or chords
/// between points of the square's boundary; lines are continuous (asserted where it matters).
/// Cost: O(F + Σ chords² per face); no floating point. Reports between its phases to
/// `progress` (OperationAborted when it says stop).
Layout buildLayout(const QuadMesh& mesh,
  const std::vector<SelectedLine>& lines,
  const ProgressCallback& progress = ProgressCallback());

/// The same arrangement on a mesh whose face f is the rectangle [0, w] × [0, h] with
/// (w, h) = faceSize[f] instead of the unit square (corner i at (0,0), (w,0), (w,h), (0,h));
/// the two faces of an edge must give it the same length. Pieces are in those coordinates.
/// This is how the layout is checked on B's patch grids (Layout/PatchGridLayout.h).
Layout buildLayout(const QuadMesh& mesh,
  const std::vector<SelectedLine>& lines,
  const std::vector<std::array<int, 2>>& faceSize,
  const ProgressCallback& progress = ProgressCallback());

} // namespace ql

#endif
