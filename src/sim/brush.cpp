#include "sim/brush.h"

#include "sim/spring.h"

#include <cstddef>

namespace wp {

const char* brushModeName(BrushMode mode) {
  switch (mode) {
    case BrushMode::Push: return "push";
    case BrushMode::Paint: return "paint";
    case BrushMode::Erase: return "erase";
  }
  return "push";
}

std::optional<BrushMode> parseBrushMode(std::string_view name) {
  for (BrushMode m : {BrushMode::Push, BrushMode::Paint, BrushMode::Erase}) {
    if (name == brushModeName(m)) return m;
  }
  return std::nullopt;
}

void pushParticle(Vec2& p, const BrushSample& brush, const Params& params) {
  const double rb = brush.radius;
  const double d = distance(p, brush.center);      // S9
  if (d > rb + params.particleRadius) return;      // S10: out of reach
  if (d < rb) {                                    // S11
    const Vec2 u = direction(p, brush.center, d);  // S14: straight out to the rim
    p = Vec2(brush.center.x() + rb * u.x(), brush.center.y() + rb * u.y());
  } else if (d > rb) {                                                  // S12
    applyAnchoredSpring(p, brush.center, d, rb, springFactor(params));  // S13
  }                                                                     // D = rb exactly: nothing
}

void applyBrush(Particles& water, const BrushSample& brush, const Params& params) {
  switch (brush.mode) {
    case BrushMode::Push:
      for (Vec2& p : water.position) pushParticle(p, brush, params);
      break;
    case BrushMode::Paint: water.add(brush.center, freshRegionId(water)); break;
    case BrushMode::Erase: {
      std::size_t kept = 0;
      for (std::size_t i = 0; i < water.size(); ++i) {
        if (distance(water.position[i], brush.center) < brush.radius) continue;
        water.position[kept] = water.position[i];
        water.region[kept] = water.region[i];
        ++kept;
      }
      water.position.resize(kept);
      water.region.resize(kept);
      break;
    }
  }
}

}  // namespace wp
