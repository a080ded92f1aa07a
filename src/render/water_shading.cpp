#include "render/water_field.h"

#include "render/internal/field_kernels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace wp {
namespace {

// 1 − the normal's z at kRimSlope, the steepest the shaded surface gets.
const float kSteepest = 1.0f - 1.0f / std::sqrt(1.0f + kRimSlope * kRimSlope);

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

// What shadeBand reads the contact shadow with, worked out once a band from the look. The
// shadow: the surface's red read bilinearly `shift` texels away (clamped to the field's
// edges), as GL's linear filtering reads it.
struct ShadowRead {
  int dx = 0, dy = 0;           // the shift's whole texels
  float wx = 0, wy = 0;         // and the weights of the texels past them
  float depth = 0;              // the shadow's darkness at its deepest
  float toGain = 0;             // a gain of 1 over kSheetGainRange
  std::uint32_t dryShaded = 0;  // a texel nothing shades: red 0 and the sheet's full light
};

ShadowRead shadowRead(const SurfaceLook& look) {
  ShadowRead s;
  const float fx = std::floor(look.shiftX), fy = std::floor(look.shiftY);
  s.wx = look.shiftX - fx;
  s.wy = look.shiftY - fy;
  s.dx = static_cast<int>(fx);
  s.dy = static_cast<int>(fy);
  s.depth = look.shadow * kShadowDepth;
  s.toGain = 1.0f / kSheetGainRange;
  const std::uint32_t fullLight = unorm8(s.toGain);
  s.dryShaded = fullLight << 8 | fullLight << 16 | fullLight << 24;  // red 0
  return s;
}

// The look of the water's optics in the terms shadeBand's loop works in, once a band.
struct WaterOptics {
  float tintR = 0, tintG = 0, tintB = 0, tintStrength = 0, specular = 0;
  float lightX = 0, lightY = 0;
  float hx = 0, hy = 0, hz = 0;
  float level64 = 0;  // what a level surface gives
  float sheet[3] = {}, perSheet[3] = {};
  float skyLight = 0, perCap = 0;
};

WaterOptics waterOptics(const SurfaceLook& look, float heightCap) {
  WaterOptics o;
  o.tintR = look.tint[0] - 1.0f;
  o.tintG = look.tint[1] - 1.0f;
  o.tintB = look.tint[2] - 1.0f;
  o.tintStrength = look.tintStrength;
  o.specular = look.specular;
  o.lightX = look.lightFlatX;
  o.lightY = look.lightFlatY;
  o.hx = look.halfway[0];
  o.hy = look.halfway[1];
  o.hz = look.halfway[2];
  const float hz = o.hz;
  const float hz2 = hz * hz, hz4 = hz2 * hz2, hz8 = hz4 * hz4, hz16 = hz8 * hz8;
  o.level64 = hz16 * hz16 * hz16 * hz16;
  // The sheet's colour (not below a tenth: a black sheet), for the light reflected over it,
  // and one over it.
  for (int c = 0; c < 3; ++c) o.sheet[c] = std::max(look.sheet[c], 0.1f);
  for (int c = 0; c < 3; ++c) o.perSheet[c] = 1.0f / o.sheet[c];
  o.skyLight = look.sky;
  o.perCap = 1.0f / heightCap;
  return o;
}

// A band's scratch rows (WaterField::ShadeRow's), one float a texel each.
struct ShadeScratch {
  float* shade;
  float* nx;
  float* ny;
  float* nz;
  float* thick;
  float* through[3];  // with inks: the transmittance, per channel
};

// The shadow's read at texels [x0, x1) of a row into `shade`: r0 and r1 are the surface's
// rows `dy` and `dy` + 1 away. A plain copy for runs that reach the field's edge, whose
// clamped reads do not vectorize.
[[gnu::always_inline]] inline void readShadow(const ShadowRead& s,
                                              const std::uint32_t* __restrict r0,
                                              const std::uint32_t* __restrict r1, int w, int x0,
                                              int x1, float* __restrict shade) {
  const float inv255 = 1.0f / 255.0f;
  const int dx = s.dx;
  const float wx = s.wx, wy = s.wy;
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
}

// A run of blocks that only the shadow reaches: its light, grey.
[[gnu::always_inline]] inline void shadowOnlyRun(const ShadowRead& s, const float* __restrict shade,
                                                 std::uint32_t* __restrict dst, int x0, int x1) {
  const float shadowDepth = s.depth, toGain = s.toGain;
  for (int x = x0; x < x1; ++x) {
    const std::uint32_t grey = unorm8(shadowLight(shadowDepth, shade[x]) * toGain);
    dst[x] = grey << 8 | grey << 16 | grey << 24;
  }
}

// With inks, first the transmittance of the ink here (A = pigment field / field, a
// kernel-weighted mean of the nearby splats' inks) through the water's thickness,
// exp(−A · thickness), per channel: `f`, `fh` and `ink` are the row's field, field x height
// and pigment field.
[[gnu::always_inline]] inline void inkThrough(const float* __restrict f, const float* __restrict fh,
                                              const float* const (&ink)[3], float perCap,
                                              const ShadeScratch& row, int x0, int x1) {
  const float* __restrict pr = ink[0];
  const float* __restrict pg = ink[1];
  const float* __restrict pb = ink[2];
  const float* __restrict thick = row.thick;
  float* __restrict throughR = row.through[0];
  float* __restrict throughG = row.through[1];
  float* __restrict throughB = row.through[2];
  for (int x = x0; x < x1; ++x) {
    const float field = std::max(f[x], 1e-12f);
    const float pool = poolShare(fh[x] / field * perCap);
    const float depth = kThicknessPerCap * thick[x] * (1.0f + kPoolInkDepth * pool) / field;
    throughR[x] = expBelowZero(-pr[x] * depth);
    throughG[x] = expBelowZero(-pg[x] * depth);
    throughB[x] = expBelowZero(-pb[x] * depth);
  }
}

// The gain of a sheet of colour `s` seen with gain `through`, with `reflected` light added.
[[gnu::always_inline]] inline float withReflected(float through, float reflected, float s,
                                                  float perS) {
  const float seen = s * through;
  return encodeGain(std::sqrt(seen * seen + reflected) * perS);
}

// The water's texels of a run (`here`: surface()'s words of the row); with inks (kInked),
// the light through the water times its transmittance (inkThrough). One body for both,
// inlined into shadeBand's clones; clear water's runs do none of the inks' work.
template <bool kInked>
[[gnu::always_inline]] inline void waterRun(const ShadowRead& s, const WaterOptics& o,
                                            const ShadeScratch& row,
                                            const std::uint32_t* __restrict here,
                                            std::uint32_t* __restrict dst, int x0, int x1) {
  const float* __restrict shade = row.shade;
  const float* __restrict nx = row.nx;
  const float* __restrict ny = row.ny;
  const float* __restrict nz = row.nz;
  const float* __restrict thick = row.thick;
  const float* __restrict throughR = row.through[0];
  const float* __restrict throughG = row.through[1];
  const float* __restrict throughB = row.through[2];
  const float shadowDepth = s.depth, toGain = s.toGain;
  const float tintR = o.tintR, tintG = o.tintG, tintB = o.tintB;
  const float tintStrength = o.tintStrength, specular = o.specular;
  const float lightX = o.lightX, lightY = o.lightY;
  const float hx = o.hx, hy = o.hy, hz = o.hz, level64 = o.level64, skyLight = o.skyLight;
  const float(&sheet)[3] = o.sheet;
  const float(&perSheet)[3] = o.perSheet;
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
    if constexpr (kInked) {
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
}

}  // namespace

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
  const ShadowRead shadow = shadowRead(look);
  const WaterOptics optics = waterOptics(look, heightCap_);
  const ShadeScratch scratch{
      row.shade.data(), row.nx.data(),
      row.ny.data(),    row.nz.data(),
      row.thick.data(), {row.through[0].data(), row.through[1].data(), row.through[2].data()}};
  for (int y = from; y < to; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * w;
    const BlockShade* marks = blocks.data() + static_cast<std::size_t>(y / 4) * bw;
    const std::uint32_t* __restrict r0 =
        surface + static_cast<std::size_t>(std::clamp(y + shadow.dy, 0, height_ - 1)) * w;
    const std::uint32_t* __restrict r1 =
        surface + static_cast<std::size_t>(std::clamp(y + shadow.dy + 1, 0, height_ - 1)) * w;
    const std::uint32_t* __restrict here = surface + at;
    std::uint32_t* __restrict dst = out + at;
    // With inks, this row of the field and of the pigment field.
    const float* fieldRow = field_.data() + at;
    const float* fieldHeightRow = fieldHeight_.data() + at;
    const float* inkRow[3] = {nullptr, nullptr, nullptr};
    if (inked_)
      for (int c = 0; c < 3; ++c) inkRow[c] = ink_[c].data() + at;
    std::fill(dst, dst + w, shadow.dryShaded);
    // Runs of blocks that need the same.
    for (int b0 = 0; b0 < bw;) {
      const BlockShade kind = marks[b0];
      int b1 = b0 + 1;
      while (b1 < bw && marks[b1] == kind) ++b1;
      const int x0 = 4 * b0, x1 = 4 * b1;
      b0 = b1;
      if (kind == BlockShade::None) continue;
      readShadow(shadow, r0, r1, w, x0, x1, scratch.shade);
      if (kind == BlockShade::ShadowOnly) {
        shadowOnlyRun(shadow, scratch.shade, dst, x0, x1);
        continue;
      }
      surfaceNormals(here, scratch.nx, scratch.ny, scratch.nz, scratch.thick, x0, x1);
      if (inked_) {
        inkThrough(fieldRow, fieldHeightRow, inkRow, optics.perCap, scratch, x0, x1);
        waterRun<true>(shadow, optics, scratch, here, dst, x0, x1);
      } else {
        waterRun<false>(shadow, optics, scratch, here, dst, x0, x1);
      }
    }
  }
}

}  // namespace wp
