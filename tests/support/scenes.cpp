#include "support/scenes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wp {
namespace {

// SplitMix64: tiny, fully specified, so scenes are identical everywhere.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53);
  }

 private:
  std::uint64_t state_;
};

void addOwnRegion(Particles& w, double x, double y) {
  w.add(Vec2(x, y), static_cast<RegionId>(w.size()));
}

Particles scattered(std::size_t n, Random& rng, const Params& params) {
  const double side = params.secondActionDistance * std::sqrt(static_cast<double>(n));
  Particles w;
  w.position.reserve(n);
  w.region.reserve(n);
  for (std::size_t i = 0; i < n; ++i) addOwnRegion(w, rng.uniform(0, side), rng.uniform(0, side));
  return w;
}

// Outlines in a row-major array of tiles, far enough apart (more than d1) not to touch.
Particles contour(std::size_t n, Random& rng, const Params& params) {
  const double d1 = params.firstActionDistance, d2 = params.secondActionDistance;
  const double maxRadius = 8.0 * d1;
  const double tile = 2.0 * maxRadius + 2.0 * d1;
  const double meanPerOutline = 2.0 * std::numbers::pi * 0.6 * maxRadius / (0.5 * (d1 + d2));
  const std::size_t columns =
      1 + static_cast<std::size_t>(std::sqrt(static_cast<double>(n) / meanPerOutline));
  Particles w;
  w.position.reserve(n);
  w.region.reserve(n);
  for (std::size_t outline = 0; w.size() < n; ++outline) {
    const double cx = (static_cast<double>(outline % columns) + 0.5) * tile;
    const double cy = (static_cast<double>(outline / columns) + 0.5) * tile;
    const double spacing = d2 + (d1 - d2) * rng.uniform(0.3, 0.7);
    const double r = rng.uniform(0.25, 1.0) * maxRadius;
    if (outline % 2 == 0) {  // a circle
      const auto count = static_cast<std::size_t>(2.0 * std::numbers::pi * r / spacing);
      const double start = rng.uniform(0, 2.0 * std::numbers::pi);
      for (std::size_t k = 0; k < count && w.size() < n; ++k) {
        const double a =
            start + 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(count);
        addOwnRegion(w, cx + r * std::cos(a), cy + r * std::sin(a));
      }
    } else {  // a rectangle, walked round its edges
      const double hw = r, hh = r * rng.uniform(0.4, 1.0);
      const double corner[5][2] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}, {-hw, -hh}};
      for (int e = 0; e < 4 && w.size() < n; ++e) {
        const double ex = corner[e + 1][0] - corner[e][0], ey = corner[e + 1][1] - corner[e][1];
        const double len = std::hypot(ex, ey);
        const auto count = std::max<std::size_t>(1, static_cast<std::size_t>(len / spacing));
        for (std::size_t k = 0; k < count && w.size() < n; ++k) {
          const double t = static_cast<double>(k) / static_cast<double>(count);
          addOwnRegion(w, cx + corner[e][0] + t * ex, cy + corner[e][1] + t * ey);
        }
      }
    }
  }
  return w;
}

Particles pool(std::size_t n, Random& rng, const Params& params) {
  const double spacing = params.secondRestDistance;
  const double jitter = 0.2 * spacing;
  const auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  Particles w;
  w.position.reserve(n);
  w.region.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i % columns) * spacing + rng.uniform(-jitter, jitter);
    const double y = static_cast<double>(i / columns) * spacing + rng.uniform(-jitter, jitter);
    addOwnRegion(w, x, y);
  }
  return w;
}

}  // namespace

const char* sceneName(SceneKind kind) {
  switch (kind) {
    case SceneKind::Scattered: return "scattered";
    case SceneKind::Contour: return "contour";
    case SceneKind::Pool: return "pool";
  }
  return "scattered";
}

std::optional<SceneKind> parseSceneKind(std::string_view name) {
  for (SceneKind k : {SceneKind::Scattered, SceneKind::Contour, SceneKind::Pool}) {
    if (name == sceneName(k)) return k;
  }
  return std::nullopt;
}

Particles makeScene(SceneKind kind, std::size_t n, std::uint64_t seed, const Params& params) {
  Random rng(seed);
  switch (kind) {
    case SceneKind::Scattered: return scattered(n, rng, params);
    case SceneKind::Contour: return contour(n, rng, params);
    case SceneKind::Pool: return pool(n, rng, params);
  }
  return {};
}

std::vector<LaidStep> laidPainting(double width, double height, int steps, std::uint64_t seed,
                                   int strokes) {
  Random rng(seed);
  auto u = [&] { return rng.uniform(0, 1); };
  const Pigment inks[] = {Pigment(2.08, 0.98, 0.29), Pigment(0.06, 0.20, 2.08),
                          Pigment(0.15, 2.3, 1.9), Pigment::Zero()};
  struct Stroke {
    Vec2 at, step;
    int left = 0;
    BrushMode mode = BrushMode::Paint;
    Pigment ink = Pigment::Zero();
    bool mirrored = false;
  };
  auto newStroke = [&](int k) {
    Stroke s;
    s.at = Vec2(width * u(), height * u());
    const double a = 2.0 * std::numbers::pi * u(), speed = 1.5 + 2.5 * u();
    s.step = Vec2(speed * std::cos(a), speed * std::sin(a));
    s.left = 20 + static_cast<int>(60 * u());
    const double m = u();
    s.mode = m < 0.8    ? BrushMode::Paint
             : m < 0.9  ? BrushMode::Push
             : m < 0.96 ? BrushMode::Pull
                        : BrushMode::Erase;
    s.ink = inks[rng.next() % 4];
    s.mirrored = k % 2 == 0;
    return s;
  };
  Symmetry mirror;
  mirror.kind = Symmetry::Kind::Mirror;
  mirror.center = Vec2(width / 2, height / 2);
  const Symmetry none;
  std::vector<Stroke> under;
  for (int k = 0; k < strokes; ++k) under.push_back(newStroke(k));
  std::vector<LaidStep> laid(static_cast<std::size_t>(steps));
  for (int t = 0; t < steps; ++t) {
    LaidStep& step = laid[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < under.size(); ++k) {
      Stroke& s = under[k];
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
      const Vec2 c(width * u(), height * u());
      step.drop = dropPoints(c, 20 + static_cast<std::size_t>(60 * u()), Params{});
    }
  }
  return laid;
}

}  // namespace wp
