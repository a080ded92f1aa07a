// What a brush does in phase 2 of a step (docs/method.md, "Phase 2: brushes").
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <optional>
#include <string_view>
#include <vector>

namespace wp {

enum class BrushMode {
  Push,   // the patent's brush, S9–S14: water is pushed to the brush's rim
  Paint,  // one new particle at the centre, in a region of its own
  Erase,  // every particle with D < radius is removed; the rest keep their order
  // The needle, an action beside the patent's brush (docs/method.md, "Phase 2"): every
  // particle with D < radius moves by `motion` times 0.75 (1 - D/radius), so the water
  // under the needle is drawn along behind it and the springs bring the body after it.
  Pull,
};

struct BrushSample {
  Vec2 center = Vec2::Zero();
  double radius = 12.0;
  BrushMode mode = BrushMode::Push;
  Vec2 motion = Vec2::Zero();  // Pull: the pointer's move since the last sample
};

const char* brushModeName(BrushMode mode);
std::optional<BrushMode> parseBrushMode(std::string_view name);

// S9–S14 for one particle: pushes p out of the brush disc, or springs it towards the rim
// when it lies just outside (within rp), and leaves it alone further out or on the rim.
void pushParticle(Vec2& p, const BrushSample& brush, const Params& params);

// The needle's move of one particle (BrushMode::Pull).
void pullParticle(Vec2& p, const BrushSample& brush);

// One brush sample applied to the water: push, paint, erase or pull.
void applyBrush(Particles& water, const BrushSample& brush, const Params& params);

// A drop of `count` particles centred on `center`: the `count` points of the square lattice
// of step `spacing` through `center` that lie nearest to it (ties: by row, then column), so
// a drop is laid as a paint stroke lays water, as a disc of radius about
// spacing * sqrt(count / pi). In order of distance from the centre.
std::vector<Vec2> dropPoints(const Vec2& center, std::size_t count, double spacing);
inline constexpr std::size_t kMaxDropParticles = 5000;  // one drop's, the dropper's cap
// The radius of the disc dropPoints fills with `count` points.
double dropRadius(std::size_t count, double spacing);

// Symmetry for every tool: each brush sample is also applied at its mirror images and
// rotations about `center` (a Pull's motion turned with it), in a fixed order: the sample
// itself first.
struct Symmetry {
  enum class Kind { None, Mirror, Radial };
  enum class Axes { Vertical, Horizontal, Both };  // Mirror: about which lines through center
  Kind kind = Kind::None;
  Axes axes = Axes::Vertical;
  int folds = 6;        // Radial: 2 to 12 copies, 360/folds degrees apart
  bool mirror = false;  // Radial: each copy mirrored about the vertical too (2 * folds)
  Vec2 center = Vec2(640, 400);
  bool operator==(const Symmetry&) const = default;
};
inline constexpr int kMinSymmetryFolds = 2, kMaxSymmetryFolds = 12;
// How many samples one becomes.
int symmetryCopies(const Symmetry& symmetry);
// Appends `sample`'s symmetric copies, the sample itself first, to `out`.
void appendSymmetric(const BrushSample& sample, const Symmetry& symmetry,
                     std::vector<BrushSample>& out);

}  // namespace wp
