// The Method panel: the method's parameters, edited live. An edit that breaks a relation
// of the method (d1 > d2 > L1 > L2 > 0, k·Δt² ≤ 0.5, ...) is shown with the broken relation
// highlighted and is not applied until the values are valid again.
#pragma once

#include "sim/params.h"

#include <string>

namespace wp {

enum class MethodField {
  FirstActionDistance,
  SecondActionDistance,
  FirstRestDistance,
  SecondRestDistance,
  Stiffness,
  Interval,
  ParticleRadius,
};
inline constexpr int kMethodFieldCount = 7;

const char* methodFieldName(MethodField field);    // as in files and wp::validate's messages
const char* methodFieldLabel(MethodField field);   // as the panel shows it
const char* methodFieldEffect(MethodField field);  // what it does to the water (its tooltip)

class MethodEdit {
 public:
  // The values being edited follow `live` while no edit is pending; the inks' rates
  // (bleed, drying: the Inks panel's) follow it always.
  void follow(const Params& live);
  // Sets one field. True when the edited values are valid (then `applied` holds them,
  // to be handed to the simulation); false with the reason in error() otherwise.
  bool set(MethodField field, double value, Params& applied);
  // Sets S8's range (Params::cohesion); the same as set().
  bool setCohesion(Cohesion cohesion, Params& applied);
  // The method's defaults; the inks' rates are kept.
  bool resetToDefaults(Params& applied);

  const Params& editing() const { return editing_; }
  const std::string& error() const { return error_; }
  // True when `field` takes part in the broken relation.
  bool highlighted(MethodField field) const;

 private:
  bool check(Params& applied);

  Params editing_;
  std::string error_;
};

// Draws the panel's widgets into the current ImGui window. True when `applied` holds new
// valid parameters.
bool drawMethodPanel(MethodEdit& edit, const Params& live, Params& applied);

}  // namespace wp
