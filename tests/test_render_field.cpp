// The field's vectorized splat loop against its plain reference (src/render/water_field.h):
// the same field, heights, surface and blocks, bit for bit, for splats of every size, in
// the field and across its edges, frame after frame. No GL: waterpaint_field_tests.
#include "render/water_field.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace wp {
namespace {

std::vector<FieldSplat> randomSplats(std::size_t n, float width, float height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(-20, width + 20), y(-20, height + 20), u(0, 1);
  std::vector<FieldSplat> splats;
  for (std::size_t i = 0; i < n; ++i) {
    // Mostly particle-sized, some drops up to 60 texels across, some under a texel.
    const float r = i % 17 == 0 ? 30 * u(rng) : (i % 5 == 0 ? 0.6f * u(rng) : 1 + 6 * u(rng));
    splats.push_back({x(rng), y(rng), r, 0.05f + 0.95f * u(rng), 0.2f + 4 * u(rng)});
  }
  return splats;
}

void expectSameField(const WaterField& fast, const WaterField& reference) {
  ASSERT_EQ(fast.field().size(), reference.field().size());
  std::size_t differing = 0;
  for (std::size_t t = 0; t < fast.field().size(); ++t)
    differing += fast.field()[t] != reference.field()[t] ||
                 fast.fieldHeight()[t] != reference.fieldHeight()[t];
  EXPECT_EQ(differing, 0u) << "texels whose field or height differ";
  EXPECT_EQ(fast.surface(), reference.surface());
  EXPECT_EQ(fast.wetBlocks(), reference.wetBlocks());
}

// Fields 64, 100 (a multiple of 4 but not of 8, so the last vector of a row may not fit)
// and 672 texels wide; mappings of one texel per unit and of 0.9 with an offset.
TEST(FieldKernels, VectorizedSplatsAddTheSameBitsAsThePlainLoop) {
  struct Case {
    int width, height;
    FieldMapping map;
  };
  for (const Case& c :
       {Case{64, 48, {}}, Case{100, 60, {0.9f, 3.25f, -2.5f}}, Case{672, 432, {0.895f, 16, 16}}}) {
    SCOPED_TRACE(c.width);
    WaterField fast, reference;
    reference.useReferenceKernels(true);
    fast.resize(c.width, c.height);
    reference.resize(c.width, c.height);
    for (unsigned frame = 0; frame < 3; ++frame) {
      const std::vector<FieldSplat> splats =
          randomSplats(frame == 1 ? 40 : 3000, static_cast<float>(c.width) / c.map.scale,
                       static_cast<float>(c.height) / c.map.scale, 11 + frame);
      fast.build(splats, c.map, 5.0f);
      reference.build(splats, c.map, 5.0f);
      expectSameField(fast, reference);
    }
  }
}

// Overlapping splats in one strip (the order of their sums matters) and splats whose
// columns end exactly at the field's right edge.
TEST(FieldKernels, OverlapsAndTheRightEdgeAddTheSameBits) {
  std::vector<FieldSplat> splats;
  for (int k = 0; k < 200; ++k)
    splats.push_back({30.3f + 0.37f * static_cast<float>(k % 13), 20.1f + 0.11f * k, 4.6f,
                      0.3f + 0.003f * k, 1.0f + 0.01f * k});
  for (int k = 0; k < 20; ++k) splats.push_back({99.5f - 0.25f * k, 10.0f + 2 * k, 3.0f, 1, 2});
  WaterField fast, reference;
  reference.useReferenceKernels(true);
  fast.resize(100, 60);
  reference.resize(100, 60);
  fast.build(splats, FieldMapping{}, 4.0f);
  reference.build(splats, FieldMapping{}, 4.0f);
  expectSameField(fast, reference);
}

}  // namespace
}  // namespace wp
