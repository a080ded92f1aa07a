#include "sim/params.h"

#include <cmath>
#include <sstream>
#include <string_view>

namespace wp {
namespace {

// `name (symbol) = value`, as validate's messages name a parameter.
std::string describe(const ParamInfo& info, const Params& p) {
  std::ostringstream out;
  out << info.key;
  if (std::string_view(info.key) != info.symbol) out << " (" << info.symbol << ")";
  out << " = " << p.*info.member;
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
  // The method's seven, in the table's order: d1, d2, L1, L2, k, dt, rp.
  const ParamInfo* all = kParams;
  if (p.cohesion != Cohesion::SecondActionDistance && p.cohesion != Cohesion::Unbounded) {
    return "cohesion must be \"second_action_distance\" or \"unbounded\"";
  }
  for (const ParamInfo& n : kParams) {
    if (n.group == ParamGroup::Method && !std::isfinite(p.*n.member))
      return describe(n, p) + " is not a finite number";
  }

  // d1 > d2 > L1 > L2 > 0, checked link by link so the message names the broken one.
  const char* chain = "the distances must satisfy d1 > d2 > L1 > L2 > 0";
  for (int i = 0; i < 3; ++i) {
    if (!(p.*all[i].member > p.*all[i + 1].member)) {
      return std::string(chain) + ", but " + describe(all[i], p) + " is not greater than " +
             describe(all[i + 1], p);
    }
  }
  if (!(p.secondRestDistance > 0)) {
    return std::string(chain) + ", but " + describe(all[3], p) + " is not greater than 0";
  }
  for (int i = 4; i < 7; ++i) {
    if (!(p.*all[i].member > 0)) return describe(all[i], p) + " must be greater than 0";
  }
  for (const ParamInfo& n : kParams) {
    if (n.group != ParamGroup::Inks) continue;
    if (!std::isfinite(p.*n.member)) return describe(n, p) + " is not a finite number";
    if (!(p.*n.member >= 0)) return describe(n, p) + " must be 0 or more";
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
        << describe(all[4], p) << " and " << describe(all[5], p) << " give " << alpha;
    return out.str();
  }
  return {};
}

}  // namespace wp
