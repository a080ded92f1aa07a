// The water's surface height, worked out on the CPU from kernel splats: the first half of
// the droplet renderer (water_renderer.cpp draws what this computes). No GL here.
//
// Each splat adds the smooth compact kernel w·(1 − r²/R²)³ (and w·h·kernel, so that the
// field's height-weighted mean gives the water's height). Splats of one body of water
// (region) add up; bodies do not: each texel keeps the largest body's sum and the
// runner-up's, so two drops the simulation has not merged stay two, with a crease where
// they meet, however close they come.
//
// Why the CPU: llvmpipe pays about 0.5 µs per point sprite before it fills a pixel, so
// 20,000 splats cost 10 ms as points, and under 2 ms summed here.
#pragma once

#include <cstdint>
#include <vector>

namespace wp {

// One kernel, in canvas units: centre, support radius, peak value, height of the water.
struct FieldSplat {
  float x, y, radius, weight, height;
};

// Where the field lies: texel = canvas · scale + offset, with the field's rows running
// bottom-up as GL's do (row 0 is the largest canvas y), so that it uploads as it is.
struct FieldMapping {
  float scale = 1;    // texels per canvas unit
  float offsetX = 0;  // texel x of canvas x = 0
  float offsetY = 0;  // texel y, counted downwards, of canvas y = 0
};

class WaterField {
 public:
  // The field's threshold: where the field passes it, there is water.
  static constexpr float kThreshold = 0.1f;

  // Sizes the field (texels; both multiples of 4, for the shadow grid).
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // Splats, body by body: body b's splats are splats[first[b] .. first[b + 1]), so `first`
  // holds one more entry than there are bodies. heightCap: the height that large drops
  // flatten to (canvas units).
  void build(const std::vector<FieldSplat>& splats, const std::vector<std::uint32_t>& first,
             const FieldMapping& map, float heightCap);

  // Per texel, row by row from the bottom, two values: the signed height of the surface
  // (canvas units) with its creases, and without: zero at the water's edge, the height
  // inside, the field's shortfall outside (down to −heightCap where there is no water).
  // The creases dip to zero where two bodies meet: the shading's valley between them.
  const std::vector<float>& signedHeight() const { return signedHeight_; }
  // A quarter of the field's resolution each way: the mean field of each 4x4 block, what
  // the soft contact shadow is made of.
  const std::vector<float>& shadowField() const { return shadow_; }
  // Per 4x4 block of texels, as the shadow field: whether the water's edge (its
  // antialiased border included) may show in a pixel that reads this block's texels.
  const std::vector<std::uint8_t>& wetBlocks() const { return wetBlocks_; }

 private:
  int width_ = 0, height_ = 0;
  // Per texel: the largest body's field and field x height, the runner-up's field.
  std::vector<float> best_, bestHeight_, second_;
  // The body being summed now: its field, field x height and which body wrote the texel
  // last (a stamp, so nothing is cleared between bodies), and the texels it touched.
  std::vector<float> sum_, sumHeight_;
  std::vector<std::uint32_t> owner_;
  std::vector<std::uint32_t> touched_;
  std::vector<float> signedHeight_, shadow_;
  std::vector<std::uint8_t> wetBlocks_;
  // Per row, the texels that splats reached: [begin, end), what needs clearing next time.
  std::vector<int> spanBegin_, spanEnd_;

  template <typename Row>
  void splat(const FieldSplat& s, const FieldMapping& map, Row&& row);
};

}  // namespace wp
