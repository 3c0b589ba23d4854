#ifndef QL_SPARSE_HALFEDGE_MAP_H
#define QL_SPARSE_HALFEDGE_MAP_H

#include <algorithm>
#include <utility>
#include <vector>

namespace ql
{

/// A value per halfedge where only a few halfedges have one (the ports, the halfedges along
/// traces): a sorted list of (halfedge, value), read like a dense vector. The dense vectors it
/// replaces cost 12 bytes per halfedge, 50 MB at a million quads kept for the whole run, for the
/// few thousand halfedges the traces use (issue 12). Lookup: O(log n) for n stored halfedges.
template<typename T>
class SparseHalfedgeMap
{
public:
  SparseHalfedgeMap() = default;
  /// Every halfedge of 0 .. numberOfHalfedges - 1 reads `missing` until set.
  explicit SparseHalfedgeMap(int numberOfHalfedges, T missing = T{})
    : numberOfHalfedges_(numberOfHalfedges)
    , missing_(std::move(missing))
  {
  }

  /// The dense vector's view: `dense[h]` per halfedge; entries equal to `missing` are not kept.
  SparseHalfedgeMap(const std::vector<T>& dense, T missing)
    : SparseHalfedgeMap(static_cast<int>(dense.size()), std::move(missing))
  {
    for (int h = 0; h < numberOfHalfedges_; ++h)
      if (!(dense[h] == missing_))
        entries_.emplace_back(h, dense[h]);
  }

  /// Sets halfedge h's value; `h` must be above every halfedge set so far (kept sorted).
  void append(int h, T value) { entries_.emplace_back(h, std::move(value)); }

  /// The value of halfedge h (`missing` when none was set).
  const T& operator[](int h) const
  {
    const auto it = std::lower_bound(entries_.begin(),
      entries_.end(),
      h,
      [](const std::pair<int, T>& entry, int key) { return entry.first < key; });
    return it != entries_.end() && it->first == h ? it->second : missing_;
  }

  /// The number of halfedges it covers (as the dense vector's size).
  int size() const { return numberOfHalfedges_; }
  /// The halfedges with a value, with it, by increasing halfedge.
  const std::vector<std::pair<int, T>>& entries() const { return entries_; }

private:
  int numberOfHalfedges_ = 0;
  T missing_{};
  std::vector<std::pair<int, T>> entries_;
};

} // namespace ql

#endif
