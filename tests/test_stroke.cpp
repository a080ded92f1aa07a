// The stroke sampler (app/stroke.h): brush samples along a pointer's path, the same however
// the path arrives in moves.
#include "app/stroke.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace wp {
namespace {

TEST(StrokeSampler, PushSamplesAreEvenlySpacedWhateverTheMoves) {
  std::vector<BrushSample> a, b;
  StrokeSampler one(BrushMode::Push, 20, 4), many(BrushMode::Push, 20, 4);
  one.begin(Vec2(0, 0), a);
  one.moveTo(Vec2(100, 0), a);
  many.begin(Vec2(0, 0), b);
  for (int i = 1; i <= 37; ++i) many.moveTo(Vec2(100.0 * i / 37, 0), b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i].center.x(), 5.0 * i, 1e-9);
}

TEST(StrokeSampler, PaintLaysTheSameWaterHoweverThePathIsCut) {
  std::vector<BrushSample> a, b;
  StrokeSampler one(BrushMode::Paint, 12, 4), many(BrushMode::Paint, 12, 4);
  one.begin(Vec2(10, 10), a);
  one.moveTo(Vec2(410, 110), a);
  many.begin(Vec2(10, 10), b);
  for (int i = 1; i <= 83; ++i) many.moveTo(Vec2(10 + 400.0 * i / 83, 10 + 100.0 * i / 83), b);
  ASSERT_GT(a.size(), 500u);
  auto key = [](const BrushSample& s) { return std::pair(s.center.x(), s.center.y()); };
  std::vector<std::pair<double, double>> ka, kb;
  for (const auto& s : a) ka.push_back(key(s));
  for (const auto& s : b) kb.push_back(key(s));
  std::sort(ka.begin(), ka.end());
  std::sort(kb.begin(), kb.end());
  EXPECT_EQ(ka, kb);
}

}  // namespace
}  // namespace wp
