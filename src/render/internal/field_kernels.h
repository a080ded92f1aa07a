// The field's kernels and byte encodings shared by its translation units (water_field.cpp,
// water_shading.cpp, frame_water.cpp), all compiled with the field's flags
// (src/render/CMakeLists.txt). Internal to waterpaint_field and waterpaint_render.
#pragma once

#include "render/water_field.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace wp {

// Eight texels of a row at once (GCC's vector extensions): the splat loop, and with it the
// others, built for AVX2 as well as the plain x86-64 (target_clones, picked when the
// program starts). Without AVX2 eight lanes cost more than the plain loop, which then runs.
constexpr int kLanes = 8;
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

// 0 to 1 into 0 to 255, rounded, as GL stores a colour into an 8-bit target.
[[gnu::always_inline]] inline std::uint32_t unorm8(float v) {
  return static_cast<std::uint32_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

// Calls row(y, x0, x1, kernel) for each row y in [rowFrom, rowTo) of a grid of texels
// width by height (canvas y up, texel rows down) whose centres the splat's support covers:
// texels x0 ≤ x < x1, the columns of the support's bounding box (texel centres at whole +
// ½; the kernel is at least one texel wide, so that a drop smaller than a texel still
// shows, as a point of GL's would); kernel(x) is the kernel's value at texel x, 0 outside
// the support. The bounding columns, not each row's own ends: the kernel is 0 at the
// corners, and the few texels there cost less than finding the ends.
template <typename Row>
[[gnu::always_inline]] inline void forSplatRows(const FieldSplat& s, const FieldMapping& map,
                                                int width, int height, int rowFrom, int rowTo,
                                                Row&& row) {
  const float cx = s.x * map.scale + map.offsetX;
  const float cy = static_cast<float>(height) - (s.y * map.scale + map.offsetY);
  const float r = std::max(s.radius * map.scale, 1.0f);
  const int y0 = std::max(rowFrom, static_cast<int>(std::ceil(cy - r - 0.5f)));
  const int y1 = std::min(rowTo - 1, static_cast<int>(std::floor(cy + r - 0.5f)));
  const float inv = 1.0f / (r * r);
  const int x0 = std::max(0, static_cast<int>(std::ceil(cx - r - 0.5f)));
  const int x1 = std::min(width, static_cast<int>(std::floor(cx + r - 0.5f)) + 1);
  if (x0 >= x1) return;
  for (int y = y0; y <= y1; ++y) {
    const float dy = static_cast<float>(y) + 0.5f - cy;
    const float rowLeft = 1.0f - dy * dy * inv;
    if (rowLeft <= 0) continue;
    row(y, x0, x1, SplatKernel{rowLeft, 0.5f - cx, inv, s.weight});
  }
}

}  // namespace wp
