#include "sim/particles.h"

#include <gtest/gtest.h>

namespace wp {
namespace {

TEST(Particles, CanonicalLabelsFollowFirstAppearance) {
  std::vector<RegionId> r = {7, 7, 3, 9, 3, 7};
  canonicalizeRegions(r);
  EXPECT_EQ(r, (std::vector<RegionId>{0, 0, 1, 2, 1, 0}));
}

TEST(Particles, CanonicalLabelsOfWiderIdsKeepDistinctIdsApart) {
  // 2^32 + 7 would be 7 as a RegionId: as a 64-bit ID it is a region of its own.
  const std::vector<std::int64_t> ids = {4294967303, 7, 4294967303, 0, 7};
  std::vector<RegionId> labels = {9};  // whatever was there goes
  canonicalLabels(ids, labels);
  EXPECT_EQ(labels, (std::vector<RegionId>{0, 1, 0, 2, 1}));
  canonicalLabels(std::vector<int>{}, labels);
  EXPECT_TRUE(labels.empty());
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
