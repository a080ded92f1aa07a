// Brush samples for the stepper tests: random ones of every mode over some water, and a
// painting laid stroke by stroke with every tool, in symmetry.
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

// One step of a painting being laid: its brush samples, and a dropper's drop put down
// before it (empty: none).
struct LaidStep {
  std::vector<BrushSample> brushes;
  std::vector<Vec2> drop;
};

// A painting laid stroke by stroke on a `width` × `height` card, as an artist lays one:
// each step the strokes under way lay a paint sample a little further on (three at once,
// every other one mirrored about the card's middle, each of one ink), and now and then a
// push, a needle's pull or an erase runs along; every 25th step a drop of 20 to 80
// particles is set down. Merges are frequent, all over the card.
inline std::vector<LaidStep> laidPainting(double width, double height, int steps, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  struct Stroke {
    Vec2 at, step;
    int left = 0;
    BrushMode mode = BrushMode::Paint;
    Pigment ink = Pigment::Zero();
    bool mirrored = false;
  };
  auto newStroke = [&](int k) {
    Stroke s;
    s.at = Vec2(width * u(rng), height * u(rng));
    const double a = 6.283185307179586 * u(rng), speed = 1.5 + 2.5 * u(rng);
    s.step = Vec2(speed * std::cos(a), speed * std::sin(a));
    s.left = 20 + static_cast<int>(60 * u(rng));
    const double m = u(rng);
    s.mode = m < 0.8    ? BrushMode::Paint
             : m < 0.9  ? BrushMode::Push
             : m < 0.96 ? BrushMode::Pull
                        : BrushMode::Erase;
    s.ink = someInk(rng());
    s.mirrored = k % 2 == 0;
    return s;
  };
  Symmetry mirror;
  mirror.kind = Symmetry::Kind::Mirror;
  mirror.center = Vec2(width / 2, height / 2);
  const Symmetry none;
  std::vector<Stroke> strokes;
  for (int k = 0; k < 3; ++k) strokes.push_back(newStroke(k));
  std::vector<LaidStep> laid(static_cast<std::size_t>(steps));
  for (int t = 0; t < steps; ++t) {
    LaidStep& step = laid[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < strokes.size(); ++k) {
      Stroke& s = strokes[k];
      BrushSample b;
      b.center = s.at;
      b.mode = s.mode;
      b.pigment = s.ink;
      b.radius = s.mode == BrushMode::Paint ? 6 : s.mode == BrushMode::Pull ? 8 : 14;
      if (s.mode == BrushMode::Pull) b.motion = s.step;
      appendSymmetric(b, s.mirrored ? mirror : none, step.brushes);
      s.at += s.step;
      if (--s.left == 0) s = newStroke(static_cast<int>(k) + t);
    }
    if (t % 25 == 12) {
      const Vec2 c(width * u(rng), height * u(rng));
      step.drop = dropPoints(c, 20 + static_cast<std::size_t>(60 * u(rng)), Params{});
    }
  }
  return laid;
}

}  // namespace wp::test
