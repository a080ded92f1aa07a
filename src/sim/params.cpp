#include "sim/params.h"

#include <cmath>
#include <sstream>
#include <string_view>

namespace wp {
namespace {

struct Named {
  const char* name;    // as in files and the UI
  const char* symbol;  // as in the method
  double value;
};

std::string describe(const Named& a) {
  std::ostringstream out;
  out << a.name;
  if (std::string_view(a.name) != a.symbol) out << " (" << a.symbol << ")";
  out << " = " << a.value;
  return out.str();
}

}  // namespace

const char* cohesionName(Cohesion cohesion) {
  return cohesion == Cohesion::Unbounded ? "unbounded" : "second_action_distance";
}

std::optional<Cohesion> parseCohesion(std::string_view name) {
  for (Cohesion c : {Cohesion::SecondActionDistance, Cohesion::Unbounded}) {
    if (name == cohesionName(c)) return c;
  }
  return std::nullopt;
}

std::string validate(const Params& p) {
  const Named all[] = {
      {"first_action_distance", "d1", p.firstActionDistance},
      {"second_action_distance", "d2", p.secondActionDistance},
      {"first_rest_distance", "L1", p.firstRestDistance},
      {"second_rest_distance", "L2", p.secondRestDistance},
      {"stiffness", "k", p.stiffness},
      {"interval", "dt", p.interval},
      {"particle_radius", "rp", p.particleRadius},
  };
  if (p.cohesion != Cohesion::SecondActionDistance && p.cohesion != Cohesion::Unbounded) {
    return "cohesion must be \"second_action_distance\" or \"unbounded\"";
  }
  for (const Named& n : all) {
    if (!std::isfinite(n.value)) return describe(n) + " is not a finite number";
  }

  // d1 > d2 > L1 > L2 > 0, checked link by link so the message names the broken one.
  const char* chain = "the distances must satisfy d1 > d2 > L1 > L2 > 0";
  for (int i = 0; i < 3; ++i) {
    if (!(all[i].value > all[i + 1].value)) {
      return std::string(chain) + ", but " + describe(all[i]) + " is not greater than " +
             describe(all[i + 1]);
    }
  }
  if (!(p.secondRestDistance > 0)) {
    return std::string(chain) + ", but " + describe(all[3]) + " is not greater than 0";
  }
  for (int i = 4; i < 7; ++i) {
    if (!(all[i].value > 0)) return describe(all[i]) + " must be greater than 0";
  }
  for (const Named& n : {Named{"bleed", "bleed", p.bleed}, Named{"drying", "drying", p.drying}}) {
    if (!std::isfinite(n.value)) return describe(n) + " is not a finite number";
    if (!(n.value >= 0)) return describe(n) + " must be 0 or more";
  }
  if (!std::isfinite(p.tilt) || !(p.tilt >= 0 && p.tilt <= kMaxTilt)) {
    std::ostringstream out;
    out << "the tilt must be from 0 to " << kMaxTilt << " degrees, but it is " << p.tilt;
    return out.str();
  }
  if (!std::isfinite(p.tiltDirection))
    return "the tilt's direction is not a finite number of degrees";
  const double alpha = springFactor(p);
  if (!(alpha <= kMaxSpringFactor)) {
    std::ostringstream out;
    out << "k*dt^2 must be at most " << kMaxSpringFactor << " for a stable step, but "
        << describe(all[4]) << " and " << describe(all[5]) << " give " << alpha;
    return out.str();
  }
  return {};
}

}  // namespace wp
