// solveGlueClasses (GlueClasses.h) on count programs built by hand, each against the whole
// program's CBC search (solveWholeGlueProgram): the same status, the same optimum, counts that
// glue. The real-mesh test GlueClassesSolveTheWholeCountProgram does the same on remeshes.
#include "Remesh/GlueClasses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
/// A piece of `edges` halfedges (the programs read only their number), on a curve unless
/// `onCurve` is false; `skipCosts` given makes it curved.
ql::GluePiece makePiece(int edges,
  std::vector<double> skipCosts = {},
  bool atInputVertices = false,
  bool onCurve = true)
{
  static int face = 0;
  ql::GluePiece piece;
  for (int k = 0; k < edges; ++k)
    piece.halfedges.push_back(ql::QuadMesh::halfedge(face++, 0));
  piece.onCurve = onCurve;
  piece.atInputVertices = atInputVertices;
  piece.curved = !skipCosts.empty();
  piece.skipCosts = std::move(skipCosts);
  return piece;
}

/// `ofArc` lists each arc's pieces (walked forward); `chordOfArc` its chord; `wanted` per chord.
struct Program
{
  ql::GluePieces pieces;
  ql::Chords chords;
  Program(std::vector<ql::GluePiece> of,
    const std::vector<std::vector<int>>& ofArc,
    std::vector<int> chordOfArc,
    std::vector<int> wanted)
  {
    pieces.pieces = std::move(of);
    for (const std::vector<int>& arc : ofArc)
    {
      pieces.ofArc.emplace_back();
      for (const int p : arc)
        pieces.ofArc.back().push_back({ p, true });
    }
    chords.chordOfArc = std::move(chordOfArc);
    chords.segments = std::move(wanted);
    chords.length.assign(chords.segments.size(), 1.0);
  }
};

bool isFractional(const ql::GlueRelaxation& relaxation)
{
  for (const std::vector<double>* values :
    { &relaxation.pieces, &relaxation.chords, &relaxation.bands })
    for (const double x : *values)
      if (!std::isnan(x) && std::abs(x - std::round(x)) > 1e-6)
        return true;
  return false;
}

/// The merged solves (from the whole LP's optimum; without it; without it and without CBC, as
/// solveGlueCounts first tries) against the whole program: its status, and when optimal its
/// objective and counts that glue. These programs are small enough for the exact search, so
/// the search-only solve must answer too.
void expectTheWholeProgramsAnswer(const Program& program, ql::MipStatus expected)
{
  const ql::GlueCounts whole = ql::solveWholeGlueProgram(program.pieces, program.chords, nullptr);
  ASSERT_EQ(whole.status, expected);
  const ql::GlueRelaxation relaxation =
    ql::relaxWholeGlueProgram(program.pieces, program.chords, nullptr);
  for (const int mode : { 0, 1, 2 })
  {
    SCOPED_TRACE(mode == 0 ? "from the whole LP" : mode == 1 ? "without it" : "search only");
    const ql::GlueCounts merged = ql::solveGlueClasses(
      program.pieces, program.chords, nullptr, mode == 0 ? &relaxation : nullptr, mode == 2);
    ASSERT_EQ(merged.status, expected);
    if (expected != ql::MipStatus::Optimal)
      continue;
    EXPECT_NEAR(merged.objective, whole.objective, 1e-4);
    EXPECT_NEAR(
      ql::glueObjective(merged, program.pieces, program.chords, nullptr), merged.objective, 1e-9);
    for (size_t a = 0; a < program.pieces.ofArc.size(); ++a)
    {
      int sum = 0;
      for (const auto& [piece, forward] : program.pieces.ofArc[a])
      {
        EXPECT_GE(merged.pieceSegments[piece], 1);
        sum += merged.pieceSegments[piece];
      }
      EXPECT_EQ(merged.chordSegments[program.chords.chordOfArc[a]], sum) << "arc " << a;
    }
  }
}
} // namespace

TEST(GlueClasses, SeveralCurvedPiecesInOneClassAddTheirSkipCosts)
{
  // Chord 0's two arcs are one curved piece each (5 and 4 edges): one class of the chord and
  // both pieces, whose cost adds each piece's cheapest skips to the chord's |n - 2|. Chord 1's
  // arc has two pieces (a straight one and the 4-edge curved one's neighbour): a row linking it.
  const Program program({ makePiece(5, { 2, 3, 7, 12 }),
                          makePiece(4, { 2, 2, 5 }),
                          makePiece(3),
                          makePiece(3, { 2, 9 }) },
    { { 0 }, { 1 }, { 2, 3 } },
    { 0, 0, 1 },
    { 2, 3 });
  expectTheWholeProgramsAnswer(program, ql::MipStatus::Optimal);
}

TEST(GlueClasses, FractionalComponentIsSearchedForItsIntegerOptimum)
{
  // Chord 1 (wanted 2) is each of pieces 0 and 1 (one-piece arcs: one class K off any curve),
  // chord 0 (wanted 5) their sum, n_0 = 2 K: the LP takes K = 2.5 (cost 0.5), the integers
  // K = 2, n_0 = 4 (cost 1). The LP must be fractional, or the component's search is not run.
  const Program program({ makePiece(3, {}, false, false), makePiece(2, {}, false, false) },
    { { 0, 1 }, { 0 }, { 1 } },
    { 0, 1, 1 },
    { 5, 2 });
  EXPECT_TRUE(isFractional(ql::relaxWholeGlueProgram(program.pieces, program.chords, nullptr)));
  expectTheWholeProgramsAnswer(program, ql::MipStatus::Optimal);
  const ql::GlueCounts merged = ql::solveGlueClasses(program.pieces, program.chords, nullptr);
  EXPECT_EQ(merged.chordSegments[0], 4);
  EXPECT_EQ(merged.chordSegments[1], 2);
}

TEST(GlueClasses, RowWhoseClassesCancelToOneIsInfeasible)
{
  // Chord 0 is piece 0 (arc 0) and pieces 0 + 1 (arc 1): over classes the row n_0 - n_0 - n_1
  // keeps only -n_1 = 0, which no count >= 1 meets; the whole program is infeasible too.
  const Program program({ makePiece(2), makePiece(2) }, { { 0 }, { 0, 1 } }, { 0, 0 }, { 3 });
  expectTheWholeProgramsAnswer(program, ql::MipStatus::Infeasible);
}

TEST(GlueClasses, CrossingBoundsInOneClassAreInfeasible)
{
  // One chord over two passed-through pieces of 3 and 4 edges: its class is bounded to [4, 3].
  const Program fixed(
    { makePiece(3, {}, true), makePiece(4, {}, true) }, { { 0 }, { 1 } }, { 0, 0 }, { 3 });
  expectTheWholeProgramsAnswer(fixed, ql::MipStatus::Infeasible);
  // A curved piece of 6 edges with 2 skips (>= 4 segments) and a passed-through one of 3.
  const Program curved(
    { makePiece(6, { 2, 2 }), makePiece(3, {}, true) }, { { 0 }, { 1 } }, { 0, 0 }, { 3 });
  expectTheWholeProgramsAnswer(curved, ql::MipStatus::Infeasible);
}
