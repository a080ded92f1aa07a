#include "render/water_field.h"

#include "render/internal/field_kernels.h"
#include "sim/counting_sort.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace wp {
namespace {

// The water's height from a body's field f (at least the threshold) and field x height
// fh. For one kernel (1 − r²/R²)³ cut at T, w = (f^¼ − T^¼) / (1 − T^¼) falls from 1 at
// the centre to 0 at the edge, close to 1 − (r / edge)²; h = H·√w is a drop with a
// contact angle at its rim and a round top (the highlight sits about halfway out). Where
// kernels add up (pools, merged drops) w passes 1 and the top is flat. Drops taller than
// the cap flatten to it: large drops are flatter than small ones. Spread water's splats
// carry kSpreadHeight caps (buildSplats), which no drop's does: there the knee is reached
// early, so that a pool is level over the dips between its particles, and the top is
// lowered towards kPoolTop of the cap, a film thinner than a drop, as a puddle is.
inline float waterHeight(float f, float fh, float edge, float cap) {
  const float w = std::min((std::sqrt(std::sqrt(f)) - edge) / (1.0f - edge), 1.0f);
  const float mean = fh / f / cap;  // the splats' height here, in caps
  const float h = mean * std::sqrt(std::max(w, 0.0f));
  const float top = 1.0f - (1.0f - kPoolTop) * poolShare(mean);
  return cap * top * h / std::sqrt(1.0f + h * h);  // a tanh-like knee
}

// Where the field's tail, that the shadow is made of, starts: a share of the threshold
// (below where shadowLight's shadow begins, 0.16 of it).
constexpr float kNearEdge = 0.12f;

// A texel of surface() with no water, as one little-endian word (red in the low byte).
constexpr std::uint32_t kDryTexel = 0x80800000u;

// Whether this CPU has the eight lanes (AVX2) that SplatKernel::addEight is built for.
bool haveEightLanes() {
#if defined(__x86_64__)
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return avx2;
#else
  return false;
#endif
}

// −1 to 1 into 128 + 127·b, rounded (0 is 128 exactly): a bend, or half a slope.
[[gnu::always_inline]] inline std::uint32_t signed8(float b) {
  return static_cast<std::uint32_t>(128.0f + 127.0f * std::clamp(b, -1.0f, 1.0f) + 0.5f);
}

}  // namespace

void WaterField::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  field_.assign(n, 0);
  fieldHeight_.assign(n, 0);
  plain_.assign(n, -1e9f);    // stale everywhere: written_ below says so
  surface_.assign(4 * n, 0);  // surfaceWritten_ below: cleared to dry on the first build
  shaded_.assign(4 * n, 0);
  written_.assign(static_cast<std::size_t>(height), std::pair{0, width});
  surfaceWritten_.assign(static_cast<std::size_t>(height), std::pair{0, width});
  wetBlocks_.assign(n / 16, 0);
  nearRows_.assign(static_cast<std::size_t>(height) * (width / 4), 0);
  spanBegin_.assign(static_cast<std::size_t>(height), width);
  spanEnd_.assign(static_cast<std::size_t>(height), 0);
  for (std::vector<float>& plane : ink_) plane.clear();  // allocated again when inked
  inkLast_ = false;
}

// Calls row(start, x0, x1, kernel) for each row of texels in [rowFrom, rowTo) whose
// centres the splat's support covers (forSplatRows), noting the row's span.
template <typename Row>
[[gnu::always_inline]] inline void WaterField::splat(const FieldSplat& s, const FieldMapping& map,
                                                     int rowFrom, int rowTo, Row&& row) {
  forSplatRows(s, map, width_, height_, rowFrom, rowTo,
               [&](int y, int x0, int x1, const SplatKernel& kernel) {
                 spanBegin_[y] = std::min(spanBegin_[y], x0);
                 spanEnd_[y] = std::max(spanEnd_[y], x1);
                 row(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_), x0, x1,
                     kernel);
               });
}

WaterField::WaterField() {
  helper_ = std::thread([this] { helperLoop(); });
}

WaterField::~WaterField() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  helper_.join();
}

void WaterField::helperLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || job_ != nullptr; });
    if (quit_) return;
    const std::function<void(int)>* job = job_;
    lock.unlock();
    (*job)(1);
    lock.lock();
    job_ = nullptr;
    done_.notify_all();
  }
}

// Runs phase(0) here and phase(1) on the helper thread, and returns when both are done.
void WaterField::onBothBands(const std::function<void(int)>& phase) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &phase;
  }
  wake_.notify_all();
  phase(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return job_ == nullptr; });
}

void WaterField::build(const std::vector<FieldSplat>& splats, const FieldMapping& map,
                       float heightCap, const std::vector<InkSplat>* inks) {
  // With inks, the pigment field too: zeroed whole when the last build had none (what it
  // held then may be stale anywhere), otherwise cleared along the rows' spans as the field is.
  inked_ = inks != nullptr && inks->size() == splats.size();
  heightCap_ = heightCap;
  const std::size_t texels = static_cast<std::size_t>(width_) * height_;
  if (inked_ && (!inkLast_ || ink_[0].size() != texels))
    for (std::vector<float>& plane : ink_) plane.assign(texels, 0.0f);
  inkLast_ = inked_;
  // Two bands of rows, one for each of two threads (the GL's own threads wait meanwhile),
  // with about as many splats each (most of the work is theirs), split between two strips
  // (whole 4x4 blocks, so that each block belongs to one band).
  sortIntoStrips(splats, inked_ ? inks : nullptr, map);
  int split = (height_ / 8) * 4;
  if (!splats.empty()) {
    const auto half = static_cast<std::uint32_t>(splats.size() / 2);
    const auto strip = std::lower_bound(stripStart_.begin(), stripStart_.end(), half);
    split = std::min(height_, static_cast<int>(strip - stripStart_.begin()) * kStripRows);
  }
  const int from[2] = {0, split}, to[2] = {split, height_};
  onBothBands([&](int b) { splatBand(map, from[b], to[b]); });
  // The heights read the field of the rows either side, which may be the other band's.
  onBothBands([&](int b) { heightsBand(map, heightCap, from[b], to[b], nearTexels_[b]); });
  onBothBands([&](int b) {
    surfaceBand(map, heightCap, from[b], to[b], surfaceRows_[b]);
    blocksBand(from[b] / 4, to[b] / 4);
  });
}

// The splats sorted by the strip of kStripRows texel rows their centre lies in (a
// counting sort): one strip's splats touch the same few rows, which stay in the cache. In
// the order given, spread over the frame, nearly every row a splat touched was a cache
// miss (100,000 splats cost about 10 ms of CPU a frame), and so was the splat itself
// when only its index was sorted.
void WaterField::sortIntoStrips(const std::vector<FieldSplat>& splats,
                                const std::vector<InkSplat>* inks, const FieldMapping& map) {
  const int strips = height_ / kStripRows + 1;
  sorted_.resize(splats.size());
  auto stripOf = [&](std::size_t i) {
    const float row = static_cast<float>(height_) - (splats[i].y * map.scale + map.offsetY);
    return static_cast<std::size_t>(std::clamp(static_cast<int>(row) / kStripRows, 0, strips - 1));
  };
  if (!inks) {
    countingSort(
        splats.size(), static_cast<std::size_t>(strips), stripOf,
        [&](std::uint32_t slot, std::size_t i) { sorted_[slot] = splats[i]; }, stripStart_,
        stripNext_);
    return;
  }
  sortedInks_.resize(splats.size());
  countingSort(
      splats.size(), static_cast<std::size_t>(strips), stripOf,
      [&](std::uint32_t slot, std::size_t i) {
        sorted_[slot] = splats[i];
        sortedInks_[slot] = (*inks)[i];
      },
      stripStart_, stripNext_);
}

WATERPAINT_AVX2_CLONES void WaterField::splatBand(const FieldMapping& map, int from, int to) {
  float* const field = field_.data();
  float* const fieldHeight = fieldHeight_.data();
  // Clear what the last frame wrote, row by row (and of the pigment field, when inked:
  // build zeroed it whole when the last frame was not).
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * width_;
    if (spanBegin_[y] < spanEnd_[y]) {
      std::fill(field + at + spanBegin_[y], field + at + spanEnd_[y], 0.0f);
      std::fill(fieldHeight + at + spanBegin_[y], fieldHeight + at + spanEnd_[y], 0.0f);
      if (inked_)
        for (std::vector<float>& plane : ink_)
          std::fill(plane.data() + at + spanBegin_[y], plane.data() + at + spanEnd_[y], 0.0f);
    }
    spanBegin_[y] = width_;
    spanEnd_[y] = 0;
  }
  // Every splat adds into one field: water is one surface wherever it runs together. The
  // same sums, in the same order, as the plain loop: eight texels at a time, a whole number
  // of vectors over the splat's columns, inside the row; the texels outside them get +0,
  // which leaves every value as it is (the field and its heights are never −0).
  const bool eightLanes = haveEightLanes();
  auto addField = [&](float h, std::size_t row, int x0, int x1, const SplatKernel& kernel) {
    // Vectors at whole multiples of eight texels into the row: a load then finds what the
    // splat before stored at the same place whole, from the store buffer.
    const int start = x0 / kLanes * kLanes;
    const int vectors = (x1 - start + kLanes - 1) / kLanes;
    if (referenceKernels_ || !eightLanes || start + vectors * kLanes > width_) {
      float* __restrict rowField = field + row;
      float* __restrict rowHeight = fieldHeight + row;
      for (int x = x0; x < x1; ++x) {
        const float k = kernel(x);
        rowField[x] += k;
        rowHeight[x] += k * h;
      }
      return;
    }
    kernel.addEight(field + row, fieldHeight + row, start, vectors, x0, x1, h);
  };
  if (!inked_) {
    for (const FieldSplat& s : sorted_) {
      splat(s, map, from, to, [&](std::size_t row, int x0, int x1, const SplatKernel& kernel) {
        addField(s.height, row, x0, x1, kernel);
      });
    }
    return;
  }
  // With inks: the same field, and the pigment field beside it.
  float* const inkR = ink_[0].data();
  float* const inkG = ink_[1].data();
  float* const inkB = ink_[2].data();
  for (std::size_t i = 0; i < sorted_.size(); ++i) {
    const FieldSplat& s = sorted_[i];
    const InkSplat ink = sortedInks_[i];
    splat(s, map, from, to, [&](std::size_t row, int x0, int x1, const SplatKernel& kernel) {
      addField(s.height, row, x0, x1, kernel);
      kernel.addInk(inkR + row, inkG + row, inkB + row, x0, x1, ink);
    });
  }
}

// The surface: the water's height where the field passes the threshold, and outside the
// water the field's shortfall below it (so that interpolating finds the edge).
WATERPAINT_AVX2_CLONES void WaterField::heightsBand(const FieldMapping& map, float heightCap,
                                                    int from, int to,
                                                    std::vector<std::uint8_t>& nearTexels) {
  const float* const field = field_.data();
  const float* const fieldHeight = fieldHeight_.data();
  const float edge = std::sqrt(std::sqrt(kThreshold));
  const float outside = heightCap / kThreshold;
  float* const plain = plain_.data();
  const int bw = width_ / 4;
  const float nearEdge = kNearEdge * kThreshold;
  // nearTexels[1 + x]: texel x of the row is at nearEdge or more; 0 before texel 0 and after
  // the last, and 8 bytes to spare, so that a block's six bytes are one 64-bit read.
  nearTexels.assign(static_cast<std::size_t>(width_) + 8, 0);
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * width_;
    // One texel either side of the water too: the slopes read them.
    const int x0 = std::max(0, spanBegin_[y] - 1), x1 = std::min(width_, spanEnd_[y] + 1);
    std::fill(plain + at + written_[y].first, plain + at + written_[y].second, -heightCap);
    written_[y] = x0 < x1 ? std::pair{x0, x1} : std::pair{0, 0};
    // The rows either side (clamped at the field's edges), for the field's gradient.
    const float* __restrict up =
        field + static_cast<std::size_t>(std::min(y + 1, height_ - 1)) * width_;
    const float* __restrict down = field + static_cast<std::size_t>(std::max(y - 1, 0)) * width_;
    const float* __restrict here = field + at;
    const float* __restrict heights = fieldHeight + at;
    float* __restrict out = plain + at;
    // The texel at x, its neighbours along the row at xl and xr (clamped at the field's edges).
    auto height = [&](int x, int xl, int xr) {
      const float f0 = here[x];
      const float f = std::max(f0, kThreshold);
      // The distance to the edge, canvas units: how far the field is above the threshold
      // over how fast it falls (its gradient by central differences, per texel).
      const float gx = here[xr] - here[xl], gy = up[x] - down[x];
      const float fall = 0.5f * std::sqrt(gx * gx + gy * gy) * map.scale;
      const float toEdge = (f - kThreshold) / std::max(fall, 1e-12f);
      const float inside =
          std::min(waterHeight(f, heights[x], edge, heightCap), kContactSlope * toEdge) + 1e-3f;
      out[x] = f0 >= kThreshold ? inside : (f0 - kThreshold) * outside;
    };
    // The field's first and last texels apart, so that the loop between them vectorizes.
    const int xa = std::max(x0, 1), xb = std::min(x1, width_ - 1);
    if (x0 == 0 && x1 > 0) height(0, 0, std::min(1, width_ - 1));
    for (int x = xa; x < xb; ++x) height(x, x - 1, x + 1);
    if (x1 == width_ && xb < x1) height(width_ - 1, std::max(width_ - 2, 0), width_ - 1);
    // The row's part of the wet blocks (blocksBand): a block's columns and the texel either
    // side. Outside the splats' span the field is 0.
    std::uint8_t* near = nearRows_.data() + static_cast<std::size_t>(y) * bw;
    const int s0 = spanBegin_[y], s1 = spanEnd_[y];
    if (s0 >= s1) {
      std::fill(near, near + bw, 0);
      continue;
    }
    std::uint8_t* __restrict hot = nearTexels.data() + 1;
    const float* __restrict row = field + at;
    for (int x = s0; x < s1; ++x) hot[x] = row[x] >= nearEdge ? 1 : 0;
    for (int bx = 0; bx < bw; ++bx) {
      std::uint64_t six;  // the texels 4 bx − 1 to 4 bx + 4
      std::memcpy(&six, hot + 4 * bx - 1, sizeof six);
      near[bx] = (six & 0xffffffffffffull) != 0 ? 1 : 0;  // the first six bytes, little-endian
    }
    std::fill(hot + s0, hot + s1, 0);
  }
}

// Per texel: the height, and the slope (canvas units per canvas unit, y down) of the
// surface above the sheet smoothed over a texel either way: the central difference of the
// height blurred by [1 2 1] ⊗ [1 2 1] / 16, in one 5x5 stencil. Water's surface is smooth
// at the scale of its particles (surface tension); unsmoothed, the scallops a spread pool's
// particles leave along its edge, two texels apart, tilted the normal back and forth and
// the rim's light came out dashed, and the lattice's small bumps inside it glinted. The
// outermost two texels of the field are dry, flat: the stencil does not fit there.
WATERPAINT_AVX2_CLONES void WaterField::surfaceBand(const FieldMapping& map, float heightCap,
                                                    int from, int to, SurfaceRow& scratch) {
  const float* const plain = plain_.data();
  std::uint8_t* const out = surface_.data();
  const float perTexel = 0.5f * map.scale;
  const float perHeight = 0.5f / heightCap;
  scratch.blurred.resize(static_cast<std::size_t>(width_));
  scratch.across.resize(static_cast<std::size_t>(width_));
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * width_;
    const int x0 = std::max(2, written_[y].first), x1 = std::min(width_ - 2, written_[y].second);
    // No water: −heightCap, flat (red 0, green 0, blue and alpha 128).
    std::fill(reinterpret_cast<std::uint32_t*>(out) + at + surfaceWritten_[y].first,
              reinterpret_cast<std::uint32_t*>(out) + at + surfaceWritten_[y].second, kDryTexel);
    surfaceWritten_[y] = {0, 0};
    if (x0 >= x1 || y < 2 || y > height_ - 3) continue;
    surfaceWritten_[y] = {x0, x1};
    std::uint32_t* __restrict word = reinterpret_cast<std::uint32_t*>(out) + at;
    // Rows y − 2 to y + 2 (rows run bottom-up: row y + 1 is the smaller canvas y), above
    // the sheet (0 outside the water).
    const float* __restrict r0 = plain + at - 2 * static_cast<std::size_t>(width_);
    const float* __restrict r1 = r0 + width_;
    const float* __restrict r2 = r1 + width_;
    const float* __restrict r3 = r2 + width_;
    const float* __restrict r4 = r3 + width_;
    // Separably: down the rows, [1 2 1] (for the slope along x) and [1 2 0 −2 −1] (along y)
    // over columns x0 − 2 to x1 + 2; then along the row, [1 2 0 −2 −1] and [1 2 1].
    float* __restrict blurred = scratch.blurred.data();
    float* __restrict across = scratch.across.data();
    for (int x = x0 - 2; x < x1 + 2; ++x) {
      const float p0 = std::max(r0[x], 0.0f), p1 = std::max(r1[x], 0.0f);
      const float p2 = std::max(r2[x], 0.0f), p3 = std::max(r3[x], 0.0f);
      const float p4 = std::max(r4[x], 0.0f);
      blurred[x] = p1 + 2.0f * p2 + p3;
      across[x] = p0 + 2.0f * p1 - 2.0f * p3 - p4;
    }
    const float* __restrict height = r2;
    for (int x = x0; x < x1; ++x) {
      const float dx =
          (blurred[x + 2] + 2.0f * blurred[x + 1] - 2.0f * blurred[x - 1] - blurred[x - 2]) *
          (1.0f / 16.0f);
      const float dy = (across[x - 1] + 2.0f * across[x] + across[x + 1]) * (1.0f / 16.0f);
      const std::uint32_t red = unorm8(0.5f + height[x] * perHeight);
      const std::uint32_t b = signed8(0.5f * dx * perTexel);
      const std::uint32_t a = signed8(0.5f * dy * perTexel);
      word[x] = red | b << 16 | a << 24;
    }
  }
}

// Which blocks hold water, or the field's tail that the shadow is made of: any texel at
// kNearEdge of the threshold or more in the block or its one-texel border (a pixel reads its
// texels bilinearly): the rows' parts (heightsBand) of the block's rows and the row either
// side.
WATERPAINT_AVX2_CLONES void WaterField::blocksBand(int fromBlock, int toBlock) {
  const int bw = width_ / 4;
  for (int by = fromBlock; by < toBlock; ++by) {
    std::uint8_t* __restrict wet = wetBlocks_.data() + static_cast<std::size_t>(by) * bw;
    std::fill(wet, wet + bw, 0);
    for (int y = std::max(0, 4 * by - 1); y < std::min(height_, 4 * by + 5); ++y) {
      const std::uint8_t* __restrict near = nearRows_.data() + static_cast<std::size_t>(y) * bw;
      for (int bx = 0; bx < bw; ++bx) wet[bx] |= near[bx];
    }
  }
}

}  // namespace wp
