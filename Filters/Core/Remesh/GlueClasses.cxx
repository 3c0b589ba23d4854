#include "Remesh/GlueClasses.h"

#include "Common/UnionFind.h"
#include "Remesh/CountSearch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace ql
{

namespace
{

constexpr long long unbounded = ConvexCount::unbounded;
/// The exact search's limits (CountSearch.h): components of at most maximumSearchedClasses
/// classes, within 100 nodes on their costs and then searchNodes on shifted costs (the
/// default-path meshes' components of up to 57 classes take at most 300; one that stops costs
/// about 5 µs a node before CBC takes it); beyond them
/// CBC, whose setup alone costs more than the search (qex_duck_miq28: one component of 12
/// classes, 1.5 ms of Clp for the whole LP; 0.07 ms searched).
constexpr long long searchNodes = 500;
constexpr size_t maximumSearchedClasses = 60;
/// Searching first, a program of more counts than this (pieces, chords and bands) has its
/// components too large for the search solved by the classes' LP instead of the whole program's
/// LP: qm_hedgehog_spikes' 23 212 counts (55 948 columns) took 24-51 ms in the whole LP, ~75 % of
/// its remesh, against ~2 ms in the classes' LP. Below it the whole LP costs a few milliseconds
/// and decides the ties among optima as before: on the 28 default-path meshes (at most 2 300
/// counts, quadriflow_gargoyle) the classes' LP chose other optima on three (qex_bunny,
/// quadriflow_gargoyle, suzanne_subdiv_f8000_s0), of equal cost but not equal smoothing work
/// (gargoyle's remesh 0.83 -> 1.08 s per 100 000 quads).
constexpr int classesLpAboveCounts = 10000;

/// One count of the program: a piece, a chord or a band (GlueEntities gives its bounds and its
/// cost as a function of the count, convex and linear between integer breakpoints).
struct Member
{
  enum Kind
  {
    Piece,
    Chord,
    Band
  } kind;
  int index;
};

/// The entities are numbered pieces, then chords, then bands.
class GlueEntities
{
public:
  GlueEntities(const GluePieces& pieces, const Chords& chords, const std::vector<GlueBand>* bands)
    : pieces_(pieces)
    , chords_(chords)
    , bands_(bands)
  {
    // A curved piece's k fewer segments skip its k cheapest vertices (the program's skip
    // columns are each 0..1 at their cost; the LP takes the cheapest first).
    skipSums_.resize(pieces.pieces.size());
    for (size_t p = 0; p < pieces.pieces.size(); ++p)
    {
      const GluePiece& piece = pieces.pieces[p];
      if (!piece.onCurve || piece.atInputVertices || !piece.curved)
        continue;
      std::vector<double> costs = piece.skipCosts;
      std::sort(costs.begin(), costs.end());
      skipSums_[p].assign(costs.size() + 1, 0.0);
      for (size_t k = 0; k < costs.size(); ++k)
        skipSums_[p][k + 1] = skipSums_[p][k] + costs[k];
    }
  }

  int numberOfPieces() const { return static_cast<int>(pieces_.pieces.size()); }
  int numberOfChords() const { return static_cast<int>(chords_.segments.size()); }
  int size() const
  {
    return numberOfPieces() + numberOfChords() + (bands_ ? static_cast<int>(bands_->size()) : 0);
  }
  int chord(int c) const { return numberOfPieces() + c; }
  int band(int b) const { return numberOfPieces() + numberOfChords() + b; }
  Member member(int e) const
  {
    if (e < numberOfPieces())
      return { Member::Piece, e };
    if (e < numberOfPieces() + numberOfChords())
      return { Member::Chord, e - numberOfPieces() };
    return { Member::Band, e - numberOfPieces() - numberOfChords() };
  }

  /// [lower, upper] of an entity's count.
  std::pair<long long, long long> bounds(int e) const
  {
    const Member m = member(e);
    if (m.kind == Member::Band)
      return { 3, unbounded };
    if (m.kind == Member::Chord)
      return { 1, unbounded };
    const GluePiece& piece = pieces_.pieces[m.index];
    const long long edges = static_cast<long long>(piece.halfedges.size());
    if (piece.atInputVertices)
      return { edges, edges };
    if (piece.onCurve && piece.curved)
      return { std::max(1LL, edges - static_cast<long long>(skipSums_[m.index].size() - 1)),
        unbounded };
    return { 1, unbounded };
  }

  /// The integer counts where an entity's cost changes slope.
  void breakpoints(int e, std::vector<long long>& out) const
  {
    const Member m = member(e);
    if (m.kind == Member::Chord)
      out.push_back(chords_.segments[m.index]);
    else if (m.kind == Member::Band)
      out.push_back((*bands_)[m.index].wanted);
    else
    {
      const GluePiece& piece = pieces_.pieces[m.index];
      if (!piece.onCurve || piece.atInputVertices)
        return;
      const long long edges = static_cast<long long>(piece.halfedges.size());
      out.push_back(edges);
      for (size_t k = 1; k < skipSums_[m.index].size(); ++k)
        out.push_back(edges - static_cast<long long>(k));
    }
  }

  /// An entity's cost at count n (within its bounds).
  double cost(int e, long long n) const
  {
    const Member m = member(e);
    if (m.kind == Member::Chord)
      return GlueCosts::chord * std::abs(double(n - chords_.segments[m.index]));
    if (m.kind == Member::Band)
      return GlueCosts::band * std::abs(double(n - (*bands_)[m.index].wanted));
    const GluePiece& piece = pieces_.pieces[m.index];
    if (!piece.onCurve || piece.atInputVertices)
      return 0;
    const long long edges = static_cast<long long>(piece.halfedges.size());
    if (n >= edges)
      return GluePiece::segmentCost * double(n - edges);
    if (!piece.curved)
      return GluePiece::segmentCost * double(edges - n);
    return skipSums_[m.index][static_cast<size_t>(edges - n)];
  }

private:
  const GluePieces& pieces_;
  const Chords& chords_;
  const std::vector<GlueBand>* bands_;
  std::vector<std::vector<double>> skipSums_;
};

/// Whether the program has a column for an entity: every piece and band; a chord only when
/// one of its arcs has pieces.
std::vector<char> usedEntities(const GlueEntities& entities,
  const GluePieces& pieces,
  const Chords& chords)
{
  std::vector<char> used(entities.size(), 1);
  for (int c = 0; c < entities.numberOfChords(); ++c)
    used[entities.chord(c)] = 0;
  for (size_t a = 0; a < pieces.ofArc.size(); ++a)
    if (!pieces.ofArc[a].empty() && chords.chordOfArc[a] >= 0)
      used[entities.chord(chords.chordOfArc[a])] = 1;
  return used;
}

/// A sum row: Σ coefficient × count = 0 over entities (or over classes, once merged).
using SumRow = std::vector<std::pair<int, double>>;

/// A class of counts: its members, bounds and cost.
struct CountClass
{
  std::vector<int> members;
  long long lower = 1, upper = unbounded;
  std::vector<long long> breaks; ///< sorted, within [lower, upper], with lower
};

double classCost(const GlueEntities& entities, const CountClass& k, long long n)
{
  double sum = 0;
  for (const int e : k.members)
    sum += entities.cost(e, n);
  return sum;
}

/// The count of least cost of a class alone (the smallest on ties): at a breakpoint.
long long cheapestCount(const GlueEntities& entities, const CountClass& k)
{
  long long best = k.breaks.front();
  double bestCost = classCost(entities, k, best);
  for (const long long n : k.breaks)
  {
    const double c = classCost(entities, k, n);
    if (c < bestCost - 1e-12)
    {
      best = n;
      bestCost = c;
    }
  }
  return best;
}

/// The program over `component` (classes) and `rows`: a column per class (integer or not), its
/// cost by an epigraph column t >= the line of each linear piece of the cost (convex, so t is the
/// cost at the optimum), the sum rows. `value` gets the classes' counts (by class index).
MipStatus solveClassProgram(const GlueEntities& entities,
  const std::vector<CountClass>& classes,
  const std::vector<int>& component,
  const std::vector<SumRow>& rows,
  bool integer,
  double seconds,
  std::vector<double>& value)
{
  const double infinity = std::numeric_limits<double>::infinity();
  std::unique_ptr<MipSolver> solver = makeCbcMipSolver();
  solver->setThreads(1, true);
  solver->setTimeLimit(seconds);
  solver->setRelativeGap(0);
  solver->setPlainSearch(true);
  std::vector<int> columnOfClass(classes.size(), -1);
  for (const int k : component)
  {
    const CountClass& c = classes[k];
    const int column = solver->addColumn(
      0, double(c.lower), c.upper >= unbounded ? infinity : double(c.upper), integer);
    columnOfClass[k] = column;
    const int t = solver->addColumn(1, 0, infinity, false);
    // t - slope × n >= cost(b) - slope × b for each linear piece [b, next breakpoint] (and
    // beyond the last breakpoint when unbounded); a single point: t >= cost(b).
    for (size_t i = 0; i < c.breaks.size(); ++i)
    {
      const long long b = c.breaks[i];
      const long long next = i + 1 < c.breaks.size() ? c.breaks[i + 1] : c.upper > b ? b + 1 : b;
      const double at = classCost(entities, c, b);
      if (next > b)
      {
        const double slope = (classCost(entities, c, next) - at) / double(next - b);
        solver->addRow({ t, column }, { 1, -slope }, at - slope * double(b), infinity);
      }
      else if (c.breaks.size() == 1)
        solver->addRow({ t }, { 1 }, at, infinity);
    }
  }
  for (const auto& row : rows)
  {
    std::vector<int> columns;
    std::vector<double> coefficients;
    for (const auto& [k, coefficient] : row)
    {
      columns.push_back(columnOfClass[k]);
      coefficients.push_back(coefficient);
    }
    solver->addRow(columns, coefficients, 0, 0);
  }
  const MipStatus status = solver->solve();
  if (status != MipStatus::Optimal)
    return status;
  const std::vector<double> x = solver->solution();
  for (const int k : component)
    value[k] = x[columnOfClass[k]];
  return status;
}

bool isIntegral(double x)
{
  return std::abs(x - std::round(x)) <= 1e-9; // false for NaN
}

/// The program merged: the classes of entities its one-piece sums make equal, its other sum rows
/// over those classes (coefficients of one class added up), and the components the rows link.
struct MergedProgram
{
  std::vector<int> classOf; ///< per entity
  std::vector<CountClass> classes;
  std::vector<SumRow> rows;              ///< over classes
  std::vector<std::vector<int>> members; ///< per component: its classes (with members)
  std::vector<std::vector<int>> rowsOf;  ///< per component: its rows
};

/// Whether component `c` has rows and more classes than the exact search takes (CBC's, or
/// searching first on a large program the classes' LP's).
bool tooLargeToSearch(const MergedProgram& merged, size_t c)
{
  return !merged.rowsOf[c].empty() && merged.members[c].size() > maximumSearchedClasses;
}

/// Component `c`'s rows, appended to `rows`.
void appendRowsOf(const MergedProgram& merged, size_t c, std::vector<SumRow>& rows)
{
  for (const int r : merged.rowsOf[c])
    rows.push_back(merged.rows[r]);
}

/// The sum rows (chord - Σ its arc's pieces, band - Σ each rim's pieces; one piece: merged) and
/// the classes with their members, bounds (the tightest) and breakpoints. Failed for an arc
/// with pieces but no chord (the whole program reports it), Infeasible for a class whose bounds
/// cross, else Optimal.
MipStatus mergeIntoClasses(const GlueEntities& entities,
  const std::vector<char>& used,
  const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands,
  MergedProgram& merged,
  std::vector<SumRow>& sums)
{
  const int n = entities.size();
  UnionFind equal(n);
  const auto addSum = [&](int whole, const std::vector<std::pair<int, bool>>& parts)
  {
    if (parts.size() == 1)
    {
      equal.unite(whole, parts.front().first);
      return;
    }
    SumRow row{ { whole, 1.0 } };
    for (const auto& [piece, forward] : parts)
    {
      (void)forward;
      row.push_back({ piece, -1.0 });
    }
    sums.push_back(std::move(row));
  };
  for (size_t a = 0; a < pieces.ofArc.size(); ++a)
  {
    if (pieces.ofArc[a].empty())
      continue;
    if (chords.chordOfArc[a] < 0)
      return MipStatus::Failed;
    addSum(entities.chord(chords.chordOfArc[a]), pieces.ofArc[a]);
  }
  for (size_t b = 0; bands && b < bands->size(); ++b)
    for (const int loop : (*bands)[b].loops)
      addSum(entities.band(static_cast<int>(b)), pieces.ofLoop[loop]);

  equal.label(merged.classOf);
  int numberOfClasses = 0;
  for (int e = 0; e < n; ++e)
    numberOfClasses = std::max(numberOfClasses, merged.classOf[e] + 1);
  merged.classes.assign(numberOfClasses, CountClass{});
  for (int e = 0; e < n; ++e)
  {
    if (!used[e])
      continue;
    CountClass& k = merged.classes[merged.classOf[e]];
    k.members.push_back(e);
    const auto [lower, upper] = entities.bounds(e);
    k.lower = std::max(k.lower, lower);
    k.upper = std::min(k.upper, upper);
    entities.breakpoints(e, k.breaks);
  }
  for (CountClass& k : merged.classes)
  {
    if (k.members.empty())
      continue;
    if (k.lower > k.upper)
      return MipStatus::Infeasible;
    k.breaks.push_back(k.lower);
    std::sort(k.breaks.begin(), k.breaks.end());
    k.breaks.erase(std::unique(k.breaks.begin(), k.breaks.end()), k.breaks.end());
    k.breaks.erase(
      std::remove_if(
        k.breaks.begin(), k.breaks.end(), [&](long long b) { return b < k.lower || b > k.upper; }),
      k.breaks.end());
  }
  return MipStatus::Optimal;
}

/// The rows over classes (a class's coefficients added up; rows left empty dropped) and the
/// components they link.
void linkComponents(const std::vector<SumRow>& sums, MergedProgram& merged)
{
  const int numberOfClasses = static_cast<int>(merged.classes.size());
  UnionFind linked(numberOfClasses);
  for (const SumRow& sum : sums)
  {
    std::map<int, double> byClass;
    for (const auto& [e, coefficient] : sum)
      byClass[merged.classOf[e]] += coefficient;
    SumRow row;
    for (const auto& [k, coefficient] : byClass)
      if (coefficient != 0)
        row.push_back({ k, coefficient });
    if (row.empty())
      continue;
    for (const auto& [k, coefficient] : row)
      linked.unite(row.front().first, k);
    merged.rows.push_back(std::move(row));
  }
  std::vector<int> componentOf;
  const int numberOfComponents = linked.label(componentOf);
  merged.members.assign(numberOfComponents, {});
  for (int k = 0; k < numberOfClasses; ++k)
    if (!merged.classes[k].members.empty())
      merged.members[componentOf[k]].push_back(k);
  merged.rowsOf.assign(numberOfComponents, {});
  for (size_t r = 0; r < merged.rows.size(); ++r)
    merged.rowsOf[componentOf[merged.rows[r].front().first]].push_back(static_cast<int>(r));
}

/// Each class at the whole program's LP optimum `relaxed` (its members agree: the LP holds the
/// same equalities; NaN where they do not).
void startAtRelaxation(const GlueEntities& entities,
  const MergedProgram& merged,
  const GlueRelaxation& relaxed,
  std::vector<double>& value)
{
  const auto relaxedOf = [&](int e)
  {
    const Member m = entities.member(e);
    const std::vector<double>& values = m.kind == Member::Piece ? relaxed.pieces
      : m.kind == Member::Chord                                 ? relaxed.chords
                                                                : relaxed.bands;
    return size_t(m.index) < values.size() ? values[m.index]
                                           : std::numeric_limits<double>::quiet_NaN();
  };
  for (size_t k = 0; k < merged.classes.size(); ++k)
  {
    const CountClass& c = merged.classes[k];
    if (c.members.empty())
      continue;
    value[k] = relaxedOf(c.members.front());
    for (const int e : c.members)
      if (!(std::abs(relaxedOf(e) - value[k]) <= 1e-9))
        value[k] = std::numeric_limits<double>::quiet_NaN();
  }
}

/// The component's classes and rows for searchCounts (CountSearch.h): false when a row's
/// coefficient is not an integer (none is: they count pieces).
bool searchProgram(const GlueEntities& entities,
  const MergedProgram& merged,
  size_t component,
  std::vector<ConvexCount>& counts,
  std::vector<CountRow>& rows)
{
  const std::vector<int>& members = merged.members[component];
  std::map<int, int> local;
  for (const int k : members)
  {
    const CountClass& c = merged.classes[k];
    local[k] = static_cast<int>(counts.size());
    ConvexCount count;
    count.lower = c.lower;
    count.upper = c.upper;
    count.breaks = c.breaks;
    for (const long long b : c.breaks)
      count.values.push_back(classCost(entities, c, b));
    const long long last = c.breaks.back();
    if (c.upper > last)
      count.slopeAbove = classCost(entities, c, last + 1) - count.values.back();
    counts.push_back(std::move(count));
  }
  for (const int r : merged.rowsOf[component])
  {
    CountRow row;
    for (const auto& [k, coefficient] : merged.rows[r])
    {
      if (coefficient != std::round(coefficient))
        return false;
      row.push_back({ local.at(k), std::llround(coefficient) });
    }
    rows.push_back(std::move(row));
  }
  return true;
}

/// The classes' LP (one Clp call, separable by components) over every component with rows too
/// large for the exact search: their values there, fractional or not; the others untouched.
MipStatus relaxLargeComponents(const GlueEntities& entities,
  const MergedProgram& merged,
  double seconds,
  std::vector<double>& value)
{
  std::vector<int> members;
  std::vector<SumRow> rows;
  for (size_t c = 0; c < merged.members.size(); ++c)
    if (tooLargeToSearch(merged, c))
    {
      members.insert(members.end(), merged.members[c].begin(), merged.members[c].end());
      appendRowsOf(merged, c, rows);
    }
  return members.empty()
    ? MipStatus::Optimal
    : solveClassProgram(entities, merged.classes, members, rows, false, seconds, value);
}

/// An integer program for each component left fractional (a class in no row: its cheapest
/// count), each within what `remaining` gives. Optimal when all are, else the first other status.
template<typename Remaining>
MipStatus solveFractionalComponents(const GlueEntities& entities,
  const MergedProgram& merged,
  const Remaining& remaining,
  bool searchFirst,
  std::vector<double>& value)
{
  for (size_t c = 0; c < merged.members.size(); ++c)
  {
    const std::vector<int>& members = merged.members[c];
    if (std::all_of(members.begin(), members.end(), [&](int k) { return isIntegral(value[k]); }))
      continue;
    if (merged.rowsOf[c].empty())
    {
      for (const int k : members)
        value[k] = double(cheapestCount(entities, merged.classes[k]));
      continue;
    }
    // Small components by an exact search without any solver setup; CBC where it would need
    // more nodes than searchNodes.
    std::vector<ConvexCount> counts;
    std::vector<CountRow> countRows;
    std::vector<long long> searched;
    double objective = 0;
    const MipStatus found =
      !tooLargeToSearch(merged, c) && searchProgram(entities, merged, c, counts, countRows)
      ? searchCounts(counts, countRows, searchNodes, searched, objective)
      : MipStatus::NoSolution;
    if (found == MipStatus::Infeasible)
      return found;
    if (found == MipStatus::Optimal)
    {
      for (size_t i = 0; i < members.size(); ++i)
        value[members[i]] = double(searched[i]);
      continue;
    }
    if (searchFirst && !tooLargeToSearch(merged, c))
      return MipStatus::NoSolution;
    std::vector<SumRow> componentRows;
    appendRowsOf(merged, c, componentRows);
    const double seconds = remaining();
    const MipStatus status = seconds > 0
      ? solveClassProgram(entities, merged.classes, members, componentRows, true, seconds, value)
      : MipStatus::NoSolution;
    if (status != MipStatus::Optimal)
      return status;
  }
  return MipStatus::Optimal;
}

/// The counts of `counts` that an entity of `kind` has (pieces', chords' or bands').
template<typename Counts>
auto& countsOfKind(Counts& counts, Member::Kind kind)
{
  return kind == Member::Piece ? counts.pieceSegments
    : kind == Member::Chord    ? counts.chordSegments
                               : counts.bandSegments;
}

/// The program's objective at `counts`: the used entities' costs.
double objectiveOf(const GlueEntities& entities,
  const std::vector<char>& used,
  const GlueCounts& counts)
{
  double sum = 0;
  for (int e = 0; e < entities.size(); ++e)
    if (used[e])
    {
      const Member m = entities.member(e);
      sum += entities.cost(e, countsOfKind(counts, m.kind)[m.index]);
    }
  return sum;
}

/// The counts per piece, chord and band from their classes' values.
void writeCounts(const GlueEntities& entities,
  const std::vector<char>& used,
  const MergedProgram& merged,
  const std::vector<double>& value,
  GlueCounts& result)
{
  for (int e = 0; e < entities.size(); ++e)
  {
    if (!used[e])
      continue;
    const int count = static_cast<int>(std::llround(value[merged.classOf[e]]));
    const Member m = entities.member(e);
    countsOfKind(result, m.kind)[m.index] = count;
  }
}

} // namespace

//------------------------------------------------------------------------------
double glueObjective(const GlueCounts& counts,
  const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands)
{
  const GlueEntities entities(pieces, chords, bands);
  return objectiveOf(entities, usedEntities(entities, pieces, chords), counts);
}

//------------------------------------------------------------------------------
GlueCounts solveGlueClasses(const GluePieces& pieces,
  const Chords& chords,
  const std::vector<GlueBand>* bands,
  const GlueRelaxation* relaxed,
  bool searchFirst)
{
  GlueCounts result;
  // All components' searches share half the whole program's limit (wall clock, as CBC's), so
  // that falling back to the whole program keeps the glue under 1.5 times that limit.
  const auto start = std::chrono::steady_clock::now();
  const auto remaining = [&]
  {
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    return 0.5 * GlueCosts::timeLimitSeconds - spent.count();
  };
  const GlueEntities entities(pieces, chords, bands);
  const std::vector<char> used = usedEntities(entities, pieces, chords);
  MergedProgram merged;
  std::vector<SumRow> sums;
  result.status = mergeIntoClasses(entities, used, pieces, chords, bands, merged, sums);
  if (result.status != MipStatus::Optimal)
    return result;
  linkComponents(sums, merged);

  // Given the whole program's LP optimum, each class takes its count there; searching first,
  // the components too large for the search take theirs in the classes' LP. Then an integer
  // program for each component left fractional (or unset).
  std::vector<double> value(merged.classes.size(), std::numeric_limits<double>::quiet_NaN());
  if (relaxed)
    startAtRelaxation(entities, merged, *relaxed, value);
  else if (searchFirst && entities.size() > classesLpAboveCounts)
    result.status = relaxLargeComponents(entities, merged, remaining(), value);
  else if (searchFirst)
    for (size_t c = 0; c < merged.members.size(); ++c)
      if (tooLargeToSearch(merged, c))
        result.status = MipStatus::NoSolution; // the whole LP decides
  if (result.status != MipStatus::Optimal)
    return result;
  result.status = solveFractionalComponents(entities, merged, remaining, searchFirst, value);
  if (result.status != MipStatus::Optimal)
    return result;

  result.pieceSegments.assign(pieces.pieces.size(), 0);
  result.chordSegments.assign(chords.segments.size(), -1);
  result.bandSegments.assign(bands ? bands->size() : 0, 0);
  writeCounts(entities, used, merged, value, result);
  result.objective = objectiveOf(entities, used, result);
  return result;
}

} // namespace ql
