#include "Remesh/FeatureGlue.h"

#include "Common/UnionFind.h"
#include "Matching/MipSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ql
{

//------------------------------------------------------------------------------
FeatureGlue glueOfCut(const QuadMesh& cut,
  const std::vector<Vec3>& cutPositions,
  const std::vector<Vertex>& inputVertex,
  double cornerAngleDegrees)
{
  if (static_cast<int>(inputVertex.size()) != cut.numberOfVertices() ||
    cutPositions.size() != inputVertex.size())
    throw std::invalid_argument("the cut's vertex map needs one input vertex per cut vertex");
  FeatureGlue glue;
  glue.inputVertex = inputVertex;
  int vertices = 0;
  for (const Vertex v : inputVertex)
  {
    if (v < 0)
      throw std::invalid_argument("the cut's vertex map names a negative input vertex");
    vertices = std::max(vertices, v + 1);
  }
  glue.positions.assign(vertices, Vec3::Zero());
  for (size_t c = 0; c < inputVertex.size(); ++c)
    glue.positions[inputVertex[c]] = cutPositions[c];
  std::vector<std::array<Vertex, 4>> faces = cut.faces();
  for (auto& face : faces)
    for (Vertex& v : face)
      v = inputVertex[v];
  glue.input = QuadMesh(vertices, std::move(faces));
  // The feature edges are exactly the edges the cut opened: boundary there, interior here.
  FeatureOptions options;
  options.featureAngleDegrees = 0;
  options.cornerAngleDegrees = cornerAngleDegrees;
  for (Halfedge h = 0; h < cut.numberOfHalfedges(); ++h)
    if (cut.isBoundaryHalfedge(h) && !glue.input.isBoundaryHalfedge(h) &&
      h < glue.input.opposite(h))
      options.userEdges.push_back({ glue.input.tail(h), glue.input.tip(h) });
  glue.features = findFeatureCurves(glue.input, glue.positions, options);
  glue.onCurve.assign(vertices, 0);
  for (Halfedge h = 0; h < glue.input.numberOfHalfedges(); ++h)
    if (glue.features.isFeatureHalfedge[h])
      glue.onCurve[glue.input.tail(h)] = 1;
  return glue;
}

//------------------------------------------------------------------------------
GluePieces findGluePieces(const QuadMesh& cut,
  const Layout& layout,
  const FeatureGlue& glue,
  const std::vector<char>& remeshed)
{
  const QuadMesh& input = glue.input;
  // Pieces end at every node of either side and at every feature corner (curve ends).
  std::vector<char> split(input.numberOfVertices(), 0);
  for (const LayoutNode& node : layout.nodes)
    if (node.vertex != invalidIndex && cut.isBoundaryVertex(node.vertex))
      split[glue.inputVertex[node.vertex]] = 1;
  for (Vertex v = 0; v < input.numberOfVertices(); ++v)
    if (glue.features.isCorner[v])
      split[v] = 1;

  const int arcs = static_cast<int>(layout.arcs.size());
  GluePieces result;
  result.ofArc.assign(arcs, {});
  result.halfedgesOfArc.assign(arcs, {});
  static const ExactPoint squareCorner[4] = { { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  const auto same = [](const ExactPoint& a, const ExactPoint& b)
  {
    return a.x * b.denominator == b.x * a.denominator && a.y * b.denominator == b.y * a.denominator;
  };
  for (int a = 0; a < arcs; ++a)
  {
    const LayoutArc& arc = layout.arcs[a];
    if (arc.line >= 0 || arc.leftHalfArc < 0 || !remeshed[layout.halfArcs[arc.leftHalfArc].patch])
      continue;
    for (const int c : layout.halfArcs[arc.leftHalfArc].edges)
    {
      const int side = layout.corners[c].side;
      if (side < 0 || !same(layout.corners[c].position, squareCorner[side]) ||
        !same(layout.corners[layout.nextCorner(c)].position, squareCorner[(side + 1) & 3]))
        throw std::runtime_error(
          "boundary arc " + std::to_string(a) + " is not made of whole mesh edges");
      result.halfedgesOfArc[a].push_back(
        QuadMesh::halfedge(layout.polygons[layout.polygonOfCorner[c]].face, side));
    }
  }
  // One class per piece: consecutive edges of an arc not separated by a split vertex. An edge of
  // a curve is keyed by its lower halfedge, so that both sides walk the same keys.
  const auto key = [&](Halfedge h)
  { return input.isBoundaryHalfedge(h) ? h : std::min(h, input.opposite(h)); };
  UnionFind classes(input.numberOfHalfedges());
  for (const auto& hs : result.halfedgesOfArc)
    for (size_t i = 1; i < hs.size(); ++i)
      if (!split[input.tail(hs[i])])
        classes.unite(key(hs[i - 1]), key(hs[i]));
  std::vector<int> pieceOfClass(input.numberOfHalfedges(), -1);
  std::vector<char> faceRemeshed(input.numberOfFaces(), 0);
  for (Face f = 0; f < input.numberOfFaces(); ++f)
    faceRemeshed[f] = layout.patchOfFace[f] >= 0 && remeshed[layout.patchOfFace[f]];
  for (int a = 0; a < arcs; ++a)
  {
    const std::vector<Halfedge>& hs = result.halfedgesOfArc[a];
    for (size_t i = 0; i < hs.size();)
    {
      const int root = classes.find(key(hs[i]));
      size_t end = i + 1;
      while (end < hs.size() && classes.find(key(hs[end])) == root)
        ++end;
      const std::vector<Halfedge> run(hs.begin() + i, hs.begin() + end);
      int& piece = pieceOfClass[root];
      if (piece < 0)
      {
        piece = static_cast<int>(result.pieces.size());
        GluePiece made;
        made.halfedges = run;
        made.onCurve = !input.isBoundaryHalfedge(run.front());
        for (const Halfedge h : run)
          if (made.onCurve &&
            (!faceRemeshed[QuadMesh::faceOf(h)] ||
              !faceRemeshed[QuadMesh::faceOf(input.opposite(h))]))
            made.atInputVertices = true;
        result.pieces.push_back(std::move(made));
        result.ofArc[a].push_back({ piece, true });
      }
      else
      {
        const GluePiece& seen = result.pieces[piece];
        if (!seen.onCurve || run.size() != seen.halfedges.size() ||
          run.front() != input.opposite(seen.halfedges.back()))
          throw std::runtime_error("the two sides of a feature curve piece at input vertex " +
            std::to_string(input.tail(run.front())) + " do not match");
        result.ofArc[a].push_back({ piece, false });
      }
      i = end;
    }
  }
  return result;
}

//------------------------------------------------------------------------------
namespace
{

/// The count program of solveGlueCounts; `elastic` gives every arc's sum row a slack (cost
/// 1000 per segment of violation), so that it is always feasible and its violated rows name the
/// arcs that cannot agree.
struct GlueProgram
{
  std::unique_ptr<MipSolver> solver = makeCbcMipSolver();
  std::vector<int> pieceColumn, chordColumn;
  std::vector<std::pair<int, int>> slackOfArc; ///< elastic: per arc (surplus, deficit), or -1
  std::string error;

  GlueProgram(const GluePieces& pieces, const Chords& chords, bool elastic)
  {
    const double infinity = std::numeric_limits<double>::infinity();
    solver->setThreads(1, true);
    solver->setTimeLimit(20);
    solver->setRelativeGap(0);
    const int numberOfPieces = static_cast<int>(pieces.pieces.size());
    pieceColumn.assign(numberOfPieces, -1);
    for (int p = 0; p < numberOfPieces; ++p)
    {
      const GluePiece& piece = pieces.pieces[p];
      const double edges = static_cast<double>(piece.halfedges.size());
      pieceColumn[p] = piece.atInputVertices ? solver->addColumn(0, edges, edges, true)
                                             : solver->addColumn(0, 1, infinity, true);
      if (piece.onCurve && !piece.atInputVertices)
      {
        const int deviation = solver->addColumn(2, 0, infinity, false);
        solver->addRow({ pieceColumn[p], deviation }, { 1, -1 }, -infinity, edges);
        solver->addRow({ pieceColumn[p], deviation }, { 1, 1 }, edges, infinity);
      }
    }
    chordColumn.assign(chords.segments.size(), -1);
    slackOfArc.assign(pieces.ofArc.size(), { -1, -1 });
    for (size_t a = 0; a < pieces.ofArc.size(); ++a)
    {
      if (pieces.ofArc[a].empty())
        continue;
      const int c = chords.chordOfArc[a];
      if (c < 0)
      {
        error = "boundary arc " + std::to_string(a) + " of a remeshed patch has no chord";
        return;
      }
      if (chordColumn[c] < 0)
      {
        const double wanted = chords.segments[c];
        chordColumn[c] = solver->addColumn(0, 1, infinity, true);
        const int deviation = solver->addColumn(1, 0, infinity, false);
        solver->addRow({ chordColumn[c], deviation }, { 1, -1 }, -infinity, wanted);
        solver->addRow({ chordColumn[c], deviation }, { 1, 1 }, wanted, infinity);
      }
      std::vector<int> columns{ chordColumn[c] };
      std::vector<double> coefficients{ 1 };
      for (const auto& [piece, forward] : pieces.ofArc[a])
      {
        (void)forward;
        columns.push_back(pieceColumn[piece]);
        coefficients.push_back(-1);
      }
      if (elastic)
      {
        slackOfArc[a] = { solver->addColumn(1000, 0, infinity, false),
          solver->addColumn(1000, 0, infinity, false) };
        columns.push_back(slackOfArc[a].first);
        coefficients.push_back(1);
        columns.push_back(slackOfArc[a].second);
        coefficients.push_back(-1);
      }
      solver->addRow(columns, coefficients, 0, 0);
    }
  }
};

/// "vertex 12 to 40 (9 edges, fixed: its other side is passed through)": a piece on `input`.
std::string describePiece(const GluePiece& piece, const QuadMesh& input)
{
  std::string text = "vertex " + std::to_string(input.tail(piece.halfedges.front())) + " to " +
    std::to_string(input.tip(piece.halfedges.back())) + " (" +
    std::to_string(piece.halfedges.size()) + (piece.halfedges.size() == 1 ? " edge" : " edges");
  if (piece.atInputVertices)
    text += ", fixed: its other side is passed through";
  return text + ")";
}

/// Why the count program is infeasible: the elastic program's violated arcs, each with the
/// count its chord takes and the sum of its pieces (at most three).
std::string diagnoseGlue(const GluePieces& pieces,
  const Chords& chords,
  const QuadMesh& input,
  std::vector<int>& conflicting)
{
  GlueProgram elastic(pieces, chords, true);
  const MipStatus status = elastic.solver->solve();
  if (!elastic.error.empty() || (status != MipStatus::Optimal && status != MipStatus::Feasible))
    return "";
  const std::vector<double> x = elastic.solver->solution();
  std::string text;
  int named = 0;
  for (size_t a = 0; a < pieces.ofArc.size(); ++a)
  {
    const auto [surplus, deficit] = elastic.slackOfArc[a];
    if (surplus < 0 || x[surplus] + x[deficit] < 0.5)
      continue;
    for (const auto& [piece, forward] : pieces.ofArc[a])
    {
      (void)forward;
      conflicting.push_back(piece);
    }
    if (named == 3)
      continue;
    const int c = chords.chordOfArc[a];
    const long long chord = std::llround(x[elastic.chordColumn[c]]);
    text += named++ ? "; " : ": ";
    // Row: chord - Σ pieces + surplus - deficit = 0.
    text += "arc " + std::to_string(a) + " of chord " + std::to_string(c) + " gets " +
      std::to_string(chord) + " segments from its chord but " +
      std::to_string(chord + std::llround(x[surplus] - x[deficit])) + " from its pieces";
    for (const auto& [piece, forward] : pieces.ofArc[a])
    {
      (void)forward;
      text += " [" + describePiece(pieces.pieces[piece], input) + "]";
    }
  }
  return text;
}

} // namespace

bool solveGlueCounts(const GluePieces& pieces,
  const QuadMesh& input,
  Chords& chords,
  std::vector<int>& pieceSegments,
  std::string& why,
  std::vector<int>* conflictingPieces)
{
  GlueProgram program(pieces, chords, false);
  if (!program.error.empty())
  {
    why = program.error;
    return false;
  }
  const MipStatus status = program.solver->solve();
  if (status != MipStatus::Optimal && status != MipStatus::Feasible)
  {
    std::vector<int> conflicting;
    why = status == MipStatus::Infeasible
      ? "no segment counts glue the two sides of the feature curves (the cut layout forces "
        "different counts on one curve piece" +
        diagnoseGlue(pieces, chords, input, conflicting) + ")"
      : "the glue's segment counts were not found in time";
    std::sort(conflicting.begin(), conflicting.end());
    conflicting.erase(std::unique(conflicting.begin(), conflicting.end()), conflicting.end());
    if (conflictingPieces)
      *conflictingPieces = conflicting;
    return false;
  }
  const std::vector<double> x = program.solver->solution();
  const int numberOfPieces = static_cast<int>(pieces.pieces.size());
  pieceSegments.assign(numberOfPieces, 0);
  for (int p = 0; p < numberOfPieces; ++p)
    pieceSegments[p] = static_cast<int>(std::llround(x[program.pieceColumn[p]]));
  for (size_t c = 0; c < chords.segments.size(); ++c)
    if (program.chordColumn[c] >= 0)
      chords.segments[c] = static_cast<int>(std::llround(x[program.chordColumn[c]]));
  return true;
}

//------------------------------------------------------------------------------
std::vector<std::pair<int, double>> samplesOfPiece(const GluePiece& piece,
  int n,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions)
{
  const int edges = static_cast<int>(piece.halfedges.size());
  std::vector<std::pair<int, double>> samples;
  if (n == edges)
  {
    for (int m = 1; m < n; ++m)
      samples.push_back({ m, 0.0 });
    return samples;
  }
  std::vector<double> cumulative(edges + 1, 0.0);
  for (int k = 0; k < edges; ++k)
    cumulative[k + 1] = cumulative[k] +
      (positions[mesh.tip(piece.halfedges[k])] - positions[mesh.tail(piece.halfedges[k])]).norm();
  int k = 0;
  for (int m = 1; m < n; ++m)
  {
    const double wanted = cumulative[edges] * double(m) / n;
    while (k + 1 < edges && cumulative[k + 1] <= wanted)
      ++k;
    const double span = cumulative[k + 1] - cumulative[k];
    double fraction = span > 0 ? (wanted - cumulative[k]) / span : 0.0;
    fraction = std::min(std::max(fraction, 0.0), 1.0);
    if (fraction > 1 - 1e-12)
      samples.push_back({ k + 1, 0.0 });
    else
      samples.push_back({ k, fraction });
  }
  return samples;
}

} // namespace ql
