#include "app/render_panel.h"

#include "render/looks.h"

#include <imgui.h>

#include <cmath>

namespace wp {
namespace {

// A slider over one of the settings' ranges (model/document.h), which a file holds too.
bool slider(const char* label, float& value, SettingRange range) {
  return ImGui::SliderFloat(label, &value, static_cast<float>(range.lo),
                            static_cast<float>(range.hi));
}

}  // namespace

bool renderPanel(SheetSettings& sheet, RenderSettings& render, ViewSettings& view,
                 const std::function<void()>& aboutUnderlay) {
  bool changed = false;
  if (ImGui::CollapsingHeader("Looks", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (const Look& look : kLooks) {
      if (ImGui::Button(look.label, ImVec2(-1, 0))) {
        applyLook(look, sheet, render);
        changed = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", look.description);
    }
  }
  if (ImGui::CollapsingHeader("Sheet", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= ImGui::ColorEdit3("Colour##sheet", &sheet.color.r);
    changed |= slider("Texture", sheet.texture, kUnitRange);
    if (!sheet.underlay.empty()) {
      ImGui::TextWrapped("Underlay: %s", sheet.underlay.c_str());
      changed |= slider("Underlay opacity", sheet.underlayOpacity, kUnitRange);
      if (aboutUnderlay) aboutUnderlay();
    }
  }
  if (ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen)) {
    // The light's direction as an angle around the sheet and a height above it.
    float azimuth = std::atan2(render.lightY, render.lightX) * 180.0f / 3.14159265f;
    const float flat = std::hypot(render.lightX, render.lightY);
    float elevation = std::atan2(render.lightZ, flat) * 180.0f / 3.14159265f;
    bool moved = ImGui::SliderFloat("Direction", &azimuth, -180.0f, 180.0f, "%.0f deg");
    moved |= ImGui::SliderFloat("Height", &elevation, static_cast<float>(kLightHeightRange.lo),
                                static_cast<float>(kLightHeightRange.hi), "%.0f deg");
    if (moved) {
      const float a = azimuth * 3.14159265f / 180.0f, e = elevation * 3.14159265f / 180.0f;
      render.lightX = std::cos(e) * std::cos(a);
      render.lightY = std::cos(e) * std::sin(a);
      render.lightZ = std::sin(e);
      changed = true;
    }
    changed |= slider("Highlight", render.specular, kHighlightRange);
    changed |= slider("Sky", render.sky, kSkyRange);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "How bright the sky or room the water mirrors is, times a white sheet's "
          "light:\n5, a bright sky over a shaded sheet (drops on a leaf); 1, a room; "
          "0, none.\nThe darker the sheet, the more the water shows it.");
    changed |= slider("Shadow", render.shadow, kUnitRange);
  }
  if (ImGui::CollapsingHeader("Water", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= ImGui::ColorEdit3("Tint", &render.tint.r);
    changed |= slider("Tint strength", render.tintStrength, kUnitRange);
    changed |= slider("Refraction", render.refraction, kRefractionRange);
    changed |= slider("Drop size", render.dropSize, kDropSizeRange);
  }
  if (ImGui::CollapsingHeader("Debug view")) {
    changed |= ImGui::Checkbox("Particles by region", &view.showParticles);
    if (view.showParticles) changed |= ImGui::Checkbox("Water under them", &view.showWater);
  }
  return changed;
}

}  // namespace wp
