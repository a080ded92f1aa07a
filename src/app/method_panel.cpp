#include "app/method_panel.h"

#include <imgui.h>

namespace wp {
namespace {

// Field i is the table's entry i (sim/params.h: the method's seven come first, in order).
const ParamInfo& infoOf(MethodField field) {
  return kParams[static_cast<int>(field)];
}
static_assert(kMethodFieldCount == kMethodParamCount);

double& fieldOf(Params& p, MethodField f) {
  return p.*infoOf(f).member;
}

}  // namespace

const char* methodFieldLabel(MethodField field) {
  return infoOf(field).label;
}

const char* methodFieldEffect(MethodField field) {
  return infoOf(field).effect;
}

const char* methodFieldName(MethodField field) {
  return infoOf(field).key;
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
  for (int i = 0; i < kMethodFieldCount; ++i) {
    const MethodField field = static_cast<MethodField>(i);
    const ParamInfo& f = infoOf(field);
    Params values = edit.editing();
    double& value = fieldOf(values, field);
    const bool bad = edit.highlighted(field);
    if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.65f, 0.12f, 0.12f, 1.0f));
    const bool changed = ImGui::DragScalar(f.label, ImGuiDataType_Double, &value,
                                           static_cast<float>(f.dragSpeed), &f.lo, &f.hi, "%.3f");
    if (bad) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
      ImGui::TextUnformatted(f.effect);
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
    if (changed && edit.set(field, value, applied)) apply = true;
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
