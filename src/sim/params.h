// The method's parameters (docs/method.md, "Parameters") and their validation.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wp {

// S8's range (docs/method.md, "S8 and the two readings"): which pairs of one region
// pull at each other.
enum class Cohesion {
  // Only pairs closer than d2, as the patent's description says ([0029], [0047]): water
  // moves locally and stays where it was put. The default for everything new.
  SecondActionDistance,
  // Every pair of the region, at any distance, as claim 1 literally writes: a body
  // contracts towards one point. How every version-1 painting file was simulated.
  Unbounded,
};

// The names in files, on the command line and in the UI.
const char* cohesionName(Cohesion cohesion);
std::optional<Cohesion> parseCohesion(std::string_view name);

// A plain struct, filled with defaults that look good on a 1280x800 canvas.
// Names follow the method: d1, d2, L1, L2, k, Δt, rp.
struct Params {
  double firstActionDistance = 12.0;  // d1: different regions attract inside it
  double secondActionDistance = 6.0;  // d2: closer than this after attracting, they merge
  double firstRestDistance = 5.0;     // L1: rest length between different regions
  double secondRestDistance = 3.0;    // L2: rest length inside one region
  double stiffness = 10.0;            // k: spring constant of every spring
  double interval = 0.1;              // Δt: simulated seconds per step
  double particleRadius = 2.0;        // rp: size of one particle (brush, renderer)
  Cohesion cohesion = Cohesion::SecondActionDistance;  // S8 within d2, or at any distance
  // Beside the patent's method (docs/method.md, "Inks" and "Drying"); 0 leaves its bits.
  double bleed = 0.0;   // 1/s: how fast the inks of touching water even out (0: never)
  double drying = 0.0;  // 1/s: how fast water exposed to the air evaporates (0: never)
  // Beside the patent's method too (docs/method.md, "Tilt"); a flat card (0) leaves its bits.
  double tilt = 0.0;            // degrees: the card's tilt, 0 (flat) to kMaxTilt
  double tiltDirection = 90.0;  // degrees: downhill on the canvas, 0 = +x, 90 = +y (down)
  bool operator==(const Params&) const = default;
};

inline constexpr double kMaxTilt = 60.0;  // degrees

// Which parameters go together: the patent's method (in every file), the inks' rates
// (file version 6, written where not 0) and the card's tilt (version 7, written where the
// card is tilted). Params::cohesion, not a number, is apart.
enum class ParamGroup { Method, Inks, Tilt };

// One of the method's numeric parameters. kParams is the one table of them: validation,
// the painting file's reader and writer, the command line's JSON and the Method panel all
// read it, so a new parameter is one line there (and its rule in docs/method.md).
struct ParamInfo {
  const char* key;     // in files, on the command line and in validate's messages
  const char* symbol;  // the method's: d1, L2, k, ... (the key where it has none)
  double Params::*member;
  ParamGroup group;
  double lo, hi;       // the panels' range (validate checks the method's relations)
  double dragSpeed;    // the Method panel's drag, per pixel
  const char* label;   // as a panel shows it
  const char* effect;  // what it does to the water, as a painter sees it (a tooltip)
};

inline constexpr ParamInfo kParams[] = {
    {"first_action_distance", "d1", &Params::firstActionDistance, ParamGroup::Method, 0.0, 200.0,
     0.05, "d1 first action distance",
     "Separate bodies of water closer than d1 pull weakly towards each other. Larger: drops "
     "reach further and join more readily."},
    {"second_action_distance", "d2", &Params::secondActionDistance, ParamGroup::Method, 0.0, 200.0,
     0.05, "d2 second action distance",
     "Two bodies pulled closer than d2 merge into one. Inside a body, particles closer than "
     "d2 pull hard together (within d2), and a body splits where it is pulled further apart."},
    {"first_rest_distance", "L1", &Params::firstRestDistance, ParamGroup::Method, 0.0, 200.0, 0.05,
     "L1 first rest distance",
     "How close the weak pull between two bodies tries to bring them: within L1 they merge."},
    {"second_rest_distance", "L2", &Params::secondRestDistance, ParamGroup::Method, 0.0, 200.0,
     0.05, "L2 second rest distance",
     "How tightly the water inside a body packs. Smaller: denser water, smaller drops."},
    {"stiffness", "k", &Params::stiffness, ParamGroup::Method, 0.0, 1000.0, 0.05, "k stiffness",
     "The stiffness of every spring. With dt it sets alpha = k*dt^2, the share of a "
     "stretch closed in one step (at most 0.5): larger, the water moves faster."},
    {"interval", "dt", &Params::interval, ParamGroup::Method, 0.0, 10.0, 0.001, "dt interval",
     "Simulated seconds a step; with k it sets alpha = k*dt^2."},
    {"particle_radius", "rp", &Params::particleRadius, ParamGroup::Method, 0.0, 100.0, 0.02,
     "rp particle radius",
     "The size of one particle: how far the brush reaches past its rim, and how big the "
     "water is drawn."},
    // Files accept any rate of 0 or more; the range is the Inks panel's.
    {"bleed", "bleed", &Params::bleed, ParamGroup::Inks, 0.0, 10.0, 0.01, "bleed",
     "How fast the inks of water that touches even out, per second: 0 keeps each stroke's "
     "colour where it was laid; more mixes them as wet paint does (blue and yellow make "
     "green)."},
    {"drying", "drying", &Params::drying, ParamGroup::Inks, 0.0, 2.0, 0.01, "drying",
     "How fast water open to the air dries, per second: 0 never. A drop dries from its "
     "rim inwards and leaves its ink on the sheet as a stain, darker at the rim."},
    {"tilt", "tilt", &Params::tilt, ParamGroup::Tilt, 0.0, kMaxTilt, 0.1, "tilt",
     "The card's tilt, in degrees: big drops run downhill, small ones hold on (0: flat)."},
    {"tilt_direction", "tilt_direction", &Params::tiltDirection, ParamGroup::Tilt, -180.0, 180.0,
     1.0, "downhill", "Which way is downhill on the canvas, in degrees: 0 is +x, 90 is +y."},
};

// The table's entry for `member`.
constexpr const ParamInfo& paramInfo(double Params::*member) {
  for (const ParamInfo& p : kParams)
    if (p.member == member) return p;
  return kParams[0];  // never: every member is in the table
}

// validate and the Method panel take the method's seven as the table's first, in order.
inline constexpr int kMethodParamCount = 7;
static_assert(kParams[0].member == &Params::firstActionDistance &&
              kParams[1].member == &Params::secondActionDistance &&
              kParams[2].member == &Params::firstRestDistance &&
              kParams[3].member == &Params::secondRestDistance &&
              kParams[4].member == &Params::stiffness && kParams[5].member == &Params::interval &&
              kParams[6].member == &Params::particleRadius &&
              kParams[kMethodParamCount].group != ParamGroup::Method);

// True when S8 acts on two particles of one region at distance d (computed as S1 does).
inline bool cohesionActs(const Params& p, double d) {
  return p.cohesion == Cohesion::Unbounded || d < p.secondActionDistance;
}

// α = k·Δt²/m with m = 1: the fraction of a spring's stretch each end moves per step.
inline double springFactor(const Params& p) {
  return p.stiffness * p.interval * p.interval;
}

// The largest α that keeps a step stable: two ends moving α(D − L) each close at most
// the whole stretch, never overshoot past the rest length.
inline constexpr double kMaxSpringFactor = 0.5;

// Some of the parameters, to put in place of a painting's (a re-flow, sim/history.h).
struct ParamsChange {
  std::vector<std::pair<double Params::*, double>> values;
  std::optional<Cohesion> cohesion;
  Params applied(Params p) const {
    for (const auto& [member, value] : values) p.*member = value;
    if (cohesion) p.cohesion = *cohesion;
    return p;
  }
};

// Empty when the parameters are valid; otherwise one sentence that names the broken
// relation (`d1 > d2 > L1 > L2 > 0`, `k·Δt² ≤ 0.5`, ...) and the values that break it.
// Invalid parameters are rejected, never silently "fixed".
std::string validate(const Params& params);

}  // namespace wp
