// Brush samples for the stepper tests: random ones of every mode over some water (a
// painting laid stroke by stroke is support/scenes.h's laidPainting).
#pragma once

#include "sim/brush.h"
#include "sim/particles.h"
#include "test_util.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace wp::test {

using Script = std::vector<std::vector<BrushSample>>;  // brush samples for each step

// Random brush samples of all three modes over the water's box (and a little beyond);
// with `inks`, paint samples lay water of one of three inks or clear water.
inline Script randomScript(const Particles& water, int steps, unsigned seed, double perStep = 0.7,
                           bool inks = false) {
  double x0 = 0, x1 = 100, y0 = 0, y1 = 100;
  if (!water.empty()) {
    x0 = x1 = water.position[0].x();
    y0 = y1 = water.position[0].y();
    for (const Vec2& p : water.position) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Script script(static_cast<std::size_t>(steps));
  for (auto& samples : script) {
    while (u(rng) < perStep) {
      BrushSample b;
      b.center = Vec2(x0 - 10 + (x1 - x0 + 20) * u(rng), y0 - 10 + (y1 - y0 + 20) * u(rng));
      b.radius = 4 + 40 * u(rng);
      const double m = u(rng);
      b.mode = m < 0.5 ? BrushMode::Push : m < 0.8 ? BrushMode::Paint : BrushMode::Erase;
      if (inks && b.mode == BrushMode::Paint) b.pigment = someInk(rng());
      samples.push_back(b);
      if (samples.size() >= 4) break;
    }
  }
  return script;
}

}  // namespace wp::test
