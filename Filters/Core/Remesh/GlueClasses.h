#ifndef QL_GLUE_CLASSES_H
#define QL_GLUE_CLASSES_H

#include "Matching/MipSolver.h"
#include "Remesh/ChordSizing.h"
#include "Remesh/FeatureGlue.h"

#include <vector>

namespace ql
{

/// The program's objective at the counts of `counts` (status ignored): Σ chords |n_c - wanted|
/// + Σ curve pieces their cost (GluePiece: 2 per segment above the edge count, below it 2 or
/// on a curved piece the cheapest skips) + Σ bands 0.25 |n_around - wanted|. Cost: O(pieces +
/// skips).
double glueObjective(const GlueCounts& counts,
  const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands);

/// The same integer program as solveGlueCounts' (the same optimum), smaller: an arc of one
/// piece (or a band's rim of one) makes its chord's count and the piece's one count, so the
/// counts are merged into classes by those equalities; each class has one convex piecewise
/// linear cost, the sum of its members' (integer breakpoints). What is left are the rows of the
/// arcs and rims of two or more pieces; the classes they link make independent components.
/// With `relaxed` (the whole program's LP optimum) each class starts at its count there: a
/// component left integral keeps those counts (the LP restricted to a component is that
/// component's LP, so an integral optimum there is the integer one). A class in no row takes its
/// cheapest count (the smallest on ties). Each other component is one small integer program over
/// its classes instead of the whole program's columns: an exact search (CountSearch.h: 100 nodes on
/// the costs, then 500 on costs shifted by the rows' multipliers) for one of at most 60 classes
/// that it settles so, else CBC (qex_botijo_quadcover: 1 607 columns and 1 098 rows, one fractional
/// component of 156 classes and 84 sum rows). `searchFirst` (what solveGlueCounts tries before the
/// whole program's LP): NoSolution as soon as a component of at most 60 classes is not settled by
/// the search (there the whole LP decides among ties: torus_f30000_s0's 31-class components, whose
/// counts the classes' LP and CBC chose otherwise, keeping 90 % of its crease samples instead of
/// 100 %); the larger ones, in a program of over 10 000 counts, by one LP over their classes and
/// CBC on those it leaves fractional, without the whole program's LP (qm_hedgehog_spikes: 55 948
/// columns, 24-51 ms, most of its remesh), in a smaller program NoSolution too (the whole LP costs
/// milliseconds there and keeps its ties). Where the optimum is not unique the counts may differ
/// from the whole program's. Status Optimal when every component is, else that of the first that is
/// not: Infeasible proves the whole program infeasible; on any other the caller solves the whole
/// program. The CBC searches share half of GlueCosts::timeLimitSeconds (wall clock): one stopped by
/// it falls back to the whole program, whose optimum may be another among ties, so the counts are
/// deterministic only while the components end within it (milliseconds on the default-path meshes;
/// the exact search is limited by nodes, not time). Cost: O(pieces + arcs
/// + skips) plus the programs.
GlueCounts solveGlueClasses(const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands,
  const GlueRelaxation* relaxed = nullptr,
  bool searchFirst = false);

} // namespace ql

#endif
