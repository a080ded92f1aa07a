// What a brush does in phase 2 of a step (docs/method.md, "Phase 2: brushes").
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <optional>
#include <string_view>

namespace wp {

enum class BrushMode {
  Push,   // the patent's brush, S9–S14: water is pushed to the brush's rim
  Paint,  // one new particle at the centre, in a region of its own
  Erase,  // every particle with D < radius is removed; the rest keep their order
};

struct BrushSample {
  Vec2 center = Vec2::Zero();
  double radius = 12.0;
  BrushMode mode = BrushMode::Push;
};

const char* brushModeName(BrushMode mode);
std::optional<BrushMode> parseBrushMode(std::string_view name);

// S9–S14 for one particle: pushes p out of the brush disc, or springs it towards the rim
// when it lies just outside (within rp), and leaves it alone further out or on the rim.
void pushParticle(Vec2& p, const BrushSample& brush, const Params& params);

// One brush sample applied to the water: push, paint or erase.
void applyBrush(Particles& water, const BrushSample& brush, const Params& params);

}  // namespace wp
