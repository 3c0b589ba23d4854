#include "Remesh/FeatureGlue.h"

#include "Common/UnionFind.h"
#include "Matching/MipSolver.h"
#include "Remesh/GlueClasses.h"

#include <Eigen/Geometry>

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
namespace
{
/// A crease is curved where one of its vertices lies farther than this share of the bounding
/// box's diagonal from the chord of its neighbours (issue 15's criterion keeps a crease sample
/// within 1e-4 of the diagonal).
constexpr double curvedCreaseTolerance = 1e-4;

/// The mesh halfedge of layout polygon edge `c` (from corner c to the next) when it is a whole
/// side of its face's unit square, else invalidIndex.
Halfedge wholeMeshEdge(const Layout& layout, int c)
{
  static const ExactPoint squareCorner[4] = { { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  const auto same = [](const ExactPoint& a, const ExactPoint& b)
  {
    return a.x * b.denominator == b.x * a.denominator && a.y * b.denominator == b.y * a.denominator;
  };
  const int side = layout.corners[c].side;
  if (side < 0 || !same(layout.corners[c].position, squareCorner[side]) ||
    !same(layout.corners[layout.nextCorner(c)].position, squareCorner[(side + 1) & 3]))
    return invalidIndex;
  return QuadMesh::halfedge(layout.polygons[layout.polygonOfCorner[c]].face, side);
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double squared = ab.squaredNorm();
  const double t = squared > 0 ? std::clamp((p - a).dot(ab) / squared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}
} // namespace

std::vector<std::pair<int, double>> skipOrder(const std::vector<Halfedge>& halfedges,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  double tolerance)
{
  const int edges = static_cast<int>(halfedges.size());
  std::vector<Vec3> p(edges + 1);
  std::vector<double> along(edges + 1, 0.0);
  for (int k = 0; k < edges; ++k)
  {
    p[k] = positions[mesh.tail(halfedges[k])];
    p[k + 1] = positions[mesh.tip(halfedges[k])];
    along[k + 1] = along[k] + (p[k + 1] - p[k]).norm();
  }
  // Kept vertices as a doubly linked list; skipping v merges (previous, v) and (v, next).
  std::vector<int> previous(edges + 1), next(edges + 1);
  for (int k = 0; k <= edges; ++k)
  {
    previous[k] = k - 1;
    next[k] = k + 1;
  }
  std::vector<char> kept(edges + 1, 1);
  const auto deviation = [&](int v)
  {
    double worst = 0;
    for (int i = previous[v] + 1; i < next[v]; ++i)
      worst = std::max(worst, distanceToSegment(p[i], p[previous[v]], p[next[v]]));
    return worst;
  };
  // A vertex's deviation changes only when a neighbour is skipped: cached.
  std::vector<double> cached(edges + 1, 0.0);
  for (int v = 1; v < edges; ++v)
    cached[v] = deviation(v);
  std::vector<std::pair<int, double>> order;
  for (int round = 1; round < edges; ++round)
  {
    int best = -1;
    double bestDeviation = 0, bestKey = 0;
    for (int v = 1; v < edges; ++v)
    {
      if (!kept[v])
        continue;
      const double d = cached[v];
      // Within the tolerance the shortest merged span first (even element sizes), beyond it
      // the least deviation; any skip within the tolerance before any beyond it.
      const double key = d <= tolerance ? along[next[v]] - along[previous[v]] : d;
      const bool within = d <= tolerance, bestWithin = bestDeviation <= tolerance;
      if (best < 0 || (within && !bestWithin) || (within == bestWithin && key < bestKey))
      {
        best = v;
        bestDeviation = d;
        bestKey = key;
      }
    }
    order.push_back({ best, bestDeviation });
    kept[best] = 0;
    next[previous[best]] = next[best];
    previous[next[best]] = previous[best];
    for (const int v : { previous[best], next[best] })
      if (v > 0 && v < edges)
        cached[v] = deviation(v);
  }
  return order;
}

void setPieceCosts(GluePiece& piece,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  double tolerance)
{
  const std::vector<Halfedge>& hs = piece.halfedges;
  piece.curved = false;
  for (size_t k = 1; k < hs.size() && !piece.curved; ++k)
    piece.curved = distanceToSegment(positions[mesh.tail(hs[k])],
                     positions[mesh.tail(hs[k - 1])],
                     positions[mesh.tip(hs[k])]) > tolerance;
  piece.skipCosts.clear();
  if (!piece.curved)
    return;
  double cost = 0;
  for (const auto& [vertex, deviation] : skipOrder(hs, mesh, positions, tolerance))
  {
    (void)vertex;
    // Tolerances beyond the first (a vertex at 2 tolerances keeps its edges' middles: 4), up to
    // 5 of them (12): a vertex far off the crease takes its neighbours' samples with it.
    const double beyond =
      deviation <= tolerance ? 0.0 : (tolerance > 0 ? deviation / tolerance - 1 : 3.0);
    cost = std::max(cost, GluePiece::segmentCost + 2.0 * std::clamp(beyond, 0.0, 5.0));
    piece.skipCosts.push_back(cost);
  }
}

namespace
{
/// How far a curve sample may lie off the input's crease: curvedCreaseTolerance of the input's
/// bounding box diagonal (0 without points).
double creaseTolerance(const FeatureGlue& glue)
{
  Vec3 lowest = Vec3::Constant(std::numeric_limits<double>::infinity()), highest = -lowest;
  for (const Vec3& p : glue.positions)
  {
    lowest = lowest.cwiseMin(p);
    highest = highest.cwiseMax(p);
  }
  return glue.positions.empty() ? 0.0 : curvedCreaseTolerance * (highest - lowest).norm();
}

/// Per input vertex: 1 where pieces end, at every node of either side and at every feature
/// corner (curve ends).
std::vector<char> pieceEnds(const QuadMesh& cut, const Layout& layout, const FeatureGlue& glue)
{
  std::vector<char> split(glue.input.numberOfVertices(), 0);
  for (const LayoutNode& node : layout.nodes)
    if (node.vertex != invalidIndex && cut.isBoundaryVertex(node.vertex))
      split[glue.inputVertex[node.vertex]] = 1;
  for (Vertex v = 0; v < glue.input.numberOfVertices(); ++v)
    if (glue.features.isCorner[v])
      split[v] = 1;
  return split;
}

/// `loops` each turned to start at a piece end, so that no piece wraps around its start; a loop
/// without any end (a curve between two bands: no layout node on either side) first gets one at
/// its smallest input vertex, which both sides of the curve share (marked in `split`).
std::vector<std::vector<Halfedge>> loopsFromPieceEnds(
  const std::vector<std::vector<Halfedge>>& loops,
  const QuadMesh& cut,
  const FeatureGlue& glue,
  std::vector<char>& split)
{
  const auto splitAt = [&](Halfedge h) { return split[glue.inputVertex[cut.tail(h)]] != 0; };
  for (const std::vector<Halfedge>& loop : loops)
    if (std::none_of(loop.begin(), loop.end(), splitAt))
    {
      Vertex smallest = glue.inputVertex[cut.tail(loop.front())];
      for (const Halfedge h : loop)
        smallest = std::min(smallest, glue.inputVertex[cut.tail(h)]);
      split[smallest] = 1;
    }
  std::vector<std::vector<Halfedge>> turned = loops;
  for (std::vector<Halfedge>& loop : turned)
    std::rotate(loop.begin(), std::find_if(loop.begin(), loop.end(), splitAt), loop.end());
  return turned;
}

/// Per layout arc: its halfedges in order, for the boundary arcs of remeshed patches (empty for
/// the others). Throws when such an arc's edge is only partly a mesh edge.
std::vector<std::vector<Halfedge>> halfedgesOfRemeshedArcs(const Layout& layout,
  const std::vector<char>& remeshed)
{
  std::vector<std::vector<Halfedge>> halfedges(layout.arcs.size());
  for (size_t a = 0; a < layout.arcs.size(); ++a)
  {
    const LayoutArc& arc = layout.arcs[a];
    if (arc.line >= 0 || arc.leftHalfArc < 0 || !remeshed[layout.halfArcs[arc.leftHalfArc].patch])
      continue;
    for (const int c : layout.halfArcs[arc.leftHalfArc].edges)
    {
      const Halfedge h = wholeMeshEdge(layout, c);
      if (h == invalidIndex)
        throw std::runtime_error(
          "boundary arc " + std::to_string(a) + " is not made of whole mesh edges");
      halfedges[a].push_back(h);
    }
  }
  return halfedges;
}

/// Per face of the input: 1 when the remesh replaces it (a remeshed patch's, or a gridded band's
/// beside one of `loops`).
std::vector<char> remeshedFaces(const Layout& layout,
  const std::vector<char>& remeshed,
  const std::vector<std::vector<Halfedge>>& loops,
  int faces)
{
  std::vector<char> faceRemeshed(faces, 0);
  for (Face f = 0; f < faces; ++f)
    faceRemeshed[f] = layout.patchOfFace[f] >= 0 && remeshed[layout.patchOfFace[f]];
  for (const auto& loop : loops)
    for (const Halfedge h : loop)
      faceRemeshed[QuadMesh::faceOf(h)] = 1;
  return faceRemeshed;
}
} // namespace

//------------------------------------------------------------------------------
GluePieces findGluePieces(const QuadMesh& cut,
  const Layout& layout,
  const FeatureGlue& glue,
  const std::vector<char>& remeshed,
  const std::vector<std::vector<Halfedge>>& loops)
{
  const QuadMesh& input = glue.input;
  const double tolerance = creaseTolerance(glue);
  std::vector<char> split = pieceEnds(cut, layout, glue);
  const std::vector<std::vector<Halfedge>> turned = loopsFromPieceEnds(loops, cut, glue, split);
  const int arcs = static_cast<int>(layout.arcs.size());
  GluePieces result;
  result.tolerance = tolerance;
  result.halfedgesOfLoop = turned;
  result.ofLoop.assign(turned.size(), {});
  result.ofArc.assign(arcs, {});
  result.halfedgesOfArc = halfedgesOfRemeshedArcs(layout, remeshed);
  // One class per piece: consecutive edges of an arc not separated by a split vertex. An edge of
  // a curve is keyed by its lower halfedge, so that both sides walk the same keys.
  const auto key = [&](Halfedge h)
  { return input.isBoundaryHalfedge(h) ? h : std::min(h, input.opposite(h)); };
  UnionFind classes(input.numberOfHalfedges());
  for (const auto* sequences : { &result.halfedgesOfArc, &result.halfedgesOfLoop })
    for (const auto& hs : *sequences)
      for (size_t i = 1; i < hs.size(); ++i)
        if (!split[input.tail(hs[i])])
          classes.unite(key(hs[i - 1]), key(hs[i]));
  std::vector<int> pieceOfClass(input.numberOfHalfedges(), -1);
  const std::vector<char> faceRemeshed =
    remeshedFaces(layout, remeshed, turned, input.numberOfFaces());
  // Cuts the halfedges `hs` of an arc or loop into its pieces, appended to `ofIt`.
  const auto cutIntoPieces =
    [&](const std::vector<Halfedge>& hs, std::vector<std::pair<int, bool>>& ofIt)
  {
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
        if (made.onCurve)
          setPieceCosts(made, input, glue.positions, tolerance);
        for (const Halfedge h : run)
          if (made.onCurve &&
            (!faceRemeshed[QuadMesh::faceOf(h)] ||
              !faceRemeshed[QuadMesh::faceOf(input.opposite(h))]))
            made.atInputVertices = true;
        result.pieces.push_back(std::move(made));
        ofIt.push_back({ piece, true });
      }
      else
      {
        const GluePiece& seen = result.pieces[piece];
        if (!seen.onCurve || run.size() != seen.halfedges.size() ||
          run.front() != input.opposite(seen.halfedges.back()))
          throw std::runtime_error("the two sides of a feature curve piece at input vertex " +
            std::to_string(input.tail(run.front())) + " do not match");
        ofIt.push_back({ piece, false });
      }
      i = end;
    }
  };
  for (int a = 0; a < arcs; ++a)
    cutIntoPieces(result.halfedgesOfArc[a], result.ofArc[a]);
  for (size_t l = 0; l < turned.size(); ++l)
    cutIntoPieces(turned[l], result.ofLoop[l]);
  return result;
}

//------------------------------------------------------------------------------
std::vector<char> creasesKeptByWholeQuads(const FeatureGlue& glue, double featureAngleDegrees)
{
  const QuadMesh& input = glue.input;
  const std::vector<Vec3>& x = glue.positions;
  std::vector<char> kept(input.numberOfHalfedges(), 0);
  if (!(featureAngleDegrees > 0))
    return kept;
  for (Halfedge k = 0; k < input.numberOfHalfedges(); ++k)
  {
    if (!glue.features.isFeatureHalfedge[k] || input.isBoundaryHalfedge(k) ||
      dihedralAngleDegrees(input, x, k) <= featureAngleDegrees)
      continue;
    const std::array<Vertex, 4>& f = input.face(QuadMesh::faceOf(k));
    const int i = QuadMesh::cornerOf(k);
    const Vec3 &a = x[f[i]], &b = x[f[(i + 1) & 3]], &c = x[f[(i + 2) & 3]], &d = x[f[(i + 3) & 3]];
    // The normals by the quads' diagonals; the half of F beside k: a, b and the middles of its
    // sides b-c and d-a.
    const Vec3 half = (0.5 * (b + c) - a).cross(0.5 * (d + a) - b);
    const Vec3 across = quadNormal(input, x, QuadMesh::faceOf(input.opposite(k)));
    // angleDegrees is 0 against a zero normal: the half of a degenerate input face counts as
    // keeping the crease, so its chord is sized as usual rather than held at one segment (a raw
    // atan2 of a zero vector could give 180 and hold it).
    kept[k] = angleDegrees(half, across) <= featureAngleDegrees;
  }
  return kept;
}

//------------------------------------------------------------------------------
std::vector<int> arcsAcrossCreaseQuads(const Layout& layout,
  const FeatureGlue& glue,
  double featureAngleDegrees)
{
  std::vector<int> found;
  if (!(featureAngleDegrees > 0) || !layout.faceSize.empty())
    return found;
  const QuadMesh& input = glue.input;
  const std::vector<char> kept = creasesKeptByWholeQuads(glue, featureAngleDegrees);
  for (int a = 0; a < static_cast<int>(layout.arcs.size()); ++a)
  {
    const int left = layout.arcs[a].leftHalfArc;
    if (left < 0 || layout.halfArcs[left].edges.size() != 1)
      continue;
    const Halfedge h = wholeMeshEdge(layout, layout.halfArcs[left].edges.front());
    if (h == invalidIndex)
      continue; // not one whole input edge
    bool across = false;
    for (const Halfedge g : { h, input.opposite(h) })
      if (g != invalidIndex)
        across = across || kept[QuadMesh::next(g)] || kept[QuadMesh::prev(g)];
    if (across)
      found.push_back(a);
  }
  return found;
}

//------------------------------------------------------------------------------
namespace
{

/// The count program of solveGlueCounts; `elastic` gives every arc's sum row a slack (cost
/// 1000 per segment of violation), so that it is always feasible and its violated rows name the
/// arcs that cannot agree. `integer` false: its LP relaxation (the counts continuous). `arcRows`
/// (when given): only the arcs with a nonzero entry get their sum row.
struct GlueProgram
{
  std::unique_ptr<MipSolver> solver = makeCbcMipSolver();
  std::vector<int> pieceColumn, chordColumn, bandColumn;
  std::vector<std::pair<int, int>> slackOfArc; ///< elastic: per arc (surplus, deficit), or -1
  std::string error;

  /// A curve piece's row n_p - more + fewer = edges(p), its deviations from its edge count
  /// priced per segment (pieceCosts).
  void addDeviationRow(const GluePiece& piece, int column, bool elastic)
  {
    const double infinity = std::numeric_limits<double>::infinity();
    const double edges = static_cast<double>(piece.halfedges.size());
    // Per segment either way (samplesOfPiece, pieceCosts): fewer segments skip input
    // vertices, each output edge that does cutting the corner of a curved crease; more split
    // input edges, on the crease, but beside new quads. (1 for more everywhere took
    // cylinder_f1500_s0 from 94.3 to 97.2 % kept but qm_aquadom_quad from 100 to 97.3: its
    // 35.1° crease falls below the angle beside them; 4 for fewer on curved creases only:
    // cylinder 100 %, aquadom 100 %; 6: qex_bunny 97.4 -> 99.0 %, suzanne_subdiv_f2000_s0
    // 97.5 -> 97.9 %; 7 and more took qm_neptune's glued remesh to 20 inverted elements
    // against the input's 17 (13 at 4, 16 at 6), so run fell back uncut: 99.1 -> 25-45 %.
    // Now graded by each skip's deviation, 2 to 8 (setPieceCosts): qex_bunny 99.4 %, qm_neptune
    // glued at ε 0, 99.2 %.) n_p - more + fewer = edges(p); each side its own cost.
    // The elastic program only names arcs that cannot agree (its slacks cost 1000), but
    // under its node budget the costs change which ones its first solution names, and so
    // what run cuts again: it keeps the symmetric 2 (crane_blub_quad's re-cut with the
    // curved costs there went another way and fell back uncut, 95.7 -> 10.3 % kept).
    const int more = solver->addColumn(GluePiece::segmentCost, 0, infinity, false);
    std::vector<int> columns{ column, more };
    std::vector<double> coefficients{ 1, -1 };
    if (elastic || !piece.curved)
      columns.push_back(solver->addColumn(GluePiece::segmentCost, 0, infinity, false));
    else
      // One column per vertex a curved piece can skip, each its cost (skipOrder's order,
      // which samplesOfPiece follows; the costs do not decrease, so the program takes them
      // in that order): the vertices within the tolerance cost 2 (qex_botijo_quadcover's
      // creases have such straight stretches), those beyond it more, the farther they are.
      for (const double cost : piece.skipCosts)
        columns.push_back(solver->addColumn(cost, 0, 1, false));
    coefficients.resize(columns.size(), 1);
    solver->addRow(columns, coefficients, edges, edges);
  }

  GlueProgram(const GluePieces& pieces,
    const Chords& chords,
    bool elastic,
    const std::vector<GlueBand>* bands,
    bool integer = true,
    const std::vector<char>* arcRows = nullptr)
  {
    const double infinity = std::numeric_limits<double>::infinity();
    solver->setThreads(1, true);
    solver->setTimeLimit(GlueCosts::timeLimitSeconds);
    solver->setRelativeGap(0);
    const int numberOfPieces = static_cast<int>(pieces.pieces.size());
    pieceColumn.assign(numberOfPieces, -1);
    for (int p = 0; p < numberOfPieces; ++p)
    {
      const GluePiece& piece = pieces.pieces[p];
      const double edges = static_cast<double>(piece.halfedges.size());
      pieceColumn[p] = piece.atInputVertices ? solver->addColumn(0, edges, edges, integer)
                                             : solver->addColumn(0, 1, infinity, integer);
      if (piece.onCurve && !piece.atInputVertices)
        addDeviationRow(piece, pieceColumn[p], elastic);
    }
    chordColumn.assign(chords.segments.size(), -1);
    slackOfArc.assign(pieces.ofArc.size(), { -1, -1 });
    for (size_t a = 0; a < pieces.ofArc.size(); ++a)
    {
      if (pieces.ofArc[a].empty() || (arcRows && !(*arcRows)[a]))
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
        chordColumn[c] = solver->addColumn(0, 1, infinity, integer);
        const int deviation = solver->addColumn(GlueCosts::chord, 0, infinity, false);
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
    // A band's rims: n_around - Σ pieces = 0 on each. Its sizing only breaks ties (0.25 per
    // segment, below a curve piece's 1 or 2): the neighbours' chords decide, and where they do
    // not the rims stay at the input's vertices. At a chord's weight it pulled quadwild_joint's
    // chords down to 1 segment on a 2-edge patch side bent at its node: an inverted quad.
    // Kept hard in the elastic program too: its rims have equal edge counts, so pieces fixed at
    // theirs never contradict it, and free pieces can always follow.
    for (const GlueBand& band : bands ? *bands : std::vector<GlueBand>{})
    {
      const double wanted = band.wanted;
      bandColumn.push_back(solver->addColumn(0, 3, infinity, integer));
      const int deviation = solver->addColumn(GlueCosts::band, 0, infinity, false);
      solver->addRow({ bandColumn.back(), deviation }, { 1, -1 }, -infinity, wanted);
      solver->addRow({ bandColumn.back(), deviation }, { 1, 1 }, wanted, infinity);
      for (const int loop : band.loops)
      {
        std::vector<int> columns{ bandColumn.back() };
        std::vector<double> coefficients{ 1 };
        for (const auto& [piece, forward] : pieces.ofLoop[loop])
        {
          (void)forward;
          columns.push_back(pieceColumn[piece]);
          coefficients.push_back(-1);
        }
        solver->addRow(columns, coefficients, 0, 0);
      }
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

/// One least set of arcs whose sums cannot all hold, even with the counts continuous: an
/// irreducible infeasible subset of the arc rows of the LP relaxation (the pieces' bounds and the
/// bands' rows always held), by the binary additive method (Junker's QuickXplain in its simplest
/// form): O(k log arcs) LPs for k arcs found. Empty when the relaxation with every row is
/// feasible (a conflict of integrality alone). Why: the elastic program names the arcs of one
/// cheap violation, not those of the conflict; on crane_blub_quad it named arc 311 (vertex 59 to
/// 56, 8 edges) where the conflict is chord 44 = p68 + p69 beside chord 51 = p68 on one side of
/// a curve and chords 44 = 51 = p84 on the other, so run's re-cut dropped a crease that glued.
std::vector<int> leastConflictingArcs(const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands)
{
  std::vector<int> candidates;
  for (size_t a = 0; a < pieces.ofArc.size(); ++a)
    if (!pieces.ofArc[a].empty())
      candidates.push_back(static_cast<int>(a));
  std::vector<char> rows(pieces.ofArc.size(), 0);
  const auto feasibleWith = [&](const std::vector<int>& found, size_t prefix)
  {
    std::fill(rows.begin(), rows.end(), 0);
    for (const int a : found)
      rows[a] = 1;
    for (size_t i = 0; i < prefix; ++i)
      rows[candidates[i]] = 1;
    GlueProgram lp(pieces, chords, false, bands, false, &rows);
    return lp.error.empty() && lp.solver->solve() != MipStatus::Infeasible;
  };
  std::vector<int> found;
  if (feasibleWith(found, candidates.size()))
    return {};
  // Invariant: found + candidates is infeasible. The shortest prefix of candidates that keeps it
  // so ends with an arc of the conflict; the rest of the conflict lies before it.
  while (!candidates.empty() && feasibleWith(found, 0))
  {
    size_t lo = 1, hi = candidates.size();
    while (lo < hi)
    {
      const size_t mid = (lo + hi) / 2;
      if (feasibleWith(found, mid))
        lo = mid + 1;
      else
        hi = mid;
    }
    found.push_back(candidates[lo - 1]);
    candidates.resize(lo - 1);
  }
  std::sort(found.begin(), found.end());
  return found;
}

/// "arc 3 of chord 1 (its sizing: 4) [vertex ...]": an arc and its pieces; `counts` (when not
/// empty) replaces the sizing's part.
std::string describeArc(int a,
  const std::string& counts,
  const GluePieces& pieces,
  const Chords& chords,
  const QuadMesh& input)
{
  const int c = chords.chordOfArc[a];
  std::string text = "arc " + std::to_string(a) + " of chord " + std::to_string(c) +
    (counts.empty() ? " (its sizing: " + std::to_string(chords.segments[c]) + ")" : counts);
  for (const auto& [piece, forward] : pieces.ofArc[a])
  {
    (void)forward;
    text += " [" + describePiece(pieces.pieces[piece], input) + "]";
  }
  return text;
}

/// Why the count program is infeasible: the arcs of a least conflict (leastConflictingArcs),
/// each with its chord's wanted count and the sum of its pieces' edge counts; else (integrality
/// alone) the elastic program's violated arcs, each with the count its chord takes and the sum of
/// its pieces. At most three named; `conflicting` gets the pieces of all of them.
std::string diagnoseGlue(const GluePieces& pieces,
  const Chords& chords,
  const QuadMesh& input,
  const std::vector<GlueBand>* bands,
  std::vector<int>& conflicting)
{
  std::string text;
  int named = 0;
  const std::vector<int> least = leastConflictingArcs(pieces, chords, bands);
  for (const int a : least)
  {
    for (const auto& [piece, forward] : pieces.ofArc[a])
    {
      (void)forward;
      conflicting.push_back(piece);
    }
    if (named == 3)
      continue;
    text += named++ ? "; " : ": their sums cannot all hold on ";
    text += describeArc(a, "", pieces, chords, input);
  }
  if (!least.empty())
    return text;
  GlueProgram elastic(pieces, chords, true, bands);
  // Any solution names arcs that cannot agree; proving the least violation is not needed and
  // took CBC its whole 20 s on crane_blub_quad and qex_botijo_quadcover (twice per run), where
  // it stopped depended on the machine's load. A node budget is deterministic: 100 nodes gave
  // crane_blub the same pieces, the same re-cut and a byte-identical remesh in 2.4 s, not 40 s.
  elastic.solver->setNodeLimit(100);
  const MipStatus status = elastic.solver->solve();
  if (!elastic.error.empty() || (status != MipStatus::Optimal && status != MipStatus::Feasible))
    return "";
  const std::vector<double> x = elastic.solver->solution();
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
    const long long chord = std::llround(x[elastic.chordColumn[chords.chordOfArc[a]]]);
    text += named++ ? "; " : ": ";
    // Row: chord - Σ pieces + surplus - deficit = 0.
    text += describeArc(static_cast<int>(a),
      " gets " + std::to_string(chord) + " segments from its chord but " +
        std::to_string(chord + std::llround(x[surplus] - x[deficit])) + " from its pieces",
      pieces,
      chords,
      input);
  }
  return text;
}

/// A solved LP's counts per piece, chord (NaN without a column) and band.
GlueRelaxation relaxationOf(const GlueProgram& lp, const std::vector<double>& x)
{
  const auto values = [&](const std::vector<int>& columns)
  {
    std::vector<double> v(columns.size(), std::numeric_limits<double>::quiet_NaN());
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] >= 0)
        v[i] = x[columns[i]];
    return v;
  };
  return { values(lp.pieceColumn), values(lp.chordColumn), values(lp.bandColumn) };
}

/// A solved program's counts (its solution rounded) per piece, chord (-1 without a column) and
/// band, with `status` and the solver's objective.
GlueCounts countsOf(const GlueProgram& program, MipStatus status)
{
  const GlueRelaxation values = relaxationOf(program, program.solver->solution());
  const auto rounded = [](const std::vector<double>& v)
  {
    std::vector<int> counts(v.size(), -1);
    for (size_t i = 0; i < v.size(); ++i)
      if (!std::isnan(v[i]))
        counts[i] = static_cast<int>(std::llround(v[i]));
    return counts;
  };
  return { status,
    program.solver->objective(),
    rounded(values.pieces),
    rounded(values.chords),
    rounded(values.bands) };
}

/// `counts` (a solved program's) into the chords (those with a column), pieces and bands.
bool writeGlueCounts(const GlueCounts& counts,
  Chords& chords,
  std::vector<int>& pieceSegments,
  std::vector<GlueBand>* bands)
{
  pieceSegments = counts.pieceSegments;
  for (size_t c = 0; c < chords.segments.size(); ++c)
    if (counts.chordSegments[c] >= 0)
      chords.segments[c] = counts.chordSegments[c];
  for (size_t b = 0; bands && b < bands->size(); ++b)
    (*bands)[b].segments = counts.bandSegments[b];
  return true;
}

} // namespace

bool solveGlueCounts(const GluePieces& pieces,
  const QuadMesh& input,
  Chords& chords,
  std::vector<int>& pieceSegments,
  std::string& why,
  std::vector<int>* conflictingPieces,
  std::vector<GlueBand>* bands,
  std::shared_ptr<const LinearBasis>* lpStart)
{
  // First without any solver: merged into classes of counts that one-piece arcs make equal, by
  // components (GlueClasses.h), a component without rows at its classes' cheapest counts, one of
  // a few dozen classes by an exact search (CountSearch.h). Where every component is one of
  // those (qex_duck_miq28: 12 classes in 8 rows; osd_catmark_torus: no rows), Clp's setup for
  // the whole LP, most of the glue's time on such meshes, is not spent. A component proven
  // infeasible makes the program infeasible (it is the program restricted to that component's
  // counts): not searched again.
  const GlueCounts searched = solveGlueClasses(pieces, chords, bands, nullptr, true);
  if (searched.status == MipStatus::Optimal)
    return writeGlueCounts(searched, chords, pieceSegments, bands);
  MipStatus integerStatus =
    searched.status == MipStatus::Infeasible ? searched.status : MipStatus::NoSolution;
  // Anything else but a proven optimum (an arc without chord, a search stopped by its limit):
  // the whole program's LP relaxation; where its optimum is integral (qm_hedgehog_spikes' 44 584
  // columns, qm_scorpion's 14 018) it is the program's, and CBC's search around the same LP cost
  // 4x the LP alone (hedgehog 1.33 -> 0.32 CPU s, scorpion 0.36 -> 0.10). Else the integer
  // program.
  std::unique_ptr<GlueProgram> relaxed;
  if (integerStatus != MipStatus::Infeasible)
  {
    relaxed = std::make_unique<GlueProgram>(pieces, chords, false, bands, false);
    if (!relaxed->error.empty())
    {
      why = relaxed->error;
      return false;
    }
    if (lpStart)
      relaxed->solver->setLinearStart(*lpStart);
    const MipStatus relaxedStatus = relaxed->solver->solve();
    if (lpStart && relaxedStatus == MipStatus::Optimal)
      *lpStart = relaxed->solver->linearBasis();
    // Known before the whole integer program: infeasible when its LP is (qex_botijo_quadcover's
    // first cut, 7-17 ms) or a merged component is; then not searched again.
    integerStatus = relaxedStatus == MipStatus::Infeasible ? relaxedStatus : MipStatus::NoSolution;
    if (relaxedStatus == MipStatus::Optimal)
    {
      const std::vector<double> x = relaxed->solver->solution();
      const auto integral = [&](const std::vector<int>& columns)
      {
        for (const int c : columns)
          if (c >= 0 && std::abs(x[c] - std::round(x[c])) > 1e-9)
            return false;
        return true;
      };
      if (integral(relaxed->pieceColumn) && integral(relaxed->chordColumn) &&
        integral(relaxed->bandColumn))
        return writeGlueCounts(countsOf(*relaxed, relaxedStatus), chords, pieceSegments, bands);
      // Fractional: merged again, the components the LP leaves integral keeping its counts.
      const GlueRelaxation relaxation = relaxationOf(*relaxed, x);
      const GlueCounts merged = solveGlueClasses(pieces, chords, bands, &relaxation);
      if (merged.status == MipStatus::Optimal)
        return writeGlueCounts(merged, chords, pieceSegments, bands);
      integerStatus = merged.status == MipStatus::Infeasible ? merged.status : integerStatus;
    }
  }
  relaxed.reset();
  GlueCounts whole;
  whole.status = integerStatus;
  if (integerStatus != MipStatus::Infeasible)
    whole = solveWholeGlueProgram(pieces, chords, bands);
  if (whole.status != MipStatus::Optimal && whole.status != MipStatus::Feasible)
  {
    std::vector<int> conflicting;
    why = whole.status == MipStatus::Infeasible
      ? "no segment counts glue the two sides of the feature curves (the cut layout forces "
        "different counts on one curve piece" +
        diagnoseGlue(pieces, chords, input, bands, conflicting) + ")"
      : "the glue's segment counts were not found in time";
    std::sort(conflicting.begin(), conflicting.end());
    conflicting.erase(std::unique(conflicting.begin(), conflicting.end()), conflicting.end());
    if (conflictingPieces)
      *conflictingPieces = conflicting;
    return false;
  }
  return writeGlueCounts(whole, chords, pieceSegments, bands);
}

GlueCounts solveWholeGlueProgram(const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands)
{
  GlueCounts counts;
  GlueProgram program(pieces, chords, false, bands);
  if (!program.error.empty())
    return counts;
  // Without probing, Gomory cuts and CBC's primal heuristics: on the small fractional programs
  // they cost more than they find (fandisk_like_f8000 0.22 -> 0.13 CPU s, suzanne_subdiv_f500
  // 0.093 -> 0.062, qex_botijo_miq 0.070 -> 0.044; same counts).
  program.solver->setCliqueModelTuning(true);
  counts.status = program.solver->solve();
  if (counts.status != MipStatus::Optimal && counts.status != MipStatus::Feasible)
    return counts;
  return countsOf(program, counts.status);
}

GlueRelaxation relaxWholeGlueProgram(const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands)
{
  GlueProgram lp(pieces, chords, false, bands, false);
  if (!lp.error.empty() || lp.solver->solve() != MipStatus::Optimal)
    return {};
  return relaxationOf(lp, lp.solver->solution());
}

//------------------------------------------------------------------------------
std::vector<std::pair<int, double>> samplesOfPiece(const GluePiece& piece,
  int n,
  const QuadMesh& mesh,
  const std::vector<Vec3>& positions,
  double tolerance)
{
  const int edges = static_cast<int>(piece.halfedges.size());
  std::vector<std::pair<int, double>> samples;
  if (n == edges)
  {
    for (int m = 1; m < n; ++m)
      samples.push_back({ m, 0.0 });
    return samples;
  }
  std::vector<double> length(edges), cumulative(edges + 1, 0.0);
  for (int k = 0; k < edges; ++k)
  {
    length[k] =
      (positions[mesh.tip(piece.halfedges[k])] - positions[mesh.tail(piece.halfedges[k])]).norm();
    cumulative[k + 1] = cumulative[k] + length[k];
  }
  // The output's curve edges should lie on the input's: a sample between two input vertices
  // makes an output edge that cuts the corner at the vertex it skips, off a curved crease by its
  // sagitta (cylinder_f1500_s0's rims resampled by equal arc length kept 69 % of their sharp-edge
  // samples). So more segments than edges split input edges (each into whole parts, the longest
  // parts split first), and fewer keep a subset of the input's vertices (the one nearest each
  // equal arc-length position, in order).
  if (n > edges)
  {
    std::vector<int> parts(edges, 1);
    for (int extra = n - edges; extra > 0; --extra)
    {
      int longest = 0;
      for (int k = 1; k < edges; ++k)
        if (length[k] * parts[longest] > length[longest] * parts[k])
          longest = k;
      ++parts[longest];
    }
    for (int k = 0; k < edges; ++k)
    {
      for (int j = 1; j < parts[k]; ++j)
        samples.push_back({ k, double(j) / parts[k] });
      if (k + 1 < edges)
        samples.push_back({ k + 1, 0.0 });
    }
    return samples;
  }
  if (piece.curved)
  {
    // Skip where the crease is straightest (skipOrder), so that the output's edges stay on it.
    std::vector<char> skipped(edges, 0);
    const std::vector<std::pair<int, double>> order =
      skipOrder(piece.halfedges, mesh, positions, tolerance);
    for (int k = 0; k < edges - n; ++k)
      skipped[order[k].first] = 1;
    for (int v = 1; v < edges; ++v)
      if (!skipped[v])
        samples.push_back({ v, 0.0 });
    return samples;
  }
  int last = 0;
  for (int m = 1; m < n; ++m)
  {
    const double wanted = cumulative[edges] * double(m) / n;
    // Vertex v in (last, edges - (n - m)) closest to `wanted`: room is left for the rest.
    int best = last + 1;
    for (int v = last + 1; v <= edges - (n - m); ++v)
      if (std::abs(cumulative[v] - wanted) < std::abs(cumulative[best] - wanted))
        best = v;
    samples.push_back({ best, 0.0 });
    last = best;
  }
  return samples;
}

} // namespace ql
