#ifndef QL_MATCHING_PROBLEM_GENERATORS_H
#define QL_MATCHING_PROBLEM_GENERATORS_H

#include "Matching/MatchingProblem.h"

#include <cstdint>

namespace ql
{

/// Synthetic instances of P1 (DESIGN §5) for solver tests and benchmarks, made without a mesh.
/// Both keep the shape the port graph guarantees: B is a conflict-free matching covering every
/// ordinary node. Conflicts are precomputed; `conflictsAmong` answers from them in
/// O(Σ partners · log |selection|) and `allConflicts` lists them. Deterministic in the seed.

/// Installs `conflictsAmong` and `allConflicts` answering from a precomputed pair list (in any
/// order, duplicates allowed; each pair is reported once, smaller id first).
void attachConflicts(MatchingProblem& problem, ConflictPairs pairs);

/// Parameters of makeRandomMatchingProblem.
struct RandomMatchingProblemOptions
{
  int ordinaryNodes = 10;           ///< even: B pairs them up
  int virtualNodes = 2;             ///< about half of them are matched in B (to ordinary nodes)
  int extraEdges = 12;              ///< random candidate edges besides B (parallel edges possible)
  double conflictProbability = 0.2; ///< per pair of edges not both in B
  bool integerWeights = true;       ///< else weights get a random fraction
  std::uint32_t seed = 1;
};

/// Random graph: B is a random perfect matching of the ordinary nodes, where some B edges go to
/// a virtual node instead (so that ordinary + matched virtual stay even); extra edges join
/// random nodes; B edges are heavier on average than extra ones, so that the optimum differs
/// from B.
MatchingProblem makeRandomMatchingProblem(const RandomMatchingProblemOptions& options);

/// Parameters of makeCrossingSegmentsProblem.
struct CrossingSegmentsOptions
{
  int columns = 40;            ///< grid points per row (even)
  int rows = 40;               ///< grid rows (even)
  double radius = 2.5;         ///< candidate edges join points at most this far apart (grid units)
  double jitter = 0.2;         ///< random displacement of each grid point, < 0.25
  int boundaryVirtual = 1;     ///< 1: the points of the first column are virtual nodes
  double coneSlope = 1.0;      ///< cone half-width as offset/base: 1 = ±45° (DESIGN §3)
  double baseWeightLow = 3.0;  ///< a B edge weighs 10 × length × U[low, high): B separatrices
  double baseWeightHigh = 8.0; ///< run far, so that the optimum replaces many of them
  std::uint32_t seed = 1;
};

/// Crossing-segment instances resembling the port graph: nodes are jittered grid points; B is a
/// random domino tiling (2×2 blocks of two horizontal or two vertical dominoes) and each node is
/// a port pointing along its domino; a candidate joins p and q within `radius` when each lies in
/// the other's 90° cone; weight = round(10·(base + 2·offset)) along p's direction (B: 10× its
/// length × U[baseWeightLow, baseWeightHigh)). Two segments conflict when they have the same family
/// (horizontal or vertical ports, DESIGN §4) and intersect. Virtual nodes keep only their B edge.
MatchingProblem makeCrossingSegmentsProblem(const CrossingSegmentsOptions& options);

} // namespace ql

#endif
