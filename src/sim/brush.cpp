#include "sim/brush.h"

#include "sim/internal/spring.h"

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

namespace {

// The water on a needle at `from` (D < radius), and of it what the needle holds: the
// `capacity` drops farthest along `ahead` (the first in order of those as far), as
// positions in `near`, in order. The rest stays where it lies, so a body larger than that
// is drawn out, not carried.
std::vector<std::size_t> heldWater(const Particles& water, const std::vector<std::size_t>& near,
                                   const Vec2& from, double radius, const Vec2& ahead,
                                   std::size_t capacity) {
  const auto along = [&](std::size_t k) { return (water.position[near[k]] - from).dot(ahead); };
  std::vector<std::size_t> on;
  for (std::size_t k = 0; k < near.size(); ++k)
    if ((water.position[near[k]] - from).squaredNorm() < radius * radius) on.push_back(k);
  if (on.size() > capacity) {
    std::stable_sort(on.begin(), on.end(),
                     [&](std::size_t a, std::size_t b) { return along(a) > along(b); });
    on.resize(capacity);
    std::sort(on.begin(), on.end());
  }
  return on;
}

// One piece of a needle's move (applyPull), over the water `near` it (indices, in order).
// The line's drops are `spacing` apart or a little more.
void pullPiece(Particles& water, const std::vector<std::size_t>& near, const Vec2& from,
               double radius, const Vec2& move, double spacing, std::size_t capacity,
               NeedleRule rule) {
  const Vec2 ahead = move / move.norm();
  const std::vector<std::size_t> on = heldWater(water, near, from, radius, ahead, capacity);
  if (on.empty()) return;  // a pull over no water
  std::vector<char> held(near.size(), 0);
  for (const std::size_t k : on) held[k] = 1;
  // The way the needle faces. From Version8 it is from its centre towards what it holds:
  // the held water lags the pointer's turns, so a line laid by a pointer that moves by
  // whole pixels (at 0° and 45° by turns) is laid straight, not zig-zag, which beads it and
  // lets the drop reel it back in.
  Vec2 facing = ahead;
  if (rule == NeedleRule::Version8) {
    Vec2 mean = Vec2::Zero();
    for (const std::size_t k : on) mean += water.position[near[k]] - from;
    if (mean.norm() > 1e-9 * radius) facing = mean / mean.norm();
  }
  const auto along = [&](std::size_t k) { return (water.position[near[k]] - from).dot(facing); };
  // Of what it holds, the drop farthest behind (the first in order of those as far).
  std::size_t rear = on.front();
  for (const std::size_t k : on)
    if (along(k) < along(rear)) rear = k;
  // That drop goes on the needle's rim straight behind it, out of its reach from the next
  // piece on, unless other water lies within `spacing` of that point: inside a body the
  // needle takes up water; out of it, it lays a line of drops along its way. (Laid nearer
  // the centre, the line lay within d2 of the water still on the needle, whose springs
  // pulled it out of line; laid only where it joins water behind it, a drop no larger than
  // the needle, all of it on the needle, went along whole and drew nothing.)
  const Vec2 trail = from - facing * radius;
  bool lay = true;
  for (std::size_t k = 0; k < near.size() && lay; ++k)
    if (!held[k] && (water.position[near[k]] - trail).squaredNorm() < spacing * spacing)
      lay = false;
  for (const std::size_t k : on) {
    Vec2& p = water.position[near[k]];
    p = (lay && k == rear) ? trail : Vec2(p.x() + move.x(), p.y() + move.y());
  }
}

}  // namespace

std::size_t needleCapacity(double radius, const Params& params) {
  const double spacing = 2 * params.particleRadius;  // the paint brush's at full flow
  if (!(radius > 0) || !(spacing > 0)) return 1;
  const double drops = std::floor(kPi * (radius / spacing) * (radius / spacing));
  return static_cast<std::size_t>(std::clamp(drops, 1.0, static_cast<double>(kMaxDropParticles)));
}

void applyPull(Particles& water, const BrushSample& brush, const Params& params) {
  // The trail's drops lie half way between L2 and d2 apart, as seeding lays a line
  // (seed/seed.h): within d2, so the line is one body, and far enough beyond L2 that its
  // drops do not crowd within d2 of their second neighbours, which would bead it up.
  const double d2 = params.secondActionDistance, l2 = params.secondRestDistance;
  const double length = brush.motion.norm();
  if (!(length > 0) || !(d2 > l2) || !(l2 > 0)) return;
  const double spacing = 0.5 * (l2 + d2);
  // Pieces of a third of what is left up to d2, so that the trail's drops are `spacing` to
  // d2 apart; at most kMaxPullPieces, which bounds a sample's cost (a longer move, from a
  // script, lays its trail sparser).
  const double piece = (d2 - spacing) / 3;
  const int pieces = static_cast<int>(std::min<double>(kMaxPullPieces, std::ceil(length / piece)));
  const Vec2 move = brush.motion / pieces;
  // Only water within reach of the whole move takes part, found once: what the needle
  // carries never leaves that disc, and what lies beyond it never matters.
  const double reach = brush.radius + length + spacing;
  const std::size_t capacity = needleCapacity(brush.radius, params);
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < water.size(); ++i)
    if ((water.position[i] - brush.center).squaredNorm() <= reach * reach) near.push_back(i);
  if (brush.needle != NeedleRule::Version5 &&
      !near.empty()) {  // what it holds gathered to its front
    const Vec2 ahead = brush.motion / length;
    const std::vector<std::size_t> on =
        heldWater(water, near, brush.center, brush.radius, ahead, capacity);
    double along = 0;
    for (const std::size_t k : on) along += (water.position[near[k]] - brush.center).dot(ahead);
    const double lag =
        on.empty() ? 0 : kGatherLead * brush.radius - along / static_cast<double>(on.size());
    if (lag > 0) {
      for (const std::size_t k : on) {
        Vec2& p = water.position[near[k]];
        p = Vec2(p.x() + lag * ahead.x(), p.y() + lag * ahead.y());
      }
    }
  }
  for (int k = 0; k < pieces && !near.empty(); ++k)
    pullPiece(water, near, brush.center + move * static_cast<double>(k), brush.radius, move,
              spacing, capacity, brush.needle);
}

void applyBrush(Particles& water, const BrushSample& brush, const Params& params) {
  switch (brush.mode) {
    case BrushMode::Pull: applyPull(water, brush, params); break;
    case BrushMode::Push:
      for (Vec2& p : water.position) pushParticle(p, brush, params);
      break;
    case BrushMode::Paint: water.add(brush.center, freshRegionId(water), brush.pigment); break;
    case BrushMode::Erase:  // the water only: a stain is in the sheet (undo takes it back)
      water.keepIf([&](std::size_t i) {
        return !(distance(water.position[i], brush.center) < brush.radius);
      });
      break;
  }
}

}  // namespace wp

namespace wp {

std::vector<Vec2> discPoints(const Vec2& center, std::size_t count, double radius) {
  const double golden = kPi * (3 - std::sqrt(5.0));  // the golden angle, radians
  std::vector<Vec2> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double r =
        radius * std::sqrt((static_cast<double>(k) + 0.5) / static_cast<double>(count));
    const double turn = golden * static_cast<double>(k);
    out.push_back(Vec2(center.x() + r * std::cos(turn), center.y() + r * std::sin(turn)));
  }
  return out;
}

std::vector<Vec2> dropPoints(const Vec2& center, std::size_t count, const Params& params) {
  return discPoints(center, count, kDropCore * params.secondActionDistance);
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
