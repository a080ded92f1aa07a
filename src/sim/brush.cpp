#include "sim/brush.h"

#include "sim/spring.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace wp {

const char* brushModeName(BrushMode mode) {
  switch (mode) {
    case BrushMode::Push: return "push";
    case BrushMode::Paint: return "paint";
    case BrushMode::Erase: return "erase";
    case BrushMode::Pull: return "pull";
  }
  return "push";
}

std::optional<BrushMode> parseBrushMode(std::string_view name) {
  for (BrushMode m : {BrushMode::Push, BrushMode::Paint, BrushMode::Erase, BrushMode::Pull}) {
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

void pullParticle(Vec2& p, const BrushSample& brush) {
  const double d = distance(p, brush.center);
  if (!(d < brush.radius)) return;
  // Three quarters of the motion at the centre, falling linearly to nothing at the rim:
  // the needle never carries water off whole; what it drags lags behind it, joined to the
  // body by its springs, so a drop is drawn out into a tapered tip.
  const double w = 0.75 * (1.0 - d / brush.radius);
  p = Vec2(p.x() + w * brush.motion.x(), p.y() + w * brush.motion.y());
}

void applyBrush(Particles& water, const BrushSample& brush, const Params& params) {
  switch (brush.mode) {
    case BrushMode::Pull:
      for (Vec2& p : water.position) pullParticle(p, brush);
      break;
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

namespace wp {

std::vector<Vec2> dropPoints(const Vec2& center, std::size_t count, double spacing) {
  // Rings of lattice points grow until they hold `count`; the disc's radius is known
  // in advance, with one spacing to spare for the lattice's corners.
  const double radius = dropRadius(count, spacing) + 2 * spacing;
  const auto n = static_cast<long long>(std::ceil(radius / spacing));
  struct Point {
    double d2;
    long long i, j;
  };
  std::vector<Point> points;
  for (long long j = -n; j <= n; ++j) {
    for (long long i = -n; i <= n; ++i) {
      const double x = static_cast<double>(i) * spacing, y = static_cast<double>(j) * spacing;
      points.push_back(Point{x * x + y * y, i, j});
    }
  }
  count = std::min(count, points.size());
  std::partial_sort(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(count),
                    points.end(), [](const Point& a, const Point& b) {
                      return a.d2 != b.d2 ? a.d2 < b.d2 : (a.j != b.j ? a.j < b.j : a.i < b.i);
                    });
  std::vector<Vec2> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    out.push_back(center + Vec2(static_cast<double>(points[k].i) * spacing,
                                static_cast<double>(points[k].j) * spacing));
  }
  return out;
}

double dropRadius(std::size_t count, double spacing) {
  return spacing * std::sqrt(static_cast<double>(count) / kPi);
}

int symmetryCopies(const Symmetry& s) {
  switch (s.kind) {
    case Symmetry::Kind::None: return 1;
    case Symmetry::Kind::Mirror: return s.axes == Symmetry::Axes::Both ? 4 : 2;
    case Symmetry::Kind::Radial: return s.folds * (s.mirror ? 2 : 1);
  }
  return 1;
}

void appendSymmetric(const BrushSample& sample, const Symmetry& s, std::vector<BrushSample>& out) {
  // Each copy is a linear map about the centre (a rotation, a mirror or both), applied to
  // the sample's offset from the centre and to a pull's motion alike.
  auto add = [&](double a, double b, double c, double d) {  // the matrix [a b; c d]
    BrushSample copy = sample;
    const Vec2 o = sample.center - s.center;
    copy.center = s.center + Vec2(a * o.x() + b * o.y(), c * o.x() + d * o.y());
    const Vec2 m = sample.motion;
    copy.motion = Vec2(a * m.x() + b * m.y(), c * m.x() + d * m.y());
    out.push_back(copy);
  };
  switch (s.kind) {
    case Symmetry::Kind::None: out.push_back(sample); break;
    case Symmetry::Kind::Mirror:
      out.push_back(sample);
      if (s.axes != Symmetry::Axes::Horizontal) add(-1, 0, 0, 1);  // about the vertical
      if (s.axes != Symmetry::Axes::Vertical) add(1, 0, 0, -1);    // about the horizontal
      if (s.axes == Symmetry::Axes::Both) add(-1, 0, 0, -1);       // both: the half turn
      break;
    case Symmetry::Kind::Radial:
      out.push_back(sample);
      for (int k = 1; k < s.folds; ++k) {
        const double t = 2 * kPi * k / s.folds;
        const double c = std::cos(t), n = std::sin(t);
        add(c, -n, n, c);
      }
      if (s.mirror) {
        for (int k = 0; k < s.folds; ++k) {  // each rotation of the vertical mirror image
          const double t = 2 * kPi * k / s.folds;
          const double c = std::cos(t), n = std::sin(t);
          add(-c, -n, -n, c);
        }
      }
      break;
  }
}

}  // namespace wp
