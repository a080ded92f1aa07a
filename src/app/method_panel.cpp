#include "app/method_panel.h"

#include <imgui.h>

#include <iterator>

namespace wp {
namespace {

double& fieldOf(Params& p, MethodField f) {
  switch (f) {
    case MethodField::FirstActionDistance: return p.firstActionDistance;
    case MethodField::SecondActionDistance: return p.secondActionDistance;
    case MethodField::FirstRestDistance: return p.firstRestDistance;
    case MethodField::SecondRestDistance: return p.secondRestDistance;
    case MethodField::Stiffness: return p.stiffness;
    case MethodField::Interval: return p.interval;
    case MethodField::ParticleRadius: return p.particleRadius;
  }
  return p.firstActionDistance;
}

struct FieldUi {
  MethodField field;
  const char* label;
  double speed, min, max;
  const char* effect;  // what the value does to the water, as a painter sees it
};

constexpr FieldUi kFields[] = {
    {MethodField::FirstActionDistance, "d1 first action distance", 0.05, 0.0, 200.0,
     "Separate bodies of water closer than d1 pull weakly towards each other. Larger: drops "
     "reach further and join more readily."},
    {MethodField::SecondActionDistance, "d2 second action distance", 0.05, 0.0, 200.0,
     "Two bodies pulled closer than d2 merge into one. Inside a body, particles closer than "
     "d2 pull hard together (within d2), and a body splits where it is pulled further apart."},
    {MethodField::FirstRestDistance, "L1 first rest distance", 0.05, 0.0, 200.0,
     "How close the weak pull between two bodies tries to bring them: within L1 they merge."},
    {MethodField::SecondRestDistance, "L2 second rest distance", 0.05, 0.0, 200.0,
     "How tightly the water inside a body packs. Smaller: denser water, smaller drops."},
    {MethodField::Stiffness, "k stiffness", 0.05, 0.0, 1000.0,
     "The stiffness of every spring. With dt it sets alpha = k*dt^2, the share of a "
     "stretch closed in one step (at most 0.5): larger, the water moves faster."},
    {MethodField::Interval, "dt interval", 0.001, 0.0, 10.0,
     "Simulated seconds a step; with k it sets alpha = k*dt^2."},
    {MethodField::ParticleRadius, "rp particle radius", 0.02, 0.0, 100.0,
     "The size of one particle: how far the brush reaches past its rim, and how big the "
     "water is drawn."},
};
// kFields[i] is field i's: methodFieldLabel and methodFieldEffect index it so.
constexpr bool inFieldOrder() {
  for (int i = 0; i < kMethodFieldCount; ++i) {
    if (kFields[i].field != static_cast<MethodField>(i)) return false;
  }
  return std::size(kFields) == kMethodFieldCount;
}
static_assert(inFieldOrder());

}  // namespace

const char* methodFieldLabel(MethodField field) {
  return kFields[static_cast<int>(field)].label;
}

const char* methodFieldEffect(MethodField field) {
  return kFields[static_cast<int>(field)].effect;
}

const char* methodFieldName(MethodField field) {
  switch (field) {
    case MethodField::FirstActionDistance: return "first_action_distance";
    case MethodField::SecondActionDistance: return "second_action_distance";
    case MethodField::FirstRestDistance: return "first_rest_distance";
    case MethodField::SecondRestDistance: return "second_rest_distance";
    case MethodField::Stiffness: return "stiffness";
    case MethodField::Interval: return "interval";
    case MethodField::ParticleRadius: return "particle_radius";
  }
  return "";
}

void MethodEdit::follow(const Params& live) {
  if (error_.empty()) editing_ = live;
  // The inks' rates are the Inks panel's and the tilt the View panel's: an edit held back
  // here never holds them back.
  editing_.bleed = live.bleed;
  editing_.drying = live.drying;
  editing_.tilt = live.tilt;
  editing_.tiltDirection = live.tiltDirection;
}

bool MethodEdit::set(MethodField field, double value, Params& applied) {
  fieldOf(editing_, field) = value;
  return check(applied);
}

bool MethodEdit::setCohesion(Cohesion cohesion, Params& applied) {
  editing_.cohesion = cohesion;
  return check(applied);
}

bool MethodEdit::resetToDefaults(Params& applied) {
  // The method's parameters; the inks' rates (the Inks panel's) and the tilt (the View
  // panel's) stay as they are.
  const Params kept = editing_;
  editing_ = Params{};
  editing_.bleed = kept.bleed;
  editing_.drying = kept.drying;
  editing_.tilt = kept.tilt;
  editing_.tiltDirection = kept.tiltDirection;
  return check(applied);
}

bool MethodEdit::check(Params& applied) {
  error_ = validate(editing_);
  if (!error_.empty()) return false;
  applied = editing_;
  return true;
}

bool MethodEdit::highlighted(MethodField field) const {
  // wp::validate names every value of the broken relation by its file name.
  return !error_.empty() && error_.find(methodFieldName(field)) != std::string::npos;
}

bool drawMethodPanel(MethodEdit& edit, const Params& live, Params& applied) {
  edit.follow(live);
  bool apply = false;
  for (const FieldUi& f : kFields) {
    Params values = edit.editing();
    double& value = fieldOf(values, f.field);
    const bool bad = edit.highlighted(f.field);
    if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.65f, 0.12f, 0.12f, 1.0f));
    const bool changed = ImGui::DragScalar(f.label, ImGuiDataType_Double, &value,
                                           static_cast<float>(f.speed), &f.min, &f.max, "%.3f");
    if (bad) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
      ImGui::TextUnformatted(f.effect);
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
    if (changed && edit.set(f.field, value, applied)) apply = true;
  }
  // S8's range: the two readings of the method, each with what it does to the water.
  struct CohesionUi {
    Cohesion value;
    const char* label;
    const char* effect;
  };
  static constexpr CohesionUi kCohesions[] = {
      {Cohesion::SecondActionDistance, "cohesion within d2",
       "a body pulls together only within d2: water stays where it was put"},
      {Cohesion::Unbounded, "cohesion unbounded",
       "every pair of a body pulls: bodies contract to a point (old paintings)"},
  };
  for (const CohesionUi& c : kCohesions) {
    if (ImGui::RadioButton(c.label, edit.editing().cohesion == c.value) &&
        edit.editing().cohesion != c.value && edit.setCohesion(c.value, applied))
      apply = true;
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", c.effect);
    ImGui::PopTextWrapPos();
  }
  const Params& p = edit.editing();
  ImGui::Text("alpha = k*dt^2 = %.4f (at most %.1f)", springFactor(p), kMaxSpringFactor);
  if (!edit.error().empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "Not applied: %s", edit.error().c_str());
    ImGui::PopTextWrapPos();
  }
  if (ImGui::Button("Reset to defaults") && edit.resetToDefaults(applied)) apply = true;
  return apply;
}

}  // namespace wp
