#ifndef QL_TEST_BASE_COMPLEX_CHECKS_H
#define QL_TEST_BASE_COMPLEX_CHECKS_H

#include "BaseComplex/BaseComplex.h"
#include "Mesh/QuadMesh.h"

#include <map>
#include <string>

namespace ql
{
namespace test
{

/// Euler characteristic of B seen as a graph on the surface, computed independently of the
/// face labelling: nodes = singular vertices and vertices where the B-degree is not 2
/// (crossings, separatrix ends on the boundary), arcs = chains of B edges between nodes, a
/// node-free closed chain counts as one node and one arc, faces = the patches. Equals χ(M)
/// when every patch is a disk.
int eulerCharacteristicOfBaseComplexGraph(const QuadMesh& mesh, const BaseComplex& bc);

/// Singular vertices by valence, boundary valences counted as negative keys: equal histograms
/// mean the same singularities (the remesher must keep them, DESIGN §6).
std::map<int, int> singularValenceHistogram(const QuadMesh& mesh);

/// Empty when every trace, traced from its other end, gives the same edges reversed; else a
/// description of the first mismatch.
std::string checkReverseTraces(const QuadMesh& mesh, const TraceSet& traces);

} // namespace test
} // namespace ql

#endif
