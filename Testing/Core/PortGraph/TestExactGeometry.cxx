// The exact predicates (ExactGeometry.h), the grid walk of a candidate (RasteriseSeparatrix.h) and
// C_diag (diagonalConflicts), each against values worked out by hand.
#include "PortGraph/Conflicts.h"
#include "PortGraph/ExactGeometry.h"
#include "PortGraph/RasteriseSeparatrix.h"

#include "Mesh/MeshGenerators.h"
#include "Mesh/ValidateQuadMesh.h"

#include "PolyominoCells.h"

#include <gtest/gtest.h>

#include <numeric>

using ql::test::P;

TEST(ExactGeometry, PointsAreNormalised)
{
  const ql::ExactPoint p = P(2, 4, 6);
  EXPECT_EQ(p.x, 1);
  EXPECT_EQ(p.y, 2);
  EXPECT_EQ(p.denominator, 3);
  const ql::ExactPoint q = P(1, -1, -2);
  EXPECT_EQ(q.x, -1);
  EXPECT_EQ(q.y, 1);
  EXPECT_EQ(q.denominator, 2);
  EXPECT_EQ(P(3, 0, 3), P(1, 0, 1));
  EXPECT_NE(P(1, 0, 2), P(1, 0, 1));
  EXPECT_EQ(P(0, 0, 7), P(0, 0, 1));
}

TEST(ExactGeometry, LinesSidesAndIntersections)
{
  const ql::ExactLine diagonal = ql::lineThrough(P(0, 0), P(1, 1));
  EXPECT_EQ(ql::sideOfLine(diagonal, P(1, 1, 2)), 0);
  EXPECT_EQ(ql::sideOfLine(diagonal, P(1, 0)), -ql::sideOfLine(diagonal, P(0, 1)));
  EXPECT_NE(ql::sideOfLine(diagonal, P(1, 0)), 0);
  // Just off the line by 1/10^9: still seen.
  EXPECT_NE(ql::sideOfLine(diagonal, P(500000001, 500000000, 1000000000)), 0);
  const ql::ExactLine anti = ql::lineThrough(P(1, 0), P(0, 1));
  EXPECT_EQ(ql::intersectLines(diagonal, anti), P(1, 1, 2));
  const ql::ExactLine steep = ql::lineThrough(P(0, 0, 3), P(1, 3, 3)); // y = 3x
  EXPECT_EQ(ql::intersectLines(steep, anti), P(1, 3, 4));
  // Points with other denominators on the diagonal lie on it; a parallel line's points do not.
  EXPECT_EQ(ql::sideOfLine(diagonal, P(2, 2, 3)), 0);
  EXPECT_EQ(ql::sideOfLine(diagonal, P(1, 1, 5)), 0);
  EXPECT_EQ(ql::sideOfLine(diagonal, P(2, 1)), ql::sideOfLine(diagonal, P(1, 0))); // parallel
}

TEST(ExactGeometry, FractionsAndDirections)
{
  EXPECT_EQ(ql::compareFractions(1, 3, 2, 6), 0);
  EXPECT_EQ(ql::compareFractions(1, 2, 1, 3), 1);
  EXPECT_EQ(ql::compareFractions(-1, 2, 1, 3), -1);
  EXPECT_EQ(ql::compareFractions(999999999, 1000000000, 999999998, 999999999), 1);
  const ql::ExactLine line = ql::lineThrough(P(0, 0), P(2, 1, 1));
  const ql::Direction forward = ql::directionAlong(line, P(0, 0), P(2, 1));
  const ql::Direction backward = ql::directionAlong(line, P(2, 1), P(0, 0));
  EXPECT_EQ(ql::cross(forward, { 2, 1 }), 0);
  EXPECT_GT(ql::dot(forward, { 2, 1 }), 0);
  EXPECT_LT(ql::dot(backward, { 2, 1 }), 0);
  const ql::Direction east{ 3, 1 };
  const ql::Direction north = ql::rotateQuarterTurns(east, 1);
  EXPECT_EQ(north.x, -1);
  EXPECT_EQ(north.y, 3);
  const ql::Direction back = ql::rotateQuarterTurns(east, -3);
  EXPECT_EQ(back.x, north.x);
  EXPECT_EQ(back.y, north.y);
  const ql::Direction same = ql::rotateQuarterTurns(east, 4);
  EXPECT_EQ(same.x, 3);
  EXPECT_EQ(same.y, 1);
  EXPECT_GT(ql::cross(east, north), 0); // counter-clockwise
  EXPECT_EQ(ql::dot(east, north), 0);
}

namespace
{
/// The grid's halfedge from (x, y) towards +x, and the vertex at (x, y).
ql::Halfedge eastFrom(const ql::PolygonMesh& polygons, const ql::QuadMesh& mesh, int x, int y)
{
  for (ql::Halfedge h = 0; h < mesh.numberOfHalfedges(); ++h)
  {
    const ql::Vec3 &a = polygons.points[mesh.tail(h)], &b = polygons.points[mesh.tip(h)];
    if (a.x() == x && a.y() == y && b.x() == x + 1 && b.y() == y)
      return h;
  }
  return ql::invalidIndex;
}

ql::Vertex vertexAt(const ql::PolygonMesh& polygons, int x, int y)
{
  for (ql::Vertex v = 0; v < static_cast<int>(polygons.points.size()); ++v)
    if (polygons.points[v].x() == x && polygons.points[v].y() == y)
      return v;
  return ql::invalidIndex;
}
} // namespace

TEST(RasteriseSeparatrix, WalksTheCrossedQuadsExactly)
{
  const ql::PolygonMesh polygons = ql::makeGrid(4, 3);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  ql::RasterScratch scratch;
  const ql::Halfedge port = eastFrom(polygons, mesh, 0, 0);
  ASSERT_NE(port, ql::invalidIndex);
  // (0,0) -> (4,3): crosses 4 + 3 - gcd(4, 3) = 6 quads, denominator 12.
  const ql::RasterResult r =
    ql::rasteriseCandidate(mesh, port, +1, 4, 3, vertexAt(polygons, 4, 3), scratch);
  ASSERT_EQ(r.outcome, ql::RasterOutcome::Realised);
  ASSERT_EQ(r.pieces.size(), 6u);
  for (size_t k = 0; k < r.pieces.size(); ++k)
  {
    const ql::SeparatrixPiece& piece = r.pieces[k];
    EXPECT_EQ(piece.denominator, 12);
    // The piece lies on y = 3x/4 in world coordinates, within its quad's unit square.
    const ql::Vec3& origin = polygons.points[mesh.face(piece.face)[0]];
    for (const ql::FacePoint& q : { piece.from, piece.to })
    {
      EXPECT_GE(q.x, 0);
      EXPECT_LE(q.x, 12);
      EXPECT_GE(q.y, 0);
      EXPECT_LE(q.y, 12);
      const double x = origin.x() + q.x / 12.0, y = origin.y() + q.y / 12.0;
      EXPECT_NEAR(y, 0.75 * x, 1e-12) << "piece " << k;
    }
    if (k > 0)
      EXPECT_NE(piece.face, r.pieces[k - 1].face);
  }
  EXPECT_EQ(r.lastFace, r.pieces.back().face);
  // The same segment claimed to end elsewhere, or leaving the mesh on the right.
  EXPECT_EQ(ql::rasteriseCandidate(mesh, port, +1, 4, 3, vertexAt(polygons, 4, 2), scratch).outcome,
    ql::RasterOutcome::WrongEnd);
  EXPECT_EQ(
    ql::rasteriseCandidate(mesh, port, -1, 2, 1, vertexAt(polygons, 2, -1), scratch).outcome,
    ql::RasterOutcome::Boundary);
  // (0,1) -> (6,4) passes the interior vertex (2,2), then the boundary vertex (4,3).
  const ql::PolygonMesh wide = ql::makeGrid(6, 3);
  const ql::QuadMesh wideMesh = ql::toQuadMesh(wide);
  const ql::Halfedge up = eastFrom(wide, wideMesh, 0, 1);
  EXPECT_EQ(ql::rasteriseCandidate(wideMesh, up, +1, 6, 3, vertexAt(wide, 6, 4), scratch).outcome,
    ql::RasterOutcome::SingularOnSegment);
  // (0,0) -> (6,3) passes the interior vertices (2,1) and (4,2): a piece ends and the next one
  // starts at each, in the diagonally opposite quad.
  const ql::RasterResult through = ql::rasteriseCandidate(
    wideMesh, eastFrom(wide, wideMesh, 0, 0), +1, 6, 3, vertexAt(wide, 6, 3), scratch);
  ASSERT_EQ(through.outcome, ql::RasterOutcome::Realised);
  EXPECT_EQ(through.pieces.size(), 6u); // 6 + 3 - gcd(6, 3)
  int atCorners = 0;
  for (const ql::SeparatrixPiece& piece : through.pieces)
    atCorners += (ql::cornerAt(piece.from, piece.denominator) >= 0) +
      (ql::cornerAt(piece.to, piece.denominator) >= 0);
  EXPECT_EQ(atCorners, 6); // both ends of the segment and twice at (2,1) and (4,2)
}

TEST(RasteriseSeparatrix, BaseSeparatrixPiecesLieInBothFaces)
{
  const ql::PolygonMesh polygons = ql::makeGrid(3, 2);
  const ql::QuadMesh mesh = ql::toQuadMesh(polygons);
  // The interior line y = 1 from (0,1) to (3,1).
  std::vector<ql::Halfedge> line;
  for (int x = 0; x < 3; ++x)
    line.push_back(eastFrom(polygons, mesh, x, 1));
  const std::vector<ql::SeparatrixPiece> pieces = ql::baseSeparatrixPieces(mesh, line);
  ASSERT_EQ(pieces.size(), 6u);
  for (size_t k = 0; k < pieces.size(); ++k)
  {
    const ql::SeparatrixPiece& p = pieces[k];
    EXPECT_EQ(p.denominator, 1);
    const ql::Halfedge h = line[k / 2];
    const bool own = p.face == ql::QuadMesh::faceOf(h);
    EXPECT_TRUE(own || p.face == ql::QuadMesh::faceOf(mesh.opposite(h)));
    const int corner = ql::QuadMesh::cornerOf(own ? h : mesh.opposite(h));
    EXPECT_EQ(p.family, corner % 2);
    // Along the side from one corner of the unit square to the next.
    EXPECT_EQ(std::abs(p.from.x - p.to.x) + std::abs(p.from.y - p.to.y), 1);
    EXPECT_GE(ql::cornerAt(p.from, 1), 0);
    EXPECT_GE(ql::cornerAt(p.to, 1), 0);
  }
}

TEST(Conflicts, DiagonalConflictsAreIdenticalPieceSets)
{
  // A hand-made graph: no B, four diagonal candidates and one that is not a diagonal.
  const auto piece = [](ql::Face f, std::int64_t d, ql::FacePoint a, ql::FacePoint b) {
    return ql::SeparatrixPiece{ f, 0, d, a, b };
  };
  ql::PortGraph graph;
  graph.numberOfBaseEdges = 0;
  const auto diagonal = [&](std::vector<ql::SeparatrixPiece> pieces, bool isDiagonal = true)
  {
    ql::PortGraphEdge e;
    e.isDiagonal = isDiagonal;
    e.pieces = std::move(pieces);
    graph.edges.push_back(e);
  };
  diagonal({ piece(0, 1, { 0, 0 }, { 1, 1 }), piece(1, 1, { 0, 0 }, { 1, 1 }) });        // 0
  diagonal({ piece(1, 2, { 2, 2 }, { 0, 0 }), piece(0, 3, { 3, 3 }, { 0, 0 }) });        // 1: = 0
  diagonal({ piece(0, 1, { 0, 0 }, { 1, 1 }) });                                         // 2: part
  diagonal({ piece(0, 1, { 0, 0 }, { 1, 1 }), piece(2, 1, { 0, 0 }, { 1, 1 }) });        // 3
  diagonal({ piece(0, 1, { 0, 0 }, { 1, 1 }), piece(1, 1, { 0, 0 }, { 1, 1 }) }, false); // 4
  EXPECT_EQ(ql::diagonalConflicts(graph), (ql::ConflictPairs{ { 0, 1 } }));
  graph.edges[3].pieces[1].face = 1; // now 3 = 0 = 1
  EXPECT_EQ(ql::diagonalConflicts(graph), (ql::ConflictPairs{ { 0, 1 }, { 0, 3 }, { 1, 3 } }));
  graph.numberOfBaseEdges = 1; // edge 0 is B now: B takes no part in C_diag
  EXPECT_EQ(ql::diagonalConflicts(graph), (ql::ConflictPairs{ { 1, 3 } }));
}
