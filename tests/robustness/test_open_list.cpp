// BucketOpenList caches an iterator to its last bucket; it must stay valid when the list is
// copied or moved (AlternationOpenList keeps its sub-lists in a growing vector). Under ASan the
// old behaviour is a heap-use-after-free; without it, entries could land in a garbage bucket.
#include <gtest/gtest.h>

#include <vector>

#include "planner/symbolic/open_list.h"

namespace attache::symbolic {
namespace {

using List = BucketOpenList<int>;

std::vector<int> drain(List& l) {
  std::vector<int> out;
  while (!l.empty()) out.push_back(l.pop());
  return out;
}

TEST(BucketOpenList, MovedListKeepsOrderAndFifo) {
  List a;
  a.push({1, 0}, 10);
  List b(std::move(a));
  b.push({1, 0}, 11);  // same key as the cached bucket of the moved-from list
  b.push({0, 0}, 1);
  b.push({1, 0}, 12);
  EXPECT_EQ(drain(b), (std::vector<int>{1, 10, 11, 12}));
  EXPECT_TRUE(a.empty());
  a.push({2, 0}, 20);  // the moved-from list is usable
  EXPECT_EQ(drain(a), (std::vector<int>{20}));
}

TEST(BucketOpenList, CopiedListIsIndependent) {
  List a;
  a.push({1, 0}, 10);
  List b(a);
  b.push({1, 0}, 11);
  a.push({1, 0}, 99);
  EXPECT_EQ(drain(b), (std::vector<int>{10, 11}));
  EXPECT_EQ(drain(a), (std::vector<int>{10, 99}));
}

TEST(AlternationOpenList, SubListsSurviveTheVectorGrowing) {
  AlternationOpenList<int> open;
  const int first = open.add_list(false);
  open.push(first, {3, 0}, 30);
  for (int i = 0; i < 16; ++i) open.add_list(i % 2 == 0);  // reallocates the sub-list vector
  open.push(first, {3, 0}, 31);
  open.push(first, {1, 0}, 10);
  EXPECT_EQ(open.size(), 3u);
}

}  // namespace
}  // namespace attache::symbolic
