#include "app/tool_bar.h"

#include "app/panels.h"
#include "app/theme.h"

#include <imgui.h>

#include <cmath>
#include <functional>

namespace wp {
namespace {

constexpr float kPi = 3.14159265f;

// A button's side on screen: the theme's, scaled as the font is.
float buttonSide() {
  return theme::kToolButton * ImGui::GetFontSize() / theme::kFontSize;
}

// Each icon is drawn into a square of side `s` centred on `c`, in `col`.
using Icon = std::function<void(ImDrawList*, ImVec2 c, float s, ImU32 col)>;

void dropIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  // A drop: a round bottom and a point on top.
  const float r = s * 0.26f;
  const ImVec2 centre(c.x, c.y + s * 0.1f);
  d->PathLineTo(ImVec2(c.x, c.y - s * 0.36f));
  d->PathArcTo(centre, r, -kPi * 0.22f, kPi * 1.22f, 20);
  d->PathFillConvex(col);
}

void pushIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  // The method's brush: water parted to the rim, so a ring with four arrows outwards.
  d->AddCircle(c, s * 0.16f, col, 20, s * 0.06f);
  for (int i = 0; i < 4; ++i) {
    const float a = kPi * 0.25f + kPi * 0.5f * static_cast<float>(i);
    const ImVec2 u(std::cos(a), std::sin(a)), v(-u.y, u.x);
    const float tip = s * 0.44f, base = s * 0.27f, half = s * 0.09f;
    d->AddTriangleFilled(ImVec2(c.x + u.x * tip, c.y + u.y * tip),
                         ImVec2(c.x + u.x * base + v.x * half, c.y + u.y * base + v.y * half),
                         ImVec2(c.x + u.x * base - v.x * half, c.y + u.y * base - v.y * half), col);
  }
}

void eraseIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  // An eraser, tilted: its tip filled, its body outlined.
  const ImVec2 u(0.7071f, -0.7071f), v(0.7071f, 0.7071f);
  auto at = [&](float a, float b) {
    return ImVec2(c.x + (u.x * a + v.x * b) * s, c.y + (u.y * a + v.y * b) * s);
  };
  const float len = 0.36f, half = 0.15f;
  d->AddQuadFilled(at(-len, -half), at(0, -half), at(0, half), at(-len, half), col);
  d->AddQuad(at(0, -half), at(len, -half), at(len, half), at(0, half), col, s * 0.06f);
}

void playIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  d->AddTriangleFilled(ImVec2(c.x - s * 0.18f, c.y - s * 0.26f), ImVec2(c.x + s * 0.26f, c.y),
                       ImVec2(c.x - s * 0.18f, c.y + s * 0.26f), col);
}

void pauseIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  for (float x : {-0.2f, 0.07f})
    d->AddRectFilled(ImVec2(c.x + x * s, c.y - s * 0.24f),
                     ImVec2(c.x + (x + 0.13f) * s, c.y + s * 0.24f), col, s * 0.03f);
}

// Undo (`dir` -1) and redo (+1): an arc over the top, its arrowhead pointing down at its end.
void turnIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col, float dir) {
  const float r = s * 0.22f;
  const ImVec2 centre(c.x, c.y + s * 0.06f);
  d->PathArcTo(centre, r, dir < 0 ? kPi * 0.25f : kPi * 0.75f, dir < 0 ? -kPi : kPi * 2.0f, 20);
  d->PathStroke(col, 0, s * 0.07f);
  const ImVec2 end(centre.x + dir * r, centre.y);
  const float h = s * 0.13f;
  d->AddTriangleFilled(ImVec2(end.x - h, end.y - h * 0.2f), ImVec2(end.x + h, end.y - h * 0.2f),
                       ImVec2(end.x, end.y + h * 0.9f), col);
}

// A square button with an icon: true when clicked. `selected`: drawn in the accent, as the
// tool in use.
bool iconButton(const char* id, const Icon& icon, const char* tooltip, ScreenRect& rect,
                bool selected = false, bool enabled = true) {
  const float side = buttonSide();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::BeginDisabled(!enabled);
  const bool clicked = ImGui::InvisibleButton(id, ImVec2(side, side));
  ImGui::EndDisabled();
  const bool hovered = ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled);
  rect = ScreenRect{at.x, at.y, at.x + side, at.y + side};
  ImDrawList* d = ImGui::GetWindowDrawList();
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImU32 bg = selected             ? ImGui::GetColorU32(ImGuiCol_ButtonActive)
                   : hovered && enabled ? ImGui::GetColorU32(ImGuiCol_ButtonHovered)
                                        : 0;
  if (bg) d->AddRectFilled(at, ImVec2(at.x + side, at.y + side), bg, style.FrameRounding);
  icon(d, ImVec2(at.x + side * 0.5f, at.y + side * 0.5f), side,
       enabled ? theme::kIcon : theme::kIconDim);
  if (hovered) ImGui::SetTooltip("%s", tooltip);
  ImGui::SameLine();
  return clicked && enabled;
}

void gap() {
  ImGui::SameLine(0, ImGui::GetStyle().ItemSpacing.x * 2);
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float h = buttonSide();
  ImGui::GetWindowDrawList()->AddLine(ImVec2(at.x, at.y + h * 0.15f),
                                      ImVec2(at.x, at.y + h * 0.85f),
                                      ImGui::GetColorU32(ImGuiCol_Separator));
  ImGui::Dummy(ImVec2(1, h));
  ImGui::SameLine(0, ImGui::GetStyle().ItemSpacing.x * 2);
}

// A labelled slider, centred on the buttons' line.
bool slider(const char* label, const char* id, double* value, const double* lo, const double* hi,
            const char* format, float width, const char* tooltip) {
  const float side = buttonSide();
  const float y = ImGui::GetCursorPosY();
  ImGui::SetCursorPosY(y + (side - ImGui::GetFrameHeight()) * 0.5f);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(label);
  ImGui::SameLine();
  ImGui::SetCursorPosY(y + (side - ImGui::GetFrameHeight()) * 0.5f);
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::SliderScalar(id, ImGuiDataType_Double, value, lo, hi, format,
                                           ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  ImGui::SameLine();
  ImGui::SetCursorPosY(y);
  return changed;
}

}  // namespace

ToolBarChoice drawToolBar(BrushSettings& brush, const ToolBarState& state, float top, float width,
                          float height, PanelRects& rects) {
  ToolBarChoice choice;
  ImGui::SetNextWindowPos(ImVec2(0, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing;
  const float pad = (height - buttonSide()) * 0.5f;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(pad * 2, pad));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyleColorVec4(ImGuiCol_MenuBarBg));
  if (ImGui::Begin("Tools", nullptr, flags)) {
    auto rect = [&](ToolButton b) -> ScreenRect& { return choice.buttons[static_cast<int>(b)]; };
    struct Tool {
      ToolButton button;
      BrushMode mode;
      const char* id;
      Icon icon;
      const char* tooltip;
    };
    const Tool tools[] = {
        {ToolButton::Paint, BrushMode::Paint, "paint", dropIcon,
         "Paint (1): lays water along the stroke"},
        {ToolButton::Push, BrushMode::Push, "push", pushIcon,
         "Push (2): the method's brush, which parts the water to its rim"},
        {ToolButton::Erase, BrushMode::Erase, "erase", eraseIcon,
         "Erase (3): takes the water away"},
    };
    for (const Tool& t : tools) {
      if (iconButton(t.id, t.icon, t.tooltip, rect(t.button), brush.tool == t.mode))
        brush.tool = t.mode;
    }
    gap();
    const bool live = !state.replaying;
    if (iconButton("play", state.playing ? Icon(pauseIcon) : Icon(playIcon),
                   state.playing ? "Pause the water (Space)" : "Let the water flow (Space)",
                   rect(ToolButton::Play), false, live))
      choice.togglePlay = true;
    const Icon undo = [](ImDrawList* d, ImVec2 c, float s, ImU32 col) {
      turnIcon(d, c, s, col, -1);
    };
    const Icon redo = [](ImDrawList* d, ImVec2 c, float s, ImU32 col) {
      turnIcon(d, c, s, col, 1);
    };
    if (iconButton("undo", undo, "Undo (Ctrl+Z)", rect(ToolButton::Undo), false,
                   live && state.undoCount > 0))
      choice.undo = true;
    if (iconButton("redo", redo, "Redo (Ctrl+Shift+Z or Ctrl+Y)", rect(ToolButton::Redo), false,
                   live && state.redoCount > 0))
      choice.redo = true;
    gap();
    const float em = ImGui::GetFontSize();
    double radius = brush.radius;
    if (slider("radius", "##radius", &radius, &kMinBrushRadius, &kMaxBrushRadius, "%.1f", em * 9,
               "The brush's radius in canvas units ([ and ] change it; Ctrl+wheel zooms)"))
      brush.radius = radius;
    slider("flow", "##flow", &brush.flow, &kMinBrushFlow, &kMaxBrushFlow, "%.2f", em * 7,
           "How much water Paint lays along a stroke");
  }
  rects.note();
  ImGui::End();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar(3);
  return choice;
}

}  // namespace wp
