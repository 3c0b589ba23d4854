#ifndef QL_ORDER_STATISTIC_H
#define QL_ORDER_STATISTIC_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ql
{

/// The value at `fraction` (0..1) of `values` in ascending order: the element of index
/// floor(fraction · n), the last one at most; by partial sorting, so `values` is reordered. The
/// percentiles the remesh judges its spread by (area p1 / p99, aspect-ratio p99, ...). `values`
/// must not be empty.
inline double orderStatistic(std::vector<double>& values, double fraction)
{
  const std::size_t k =
    std::min(values.size() - 1, static_cast<std::size_t>(fraction * double(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

} // namespace ql

#endif
