#include "sim/particles.h"

#include <gtest/gtest.h>

namespace wp {
namespace {

TEST(Particles, CanonicalLabelsFollowFirstAppearance) {
  std::vector<RegionId> r = {7, 7, 3, 9, 3, 7};
  canonicalizeRegions(r);
  EXPECT_EQ(r, (std::vector<RegionId>{0, 0, 1, 2, 1, 0}));
}

TEST(Particles, SamePartitionIgnoresLabelValues) {
  EXPECT_TRUE(samePartition({5, 5, 1}, {0, 0, 2}));
  EXPECT_FALSE(samePartition({5, 5, 1}, {0, 1, 1}));
  EXPECT_FALSE(samePartition({1, 2}, {1, 2, 3}));
}

TEST(Particles, FreshRegionAndCount) {
  Particles w;
  EXPECT_EQ(freshRegionId(w), 0u);
  EXPECT_EQ(countRegions(w), 0u);
  w.add(Vec2(0, 0), 4);
  w.add(Vec2(1, 0), 4);
  w.add(Vec2(2, 0), 1);
  EXPECT_EQ(freshRegionId(w), 5u);
  EXPECT_EQ(countRegions(w), 2u);
}

}  // namespace
}  // namespace wp
