// Paintings for the renderer's tests and benchmark: water as the method leaves it (drops
// whose particles sit within about L2 of their centre), or as just painted.
#pragma once

#include "sim/particles.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace wp::test {

// Adds one drop of `count` particles around (x, y), all within `spread` of it, in region r.
inline void addDrop(Particles& water, double x, double y, int count, RegionId r,
                    double spread = 1.5, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < count; ++k) {
    double dx = 0, dy = 0;
    do {
      dx = u(rng);
      dy = u(rng);
    } while (count > 1 && dx * dx + dy * dy > 1);
    water.add(Vec2(x + dx * spread * (count > 1), y + dy * spread * (count > 1)), r);
  }
}

// About `n` particles beaded into drops of 1 to 64 particles (mostly small ones), spread
// uniformly over a width x height canvas.
inline Particles beadedWater(std::size_t n, double width, double height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0, width), uy(0, height), u01(0, 1);
  Particles w;
  RegionId r = 0;
  while (w.size() < n) {
    const int count = std::clamp(static_cast<int>(std::exp(u01(rng) * std::log(64.0))), 1,
                                 static_cast<int>(n - w.size()));
    addDrop(w, ux(rng), uy(rng), count, r, 1.5, static_cast<unsigned>(rng()));
    ++r;
  }
  return w;
}

// About `n` particles as a painted, unsettled sheet of water covering a width x height
// canvas: strokes 24 units wide, 8 apart, each one region, their particles on the paint
// brush's lattice (4 units: 2·rp at flow 1), nudged a little.
inline Particles paintedWater(std::size_t n, double width, double height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> nudge(-0.5, 0.5);
  Particles w;
  RegionId r = 0;
  for (double top = 4; w.size() < n; top += 32) {
    const double y0 = std::fmod(top, height - 24);
    for (double x = 4; x < width - 4 && w.size() < n; x += 4)
      for (double y = y0; y < y0 + 24 && w.size() < n; y += 4)
        w.add(Vec2(x + nudge(rng), y + nudge(rng)), r);
    ++r;
  }
  return w;
}

}  // namespace wp::test
