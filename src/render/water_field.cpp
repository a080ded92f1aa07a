#include "render/water_field.h"

#include "sim/counting_sort.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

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

// 1 − the normal's z at kRimSlope, the steepest the shaded surface gets.
const float kSteepest = 1.0f - 1.0f / std::sqrt(1.0f + kRimSlope * kRimSlope);

// Where the field's tail, that the shadow is made of, starts: a share of the threshold
// (below where shadowLight's shadow begins, 0.16 of it).
constexpr float kNearEdge = 0.12f;

// A texel of surface() with no water, as one little-endian word (red in the low byte).
constexpr std::uint32_t kDryTexel = 0x80800000u;

// Eight texels of a row at once (GCC's vector extensions): the splat loop, and with it the
// others, built for AVX2 as well as the plain x86-64 (target_clones, picked when the
// program starts). Without AVX2 eight lanes cost more than the plain loop, which then runs.
constexpr int kLanes = 8;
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
using Floats = float __attribute__((vector_size(4 * kLanes)));
using Ints = std::int32_t __attribute__((vector_size(4 * kLanes)));

// One row of one splat's kernel: its value at texel x is weight·q³ where
// q = rowLeft − (x + base)²·inv is above 0, and 0 elsewhere.
struct SplatKernel {
  float rowLeft, base, inv, weight;

  float operator()(int x) const {
    const float dx = static_cast<float>(x) + base;
    const float q = rowLeft - dx * dx * inv;
    const float k = weight * q * q * q;
    return q > 0 ? k : 0.0f;
  }

  // Adds the kernel, and the kernel times h, into texels [x0, x1) of a row of the field and
  // of its heights, with the same sums as operator() gives: `vectors` of eight texels from
  // texel `start`, the texels outside [x0, x1) getting +0, which leaves every value as it
  // is (the field and its heights are never −0).
  [[gnu::always_inline]] void addEight(float* field, float* heights, int start, int vectors, int x0,
                                       int x1, float h) const {
    Ints x = {0, 1, 2, 3, 4, 5, 6, 7};
    x += start;
    for (int v = 0; v < vectors; ++v, x += kLanes) {
      const Floats dx = __builtin_convertvector(x, Floats) + base;
      const Floats q = rowLeft - dx * dx * inv;
      const Floats k = weight * q * q * q;
      const Ints keep = (q > 0.0f) & (x >= x0) & (x < x1);
      const Floats add = reinterpret_cast<Floats>(reinterpret_cast<Ints>(k) & keep);  // k, or +0
      float* f = field + start + kLanes * v;
      float* fh = heights + start + kLanes * v;
      Floats sum, sumHeight;
      std::memcpy(&sum, f, sizeof sum);
      std::memcpy(&sumHeight, fh, sizeof sumHeight);
      sum += add;
      sumHeight += add * h;
      std::memcpy(f, &sum, sizeof sum);
      std::memcpy(fh, &sumHeight, sizeof sumHeight);
    }
  }

  // Adds the kernel times the ink into texels [x0, x1) of the pigment field's three rows:
  // the terms the GPU's splats blend (splat.frag's INK variant), k · ink each.
  [[gnu::always_inline]] void addInk(float* __restrict r, float* __restrict g, float* __restrict b,
                                     int x0, int x1, const InkSplat& ink) const {
    for (int x = x0; x < x1; ++x) {
      const float k = (*this)(x);
      r[x] += k * ink.r;
      g[x] += k * ink.g;
      b[x] += k * ink.b;
    }
  }
};

// GLSL's smoothstep: 0 below e0, 1 above e1, a cubic between.
// The edges are constants: a multiplication by 1 / (e1 − e0) instead of a division.
[[gnu::always_inline]] inline float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) * (1.0f / (e1 - e0)), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// The light the contact shadow leaves on the sheet, 1 − darkness, from `shade`: the
// surface's red read where the water that shades this point lies (0.5 · field / threshold
// outside the water). The shadow fades in from where the field is 0.16 of the threshold,
// just outside the water's edge, to just inside it: a soft edge as wide as the kernel's
// tail there (the wider, the larger the drop).
[[gnu::always_inline]] inline float shadowLight(float depth, float shade) {
  return 1.0f - depth * smoothstep(0.08f, 0.56f, shade);
}

// 0 to 1 into 0 to 255, rounded, as GL stores a colour into an 8-bit target.
[[gnu::always_inline]] inline std::uint32_t unorm8(float v) {
  return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

// The surface's normal and thickness at texels [x0, x1) of a row (`here`: surface()'s
// words).
[[gnu::always_inline]] inline void surfaceNormals(const std::uint32_t* __restrict here,
                                                  float* __restrict nx, float* __restrict ny,
                                                  float* __restrict nz, float* __restrict thick,
                                                  int x0, int x1) {
  const float inv255 = 1.0f / 255.0f;
  for (int x = x0; x < x1; ++x) {
    const std::int32_t word = static_cast<std::int32_t>(here[x]);
    const float red = static_cast<float>(word & 0xff) * inv255;
    // Minus the slope (surface()'s encoding: 128 + 63.5 · slope).
    const float sx = (128.0f - static_cast<float>((word >> 16) & 0xff)) * (1.0f / 63.5f);
    const float sy = (128.0f - static_cast<float>((word >> 24) & 0xff)) * (1.0f / 63.5f);
    const float norm = 1.0f / std::sqrt(sx * sx + sy * sy + 1.0f);
    nx[x] = sx * norm;
    ny[x] = sy * norm;
    nz[x] = norm;
    thick[x] = std::clamp((red - 0.5f) * 2.0f, 0.0f, 1.0f);  // in heightCaps
  }
}

// e^x for x ≤ 0, to a relative 2e-7 (float's own rounding), without a branch or a call, so
// that a loop of it vectorizes (std::exp does not): x = n ln 2 + r, |r| ≤ ½ ln 2, e^r by
// its Taylor series to r⁷, times 2ⁿ put into the exponent. Below −87 it gives 0 (e^−87 is
// under a thousandth of a level).
[[gnu::always_inline]] inline float expBelowZero(float x) {
  const float clamped = std::clamp(x, -87.0f, 0.0f);
  const float n = std::floor(clamped * 1.44269504f + 0.5f);
  const float r = (clamped - n * 0.693145752f) - n * 1.42860677e-6f;  // ln 2 in two parts
  float p = 1.0f / 5040.0f;
  p = p * r + 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const std::int32_t bits = (static_cast<std::int32_t>(n) + 127) << 23;  // 2ⁿ, n ≥ −126
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return x < -87.0f ? 0.0f : p * scale;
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
// centres the splat's support covers: texels start + x for x0 ≤ x < x1, the columns of
// the support's bounding box (texel centres at whole + ½; the kernel is at least one
// texel wide, so that a drop smaller than a texel still shows, as a point of GL's
// would); kernel(x) is the kernel's value at texel x, 0 outside the support
// (SplatKernel).
template <typename Row>
[[gnu::always_inline]] inline void WaterField::splat(const FieldSplat& s, const FieldMapping& map,
                                                     int rowFrom, int rowTo, Row&& row) {
  const float cx = s.x * map.scale + map.offsetX;
  const float cy = static_cast<float>(height_) - (s.y * map.scale + map.offsetY);
  const float r = std::max(s.radius * map.scale, 1.0f);
  const int y0 = std::max(rowFrom, static_cast<int>(std::ceil(cy - r - 0.5f)));
  const int y1 = std::min(rowTo - 1, static_cast<int>(std::floor(cy + r - 0.5f)));
  const float inv = 1.0f / (r * r);
  // The support's bounding columns: the kernel is 0 at the corners, and the few texels
  // there cost less than finding each row's own ends.
  const int x0 = std::max(0, static_cast<int>(std::ceil(cx - r - 0.5f)));
  const int x1 = std::min(width_, static_cast<int>(std::floor(cx + r - 0.5f)) + 1);
  if (x0 >= x1) return;
  for (int y = y0; y <= y1; ++y) {
    const float dy = static_cast<float>(y) + 0.5f - cy;
    const float rowLeft = 1.0f - dy * dy * inv;
    if (rowLeft <= 0) continue;
    spanBegin_[y] = std::min(spanBegin_[y], x0);
    spanEnd_[y] = std::max(spanEnd_[y], x1);
    row(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_), x0, x1,
        SplatKernel{rowLeft, 0.5f - cx, inv, s.weight});
  }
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

void WaterField::shade(const SurfaceLook& look, const std::vector<BlockShade>& blocks) {
  // Two bands of block rows with about as many shaded blocks each.
  const int bw = width_ / 4, bh = height_ / 4;
  std::size_t total = 0;
  for (BlockShade b : blocks) total += b != BlockShade::None;
  int split = 0;
  for (std::size_t counted = 0; split < bh && 2 * counted < total; ++split)
    for (int bx = 0; bx < bw; ++bx)
      counted += blocks[static_cast<std::size_t>(split) * bw + bx] != BlockShade::None;
  onBothBands([&](int b) {
    shadeBand(look, blocks, b == 0 ? 0 : 4 * split, b == 0 ? 4 * split : height_, shadeRows_[b]);
  });
}

// Rows [from, to) of shaded(): on each run of blocks that need the same, the shadow's
// light, and on water blocks the surface's optics where it is water. Loops without
// branches, over arrays, so that they vectorize (the shadow's read has a plain copy for runs
// that reach the field's edge, whose clamped reads do not). shaders/surface.frag is the same
// for the GPU backend, line for line.
WATERPAINT_AVX2_CLONES void WaterField::shadeBand(const SurfaceLook& look,
                                                  const std::vector<BlockShade>& blocks, int from,
                                                  int to, ShadeRow& row) {
  const int bw = width_ / 4, w = width_;
  const std::uint32_t* const surface = reinterpret_cast<const std::uint32_t*>(surface_.data());
  std::uint32_t* const out = reinterpret_cast<std::uint32_t*>(shaded_.data());
  for (std::vector<float>* v : {&row.shade, &row.nx, &row.ny, &row.nz, &row.thick})
    v->resize(static_cast<std::size_t>(w));
  if (inked_)
    for (std::vector<float>& v : row.through) v.resize(static_cast<std::size_t>(w));
  // The shadow: the surface's red read bilinearly `shift` texels away (clamped to the
  // field's edges), as GL's linear filtering reads it.
  const float fx = std::floor(look.shiftX), fy = std::floor(look.shiftY);
  const float wx = look.shiftX - fx, wy = look.shiftY - fy;
  const int dx = static_cast<int>(fx), dy = static_cast<int>(fy);
  const float shadowDepth = look.shadow * kShadowDepth;
  const float inv255 = 1.0f / 255.0f, toGain = 1.0f / kSheetGainRange;
  const float tintR = look.tint[0] - 1.0f, tintG = look.tint[1] - 1.0f, tintB = look.tint[2] - 1.0f;
  const float tintStrength = look.tintStrength, specular = look.specular;
  const float lightX = look.lightFlatX, lightY = look.lightFlatY;
  const float hx = look.halfway[0], hy = look.halfway[1], hz = look.halfway[2];
  const float hz2 = hz * hz, hz4 = hz2 * hz2, hz8 = hz4 * hz4, hz16 = hz8 * hz8;
  const float level64 = hz16 * hz16 * hz16 * hz16;  // what a level surface gives
  const std::uint32_t fullLight = unorm8(toGain);
  const std::uint32_t dryShaded = fullLight << 8 | fullLight << 16 | fullLight << 24;  // red 0
  // The sheet's colour (not below a tenth: a black sheet), for the light reflected over it,
  // and one over it.
  const float sheet[3] = {std::max(look.sheet[0], 0.1f), std::max(look.sheet[1], 0.1f),
                          std::max(look.sheet[2], 0.1f)};
  const float perSheet[3] = {1.0f / sheet[0], 1.0f / sheet[1], 1.0f / sheet[2]};
  const float skyLight = look.sky;
  const float perCap = 1.0f / heightCap_;
  // The gain of a sheet of colour `s` seen with gain `through`, with `reflected` light added.
  auto withReflected =
      [](float through, float reflected, float s, float perS) __attribute__((always_inline)) {
    const float seen = s * through;
    return encodeGain(std::sqrt(seen * seen + reflected) * perS);
  };
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * w;
    const BlockShade* marks = blocks.data() + static_cast<std::size_t>(y / 4) * bw;
    const std::uint32_t* __restrict r0 =
        surface + static_cast<std::size_t>(std::clamp(y + dy, 0, height_ - 1)) * w;
    const std::uint32_t* __restrict r1 =
        surface + static_cast<std::size_t>(std::clamp(y + dy + 1, 0, height_ - 1)) * w;
    const std::uint32_t* __restrict here = surface + at;
    std::uint32_t* __restrict dst = out + at;
    // With inks, this row of the field and of the pigment field.
    const float* fieldRow = field_.data() + at;
    const float* fieldHeightRow = fieldHeight_.data() + at;
    const float* inkRow[3] = {nullptr, nullptr, nullptr};
    if (inked_)
      for (int c = 0; c < 3; ++c) inkRow[c] = ink_[c].data() + at;
    std::fill(dst, dst + w, dryShaded);
    // Runs of blocks that need the same.
    for (int b0 = 0; b0 < bw;) {
      const BlockShade kind = marks[b0];
      int b1 = b0 + 1;
      while (b1 < bw && marks[b1] == kind) ++b1;
      const int x0 = 4 * b0, x1 = 4 * b1;
      b0 = b1;
      if (kind == BlockShade::None) continue;
      float* __restrict shade = row.shade.data();
      if (x0 + dx >= 0 && x1 + dx + 1 <= w) {
        for (int x = x0; x < x1; ++x) {
          const float a = static_cast<float>(r0[x + dx] & 0xff);
          const float b = static_cast<float>(r0[x + dx + 1] & 0xff);
          const float c = static_cast<float>(r1[x + dx] & 0xff);
          const float d = static_cast<float>(r1[x + dx + 1] & 0xff);
          shade[x] = ((1 - wy) * ((1 - wx) * a + wx * b) + wy * ((1 - wx) * c + wx * d)) * inv255;
        }
      } else {  // at the field's edge
        for (int x = x0; x < x1; ++x) {
          const int c0 = std::clamp(x + dx, 0, w - 1), c1 = std::clamp(x + dx + 1, 0, w - 1);
          const float a = static_cast<float>(r0[c0] & 0xff), b = static_cast<float>(r0[c1] & 0xff);
          const float c = static_cast<float>(r1[c0] & 0xff), d = static_cast<float>(r1[c1] & 0xff);
          shade[x] = ((1 - wy) * ((1 - wx) * a + wx * b) + wy * ((1 - wx) * c + wx * d)) * inv255;
        }
      }
      if (kind == BlockShade::ShadowOnly) {
        for (int x = x0; x < x1; ++x) {
          const std::uint32_t grey = unorm8(shadowLight(shadowDepth, shade[x]) * toGain);
          dst[x] = grey << 8 | grey << 16 | grey << 24;
        }
        continue;
      }
      float* __restrict nx = row.nx.data();
      float* __restrict ny = row.ny.data();
      float* __restrict nz = row.nz.data();
      float* __restrict thick = row.thick.data();
      surfaceNormals(here, nx, ny, nz, thick, x0, x1);
      // With inks, first the transmittance of the ink here (A = pigment field / field, a
      // kernel-weighted mean of the nearby splats' inks) through the water's thickness,
      // exp(−A · thickness), per channel.
      float* __restrict throughR = row.through[0].data();
      float* __restrict throughG = row.through[1].data();
      float* __restrict throughB = row.through[2].data();
      if (inked_) {
        const float* __restrict f = fieldRow;
        const float* __restrict pr = inkRow[0];
        const float* __restrict pg = inkRow[1];
        const float* __restrict pb = inkRow[2];
        const float* __restrict fh = fieldHeightRow;
        for (int x = x0; x < x1; ++x) {
          const float field = std::max(f[x], 1e-12f);
          const float pool = poolShare(fh[x] / field * perCap);
          const float depth = kThicknessPerCap * thick[x] * (1.0f + kPoolInkDepth * pool) / field;
          throughR[x] = expBelowZero(-pr[x] * depth);
          throughG[x] = expBelowZero(-pg[x] * depth);
          throughB[x] = expBelowZero(-pb[x] * depth);
        }
      }
      // The water's texels of the run; with inks (kInked), the light through the water
      // times its transmittance. In one body for both, inlined into this function's
      // clones; clear water's runs do none of the inks' work.
      auto water = [&](auto kInked) __attribute__((always_inline)) {
        for (int x = x0; x < x1; ++x) {
          const std::uint32_t red = here[x] & 0xff;
          const std::uint32_t grey = unorm8(shadowLight(shadowDepth, shade[x]) * toGain);
          const float n0 = nx[x], n1 = ny[x], n2 = nz[x], t = thick[x];
          // Which way the surface faces: towards the light along the sheet (1), away (−1).
          const float flat = 1.0f / std::sqrt(std::max(n0 * n0 + n1 * n1, 1e-8f));
          const float towards = (n0 * lightX + n1 * lightY) * flat;
          const float away = std::clamp(-towards, 0.0f, 1.0f);
          // 0 where the surface is level, 1 at the contact line, where it is steepest.
          const float rim = smoothstep(0.0f, kSteepest, 1.0f - n2);
          const float rim2 = rim * rim;
          // The rim away from the light refracts the dark room beyond it: a dark band, sharp
          // at the contact line and graded inwards (on the lit side only a little).
          const float dark = rim2 * (0.12f + 0.7f * away);
          // Just inside it, the light the drop focuses: a bright crescent, away from the light.
          const float crescent = away * std::min(4.0f * t, 1.0f) * smoothstep(0.05f, 0.25f, rim) *
                                 (1.0f - smoothstep(0.3f, 0.6f, rim));
          // Fresnel: water mirrors a little straight down (kMirrorDown) and more towards the
          // rim, at grazing angles. What it mirrors: above the middle, the sky, `sky` times a
          // white sheet's light, brighter on the slopes facing the light; at the rim what lies
          // beyond it, the window on the side facing the light, the dim room on the far one.
          const float fresnel = kMirrorDown + kMirrorRim * rim2 * rim;
          // Where the eye's ray goes once mirrored, along the sheet towards the light: about
          // twice the slope that way. The sky above is brighter towards the light, so each
          // dome is brightest on its side towards the light.
          const float ra = 2.0f * n2 * (n0 * lightX + n1 * lightY);
          const float above = skyLight * std::clamp(1.0f + kSkyTowardsLight * ra, 0.1f, 2.0f);
          const float beyond = 0.1f + 1.05f * smoothstep(-0.4f, 0.9f, towards);
          const float sky = above + (beyond - above) * rim;
          // Clear water adds no colour of its own: tinted only when a tint is asked for.
          const float k = tintStrength * (0.4f + 0.6f * t);
          const float gain = (1.0f - dark) * (1.0f + 0.5f * crescent) * (1.0f - fresnel);
          // The highlight: the light mirrored where the surface faces halfway between it and
          // the eye (Blinn-Phong, exponent 64), less what a level surface would give, so that
          // level water shows none and a scalloped rim one even line, not a glint per scallop.
          const float nh = std::max(n0 * hx + n1 * hy + n2 * hz, 0.0f);
          const float p2 = nh * nh, p4 = p2 * p2, p8 = p4 * p4, p16 = p8 * p8, p32 = p16 * p16;
          const float glint = std::max(p32 * p32 - level64, 0.0f);
          const float reflected = fresnel * sky + specular * 2.0f * glint;
          float lightR = gain * (1.0f + tintR * k), lightG = gain * (1.0f + tintG * k);
          float lightB = gain * (1.0f + tintB * k);
          if constexpr (decltype(kInked)::value) {
            lightR *= throughR[x];
            lightG *= throughG[x];
            lightB *= throughB[x];
          }
          // The light reflected adds to the light through the water as light adds, in linear
          // light (a byte's value squared, near enough), so that the same sky is a bright
          // veil over a dark sheet and a faint sheen on white paper; as a gain of the sheet.
          const std::uint32_t wet =
              red | unorm8(withReflected(lightR, reflected, sheet[0], perSheet[0])) << 8 |
              unorm8(withReflected(lightG, reflected, sheet[1], perSheet[1])) << 16 |
              unorm8(withReflected(lightB, reflected, sheet[2], perSheet[2])) << 24;
          dst[x] = red > 127 ? wet : (red | grey << 8 | grey << 16 | grey << 24);
        }
      };
      if (inked_)
        water(std::true_type{});
      else
        water(std::false_type{});
    }
  }
}

void framePositions(const Particles& previous, const Particles& current, float blend,
                    FrameWater& water) {
  const std::size_t n = current.size();
  const bool interpolate = previous.size() == n && blend < 1.0f;
  const float t = std::clamp(blend, 0.0f, 1.0f);
  water.x.resize(n);
  water.y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 p = current.position[i];
    if (interpolate) p = previous.position[i] + (p - previous.position[i]) * t;
    water.x[i] = static_cast<float>(p.x());
    water.y[i] = static_cast<float>(p.y());
  }
}

void buildBodies(const std::vector<RegionId>& region, const SplatSizes& sizes, FrameWater& water) {
  const std::size_t n = region.size();
  const std::vector<float>& x = water.x;
  const std::vector<float>& y = water.y;
  const std::size_t count = canonicalLabels(region, water.bodyOf, water.scratch);
  water.bodies.assign(count, Body{});
  // Count and centre, then the reach of each.
  for (std::size_t i = 0; i < n; ++i) {
    Body& b = water.bodies[water.bodyOf[i]];
    if (b.n == 0) b.region = region[i];
    b.n += 1;
    b.sx += x[i];
    b.sy += y[i];
  }
  for (Body& b : water.bodies) {
    b.cx = b.sx / b.n;
    b.cy = b.sy / b.n;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Body& b = water.bodies[water.bodyOf[i]];
    const double dx = x[i] - b.cx, dy = y[i] - b.cy;
    b.reach = std::max(b.reach, static_cast<float>(dx * dx + dy * dy));
  }
  const float d2 = sizes.secondActionDistance;
  for (Body& b : water.bodies) {
    const float reach = std::sqrt(b.reach) / d2;
    const float c =
        std::clamp((reach - kCompactReach) / (kSpreadReach - kCompactReach), 0.0f, 1.0f);
    b.spread = b.n < 2 ? 0.0f : c * c * (3 - 2 * c);
  }
}

void buildSplats(const SplatSizes& sizes, FrameWater& water) {
  const float heightCap = sizes.heightCap();
  const float particleSupport = sizes.particleSupport();
  std::vector<FieldSplat>& splats = water.splats;
  splats.clear();
  for (const Body& b : water.bodies) {
    if (b.spread >= 1.0f) continue;
    const float r =
        std::max(sizes.oneDrop * static_cast<float>(std::sqrt(b.n)), sizes.smallestDrop);
    splats.push_back({static_cast<float>(b.cx), static_cast<float>(b.cy), r / kEdgeAt,
                      1.0f - b.spread, std::min(0.45f * r, heightCap)});
  }
  const std::size_t n = water.bodyOf.size();
  for (std::size_t i = 0; i < n; ++i) {
    const float spread = water.bodies[water.bodyOf[i]].spread;
    if (spread > 0.0f)
      splats.push_back(
          {water.x[i], water.y[i], particleSupport, spread, kSpreadHeight * heightCap});
  }
}

float SplatSizes::particleSupport() const {
  return std::max(kParticleSupportRp * particleRadius, kParticleSupportD2 * secondActionDistance);
}

void buildSplatInks(const std::vector<Pigment>& pigment, bool inked, FrameWater& water) {
  water.inks.clear();
  if (!inked) return;
  const std::size_t n = water.bodyOf.size();
  water.bodyInks.assign(water.bodies.size(), InkSplat{0, 0, 0});
  for (std::size_t i = 0; i < n && i < pigment.size(); ++i) {
    InkSplat& sum = water.bodyInks[water.bodyOf[i]];
    sum.r += static_cast<float>(pigment[i][0]);
    sum.g += static_cast<float>(pigment[i][1]);
    sum.b += static_cast<float>(pigment[i][2]);
  }
  // In buildSplats' order: the drops, then the spread particles.
  for (std::size_t b = 0; b < water.bodies.size(); ++b) {
    const Body& body = water.bodies[b];
    if (body.spread >= 1.0f) continue;
    const float per = static_cast<float>(1.0 / body.n);
    const InkSplat& sum = water.bodyInks[b];
    water.inks.push_back({sum.r * per, sum.g * per, sum.b * per});
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (water.bodies[water.bodyOf[i]].spread <= 0.0f) continue;
    const Pigment p = i < pigment.size() ? pigment[i] : Pigment::Zero();
    water.inks.push_back(
        {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
  }
}

void buildStainSplats(const Stain& stain, const SplatSizes& sizes, float texelsPerUnit,
                      std::vector<FieldSplat>& dots, std::vector<InkSplat>& inks) {
  dots.clear();
  inks.clear();
  const float radius =
      std::max(kStainSpread * sizes.particleSupport(), 1.5f / std::max(texelsPerUnit, 1e-6f));
  const float weight = sizes.particleVolume() * 4.0f / (3.14159265f * radius * radius);
  const std::size_t n = std::min(stain.position.size(), stain.pigment.size());
  dots.reserve(n);
  inks.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Pigment& p = stain.pigment[i];
    dots.push_back({static_cast<float>(stain.position[i].x()),
                    static_cast<float>(stain.position[i].y()), radius, weight, 0.0f});
    inks.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
  }
}

// WaterField::splat's texels, rows and kernel for one dot, without its spans: texel
// centres within the support's bounding box, the kernel 0 outside the support.
void buildStainField(const std::vector<FieldSplat>& dots, const std::vector<InkSplat>& inks,
                     const FieldMapping& map, int width, int height, std::vector<float>& rgba) {
  rgba.assign(static_cast<std::size_t>(width) * height * 4, 0.0f);
  const std::size_t n = std::min(dots.size(), inks.size());
  for (std::size_t i = 0; i < n; ++i) {
    const FieldSplat& s = dots[i];
    const InkSplat& ink = inks[i];
    const float cx = s.x * map.scale + map.offsetX;
    const float cy = static_cast<float>(height) - (s.y * map.scale + map.offsetY);
    const float r = std::max(s.radius * map.scale, 1.0f);
    const int y0 = std::max(0, static_cast<int>(std::ceil(cy - r - 0.5f)));
    const int y1 = std::min(height - 1, static_cast<int>(std::floor(cy + r - 0.5f)));
    const float inv = 1.0f / (r * r);
    const int x0 = std::max(0, static_cast<int>(std::ceil(cx - r - 0.5f)));
    const int x1 = std::min(width, static_cast<int>(std::floor(cx + r - 0.5f)) + 1);
    if (x0 >= x1) continue;
    for (int y = y0; y <= y1; ++y) {
      const float dy = static_cast<float>(y) + 0.5f - cy;
      const float rowLeft = 1.0f - dy * dy * inv;
      if (rowLeft <= 0) continue;
      const SplatKernel kernel{rowLeft, 0.5f - cx, inv, s.weight};
      float* row = rgba.data() + static_cast<std::size_t>(y) * width * 4;
      for (int x = x0; x < x1; ++x) {
        const float k = kernel(x);
        row[4 * x + 0] += k * ink.r;
        row[4 * x + 1] += k * ink.g;
        row[4 * x + 2] += k * ink.b;
        row[4 * x + 3] += k;
      }
    }
  }
}

}  // namespace wp
