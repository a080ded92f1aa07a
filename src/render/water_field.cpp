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

// Where two bodies overlap, the surface dips to zero along the line where they meet (their
// heights or their fields equal), as steeply as this: a crease, which the shading shows
// as a valley and a dark line.
constexpr float kCreaseSteepness = 1.5f;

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
  signedHeight_.assign(2 * n, 0);
  shadow_.assign(n / 16, 0);
  wetBlocks_.assign(n / 16, 0);
  spanBegin_.assign(static_cast<std::size_t>(height), width);
  spanEnd_.assign(static_cast<std::size_t>(height), 0);
}

// Calls row(start, x0, x1, kernel) for each row of texels whose centres the splat's
// support covers: texels start + x for x0 ≤ x < x1 (texel centres at whole + ½; the
// kernel is at least one texel wide, so that a drop smaller than a texel still shows, as
// a point of GL's would); kernel(x) is the kernel's value at texel x.
template <typename Row>
void WaterField::splat(const FieldSplat& s, const FieldMapping& map, Row&& row) {
  const float cx = s.x * map.scale + map.offsetX;
  const float cy = static_cast<float>(height_) - (s.y * map.scale + map.offsetY);
  const float r = std::max(s.radius * map.scale, 1.0f);
  const int y0 = std::max(0, static_cast<int>(std::ceil(cy - r - 0.5f)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(cy + r - 0.5f)));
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

void WaterField::build(const std::vector<FieldSplat>& splats,
                       const std::vector<std::uint32_t>& first, const FieldMapping& map,
                       float heightCap) {
  float* const best = best_.data();
  float* const bestHeight = bestHeight_.data();
  float* const second = second_.data();
  // Clear what the last frame wrote, row by row.
  for (int y = 0; y < height_; ++y) {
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
    if (end == begin + 1) {  // most bodies are one drop: nothing to sum
      const float h = splats[begin].height;
      splat(splats[begin], map, [&](std::size_t row, int x0, int x1, auto&& kernel) {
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
    touched_.clear();
    const auto body = static_cast<std::uint32_t>(b);
    for (std::uint32_t i = begin; i < end; ++i) {
      const float h = splats[i].height;
      splat(splats[i], map, [&](std::size_t row, int x0, int x1, auto&& kernel) {
        for (int x = x0; x < x1; ++x) {
          const std::size_t t = row + static_cast<std::size_t>(x);
          const float k = kernel(x);
          if (owner[t] != body) {
            owner[t] = body;
            sum[t] = 0;
            sumHeight[t] = 0;
            touched_.push_back(static_cast<std::uint32_t>(t));
          }
          sum[t] += k;
          sumHeight[t] += k * h;
        }
      });
    }
    // The stamps are body numbers: clear them as they are used, so that a later frame's
    // bodies (numbered from 0 again) never match a stale one.
    for (std::uint32_t t : touched_) {
      keep(best[t], bestHeight[t], second[t], sum[t], sumHeight[t]);
      owner[t] = kNobody;
    }
  }

  // The surface: the best body's height, and the same dipping to zero where the
  // runner-up's meets it (kCreaseSteepness). Outside the water, the shortfall below the
  // threshold.
  const float edge = std::sqrt(std::sqrt(kThreshold));
  const float outside = heightCap / kThreshold;
  float* const out = signedHeight_.data();  // pairs: creased, plain
  for (std::size_t t = 0; t < signedHeight_.size(); ++t) out[t] = -heightCap;
  for (int y = 0; y < height_; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * width_;
    for (int x = spanBegin_[y]; x < spanEnd_[y]; ++x) {
      const std::size_t t = at + static_cast<std::size_t>(x);
      const float f = std::max(best[t], kThreshold);
      const float inside = waterHeight(f, bestHeight[t], edge, heightCap) + 1e-3f;
      const float h = best[t] >= kThreshold ? inside : (best[t] - kThreshold) * outside;
      out[2 * t] = h;
      out[2 * t + 1] = h;
    }
    for (int x = spanBegin_[y]; x < spanEnd_[y]; ++x) {  // few texels have two bodies
      const std::size_t t = at + static_cast<std::size_t>(x);
      if (second[t] < kThreshold) continue;
      const float heightGap =
          out[2 * t] - waterHeight(second[t], bestHeight[t] / best[t] * second[t], edge, heightCap);
      const float fieldGap = (best[t] - second[t]) / (best[t] + second[t]) * heightCap;
      out[2 * t] = std::min(out[2 * t], kCreaseSteepness * std::max(heightGap, fieldGap));
    }
  }

  // The shadow's field, and which blocks hold water: the mean of each 4x4 block, and any
  // texel near the threshold in the block or its one-texel border (a pixel reads its
  // texels bilinearly).
  const int bw = width_ / 4, bh = height_ / 4;
  std::fill(shadow_.begin(), shadow_.end(), 0.0f);
  std::fill(wetBlocks_.begin(), wetBlocks_.end(), std::uint8_t{0});
  const float nearEdge = 0.5f * kThreshold;
  for (int y = 0; y < height_; ++y) {
    const float* row = best + static_cast<std::size_t>(y) * width_;
    float* shade = shadow_.data() + static_cast<std::size_t>(y / 4) * bw;
    const int by0 = std::max(0, (y - 1) / 4), by1 = std::min(bh - 1, (y + 1) / 4);
    for (int x = spanBegin_[y]; x < spanEnd_[y]; ++x) {
      shade[x / 4] += row[x] * (1.0f / 16.0f);
      if (row[x] < nearEdge) continue;
      const int bx0 = std::max(0, (x - 1) / 4), bx1 = std::min(bw - 1, (x + 1) / 4);
      for (int by = by0; by <= by1; ++by)
        for (int bx = bx0; bx <= bx1; ++bx) wetBlocks_[static_cast<std::size_t>(by) * bw + bx] = 1;
    }
  }
}

}  // namespace wp
