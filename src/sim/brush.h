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
  Paint,  // one new particle at the centre, in a region of its own, of the sample's ink
  Erase,  // every particle with D < radius is removed; the rest keep their order
  // The needle, an action beside the patent's brush (docs/method.md, "pull"): what it
  // holds of the water on it (D < radius from `center`, where the needle was) goes along by
  // `motion`, and leaves a line of drops behind where it passes out of a body (applyPull).
  Pull,
};

// The needle's rules, by the painting file version that brought each (docs/method.md, "The
// needle at any speed"): a pull replays by the rule it was made with.
enum class NeedleRule {
  Version5,  // what it holds moves piece by piece; the line is laid behind its move
  Version7,  // it first gathers what it holds to its front (kGatherLead)
  Version8,  // ... and lays the line behind what it holds, not behind its move: the default
};

struct BrushSample {
  Vec2 center = Vec2::Zero();
  double radius = 12.0;
  BrushMode mode = BrushMode::Push;
  Vec2 motion = Vec2::Zero();                // Pull: the needle's move from `center`
  Pigment pigment = Pigment::Zero();         // Paint: the ink of the water laid (0: clear)
  NeedleRule needle = NeedleRule::Version8;  // Pull: the rule it was made with
};

const char* brushModeName(BrushMode mode);
std::optional<BrushMode> parseBrushMode(std::string_view name);

// S9–S14 for one particle: pushes p out of the brush disc, or springs it towards the rim
// when it lies just outside (within rp), and leaves it alone further out or on the rim.
void pushParticle(Vec2& p, const BrushSample& brush, const Params& params);

// The needle (BrushMode::Pull), in pieces of a third of d2 - s along `motion`, s half way
// between L2 and d2. In each piece what the needle holds of the water on it (D < radius
// from where the piece starts; the needleCapacity drops farthest ahead) moves by the
// piece, all but the drop farthest behind, which is set on the rim straight behind the
// needle when no other water lies within s of that point: the line's next drop. So the
// needle takes up water while it moves through a body, the rest of the body staying
// where it lies, and once out of it draws a line of drops s to d2 apart, joined to the
// body, until the water on it runs out; what is left on it stays as a drop where it stops.
// First (from NeedleRule::Version7) the water it holds, if it lags, is moved along the move to
// lie kGatherLead of the radius ahead of where the needle was, on average: the springs pull
// what a slow needle carries back by more than it moves in a step, and held at its front it
// leaves the body within d2 all the same. "Behind" is behind the move; from Version8, behind
// what the needle holds, seen from its centre: that lags the pointer's turns, so the line of
// a hand-held needle, whose samples turn by whole pixels, is laid straight.
void applyPull(Particles& water, const BrushSample& brush, const Params& params);
// How much water the needle holds: as many drops as a dropper's drop of its radius on the
// paint brush's lattice at full flow (2 rp apart), at least one.
std::size_t needleCapacity(double radius, const Params& params);
inline constexpr int kMaxPullPieces = 256;  // 128 canvas units at the default L2 and d2
inline constexpr double kGatherLead = 0.85;

// One brush sample applied to the water: push, paint, erase or pull.
void applyBrush(Particles& water, const BrushSample& brush, const Params& params);

// `count` points filling the disc of `radius` about `center` evenly: a sunflower's spiral
// (point k at radius √((k + ½) / count) of the disc's, turned by the golden angle each time),
// in order of distance from the centre.
std::vector<Vec2> discPoints(const Vec2& center, std::size_t count, double radius);
// Where the dropper lays a drop of `count` particles (docs/method.md, "The dropper"): the
// disc of kDropCore·d2 about `center`, so that every pair lies within d2 of each other and
// S8 binds them all from the first step, whatever the drop's size: the drop is one body,
// as a settled drop is (a disc about L2 across). Laid wider, a drop larger than about 150
// particles tears into beads while it gathers.
std::vector<Vec2> dropPoints(const Vec2& center, std::size_t count, const Params& params);
inline constexpr double kDropCore = 0.4;
inline constexpr std::size_t kMaxDropParticles = 5000;  // one drop's, the dropper's cap
// The radius of the disc that `count` points `spacing` apart cover: how large a drop of
// `count` particles looks once laid (the renderer draws a body by its water).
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
