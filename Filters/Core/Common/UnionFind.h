#ifndef QL_UNION_FIND_H
#define QL_UNION_FIND_H

#include <numeric>
#include <vector>

namespace ql
{

/// Disjoint sets over 0..n-1 with path halving and union by size. Deterministic: the
/// representative depends only on the sequence of unite() calls.
class UnionFind
{
public:
  explicit UnionFind(int n)
    : parent_(n)
    , size_(n, 1)
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int find(int x)
  {
    while (parent_[x] != x)
    {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  /// Returns true when x and y were in different sets.
  bool unite(int x, int y)
  {
    x = find(x);
    y = find(y);
    if (x == y)
      return false;
    if (size_[x] < size_[y])
      std::swap(x, y);
    parent_[y] = x;
    size_[x] += size_[y];
    return true;
  }

  /// Labels 0..k-1 per element, numbered in order of first appearance; returns k.
  int label(std::vector<int>& labels)
  {
    const int n = static_cast<int>(parent_.size());
    labels.assign(n, -1);
    std::vector<int> labelOfRoot(n, -1);
    int count = 0;
    for (int i = 0; i < n; ++i)
    {
      const int r = find(i);
      if (labelOfRoot[r] < 0)
        labelOfRoot[r] = count++;
      labels[i] = labelOfRoot[r];
    }
    return count;
  }

private:
  std::vector<int> parent_;
  std::vector<int> size_;
};

} // namespace ql

#endif
