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
