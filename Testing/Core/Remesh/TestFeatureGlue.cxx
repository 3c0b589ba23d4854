// The remesh of a layout optimised on the mesh cut open along its feature curves, glued back
// (DESIGN §8, issue 15): on folded plates, a plain one (one patch on each flange) and one with
// two 3–5 singularity pairs on one flange only, whose separatrices end on the crease from one
// side (layout nodes the other flange does not have: the crease is split into pieces whose
// counts both sides share). The glued output must be one conforming quad mesh of the uncut
// plate: every input crease edge an output edge (the crease sampled at the input's vertices),
// every output point on the crease line shared by both flanges, χ, boundary loops and
// singular valences those of the input.
#include "Layout/OptimalLayout.h"
#include "Mesh/FeatureCurves.h"
#include "Mesh/FeatureCut.h"
#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"
#include "PortGraph/PortGraphProblem.h"
#include "Remesh/FeatureGlue.h"
#include "Remesh/PatchRemesher.h"
#include "Remesh/SurfaceSmoothing.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace
{
constexpr double foldDegrees = 60;

ql::QuadMesh connectivity(const ql::PolygonMesh& mesh)
{
  std::vector<std::array<ql::Vertex, 4>> faces;
  for (const auto& q : mesh.polygons)
    faces.push_back({ q[0], q[1], q[2], q[3] });
  return ql::QuadMesh(static_cast<int>(mesh.points.size()), faces);
}

/// `mesh` (at `points`) cut open along `features`, the layout optimised on the cut mesh and the
/// glue that maps the cut back onto `mesh`.
struct CutLayout
{
  CutLayout(const ql::QuadMesh& mesh,
    const std::vector<ql::Vec3>& points,
    const ql::FeatureCurves& features)
    : cut(ql::cutAlongFeatureCurves(mesh, features))
    , mesh(cut.mesh())
    , points(cut.carry(points))
    , layout(ql::optimiseLayout(this->mesh, ql::buildPortGraph(this->mesh), {}))
    , glue(ql::glueOfCut(this->mesh, this->points, cut.inputVertex))
  {
  }
  const ql::FeatureCut cut;
  const ql::QuadMesh mesh;
  const std::vector<ql::Vec3> points;
  const ql::OptimalLayoutResult layout;
  const ql::FeatureGlue glue;
};

/// `mesh` (planar, z = 0) folded up along the line x = column as makeFoldedPlate folds a grid.
ql::PolygonMesh folded(ql::PolygonMesh mesh, double column)
{
  const double angle = foldDegrees * M_PI / 180.0;
  for (ql::Vec3& p : mesh.points)
    if (p.x() > column)
    {
      const double d = p.x() - column;
      p = ql::Vec3(column + d * std::cos(angle), p.y(), d * std::sin(angle));
    }
  return mesh;
}

bool onCrease(const ql::Vec3& p, double column)
{
  return std::abs(p.x() - column) < 1e-9 && std::abs(p.z()) < 1e-9;
}

/// Sorted singular valences (boundary ones offset by 100) of a quad mesh.
std::vector<int> singularValences(const ql::QuadMesh& mesh)
{
  std::vector<int> valences;
  for (ql::Vertex v = 0; v < mesh.numberOfVertices(); ++v)
    if (mesh.valence(v) > 0 && mesh.isSingular(v))
      valences.push_back(mesh.valence(v) + (mesh.isBoundaryVertex(v) ? 100 : 0));
  std::sort(valences.begin(), valences.end());
  return valences;
}

struct Glued
{
  ql::RemeshResult result;
  int layoutPatches = 0;
  int uncutPatches = 0;
};

/// Cut `input` along its feature curves, optimise the layout on the cut mesh and remesh it glued.
Glued glueRemesh(const ql::PolygonMesh& input,
  int sweeps = 30,
  double edgeLength = 0,
  bool portsExpected = true)
{
  const ql::QuadMesh mesh = connectivity(input);
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, input.points);
  const CutLayout cut(mesh, input.points, features);
  // Without ports (singular vertices only at boundary corners) the layout is B itself.
  EXPECT_TRUE(cut.layout.check.isValid() || !portsExpected) << cut.layout.message;
  EXPECT_EQ(cut.glue.features.numberOfFeatureEdges, features.numberOfFeatureEdges);
  ql::RemeshOptions options;
  options.glue = &cut.glue;
  options.smoothing.sweeps = sweeps;
  options.targetEdgeLength = edgeLength;
  Glued glued;
  glued.result = ql::remeshLayout(cut.mesh, cut.points, cut.layout.layout, options);
  glued.layoutPatches = static_cast<int>(cut.layout.layout.patches.size());
  glued.uncutPatches =
    static_cast<int>(ql::optimiseLayout(mesh, ql::buildPortGraph(mesh), {}).layout.patches.size());
  return glued;
}

/// The checks every glued remesh of a folded plate must pass.
void expectGluedPlate(const ql::PolygonMesh& input, const Glued& glued, double column)
{
  const ql::RemeshResult& result = glued.result;
  ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed) << result.message;
  const ql::PolygonMesh& output = result.mesh;
  ASSERT_TRUE(ql::validateQuadMesh(output).isValid());
  const ql::QuadMesh in = connectivity(input), out = connectivity(output);
  EXPECT_EQ(out.eulerCharacteristic(), in.eulerCharacteristic());
  EXPECT_EQ(out.boundaryLoops().size(), in.boundaryLoops().size());
  EXPECT_EQ(singularValences(out), singularValences(in));

  // Every input crease edge is an output edge: the crease is sampled at the input's vertices.
  std::map<std::pair<long, long>, int> outputPoint;
  const auto keyOf = [](const ql::Vec3& p)
  { return std::make_pair(std::lround(p.y() * 1e6), std::lround(p.x() * 1e6)); };
  for (size_t v = 0; v < output.points.size(); ++v)
    if (onCrease(output.points[v], column))
    {
      // One output point per crease position: the two flanges' samples are welded.
      EXPECT_TRUE(outputPoint.emplace(keyOf(output.points[v]), static_cast<int>(v)).second)
        << "two output points at crease position y = " << output.points[v].y();
    }
  std::set<std::pair<int, int>> outputEdges;
  for (const auto& q : output.polygons)
    for (int k = 0; k < 4; ++k)
      outputEdges.insert({ std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4]) });
  int creaseEdges = 0;
  for (const auto& q : input.polygons)
    for (int k = 0; k < 4; ++k)
    {
      const ql::Vec3 &a = input.points[q[k]], &b = input.points[q[(k + 1) % 4]];
      if (!onCrease(a, column) || !onCrease(b, column) || a.y() > b.y())
        continue;
      ++creaseEdges;
      const auto ia = outputPoint.find(keyOf(a)), ib = outputPoint.find(keyOf(b));
      ASSERT_TRUE(ia != outputPoint.end() && ib != outputPoint.end())
        << "crease vertex at y = " << a.y() << " or " << b.y() << " is no output point";
      EXPECT_TRUE(
        outputEdges.count({ std::min(ia->second, ib->second), std::max(ia->second, ib->second) }))
        << "crease edge from y = " << a.y() << " to " << b.y() << " is no output edge";
    }
  EXPECT_GT(creaseEdges, 0);
  // Nothing but crease edges lies on the crease, and no output quad straddles it: every quad is
  // on one flange (its points at x <= column on the flat one, on or above z = 0 on the other).
  for (const auto& q : output.polygons)
  {
    bool flat = false, raised = false;
    for (const int v : q)
    {
      flat = flat || (output.points[v].z() < 1e-9 && output.points[v].x() < column - 1e-9);
      raised = raised || output.points[v].z() > 1e-9;
    }
    EXPECT_FALSE(flat && raised) << "an output quad straddles the crease";
  }
}
} // namespace

TEST(FeatureGlue, FoldedPlateIsGluedAlongItsCrease)
{
  const ql::PolygonMesh input = ql::makeFoldedPlate(8, 6, 4, foldDegrees);
  const Glued glued = glueRemesh(input);
  expectGluedPlate(input, glued, 4);
  EXPECT_EQ(glued.layoutPatches, 2); // one patch per flange: the crease is a layout arc
}

TEST(FeatureGlue, NodesOnOneSideOnlySplitTheOtherSidesArc)
{
  // Two 3–5 pairs on the flat flange; their separatrices end on the crease from the left only.
  const double column = 7;
  const ql::PolygonMesh input = folded(ql::makeGridWithRotatedEdge(11, 8, 2, 3), column);
  const Glued glued = glueRemesh(input);
  expectGluedPlate(input, glued, column);
  // The raised flange is one patch whose crease side is one arc; the flat flange's layout
  // nodes on the crease split it into several pieces, all sampled at the input's vertices.
  EXPECT_GT(glued.layoutPatches, 2);
}

TEST(FeatureGlue, TubeBetweenTwoRimsIsGriddedAtTheSizingAndWeldedToItsCaps)
{
  // Cut along its two rims, the side of a capped cylinder is an annulus without singular vertex
  // (no separatrix layout); each cap a disk with 4 corners (valence 1, no ports: B is the
  // layout), one patch. The side's rows are twice as fine as h = the caps' edge length: passed
  // through, it kept its 4k × rows quads (768) and fixed the rims at their edges; gridded, it
  // is n_around × round(height / h), its rims sampled where the caps' chords put them, welded.
  const int k = 8, rows = 24;
  const double height = 2.4, h = 0.2; // the caps' edges ~0.2, the side's rows 0.1 apart
  const ql::PolygonMesh input = ql::makeCappedCylinder(k, rows, height);
  const Glued glued = glueRemesh(input, 30, h, false);
  const ql::RemeshResult& result = glued.result;
  ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed) << result.message;
  EXPECT_EQ(result.griddedBands, 1);
  EXPECT_EQ(result.passedThroughFaces, 0);
  const ql::PolygonMesh& output = result.mesh;
  ASSERT_TRUE(ql::validateQuadMesh(output).isValid()); // pure quad, manifold
  const ql::QuadMesh in = connectivity(input), out = connectivity(output);
  EXPECT_EQ(out.eulerCharacteristic(), in.eulerCharacteristic());
  EXPECT_TRUE(out.boundaryLoops().empty()) << "an open cut edge: a rim not welded to its cap";
  EXPECT_NEAR(double(output.polygons.size()), result.targetFaces, 0.25 * result.targetFaces);
  for (const auto& q : output.polygons)
    EXPECT_GT(ql::quadScaledJacobian(
                output.points[q[0]], output.points[q[1]], output.points[q[2]], output.points[q[3]]),
      0);

  // The band's faces (not all corners in one cap's plane): about (2π / h) × (height / h).
  const auto inCap = [&](int v, double z) { return std::abs(output.points[v].z() - z) < 1e-9; };
  int bandFaces = 0;
  for (const auto& q : output.polygons)
  {
    bool bottom = true, top = true;
    for (const int v : q)
    {
      bottom = bottom && inCap(v, 0);
      top = top && inCap(v, height);
    }
    bandFaces += bottom || top ? 0 : 1;
  }
  const double sized = (2 * M_PI / h) * (height / h);
  EXPECT_NEAR(bandFaces, sized, 0.25 * sized);
  // Each rim is a closed row of output edges with as many points on both rims (n_around), at
  // the caps' sizing rather than the input's 4k edges.
  const double rimRadius = std::cos(M_PI / (4 * k)) - 1e-9; // the rims are inscribed polygons
  for (const double z : { 0.0, height })
  {
    std::map<int, int> rimNeighbours;
    for (size_t v = 0; v < output.points.size(); ++v)
      if (inCap(static_cast<int>(v), z) &&
        std::hypot(output.points[v].x(), output.points[v].y()) > rimRadius)
        rimNeighbours[static_cast<int>(v)] = 0;
    std::set<std::pair<int, int>> edges;
    for (const auto& q : output.polygons)
      for (int c = 0; c < 4; ++c)
      {
        const int a = q[c], b = q[(c + 1) % 4];
        if (rimNeighbours.count(a) && rimNeighbours.count(b) &&
          edges.insert({ std::min(a, b), std::max(a, b) }).second)
        {
          ++rimNeighbours[a];
          ++rimNeighbours[b];
        }
      }
    const double around = 2 * M_PI / h;
    EXPECT_NEAR(double(rimNeighbours.size()), around, 0.25 * around) << "rim at z = " << z;
    for (const auto& [v, neighbours] : rimNeighbours)
      EXPECT_EQ(neighbours, 2) << "rim point " << v << " at z = " << z;
  }
}

TEST(FeatureGlue, GlueOfCutRestoresTheUncutMesh)
{
  const ql::PolygonMesh input = folded(ql::makeGridWithRotatedEdge(11, 8, 2, 3), 7);
  const ql::QuadMesh mesh = connectivity(input);
  const ql::FeatureCurves features = ql::findFeatureCurves(mesh, input.points);
  const ql::FeatureCut cut = ql::cutAlongFeatureCurves(mesh, features);
  ASSERT_GT(cut.numberOfAddedVertices, 0);
  const ql::FeatureGlue glue = ql::glueOfCut(cut.mesh(), cut.carry(input.points), cut.inputVertex);
  EXPECT_EQ(glue.input.faces(), mesh.faces());
  EXPECT_EQ(glue.positions, input.points);
  EXPECT_EQ(glue.features.isFeatureHalfedge, features.isFeatureHalfedge);
  EXPECT_THROW(ql::glueOfCut(cut.mesh(), input.points, cut.inputVertex), std::invalid_argument);
}

namespace
{
/// Pieces along the bottom row of a 3 x 1 grid, `edges` per piece from the left, fixed (a side
/// passed through) or free: the count program reads only their sizes, its diagnosis their ends.
ql::GluePieces piecesAlongRow(const std::vector<int>& edges, bool fixed)
{
  ql::GluePieces pieces;
  int face = 0;
  for (const int n : edges)
  {
    ql::GluePiece piece;
    for (int k = 0; k < n; ++k)
      piece.halfedges.push_back(ql::QuadMesh::halfedge(face++, 0));
    piece.onCurve = true;
    piece.atInputVertices = fixed;
    pieces.pieces.push_back(piece);
  }
  return pieces;
}
} // namespace

TEST(FeatureGlue, InfeasibleCountsNameTheArcsThatCannotAgree)
{
  const ql::QuadMesh mesh = connectivity(ql::makeGrid(3, 1));
  // Two arcs of one chord on pieces whose other sides are passed through with 2 and 1 edges
  // (cylinder_f1500_s0: a cap's chord from rim to rim over 10 and 9 edges of the regular tube).
  ql::GluePieces pieces = piecesAlongRow({ 2, 1 }, true);
  pieces.ofArc = { { { 0, true } }, { { 1, true } } };
  ql::Chords chords;
  chords.chordOfArc = { 0, 0 };
  chords.segments = { 1 };
  std::vector<int> pieceSegments;
  std::string why;
  std::vector<int> conflicting;
  EXPECT_FALSE(ql::solveGlueCounts(pieces, mesh, chords, pieceSegments, why, &conflicting));
  EXPECT_NE(
    why.find("their sums cannot all hold on arc 0 of chord 0 (its sizing: 1)"), std::string::npos)
    << why;
  EXPECT_NE(why.find("; arc 1 of chord 0"), std::string::npos) << why;
  EXPECT_NE(why.find("fixed: its other side is passed through"), std::string::npos) << why;
  EXPECT_EQ(conflicting, (std::vector<int>{ 0, 1 }));

  // Free pieces, but one arc has a piece more than the other (qex_botijo_quadcover: a chord
  // that reaches both sides of a curve, one side split at a node the other lacks): that piece
  // would need 0 segments.
  pieces = piecesAlongRow({ 2, 1 }, false);
  pieces.ofArc = { { { 0, true } }, { { 0, true }, { 1, true } } };
  chords.segments = { 2 };
  why.clear();
  EXPECT_FALSE(ql::solveGlueCounts(pieces, mesh, chords, pieceSegments, why));
  const std::string firstPiece = "vertex " +
    std::to_string(mesh.tail(ql::QuadMesh::halfedge(0, 0))) + " to " +
    std::to_string(mesh.tip(ql::QuadMesh::halfedge(1, 0))) + " (2 edges)";
  EXPECT_NE(
    why.find("arc 1 of chord 0 (its sizing: 2) [" + firstPiece + "] [vertex"), std::string::npos)
    << why;
  EXPECT_NE(why.find(firstPiece), std::string::npos) << why;
  EXPECT_NE(why.find("(1 edge)"), std::string::npos) << why;
  EXPECT_EQ(why.find("fixed"), std::string::npos) << why;

  // The same conflict beside arcs that agree: only the conflict's arcs and pieces are named
  // (crane_blub_quad: the elastic program under its node budget named an arc outside the
  // conflict, whose crease run's re-cut then dropped: 95.7 % of sharp-edge samples kept, 100 %
  // with the conflict's pieces alone). Pieces 2 and 3 (2 and 1 edges) on arcs 2 and 3 of chord 1,
  // which agree.
  const ql::QuadMesh wide = connectivity(ql::makeGrid(6, 1));
  pieces = piecesAlongRow({ 2, 1, 2, 1 }, false);
  pieces.ofArc = { { { 0, true } },
    { { 0, true }, { 1, true } },
    { { 2, true }, { 3, true } },
    { { 2, true }, { 3, true } } };
  chords.chordOfArc = { 0, 0, 1, 1 };
  chords.segments = { 2, 3 };
  why.clear();
  std::vector<int> named;
  EXPECT_FALSE(ql::solveGlueCounts(pieces, wide, chords, pieceSegments, why, &named));
  EXPECT_EQ(named, (std::vector<int>{ 0, 1 })) << why;
  EXPECT_EQ(why.find("chord 1"), std::string::npos) << why;
  chords.chordOfArc = { 0, 0 };

  // Counts that agree: both arcs get the chord's count, the pieces theirs.
  pieces = piecesAlongRow({ 2, 1 }, false);
  pieces.ofArc = { { { 0, true }, { 1, true } }, { { 0, true }, { 1, true } } };
  chords.segments = { 3 };
  why.clear();
  ASSERT_TRUE(ql::solveGlueCounts(pieces, mesh, chords, pieceSegments, why)) << why;
  EXPECT_EQ(pieceSegments, (std::vector<int>{ 2, 1 }));
  EXPECT_EQ(chords.segments, (std::vector<int>{ 3 }));
}

TEST(FeatureGlue, FewerSegmentsCostMoreOnACurvedCrease)
{
  // The bottom row of a 6 x 1 grid as a crease: straight, skipping a vertex loses nothing; bent
  // into a circular arc, an output edge that skips a vertex misses it by the sagitta.
  ql::PolygonMesh grid = ql::makeGrid(6, 1);
  const ql::QuadMesh mesh = connectivity(grid);
  ql::GluePiece piece;
  piece.onCurve = true;
  for (int f = 0; f < 6; ++f)
    piece.halfedges.push_back(ql::QuadMesh::halfedge(f, 0));
  const std::vector<ql::Halfedge>& row = piece.halfedges;
  for (size_t k = 1; k < row.size(); ++k)
    ASSERT_EQ(mesh.tail(row[k]), mesh.tip(row[k - 1]));
  const auto vertex = [&](size_t k)
  { return k < row.size() ? mesh.tail(row[k]) : mesh.tip(row.back()); };
  // Straight, with noise far below the tolerance.
  std::vector<ql::Vec3> points = grid.points;
  points[vertex(2)].y() += 1e-5;
  ql::setPieceCosts(piece, mesh, points, 1e-3);
  EXPECT_FALSE(piece.curved);
  EXPECT_TRUE(piece.skipCosts.empty());
  EXPECT_EQ(ql::GluePiece::segmentCost, 2);
  // On a circle of radius 4 (0.25 rad per edge) from vertex 0 to 3, then straight on along its
  // tangent to vertex 6: a skip on the arc cuts about 4 (1 - cos 0.25) = 0.12, on the straight
  // part nothing, so its vertices 4 and 5 can both be skipped within the tolerance.
  for (size_t k = 0; k <= 3; ++k)
    points[vertex(k)] = ql::Vec3(4 * std::sin(0.25 * k), 4 * (1 - std::cos(0.25 * k)), 0);
  const ql::Vec3 tangent(std::cos(0.75), std::sin(0.75), 0);
  for (size_t k = 4; k <= 6; ++k)
    points[vertex(k)] = points[vertex(3)] + (k - 3.0) * 4 * std::sin(0.25) * tangent;
  ql::setPieceCosts(piece, mesh, points, 1e-3);
  EXPECT_TRUE(piece.curved);
  EXPECT_EQ(piece.skippable(), 2);
  // Its two straight skips cost 2 each; the arc's (about 0.12 off, 120 tolerances) the most, 12.
  EXPECT_EQ(piece.skipCosts, (std::vector<double>{ 2, 2, 12, 12, 12 }));
  EXPECT_TRUE(std::is_sorted(piece.skipCosts.begin(), piece.skipCosts.end()));
  // Fewer segments skip the straight part's vertices first, then the arc's.
  const std::vector<std::pair<int, double>> order = ql::skipOrder(row, mesh, points, 1e-3);
  ASSERT_EQ(order.size(), 5u);
  EXPECT_TRUE(
    (order[0].first == 4 && order[1].first == 5) || (order[0].first == 5 && order[1].first == 4));
  EXPECT_LE(order[1].second, 1e-3);
  EXPECT_GT(order[2].second, 0.05); // a vertex of the arc: about its sagitta
  const std::vector<std::pair<int, double>> samples =
    ql::samplesOfPiece(piece, 4, mesh, points, 1e-3);
  EXPECT_EQ(samples, (std::vector<std::pair<int, double>>{ { 1, 0.0 }, { 2, 0.0 }, { 3, 0.0 } }));
  // A single edge has no vertex to skip.
  ql::GluePiece single = piece;
  single.halfedges = { row[0] };
  ql::setPieceCosts(single, mesh, points, 1e-3);
  EXPECT_FALSE(single.curved);
  // Two edges whose middle vertex lies 2.5 tolerances off their chord: its skip loses that
  // vertex's sample but keeps the middles of its edges (1.25 off): 2 + 2 × 1.5.
  ql::GluePiece bent = piece;
  bent.halfedges = { row[0], row[1] };
  std::vector<ql::Vec3> flat = grid.points;
  flat[vertex(1)].y() += 2.5e-3;
  ql::setPieceCosts(bent, mesh, flat, 1e-3);
  EXPECT_TRUE(bent.curved);
  EXPECT_EQ(bent.skippable(), 0);
  ASSERT_EQ(bent.skipCosts.size(), 1u);
  EXPECT_NEAR(bent.skipCosts[0], 5.0, 1e-9);
  // 5.5 tolerances off: 2 + 2 × 4.5; 8 off: the most, 2 + 2 × 5.
  flat[vertex(1)].y() = grid.points[vertex(1)].y() + 5.5e-3;
  ql::setPieceCosts(bent, mesh, flat, 1e-3);
  EXPECT_NEAR(bent.skipCosts[0], 11.0, 1e-9);
  flat[vertex(1)].y() = grid.points[vertex(1)].y() + 8e-3;
  ql::setPieceCosts(bent, mesh, flat, 1e-3);
  EXPECT_NEAR(bent.skipCosts[0], 12.0, 1e-9);
}

TEST(FeatureGlue, ACurvedCreaseTakesTheLongerSidesCount)
{
  // cylinder_f1500_s0: a cap's chord runs rim to rim over 10 and 9 edges of its circular rims.
  // Both pieces share one count; at 9 the 10-edge piece skips a rim vertex (a sagitta off the
  // crease), at 10 the 9-edge piece splits an edge in two, which stays on the crease.
  const ql::QuadMesh mesh = connectivity(ql::makeGrid(19, 1));
  ql::Chords chords;
  chords.chordOfArc = { 0, 0 };
  std::vector<int> pieceSegments;
  std::string why;
  for (const bool curved : { true, false })
  {
    ql::GluePieces pieces = piecesAlongRow({ 10, 9 }, false);
    pieces.ofArc = { { { 0, true } }, { { 1, true } } };
    for (ql::GluePiece& piece : pieces.pieces)
    {
      piece.curved = curved;
      // Curved: every skip far off the crease (8: 4 tolerances off, setPieceCosts).
      piece.skipCosts.assign(curved ? piece.halfedges.size() - 1 : 0, 8.0);
    }
    chords.segments = { 9 };
    ASSERT_TRUE(ql::solveGlueCounts(pieces, mesh, chords, pieceSegments, why)) << why;
    // Curved: 10 costs a segment above the sizing (1) and one split edge (2) against a skipped
    // vertex (8); straight: the sizing's 9 and one skipped vertex (2) win.
    EXPECT_EQ(pieceSegments, (curved ? std::vector<int>{ 10, 10 } : std::vector<int>{ 9, 9 }));
    EXPECT_EQ(chords.segments, std::vector<int>{ curved ? 10 : 9 });
  }
}

TEST(FeatureGlue, GluedCountFollowsTheTargetWhereTheCreaseHoldsItsChord)
{
  // A folded plate whose quads are 4× longer along the crease than across: the default h (the
  // mean input edge, ~2.5 across-edges) asks ~1.6 segments per crease edge, but the glue keeps
  // the crease piece at its 10 edges (2 per segment off it against the chord's 1), and that
  // chord runs through both flanges. Sized once, the count stays 10 × the across chords: 50
  // faces against a target of 74 (-33 %); asked again for the missing faces, the across chords
  // make up for it.
  ql::PolygonMesh input = ql::makeFoldedPlate(12, 10, 6, foldDegrees);
  for (ql::Vec3& p : input.points)
    p = ql::Vec3(p.x(), 4 * p.y(), p.z());
  const Glued glued = glueRemesh(input, 5, 0, false);
  const ql::RemeshResult& result = glued.result;
  ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed) << result.message;
  ASSERT_GT(result.targetFaces, 0);
  // The crease keeps its input vertices (10 segments): the glue still decides that chord.
  int creaseEdges = 0;
  for (const auto& q : result.mesh.polygons)
    for (int k = 0; k < 4; ++k)
    {
      const ql::Vec3& a = result.mesh.points[q[k]];
      const ql::Vec3& b = result.mesh.points[q[(k + 1) % 4]];
      creaseEdges += onCrease(a, 6) && onCrease(b, 6);
    }
  EXPECT_EQ(creaseEdges, 2 * 10); // each crease edge seen from both flanges
  EXPECT_NEAR(double(result.mesh.polygons.size()), result.targetFaces, 0.2 * result.targetFaces);
}

TEST(FeatureGlue, PointsOnASmoothCutCurveSlideAlongItUnlessPinned)
{
  // A folded plate cut along its 60° crease (column 6) and along the smooth line x = 3 of its
  // flat flange (a cut curve over edges at 0°, as a dangling crease's continuation is), whose
  // vertices are shifted along it (by up to 0.4 rows, none at the ends, less towards the crease
  // and the boundary): pinned, its points stay at those vertices; sliding, they move along it
  // (towards their neighbours' midpoints) and never off it, while the crease's points stay.
  ql::PolygonMesh input = ql::makeFoldedPlate(12, 10, 6, foldDegrees);
  for (ql::Vec3& p : input.points)
    if (p.x() < 6)
      p = ql::Vec3(
        p.x(), p.y() + 0.4 * std::sin(M_PI * p.y() / 10) * (1 - std::abs(p.x() - 3) / 3), p.z());
  const ql::QuadMesh mesh = connectivity(input);
  ql::FeatureOptions featureOptions;
  std::set<long> rowsY;
  for (const auto& q : input.polygons)
    for (int k = 0; k < 4; ++k)
    {
      const ql::Vec3 &a = input.points[q[k]], &b = input.points[q[(k + 1) % 4]];
      if (std::abs(a.x() - 3) < 1e-9)
        rowsY.insert(std::lround(a.y() * 1e6)); // the line's input vertices
      if (std::abs(a.x() - 3) < 1e-9 && std::abs(b.x() - 3) < 1e-9 && a.y() < b.y())
        featureOptions.userEdges.push_back({ q[k], q[(k + 1) % 4] });
    }
  ASSERT_EQ(featureOptions.userEdges.size(), 10u);
  const CutLayout cut(
    mesh, input.points, ql::findFeatureCurves(mesh, input.points, featureOptions));
  const auto remesh = [&](bool pinned)
  {
    ql::RemeshOptions options;
    options.glue = &cut.glue;
    options.featureAngleDegrees = 35;
    options.pinSmoothCurvePoints = pinned;
    return ql::remeshLayout(cut.mesh, cut.points, cut.layout.layout, options);
  };
  // The output points on the line x = 3, and how many of them lie at an input vertex's y.
  const auto onLine = [&rowsY](const ql::RemeshResult& result, int& atInputVertex)
  {
    int points = 0;
    atInputVertex = 0;
    for (const ql::Vec3& p : result.mesh.points)
      if (std::abs(p.x() - 3) < 1e-9 && std::abs(p.z()) < 1e-9)
      {
        ++points;
        atInputVertex += rowsY.count(std::lround(p.y() * 1e6)) > 0;
      }
    return points;
  };
  int pinnedPoints = 0;
  for (const bool pinned : { true, false }) // pinned first
  {
    SCOPED_TRACE(pinned ? "pinned" : "sliding");
    const ql::RemeshResult result = remesh(pinned);
    Glued glued;
    glued.result = result;
    expectGluedPlate(input, glued, 6); // the crease stays at its input vertices either way
    int atInputVertex = 0;
    const int points = onLine(result, atInputVertex);
    // Points on a curve slide along it only: as many stay on the line as were pinned there.
    EXPECT_GT(points, 2);
    if (pinned)
      pinnedPoints = points;
    EXPECT_EQ(points, pinnedPoints);
    if (pinned)
      EXPECT_EQ(atInputVertex, points) << "a pinned point moved off its input vertex";
    else
      EXPECT_LT(atInputVertex, points) << "no point on the smooth curve slid";
  }
}

namespace
{
/// Two quads, 2 units across and 1 along their shared edge (x = 2, the crease): a flat one and
/// one folded up `degrees` whose outer corners are pushed ±`twist` off its plane.
ql::PolygonMesh foldedQuadPair(double degrees, double twist)
{
  const double fold = degrees * M_PI / 180;
  ql::PolygonMesh input = ql::makeGrid(2, 1);
  for (ql::Vec3& p : input.points)
  {
    const double d = 2 * (p.x() - 1);
    if (d <= 0)
      p = ql::Vec3(2 * p.x(), p.y(), 0);
    else
    {
      const double offset = (p.y() > 0.5 ? 1 : -1) * twist;
      p = ql::Vec3(2 + d * std::cos(fold) - offset * std::sin(fold),
        p.y(),
        d * std::sin(fold) + offset * std::cos(fold));
    }
  }
  return input;
}

/// foldedQuadPair(degrees, twist) with its crease found, cut open and laid out (CutLayout), and
/// the crease halfedges creasesKeptByWholeQuads keeps at 35°.
struct FoldedPairCut
{
  FoldedPairCut(double degrees, double twist)
    : input(foldedQuadPair(degrees, twist))
    , mesh(connectivity(input))
    , features(ql::findFeatureCurves(mesh, input.points))
    , cut(mesh, input.points, features)
    , kept(ql::creasesKeptByWholeQuads(cut.glue, 35))
  {
  }
  const ql::PolygonMesh input;
  const ql::QuadMesh mesh;
  const ql::FeatureCurves features;
  const CutLayout cut;
  const std::vector<char> kept;
};

/// The output edges of `output` on the crease line x = 2, z = 0 of foldedQuadPair (`onCrease`),
/// and how many of them are sharper than 35° (normals by the quads' diagonals, as
/// Testing/RealMeshes/sharp_edges_kept.py measures).
int sharpCreaseEdges(const ql::PolygonMesh& output, int& onCrease)
{
  std::map<std::pair<int, int>, std::vector<ql::Vec3>> normals;
  for (const auto& q : output.polygons)
  {
    const ql::Vec3 n =
      (output.points[q[2]] - output.points[q[0]]).cross(output.points[q[3]] - output.points[q[1]]);
    for (int k = 0; k < 4; ++k)
      normals[{ std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4]) }].push_back(n);
  }
  int sharp = 0;
  onCrease = 0;
  for (const auto& [edge, ns] : normals)
  {
    const ql::Vec3 &a = output.points[edge.first], &b = output.points[edge.second];
    if (std::abs(a.x() - 2) > 1e-9 || std::abs(b.x() - 2) > 1e-9 || std::abs(a.z()) > 1e-9 ||
      std::abs(b.z()) > 1e-9 || ns.size() != 2)
      continue;
    ++onCrease;
    sharp += std::atan2(ns[0].cross(ns[1]).norm(), ns[0].dot(ns[1])) > 35 * M_PI / 180;
  }
  return sharp;
}
} // namespace

TEST(FeatureGlue, AQuadThatKeepsACreaseIsNotSplitIntoRows)
{
  // foldedQuadPair folded 25°, twisted 0.48: the folded quad is bent 49° between its triangles
  // (as crane_spot_quad's quads beside its one-edge creases of 35.03° are bent 51°). Whole, it is
  // 35.2° from the flat one: the crease is sharp; its half beside the crease only 28.2°. At h = 1
  // the sizing splits its 2-unit sides across the crease into 2 rows, and the crease's output
  // edge is not sharp; wanted at their one edge (arcsAcrossCreaseQuads: exactly those two
  // sides), the output quad is the input's and the crease stays sharp.
  const FoldedPairCut fold(25, 0.48);
  ASSERT_EQ(fold.features.numberOfFeatureEdges, 1);
  const CutLayout& cut = fold.cut;
  const ql::FeatureGlue& glue = cut.glue;

  // Only the folded quad's crease halfedge is kept only whole: the flat quad's half is as
  // sharp (35.2°) as the flat quad itself.
  const std::vector<char>& kept = fold.kept;
  ASSERT_EQ(kept.size(), static_cast<size_t>(glue.input.numberOfHalfedges()));
  int keptHalfedges = 0;
  for (ql::Halfedge k = 0; k < glue.input.numberOfHalfedges(); ++k)
    if (kept[k])
    {
      ++keptHalfedges;
      EXPECT_TRUE(glue.features.isFeatureHalfedge[k]);
      double farthest = 0; // the face's largest x: 2 for the flat quad
      for (const ql::Vertex v : glue.input.face(ql::QuadMesh::faceOf(k)))
        farthest = std::max(farthest, glue.positions[v].x());
      EXPECT_GT(farthest, 2.5) << "the flat quad's crease halfedge is marked";
    }
  EXPECT_EQ(keptHalfedges, 1);

  // The arcs found are the folded quad's two sides across the crease, y = 0 and y = 1, each
  // from the crease (x = 2) to its outer edge.
  const std::vector<int> arcs = ql::arcsAcrossCreaseQuads(cut.layout.layout, glue, 35);
  ASSERT_EQ(arcs.size(), 2u);
  std::set<long> sides;
  for (const int a : arcs)
  {
    const ql::LayoutArc& arc = cut.layout.layout.arcs[a];
    const ql::Vertex from = cut.layout.layout.nodes[arc.fromNode].vertex,
                     to = cut.layout.layout.nodes[arc.toNode].vertex;
    ASSERT_NE(from, ql::invalidIndex);
    ASSERT_NE(to, ql::invalidIndex);
    const ql::Vec3 &p = cut.points[from], &q = cut.points[to];
    EXPECT_NEAR(std::min(p.x(), q.x()), 2, 1e-9);
    EXPECT_GT(std::max(p.x(), q.x()), 2.5);
    EXPECT_NEAR(p.y(), q.y(), 1e-9);
    sides.insert(std::lround(p.y()));
  }
  EXPECT_EQ(sides, (std::set<long>{ 0, 1 }));
  EXPECT_TRUE(ql::arcsAcrossCreaseQuads(cut.layout.layout, glue, 0).empty());  // features off
  EXPECT_TRUE(ql::arcsAcrossCreaseQuads(cut.layout.layout, glue, 40).empty()); // no crease

  struct Case
  {
    const char* what;
    bool whole;
    double h;
    size_t faces; // the flat quad in 2 (3 at h = 0.75) rows, the folded one in 1 or as sized
    int sharp;
  };
  for (const Case& c : { Case{ "crease quads kept whole", true, 1, 3, 1 },
         Case{ "as sized", false, 1, 4, 0 },
         // 2.67 h across: longer than a held chord may be (RemeshOptions'
         // maximumHeldChordElements).
         Case{ "too long a chord to hold", true, 0.75, 6, 0 } })
  {
    SCOPED_TRACE(c.what);
    ql::RemeshOptions options;
    options.glue = &glue;
    options.targetEdgeLength = c.h;
    options.keepCreaseQuadsWhole = c.whole;
    const ql::RemeshResult result =
      ql::remeshLayout(cut.mesh, cut.points, cut.layout.layout, options);
    ASSERT_EQ(result.status, ql::RemeshStatus::Remeshed) << result.message;
    ASSERT_TRUE(ql::validateQuadMesh(result.mesh).isValid());
    int onCrease = 0;
    const int sharp = sharpCreaseEdges(result.mesh, onCrease);
    EXPECT_EQ(result.mesh.polygons.size(), c.faces);
    EXPECT_EQ(onCrease, 1); // the crease at its input vertices either way
    EXPECT_EQ(sharp, c.sharp) << (c.sharp ? "" : "the crease survives rows split beside it");
  }
}

TEST(FeatureGlue, APlainFoldKeepsItsCreaseInHalfAQuad)
{
  // foldedQuadPair folded 40° without twist: both quads are planar, so the half of either beside
  // the crease is as sharp (40°) as the whole: no crease is kept only whole, and no chord is
  // wanted at 1 segment.
  const FoldedPairCut fold(40, 0);
  ASSERT_EQ(fold.features.numberOfFeatureEdges, 1);
  const CutLayout& cut = fold.cut;
  const std::vector<char>& kept = fold.kept;
  ASSERT_EQ(kept.size(), static_cast<size_t>(cut.glue.input.numberOfHalfedges()));
  EXPECT_EQ(std::count(kept.begin(), kept.end(), 1), 0);
  EXPECT_TRUE(ql::arcsAcrossCreaseQuads(cut.layout.layout, cut.glue, 35).empty());
}
