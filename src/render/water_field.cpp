#include "render/water_field.h"

#include <algorithm>
#include <cmath>

namespace wp {
namespace {

// The water's height from a body's field f (at least the threshold) and field x height
// fh. For one kernel (1 − r²/R²)³ cut at T, w = (f^¼ − T^¼) / (1 − T^¼) falls from 1 at
// the centre to 0 at the edge, close to 1 − (r / edge)²; h = H·√w is a drop with a
// contact angle at its rim and a round top (the highlight sits about halfway out). Where
// kernels add up (pools, merged drops) w passes 1 and the top is flat. Drops taller than
// the cap flatten to it: large drops are flatter than small ones.
inline float waterHeight(float f, float fh, float edge, float cap) {
  const float w = std::min((std::sqrt(std::sqrt(f)) - edge) / (1.0f - edge), 1.0f);
  const float h = fh / f * std::sqrt(std::max(w, 0.0f)) / cap;
  return cap * h / std::sqrt(1.0f + h * h);  // a tanh-like knee
}

constexpr std::uint32_t kNobody = 0xffffffffu;

// A texel of surface() with no water, as one little-endian word (red in the low byte).
constexpr std::uint32_t kDryTexel = 0x80800000u;

// Where two bodies overlap, a crease marks the line where their fields are equal, this
// many texels wide on either side: thin, whatever the size of the drops.
constexpr float kCreaseWidth = 1.5f;

}  // namespace

void WaterField::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  best_.assign(n, 0);
  bestHeight_.assign(n, 0);
  second_.assign(n, 0);
  sum_.assign(n, 0);
  sumHeight_.assign(n, 0);
  owner_.assign(n, kNobody);
  plain_.assign(n, -1e9f);  // stale everywhere: written_ below says so
  gap_.assign(n, 1.0f);
  surface_.assign(4 * n, 0);  // surfaceWritten_ below: cleared to dry on the first build
  written_.assign(static_cast<std::size_t>(height), std::pair{0, width});
  surfaceWritten_.assign(static_cast<std::size_t>(height), std::pair{0, width});
  shadow_.assign(n / 16, 0);
  wetBlocks_.assign(n / 16, 0);
  spanBegin_.assign(static_cast<std::size_t>(height), width);
  spanEnd_.assign(static_cast<std::size_t>(height), 0);
}

// Calls row(start, x0, x1, kernel) for each row of texels in [rowFrom, rowTo) whose
// centres the splat's support covers: texels start + x for x0 ≤ x < x1 (texel centres at
// whole + ½; the kernel is at least one texel wide, so that a drop smaller than a texel
// still shows, as a point of GL's would); kernel(x) is the kernel's value at texel x.
template <typename Row>
void WaterField::splat(const FieldSplat& s, const FieldMapping& map, int rowFrom, int rowTo,
                       Row&& row) {
  const float cx = s.x * map.scale + map.offsetX;
  const float cy = static_cast<float>(height_) - (s.y * map.scale + map.offsetY);
  const float r = std::max(s.radius * map.scale, 1.0f);
  const int y0 = std::max(rowFrom, static_cast<int>(std::ceil(cy - r - 0.5f)));
  const int y1 = std::min(rowTo - 1, static_cast<int>(std::floor(cy + r - 0.5f)));
  const float inv = 1.0f / (r * r);
  for (int y = y0; y <= y1; ++y) {
    const float dy = static_cast<float>(y) + 0.5f - cy;
    const float rowLeft = 1.0f - dy * dy * inv;
    if (rowLeft <= 0) continue;
    const float half = r * std::sqrt(rowLeft);
    const int x0 = std::max(0, static_cast<int>(std::ceil(cx - half - 0.5f)));
    const int x1 = std::min(width_, static_cast<int>(std::floor(cx + half - 0.5f)) + 1);
    if (x0 >= x1) continue;
    spanBegin_[y] = std::min(spanBegin_[y], x0);
    spanEnd_[y] = std::max(spanEnd_[y], x1);
    const float base = 0.5f - cx, weight = s.weight;
    row(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_), x0, x1, [=](int x) {
      const float dx = static_cast<float>(x) + base;
      const float q = rowLeft - dx * dx * inv;
      const float k = weight * q * q * q;
      return q > 0 ? k : 0.0f;
    });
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

void WaterField::build(const std::vector<FieldSplat>& splats,
                       const std::vector<std::uint32_t>& first, const FieldMapping& map,
                       float heightCap) {
  // Two bands of rows, one for each of two threads (the GL's own threads wait meanwhile),
  // split at a whole 4x4 block so that each block belongs to one band.
  const int split = (height_ / 8) * 4;
  const int from[2] = {0, split}, to[2] = {split, height_};
  onBothBands([&](int b) { splatBand(splats, first, map, from[b], to[b], touched_[b]); });
  onBothBands([&](int b) { heightsBand(heightCap, from[b], to[b]); });
  onBothBands([&](int b) {
    surfaceBand(map, heightCap, from[b], to[b]);
    blocksBand(from[b] / 4, to[b] / 4, blockMost_[b]);
  });
}

void WaterField::splatBand(const std::vector<FieldSplat>& splats,
                           const std::vector<std::uint32_t>& first, const FieldMapping& map,
                           int from, int to, std::vector<std::uint32_t>& touched) {
  float* const best = best_.data();
  float* const bestHeight = bestHeight_.data();
  float* const second = second_.data();
  // Clear what the last frame wrote, row by row.
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * width_;
    if (spanBegin_[y] < spanEnd_[y]) {
      std::fill(best + at + spanBegin_[y], best + at + spanEnd_[y], 0.0f);
      std::fill(bestHeight + at + spanBegin_[y], bestHeight + at + spanEnd_[y], 0.0f);
      std::fill(second + at + spanBegin_[y], second + at + spanEnd_[y], 0.0f);
    }
    spanBegin_[y] = width_;
    spanEnd_[y] = 0;
  }

  // A body's total at a texel against the bodies before it: the larger wins, the smaller
  // is the runner-up. Written as selects on plain loads, so that the compiler does four
  // texels at once.
  // (GCC 12 vectorizes one select per condition, hence the blend by `wins`.)
  auto keep = [](float& b, float& bh, float& s, float field, float fieldHeight) {
    const float b0 = b, bh0 = bh, s0 = s;
    const float higher = field > b0 ? field : b0, lower = field > b0 ? b0 : field;
    const float wins = static_cast<float>(field > b0);
    b = higher;
    bh = bh0 + wins * (fieldHeight - bh0);
    s = lower > s0 ? lower : s0;
  };
  const std::size_t bodies = first.empty() ? 0 : first.size() - 1;
  std::uint32_t* const owner = owner_.data();
  float* const sum = sum_.data();
  float* const sumHeight = sumHeight_.data();
  for (std::size_t b = 0; b < bodies; ++b) {
    const std::uint32_t begin = first[b], end = first[b + 1];
    if (b == 0) {  // the first body finds the field empty: its sum goes straight in
      for (std::uint32_t i = begin; i < end; ++i) {
        const float h = splats[i].height;
        splat(splats[i], map, from, to, [&](std::size_t row, int x0, int x1, auto&& kernel) {
          float* __restrict rowBest = best + row;
          float* __restrict rowHeight = bestHeight + row;
          for (int x = x0; x < x1; ++x) {
            const float k = kernel(x);
            rowBest[x] += k;
            rowHeight[x] += k * h;
          }
        });
      }
      continue;
    }
    if (end == begin + 1) {  // most bodies are one drop: nothing to sum
      const float h = splats[begin].height;
      splat(splats[begin], map, from, to, [&](std::size_t row, int x0, int x1, auto&& kernel) {
        float* __restrict rowBest = best + row;
        float* __restrict rowHeight = bestHeight + row;
        float* __restrict rowSecond = second + row;
        for (int x = x0; x < x1; ++x) {
          const float k = kernel(x);
          keep(rowBest[x], rowHeight[x], rowSecond[x], k, k * h);
        }
      });
      continue;
    }
    touched.clear();
    const auto body = static_cast<std::uint32_t>(b);
    for (std::uint32_t i = begin; i < end; ++i) {
      const float h = splats[i].height;
      splat(splats[i], map, from, to, [&](std::size_t row, int x0, int x1, auto&& kernel) {
        for (int x = x0; x < x1; ++x) {
          const std::size_t t = row + static_cast<std::size_t>(x);
          const float k = kernel(x);
          if (owner[t] != body) {
            owner[t] = body;
            sum[t] = 0;
            sumHeight[t] = 0;
            touched.push_back(static_cast<std::uint32_t>(t));
          }
          sum[t] += k;
          sumHeight[t] += k * h;
        }
      });
    }
    // The stamps are body numbers: clear them as they are used, so that a later frame's
    // bodies (numbered from 0 again) never match a stale one.
    for (std::uint32_t t : touched) {
      keep(best[t], bestHeight[t], second[t], sum[t], sumHeight[t]);
      owner[t] = kNobody;
    }
  }
}

// The surface: the best body's height (outside the water, the shortfall below the
// threshold), and where a runner-up overlaps it, the gap between their fields.
void WaterField::heightsBand(float heightCap, int from, int to) {
  const float* const best = best_.data();
  const float* const bestHeight = bestHeight_.data();
  const float* const second = second_.data();
  const float edge = std::sqrt(std::sqrt(kThreshold));
  const float outside = heightCap / kThreshold;
  float* const plain = plain_.data();
  float* const gap = gap_.data();
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * width_;
    // One texel either side of the water too: the slopes read them.
    const int x0 = std::max(0, spanBegin_[y] - 1), x1 = std::min(width_, spanEnd_[y] + 1);
    std::fill(plain + at + written_[y].first, plain + at + written_[y].second, -heightCap);
    std::fill(gap + at + written_[y].first, gap + at + written_[y].second, 1.0f);
    written_[y] = x0 < x1 ? std::pair{x0, x1} : std::pair{0, 0};
    for (int x = x0; x < x1; ++x) {
      const std::size_t t = at + static_cast<std::size_t>(x);
      const float f = std::max(best[t], kThreshold);
      const float inside = waterHeight(f, bestHeight[t], edge, heightCap) + 1e-3f;
      const float h = best[t] >= kThreshold ? inside : (best[t] - kThreshold) * outside;
      plain[t] = h;
    }
    for (int x = spanBegin_[y]; x < spanEnd_[y]; ++x) {  // few texels have two bodies
      const std::size_t t = at + static_cast<std::size_t>(x);
      if (second[t] < kThreshold) continue;
      gap[t] = (best[t] - second[t]) / (best[t] + second[t]);
    }
  }
}

// Per texel: the height, the crease, and the slope (canvas units per canvas unit, y down)
// of the surface above the sheet, by central differences.
void WaterField::surfaceBand(const FieldMapping& map, float heightCap, int from, int to) {
  const float* const plain = plain_.data();
  const float* const gap = gap_.data();
  std::uint8_t* const out = surface_.data();
  const float perTexel = 0.5f * map.scale;
  const float perHeight = 0.5f / heightCap;
  auto byte = [](float v) {  // 0 to 1 into 0 to 255, rounded
    return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
  };
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * width_;
    const int x0 = std::max(1, written_[y].first), x1 = std::min(width_ - 1, written_[y].second);
    // No water: −heightCap, no crease, flat (red 0, green 0, blue and alpha 128).
    std::fill(reinterpret_cast<std::uint32_t*>(out) + at + surfaceWritten_[y].first,
              reinterpret_cast<std::uint32_t*>(out) + at + surfaceWritten_[y].second, kDryTexel);
    surfaceWritten_[y] = {0, 0};
    if (x0 >= x1 || y == 0 || y == height_ - 1) continue;
    surfaceWritten_[y] = {x0, x1};
    // Height and slope, four texels at a time (written as one 32-bit word, little-endian:
    // red first), then the few creases.
    std::uint32_t* __restrict word = reinterpret_cast<std::uint32_t*>(out) + at;
    const float* __restrict row = plain + at;
    const float* __restrict up = row + width_;  // rows run bottom-up: the smaller canvas y
    const float* __restrict down = row - width_;
    for (int x = x0; x < x1; ++x) {
      const std::uint32_t r = byte(0.5f + row[x] * perHeight);
      const float dx = std::max(row[x + 1], 0.0f) - std::max(row[x - 1], 0.0f);
      const float dy = std::max(down[x], 0.0f) - std::max(up[x], 0.0f);
      const std::uint32_t b = byte(0.5f + 0.25f * dx * perTexel);
      const std::uint32_t a = byte(0.5f + 0.25f * dy * perTexel);
      word[x] = r | b << 16 | a << 24;
    }
    for (int x = x0; x < x1; ++x) {
      const std::size_t t = at + static_cast<std::size_t>(x);
      if (gap[t] >= 1.0f) continue;
      // The crease: how near (in texels) the line where the two bodies' fields are equal
      // is, from the gap between them and how fast it grows. The gap is |f1 − f2| / (f1 +
      // f2), with a kink on that line: the steeper one-sided difference is its slope
      // (only towards neighbours where the two overlap too: elsewhere the gap is 1).
      auto change = [&](std::size_t n) { return gap[n] < 1.0f ? std::abs(gap[n] - gap[t]) : 0.0f; };
      auto steeper = [&](std::size_t step) { return std::max(change(t + step), change(t - step)); };
      const float gx = steeper(1), gy = steeper(static_cast<std::size_t>(width_));
      const float growth = std::sqrt(gx * gx + gy * gy);
      out[4 * t + 1] = byte(1.0f - gap[t] / std::max(growth * kCreaseWidth, 1e-6f));
    }
  }
}

// The shadow's field, and which blocks hold water: the mean of each 4x4 block, and any
// texel near the threshold in the block or its one-texel border (a pixel reads its
// texels bilinearly).
void WaterField::blocksBand(int fromBlock, int toBlock, std::vector<float>& most) {
  const int bw = width_ / 4;
  const float* const best = best_.data();
  const float nearEdge = 0.5f * kThreshold;
  most.resize(static_cast<std::size_t>(bw));
  for (int by = fromBlock; by < toBlock; ++by) {
    float* shade = shadow_.data() + static_cast<std::size_t>(by) * bw;
    std::uint8_t* wet = wetBlocks_.data() + static_cast<std::size_t>(by) * bw;
    std::fill(shade, shade + bw, 0.0f);
    std::fill(most.begin(), most.end(), 0.0f);
    for (int y = std::max(0, 4 * by - 1); y < std::min(height_, 4 * by + 5); ++y) {
      if (spanBegin_[y] >= spanEnd_[y]) continue;
      const float* row = best + static_cast<std::size_t>(y) * width_;
      // The blocks the row's water reaches, and one either side for the border texel.
      const int b0 = std::max(0, spanBegin_[y] / 4 - 1);
      const int b1 = std::min(bw, (spanEnd_[y] + 3) / 4 + 1);
      const bool own = y >= 4 * by && y < 4 * by + 4;
      for (int bx = b0; bx < b1; ++bx) {
        const float* q = row + 4 * bx;
        if (own) shade[bx] += (q[0] + q[1] + q[2] + q[3]) * (1.0f / 16.0f);
        // The block's four texels and the one either side of them.
        const float left = bx > 0 ? q[-1] : 0.0f, right = bx + 1 < bw ? q[4] : 0.0f;
        const float m =
            std::max(std::max(std::max(q[0], q[1]), std::max(q[2], q[3])), std::max(left, right));
        most[bx] = std::max(most[bx], m);
      }
    }
    for (int bx = 0; bx < bw; ++bx) wet[bx] = most[bx] >= nearEdge ? 1 : 0;
  }
}

}  // namespace wp
