#include "render/water_field.h"

#include "render/internal/field_kernels.h"

#include <algorithm>
#include <cmath>

namespace wp {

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

// Each dot's ink laid as WaterField::splat lays the field (forSplatRows), without its
// spans.
void buildStainField(const std::vector<FieldSplat>& dots, const std::vector<InkSplat>& inks,
                     const FieldMapping& map, int width, int height, std::vector<float>& rgba) {
  rgba.assign(static_cast<std::size_t>(width) * height * 4, 0.0f);
  const std::size_t n = std::min(dots.size(), inks.size());
  for (std::size_t i = 0; i < n; ++i) {
    const FieldSplat& s = dots[i];
    const InkSplat& ink = inks[i];
    forSplatRows(s, map, width, height, 0, height,
                 [&](int y, int x0, int x1, const SplatKernel& kernel) {
                   float* row = rgba.data() + static_cast<std::size_t>(y) * width * 4;
                   for (int x = x0; x < x1; ++x) {
                     const float k = kernel(x);
                     row[4 * x + 0] += k * ink.r;
                     row[4 * x + 1] += k * ink.g;
                     row[4 * x + 2] += k * ink.b;
                     row[4 * x + 3] += k;
                   }
                 });
  }
}

}  // namespace wp
