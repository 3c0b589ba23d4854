// UnionFind (Filters/Core/Common/UnionFind.h): sets, return values, labels in order of first
// appearance, against a brute-force closure.
#include "Common/UnionFind.h"

#include <gtest/gtest.h>

#include <random>

TEST(UnionFind, UniteFindAndLabels)
{
  ql::UnionFind sets(6);
  EXPECT_TRUE(sets.unite(4, 5));
  EXPECT_FALSE(sets.unite(5, 4)); // already together
  EXPECT_TRUE(sets.unite(1, 4));
  EXPECT_EQ(sets.find(1), sets.find(5));
  EXPECT_NE(sets.find(0), sets.find(1));
  std::vector<int> labels;
  EXPECT_EQ(sets.label(labels), 4); // {0} {1 4 5} {2} {3}
  EXPECT_EQ(labels, (std::vector<int>{ 0, 1, 2, 3, 1, 1 }));
}

TEST(UnionFind, AgreesWithBruteForceClosure)
{
  std::mt19937 random(18);
  for (int round = 0; round < 50; ++round)
  {
    const int n = 2 + round % 20;
    ql::UnionFind sets(n);
    std::vector<int> component(n);
    for (int i = 0; i < n; ++i)
      component[i] = i;
    for (int k = 0; k < n; ++k)
    {
      const int a = static_cast<int>(random() % n), b = static_cast<int>(random() % n);
      const bool apart = component[a] != component[b];
      EXPECT_EQ(sets.unite(a, b), apart);
      const int from = component[b], to = component[a];
      for (int& c : component)
        if (c == from)
          c = to;
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        EXPECT_EQ(sets.find(i) == sets.find(j), component[i] == component[j]);
    std::vector<int> labels;
    const int count = sets.label(labels);
    int next = 0;
    for (int i = 0; i < n; ++i) // first appearances number 0, 1, 2, ...
    {
      if (labels[i] == next)
        ++next;
      EXPECT_LT(labels[i], next);
    }
    EXPECT_EQ(next, count);
  }
}
