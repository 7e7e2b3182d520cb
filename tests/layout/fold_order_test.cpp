#include "foldkit/layout/fold_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace foldkit {
namespace {

TEST(TreeDepth, OfAForest) {
  //   0 <- 1 <- 2,  0 <- 3;  4 alone; 5 <- 6
  const std::vector<int> parent{-1, 0, 1, 0, -1, -1, 5};
  EXPECT_EQ(tree_depth(parent), (std::vector<int>{0, 1, 2, 1, 0, 0, 1}));
}

TEST(GlueOrder, StartsAtTheRootAndGrowsAlongSharedVertices) {
  // Faces 0..4 with depths; seams as (faces, vertices). Seam 3 is far from the root but
  // adjacent to seam 0; seam 2 is closer to the root but shares no vertex with 0 or 3.
  const std::vector<int> depth{0, 1, 2, 3, 1};
  const std::vector<SeamForOrder> seams{
      {{0, 1}, {10, 11}},  // 0: depth sum 1
      {{3, 3}, {30, 31}},  // 1: far, isolated until 4 links it
      {{1, 4}, {20, 21}},  // 2: sum 2, not adjacent to anything before 4
      {{2, 3}, {11, 12}},  // 3: sum 5, shares vertex 11 with seam 0
      {{2, 2}, {12, 30}},  // 4: sum 4, shares 12 with seam 3 and 30 with seam 1
  };
  const std::vector<int> order = glue_order(seams, depth);
  EXPECT_EQ(order, (std::vector<int>{0, 3, 4, 1, 2}));
}

TEST(GlueOrder, IsAPermutation) {
  std::vector<SeamForOrder> seams;
  for (int i = 0; i < 50; ++i) seams.push_back({{i % 7, (i * 3) % 7}, {i % 11, (i * 5) % 13 + 20}});
  const std::vector<int> depth{0, 1, 2, 3, 2, 1, 4};
  std::vector<int> order = glue_order(seams, depth);
  std::sort(order.begin(), order.end());
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
}

}  // namespace
}  // namespace foldkit
