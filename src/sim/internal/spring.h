// The patent's "displacement formula": a linear spring between equal masses
// (docs/method.md, "The spring"). Every stepper's springs go through these two functions,
// so that all of them compute the same bits; the only other move is S14's, onto the
// brush's rim (brush.cpp).
#pragma once

#include "sim/particles.h"

#include <cmath>

namespace wp {

// Below this distance two points count as coincident and the spring pushes along +x.
inline constexpr double kCoincident = 1e-12;

inline double distance(const Vec2& a, const Vec2& b) {
  const double dx = a.x() - b.x();
  const double dy = a.y() - b.y();
  return std::sqrt(dx * dx + dy * dy);
}

// The unit vector from b to a, or (1, 0) when they coincide; d is ‖a − b‖.
inline Vec2 direction(const Vec2& a, const Vec2& b, double d) {
  if (d < kCoincident) return Vec2(1.0, 0.0);
  return Vec2((a.x() - b.x()) / d, (a.y() - b.y()) / d);
}

// A spring of rest length `rest` between a and b at distance d = ‖a − b‖, applied for one
// interval: a −= α(D − L)û, b += α(D − L)û.
inline void applySpring(Vec2& a, Vec2& b, double d, double rest, double alpha) {
  const Vec2 u = direction(a, b, d);
  const double move = alpha * (d - rest);
  a.x() -= move * u.x();
  a.y() -= move * u.y();
  b.x() += move * u.x();
  b.y() += move * u.y();
}

// The same spring to an anchor that does not move (the brush, S13): p −= α(D − L)û.
inline void applyAnchoredSpring(Vec2& p, const Vec2& anchor, double d, double rest, double alpha) {
  const Vec2 u = direction(p, anchor, d);
  const double move = alpha * (d - rest);
  p.x() -= move * u.x();
  p.y() -= move * u.y();
}

}  // namespace wp
