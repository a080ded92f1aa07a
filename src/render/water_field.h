// The water's surface height, worked out on the CPU from kernel splats: the first half of
// the droplet renderer (water_renderer.cpp draws what this computes). No GL here.
//
// Each splat adds the smooth compact kernel w·(1 − r²/R²)³ (and w·h·kernel, so that the
// field's height-weighted mean gives the water's height) into one field: where the
// splats of two bodies of water (regions) overlap, they run together as one surface,
// with a neck between them, as touching water does; where they do not, the sheet shows
// between them.
//
// Why the CPU: llvmpipe pays about 0.5 µs per point sprite before it fills a pixel, so
// 20,000 splats cost 10 ms as points, and under 2 ms summed here.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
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
  // Starts the helper thread that builds half of the field.
  WaterField();
  ~WaterField();
  WaterField(const WaterField&) = delete;
  WaterField& operator=(const WaterField&) = delete;

  // The field's threshold: where the field passes it, there is water.
  static constexpr float kThreshold = 0.1f;

  // Sizes the field (texels; both multiples of 4, for the blocks).
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // Builds the field from the splats (in any order: the sum does not depend on it).
  // heightCap: the height that large drops flatten to (canvas units).
  void build(const std::vector<FieldSplat>& splats, const FieldMapping& map, float heightCap);

  // Per texel, row by row from the bottom, four bytes (RGBA8 as GL reads them): the
  // signed height of the surface, 0.5 + 0.5 h / heightCap: zero height at the water's
  // edge, the height inside, the field's shortfall outside (down to −heightCap where
  // there is no water); 0 (unused); the slope of the surface (dh/dx, dh/dy, canvas
  // axes, y down), 0.5 + slope / 4.
  const std::vector<std::uint8_t>& surface() const { return surface_; }
  // Per 4x4 block of texels (a quarter of the field's resolution each way): whether the
  // water's edge (its antialiased border included), or the field's tail just outside it
  // that the contact shadow is made of, may show in a pixel that reads this block's
  // texels.
  const std::vector<std::uint8_t>& wetBlocks() const { return wetBlocks_; }

 private:
  int width_ = 0, height_ = 0;
  // Per texel: the field and field x height.
  std::vector<float> field_, fieldHeight_;
  std::vector<float> plain_;  // the signed height
  std::vector<std::uint8_t> surface_;
  // Per row, the texels of plain_ and of surface_ written last time: [first, second).
  std::vector<std::pair<int, int>> written_, surfaceWritten_;
  std::vector<std::uint8_t> wetBlocks_;
  std::vector<float> blockMost_[2];  // per band: the most field near each block of a row
  // Per row, the texels that splats reached: [begin, end), what needs clearing next time.
  std::vector<int> spanBegin_, spanEnd_;

  // The splats sorted by strips of rows (sortIntoStrips), and the sort's scratch.
  static constexpr int kStripRows = 8;
  std::vector<FieldSplat> sorted_;
  std::vector<std::uint32_t> stripStart_, stripNext_;

  // The field is built in two bands of rows at once, each phase on both before the next.
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;  // the helper's band is 1
  bool quit_ = false;
  std::thread helper_;  // last: it starts once all the above exist
  void helperLoop();
  void onBothBands(const std::function<void(int)>& phase);

  template <typename Row>
  void splat(const FieldSplat& s, const FieldMapping& map, int rowFrom, int rowTo, Row&& row);
  void sortIntoStrips(const std::vector<FieldSplat>& splats, const FieldMapping& map);
  void splatBand(const FieldMapping& map, int from, int to);
  void heightsBand(float heightCap, int from, int to);
  void surfaceBand(const FieldMapping& map, float heightCap, int from, int to);
  void blocksBand(int fromBlock, int toBlock, std::vector<float>& most);
};

}  // namespace wp
