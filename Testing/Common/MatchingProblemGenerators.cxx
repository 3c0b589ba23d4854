#include "MatchingProblemGenerators.h"

#include "Common/Assert.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace ql
{
namespace
{

/// Uniform integer in [0, n) from a standard-defined engine, the same on every platform.
int uniform(std::mt19937& rng, int n)
{
  return static_cast<int>(rng() % static_cast<std::uint32_t>(n));
}

double uniform01(std::mt19937& rng)
{
  return static_cast<double>(rng()) / 4294967296.0;
}

} // namespace

//------------------------------------------------------------------------------------------------
void attachConflicts(MatchingProblem& problem, ConflictPairs pairs)
{
  for (auto& [e, f] : pairs)
  {
    if (e > f)
    {
      std::swap(e, f);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  auto partners = std::make_shared<std::vector<std::vector<int>>>(problem.edges.size());
  for (const auto& [e, f] : pairs)
  {
    (*partners)[e].push_back(f); // only the larger id: each pair is reported once
  }
  auto all = std::make_shared<const ConflictPairs>(std::move(pairs));
  problem.conflictsAmong = [partners](const std::vector<int>& selected)
  {
    ConflictPairs found;
    for (int e : selected)
    {
      for (int f : (*partners)[e])
      {
        if (std::binary_search(selected.begin(), selected.end(), f))
        {
          found.emplace_back(e, f);
        }
      }
    }
    return found;
  };
  problem.allConflicts = [all]() { return *all; };
}

//------------------------------------------------------------------------------------------------
MatchingProblem makeRandomMatchingProblem(const RandomMatchingProblemOptions& options)
{
  std::mt19937 rng(options.seed);
  const int ordinary = options.ordinaryNodes;
  const int numberOfVirtual = options.virtualNodes;
  // k virtual nodes matched in B to k ordinary nodes; the other ordinary nodes pair up.
  int k = std::min(numberOfVirtual / 2, ordinary);
  if ((ordinary - k) % 2 != 0)
  {
    k = k > 0 ? k - 1 : k + 1;
  }
  QL_ASSERT(k <= numberOfVirtual && k <= ordinary && (ordinary - k) % 2 == 0,
    "cannot build B for " << ordinary << " ordinary and " << numberOfVirtual << " virtual nodes");

  MatchingProblem problem;
  problem.numberOfNodes = ordinary + numberOfVirtual;
  problem.isVirtualNode.assign(problem.numberOfNodes, 0);
  std::vector<int> nodeOrder(problem.numberOfNodes);
  for (int i = 0; i < problem.numberOfNodes; ++i)
  {
    nodeOrder[i] = i;
  }
  // Node ids are shuffled so that virtual nodes are not always the last ones.
  for (int i = problem.numberOfNodes - 1; i > 0; --i)
  {
    std::swap(nodeOrder[i], nodeOrder[uniform(rng, i + 1)]);
  }
  std::vector<int> ordinaryIds(nodeOrder.begin(), nodeOrder.begin() + ordinary);
  std::vector<int> virtualIds(nodeOrder.begin() + ordinary, nodeOrder.end());
  for (int p : virtualIds)
  {
    problem.isVirtualNode[p] = 1;
  }
  auto weight = [&](int low, int high)
  {
    double w = low + uniform(rng, high - low + 1);
    if (!options.integerWeights)
    {
      w += std::round(uniform01(rng) * 1000.0) / 1000.0;
    }
    return w;
  };
  std::vector<MatchingEdge> edges;
  for (int i = 0; i < k; ++i)
  {
    edges.push_back({ ordinaryIds[i], virtualIds[i], weight(4, 15), true });
  }
  for (int i = k; i + 1 < ordinary; i += 2)
  {
    edges.push_back({ ordinaryIds[i], ordinaryIds[i + 1], weight(4, 15), true });
  }
  for (int i = 0; i < options.extraEdges && problem.numberOfNodes >= 2; ++i)
  {
    const int u = uniform(rng, problem.numberOfNodes);
    int v = uniform(rng, problem.numberOfNodes - 1);
    v += v >= u ? 1 : 0;
    edges.push_back({ u, v, weight(1, 10), false });
  }
  for (int i = static_cast<int>(edges.size()) - 1; i > 0; --i)
  {
    std::swap(edges[i], edges[uniform(rng, i + 1)]);
  }
  problem.edges = edges;

  ConflictPairs pairs;
  const int numberOfEdges = static_cast<int>(edges.size());
  for (int e = 0; e < numberOfEdges; ++e)
  {
    for (int f = e + 1; f < numberOfEdges; ++f)
    {
      const bool bothInB = edges[e].inBaseComplex && edges[f].inBaseComplex;
      if (!bothInB && uniform01(rng) < options.conflictProbability)
      {
        pairs.emplace_back(e, f);
      }
    }
  }
  attachConflicts(problem, std::move(pairs));
  return problem;
}

//------------------------------------------------------------------------------------------------
MatchingProblem makeCrossingSegmentsProblem(const CrossingSegmentsOptions& options)
{
  QL_ASSERT(
    options.columns % 2 == 0 && options.columns >= 2 && options.rows % 2 == 0 && options.rows >= 2,
    "columns and rows must be even and positive, got " << options.columns << "×" << options.rows);
  QL_ASSERT(options.jitter >= 0.0 && options.jitter < 0.25, "jitter " << options.jitter);
  std::mt19937 rng(options.seed);
  const int columns = options.columns;
  const int rows = options.rows;
  MatchingProblem problem;
  problem.numberOfNodes = columns * rows;
  problem.isVirtualNode.assign(problem.numberOfNodes, 0);
  std::vector<double> x(problem.numberOfNodes), y(problem.numberOfNodes);
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const int p = j * columns + i;
      x[p] = i + options.jitter * (2.0 * uniform01(rng) - 1.0);
      y[p] = j + options.jitter * (2.0 * uniform01(rng) - 1.0);
      problem.isVirtualNode[p] = options.boundaryVirtual != 0 && i == 0 ? 1 : 0;
    }
  }
  // B: a random domino tiling (each 2×2 block two horizontal or two vertical dominoes); a port
  // points along its domino towards its partner.
  std::vector<int> directionX(problem.numberOfNodes, 0), directionY(problem.numberOfNodes, 0);
  auto addBase = [&](int p, int q)
  {
    directionX[p] = (q % columns) - (p % columns);
    directionY[p] = (q / columns) - (p / columns);
    directionX[q] = -directionX[p];
    directionY[q] = -directionY[p];
    const double length = std::hypot(x[p] - x[q], y[p] - y[q]);
    problem.edges.push_back({ p,
      q,
      std::round(10.0 * length *
        (options.baseWeightLow +
          (options.baseWeightHigh - options.baseWeightLow) * uniform01(rng))),
      true });
  };
  for (int j = 0; j + 1 < rows; j += 2)
  {
    for (int i = 0; i + 1 < columns; i += 2)
    {
      const int p = j * columns + i;
      if (uniform(rng, 2) == 0)
      {
        addBase(p, p + 1);
        addBase(p + columns, p + columns + 1);
      }
      else
      {
        addBase(p, p + columns);
        addBase(p + 1, p + columns + 1);
      }
    }
  }
  // Candidates: q within `radius` inside p's 90° cone and p inside q's; weight base + 2·offset
  // measured along p's direction (integers, ×10).
  auto inCone = [&](int p, int q)
  {
    const double dx = x[q] - x[p], dy = y[q] - y[p];
    const double along = dx * directionX[p] + dy * directionY[p];
    const double across = std::abs(dx * directionY[p] - dy * directionX[p]);
    return along > 0.0 && across <= options.coneSlope * along;
  };
  const int reach = static_cast<int>(std::ceil(options.radius));
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const int p = j * columns + i;
      for (int dj = 0; dj <= reach; ++dj)
      {
        for (int di = -reach; di <= reach; ++di)
        {
          if ((dj == 0 && di <= 0) || i + di < 0 || i + di >= columns || j + dj >= rows)
          {
            continue;
          }
          const int q = (j + dj) * columns + i + di;
          const bool isBase = directionX[p] == di && directionY[p] == dj;
          if (isBase || problem.isVirtualNode[p] || problem.isVirtualNode[q] ||
            std::hypot(x[p] - x[q], y[p] - y[q]) > options.radius || !inCone(p, q) || !inCone(q, p))
          {
            continue; // a virtual node has exactly one edge, its B separatrix (DESIGN §2)
          }
          const double dx = x[q] - x[p], dy = y[q] - y[p];
          const double along = dx * directionX[p] + dy * directionY[p];
          const double across = std::abs(dx * directionY[p] - dy * directionX[p]);
          problem.edges.push_back(
            { p, q, std::max(1.0, std::round(10.0 * (along + 2.0 * across))), false });
        }
      }
    }
  }

  // Conflicts: same family and the closed segments intersect (but not at a shared node).
  const int numberOfEdges = static_cast<int>(problem.edges.size());
  std::vector<int> family(numberOfEdges);
  for (int e = 0; e < numberOfEdges; ++e)
  {
    const MatchingEdge& edge = problem.edges[e];
    family[e] = directionX[edge.u] != 0 ? 0 : 1;
  }
  auto orientation = [&](int a, int b, int c)
  {
    const double value = (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
    return value > 0.0 ? 1 : (value < 0.0 ? -1 : 0);
  };
  auto intersect = [&](int e, int f)
  {
    const MatchingEdge& a = problem.edges[e];
    const MatchingEdge& b = problem.edges[f];
    if (a.u == b.u || a.u == b.v || a.v == b.u || a.v == b.v)
    {
      return false;
    }
    const int o1 = orientation(a.u, a.v, b.u), o2 = orientation(a.u, a.v, b.v);
    const int o3 = orientation(b.u, b.v, a.u), o4 = orientation(b.u, b.v, a.v);
    return o1 != o2 && o3 != o4; // jittered points are in general position
  };
  // Bucket segments by the grid cells their bounding boxes touch.
  const int cellsX = columns + 1, cellsY = rows + 1;
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(cellsX) * cellsY);
  auto cellOf = [](double value, int cells)
  { return std::clamp(static_cast<int>(std::floor(value + 0.5)), 0, cells - 1); };
  for (int e = 0; e < numberOfEdges; ++e)
  {
    const MatchingEdge& edge = problem.edges[e];
    const int x0 = cellOf(std::min(x[edge.u], x[edge.v]), cellsX);
    const int x1 = cellOf(std::max(x[edge.u], x[edge.v]), cellsX);
    const int y0 = cellOf(std::min(y[edge.u], y[edge.v]), cellsY);
    const int y1 = cellOf(std::max(y[edge.u], y[edge.v]), cellsY);
    for (int cy = y0; cy <= y1; ++cy)
    {
      for (int cx = x0; cx <= x1; ++cx)
      {
        buckets[static_cast<std::size_t>(cy) * cellsX + cx].push_back(e);
      }
    }
  }
  ConflictPairs pairs;
  for (const std::vector<int>& bucket : buckets)
  {
    for (std::size_t a = 0; a < bucket.size(); ++a)
    {
      for (std::size_t b = a + 1; b < bucket.size(); ++b)
      {
        const int e = bucket[a], f = bucket[b];
        if (family[e] == family[f] && intersect(e, f))
        {
          pairs.emplace_back(e, f);
        }
      }
    }
  }
  attachConflicts(problem, std::move(pairs)); // dedupes pairs seen in several buckets
  return problem;
}

} // namespace ql
