#include "app/tool_bar.h"

#include "app/inks.h"
#include "app/panels.h"
#include "app/shortcuts.h"
#include "app/theme.h"
#include "model/ink.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace wp {
namespace {

constexpr float kPiF = static_cast<float>(kPi);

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
  d->PathArcTo(centre, r, -kPiF * 0.22f, kPiF * 1.22f, 20);
  d->PathFillConvex(col);
}

void pushIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  // The method's brush: water parted to the rim, so a ring with four arrows outwards.
  d->AddCircle(c, s * 0.16f, col, 20, s * 0.06f);
  for (int i = 0; i < 4; ++i) {
    const float a = kPiF * 0.25f + kPiF * 0.5f * static_cast<float>(i);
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

void dropperIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  // A pipette, tilted, and the drop at its tip.
  const ImVec2 tip(c.x - s * 0.2f, c.y + s * 0.2f), top(c.x + s * 0.28f, c.y - s * 0.28f);
  d->AddLine(tip, top, col, s * 0.1f);
  d->AddCircleFilled(ImVec2(c.x + s * 0.3f, c.y - s * 0.3f), s * 0.1f, col);
  d->AddCircleFilled(ImVec2(tip.x - s * 0.06f, tip.y + s * 0.12f), s * 0.09f, col);
}

void needleIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  // A needle drawing a curl of water out of a drop.
  d->AddCircleFilled(ImVec2(c.x - s * 0.2f, c.y + s * 0.18f), s * 0.14f, col);
  d->PathArcTo(ImVec2(c.x + s * 0.02f, c.y + s * 0.02f), s * 0.2f, kPiF * 0.75f, kPiF * 1.9f, 12);
  d->PathStroke(col, 0, s * 0.07f);
  d->AddLine(ImVec2(c.x + s * 0.2f, c.y - s * 0.05f), ImVec2(c.x + s * 0.38f, c.y - s * 0.38f), col,
             s * 0.05f);
}

void symmetryIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col) {
  // Six petals round a centre.
  for (int k = 0; k < 6; ++k) {
    const float a = kPiF * 2 * static_cast<float>(k) / 6;
    d->AddCircleFilled(ImVec2(c.x + std::cos(a) * s * 0.24f, c.y + std::sin(a) * s * 0.24f),
                       s * 0.08f, col);
  }
  d->AddCircle(c, s * 0.08f, col, 12, s * 0.04f);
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
  d->PathArcTo(centre, r, dir < 0 ? kPiF * 0.25f : kPiF * 0.75f, dir < 0 ? -kPiF : kPiF * 2.0f, 20);
  d->PathStroke(col, 0, s * 0.07f);
  const ImVec2 end(centre.x + dir * r, centre.y);
  const float h = s * 0.13f;
  d->AddTriangleFilled(ImVec2(end.x - h, end.y - h * 0.2f), ImVec2(end.x + h, end.y - h * 0.2f),
                       ImVec2(end.x, end.y + h * 0.9f), col);
}

// "Undo (Ctrl+Z)": a tooltip with the keys of its command (shortcuts.h).
std::string withKeys(const char* what, KeyCommand command) {
  return std::string(what) + " (" + keysOf(command) + ")";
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

ImU32 colourU32(const Rgb& c) {
  return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, 1.0f));
}

// The colour well's icon: a disc of the ink; clear water, a ring with a drop in it.
void inkIcon(ImDrawList* d, ImVec2 c, float s, ImU32 col, const Rgb& ink) {
  const float r = s * 0.32f;
  if (ink == kClearWater) {
    d->AddCircle(c, r, col, 24, s * 0.05f);
    dropIcon(d, c, s * 0.55f, col);
    return;
  }
  d->AddCircleFilled(c, r, colourU32(ink), 24);
  d->AddCircle(c, r, col, 24, s * 0.05f);
}

// "#3366CC", or "clear water".
std::string inkName(const Rgb& ink) {
  return ink == kClearWater ? std::string("clear water") : hexColour(ink);
}

// A swatch of the ink's pop-up: true when clicked; ringed when it is the brush's colour.
bool swatch(const char* id, const Rgb& colour, bool chosen, float side, ScreenRect& rect) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const bool clicked = ImGui::ColorButton(
      id, ImVec4(colour.r, colour.g, colour.b, 1.0f),
      ImGuiColorEditFlags_NoAlpha | ImGuiColorEditFlags_NoTooltip, ImVec2(side, side));
  rect = ScreenRect{at.x, at.y, at.x + side, at.y + side};
  ImDrawList* d = ImGui::GetWindowDrawList();
  if (colour == kClearWater)  // white would not say "no pigment": a drop's outline on it
    dropIcon(d, ImVec2(at.x + side * 0.5f, at.y + side * 0.5f), side * 0.8f,
             IM_COL32(120, 150, 180, 255));
  if (chosen)
    d->AddRect(ImVec2(at.x - 2, at.y - 2), ImVec2(at.x + side + 2, at.y + side + 2),
               ImGui::GetColorU32(ImGuiCol_CheckMark), 3.0f, 0, 2.0f);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", inkName(colour).c_str());
  return clicked;
}

// A pop-up opened by a tool bar button opens under it, not over it where the pointer is.
void belowButton(const ScreenRect& button) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(button.x0),
                                 static_cast<float>(button.y1) + ImGui::GetStyle().ItemSpacing.y),
                          ImGuiCond_Appearing);
}

// The ink's pop-up: the picker, clear water and the palette.
void inkPopup(BrushSettings& brush, const ToolBarState& state, ToolBarRects& drawn,
              PanelRects& rects) {
  belowButton(drawn.button(ToolButton::Ink));
  if (!ImGui::BeginPopup("ink")) return;
  const float em = ImGui::GetFontSize();
  ImGui::TextUnformatted("The colour Paint and the Dropper lay");
  float rgb[3] = {brush.ink.r, brush.ink.g, brush.ink.b};
  const float width = em * 14;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::SetNextItemWidth(width);
  if (ImGui::ColorPicker3("##ink", rgb,
                          ImGuiColorEditFlags_PickerHueBar | ImGuiColorEditFlags_DisplayRGB |
                              ImGuiColorEditFlags_DisplayHex | ImGuiColorEditFlags_NoSidePreview))
    brush.ink = Rgb{std::clamp(rgb[0], 0.0f, 1.0f), std::clamp(rgb[1], 0.0f, 1.0f),
                    std::clamp(rgb[2], 0.0f, 1.0f)};
  // ImGui's square: the width less the hue bar (a frame's height) and the gap before it.
  const float bar = ImGui::GetFrameHeight();
  const float square = std::max(bar, width - (bar + ImGui::GetStyle().ItemInnerSpacing.x));
  drawn.inkSquare = ScreenRect{at.x, at.y, at.x + square, at.y + square};
  ImGui::Spacing();
  const float side = em * 1.5f;
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("clear water");
  ImGui::SameLine();
  drawn.swatches.emplace_back();
  if (swatch("##clear", kClearWater, brush.ink == kClearWater, side, drawn.swatches.back()))
    brush.ink = kClearWater;
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(state.palette.empty() ? "used: none yet" : "used");
  for (std::size_t i = 0; i < state.palette.size(); ++i) {
    ImGui::SameLine();
    const Rgb colour = state.palette[i];
    const std::string id = "##used" + std::to_string(i);
    drawn.swatches.emplace_back();
    if (swatch(id.c_str(), colour, brush.ink == colour, side, drawn.swatches.back()))
      brush.ink = colour;
  }
  ImGui::TextDisabled("Pick from the water: Alt+click, or %s", keysOf(KeyCommand::PickInk));
  // Closed by Escape, it takes no press from the canvas in the next frame's events.
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    ImGui::CloseCurrentPopup();
  else
    rects.note();
  ImGui::EndPopup();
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

// The tools, one button each; the one in use drawn in the accent.
void toolButtons(BrushSettings& brush, ToolBarRects& drawn) {
  struct ToolItem {
    ToolButton button;
    Tool tool;
    KeyCommand key;
    const char* id;
    Icon icon;
    const char* name;
    const char* does;
  };
  const ToolItem tools[] = {
      {ToolButton::Paint, Tool::Paint, KeyCommand::Paint, "paint", dropIcon, "Paint",
       "lays water along the stroke"},
      {ToolButton::Push, Tool::Push, KeyCommand::Push, "push", pushIcon, "Push",
       "the method's brush, which parts the water to its rim"},
      {ToolButton::Erase, Tool::Erase, KeyCommand::Erase, "erase", eraseIcon, "Erase",
       "takes the water away"},
      {ToolButton::Dropper, Tool::Dropper, KeyCommand::Dropper, "dropper", dropperIcon, "Dropper",
       "sets down one drop, larger the longer you hold (up to the radius)"},
      {ToolButton::Needle, Tool::Needle, KeyCommand::Needle, "needle", needleIcon, "Needle",
       "draws a line of drops out of a drop, a line, a petal or a curl"},
  };
  for (const ToolItem& t : tools) {
    const std::string tip = std::string(t.name) + " (" + keysOf(t.key) + "): " + t.does;
    if (iconButton(t.id, t.icon, tip.c_str(), drawn.button(t.button), brush.tool == t.tool))
      brush.tool = t.tool;
  }
}

// The ink: a well of the brush's colour, which opens the picker and the palette.
void inkButton(BrushSettings& brush, const ToolBarState& state, ToolBarRects& drawn,
               PanelRects& rects) {
  const Rgb ink = brush.ink;
  const std::string inkTip = "Ink: " + inkName(ink) +
                             ", the colour Paint and the Dropper lay. Click to choose one; "
                             "Alt+click or " +
                             keysOf(KeyCommand::PickInk) + " picks it from the water";
  if (iconButton(
          "ink", [ink](ImDrawList* d, ImVec2 c, float s, ImU32 col) { inkIcon(d, c, s, col, ink); },
          inkTip.c_str(), drawn.button(ToolButton::Ink)))
    ImGui::OpenPopup("ink");
  inkPopup(brush, state, drawn, rects);
}

// Play and pause, undo and redo: off while the painting waits for the replay.
void historyButtons(const ToolBarState& state, ToolBarChoice& choice) {
  const bool live = !state.replaying;
  if (iconButton(
          "play", state.playing ? Icon(pauseIcon) : Icon(playIcon),
          withKeys(state.playing ? "Pause the water" : "Let the water flow", KeyCommand::PlayPause)
              .c_str(),
          choice.drawn.button(ToolButton::Play), false, live))
    choice.togglePlay = true;
  const Icon undo = [](ImDrawList* d, ImVec2 c, float s, ImU32 col) { turnIcon(d, c, s, col, -1); };
  const Icon redo = [](ImDrawList* d, ImVec2 c, float s, ImU32 col) { turnIcon(d, c, s, col, 1); };
  if (iconButton("undo", undo, withKeys("Undo", KeyCommand::Undo).c_str(),
                 choice.drawn.button(ToolButton::Undo), false, live && state.undoCount > 0))
    choice.undo = true;
  if (iconButton("redo", redo, withKeys("Redo", KeyCommand::Redo).c_str(),
                 choice.drawn.button(ToolButton::Redo), false, live && state.redoCount > 0))
    choice.redo = true;
}

// The brush's radius and flow, and for the tools that lay water, the beaded line.
void brushSliders(BrushSettings& brush) {
  const float em = ImGui::GetFontSize();
  double radius = brush.radius;
  if (slider(
          "radius", "##radius", &radius, &kMinBrushRadius, &kMaxBrushRadius, "%.1f", em * 9,
          (std::string("The brush's radius in canvas units (") + keysOf(KeyCommand::SmallerBrush) +
           " and " + keysOf(KeyCommand::LargerBrush) + " or the wheel change it; Ctrl+wheel zooms)")
              .c_str()))
    brush.radius = radius;
  slider("flow", "##flow", &brush.flow, &kMinBrushFlow, &kMaxBrushFlow, "%.2f", em * 7,
         "How much water Paint lays along a stroke");
  if (brush.tool != Tool::Paint && brush.tool != Tool::Dropper) return;
  // The beaded line: the dotted lines of water-drop art.
  bool beads = brush.beadSpacing > 0;
  const float y = ImGui::GetCursorPosY();
  ImGui::SetCursorPosY(y + (buttonSide() - ImGui::GetFrameHeight()) * 0.5f);
  if (ImGui::Checkbox("beads", &beads)) brush.beadSpacing = beads ? brush.radius * 3 : 0;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A beaded line: drops of the brush's size at even spacing along the stroke");
  ImGui::SameLine();
  ImGui::SetCursorPosY(y);
  if (beads) {
    slider("apart", "##apart", &brush.beadSpacing, &kBeadSpacingRange.lo, &kBeadSpacingRange.hi,
           "%.0f", em * 6, "How far apart the beads are, in canvas units");
  }
}

// The symmetry's pop-up: off, mirror (about which lines) or radial (how many folds), and
// the centre.
void symmetryPopup(Symmetry& sym, const Canvas& canvas, PanelRects& rects) {
  if (!ImGui::BeginPopup("symmetry")) return;
  const float em = ImGui::GetFontSize();
  int kind = static_cast<int>(sym.kind);
  ImGui::RadioButton("off", &kind, 0);
  ImGui::SameLine();
  ImGui::RadioButton("mirror", &kind, 1);
  ImGui::SameLine();
  ImGui::RadioButton("radial", &kind, 2);
  sym.kind = static_cast<Symmetry::Kind>(kind);
  ImGui::SetNextItemWidth(em * 10);
  if (sym.kind == Symmetry::Kind::Mirror) {
    int axes = static_cast<int>(sym.axes);
    const char* names[] = {"vertical line", "horizontal line", "both lines"};
    if (ImGui::Combo("about", &axes, names, 3)) sym.axes = static_cast<Symmetry::Axes>(axes);
  } else if (sym.kind == Symmetry::Kind::Radial) {
    ImGui::SliderInt("folds", &sym.folds, kMinSymmetryFolds, kMaxSymmetryFolds);
    ImGui::Checkbox("mirrored too", &sym.mirror);
  }
  if (sym.kind != Symmetry::Kind::None) {
    float c[2] = {static_cast<float>(sym.center.x()), static_cast<float>(sym.center.y())};
    ImGui::SetNextItemWidth(em * 10);
    if (ImGui::DragFloat2("centre", c, 1.0f)) sym.center = Vec2(c[0], c[1]);
    if (ImGui::Button("Centre of the canvas"))
      sym.center = Vec2(canvas.width * 0.5, canvas.height * 0.5);
  }
  rects.note();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void symmetryButton(Symmetry& sym, const Canvas& canvas, ToolBarRects& drawn, PanelRects& rects) {
  if (iconButton("symmetry", symmetryIcon,
                 "Symmetry: every tool at mirror images or rotations about a centre",
                 drawn.button(ToolButton::Symmetry), sym.kind != Symmetry::Kind::None))
    ImGui::OpenPopup("symmetry");
  belowButton(drawn.button(ToolButton::Symmetry));
  symmetryPopup(sym, canvas, rects);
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
    toolButtons(brush, choice.drawn);
    inkButton(brush, state, choice.drawn, rects);
    gap();
    historyButtons(state, choice);
    gap();
    brushSliders(brush);
    gap();
    symmetryButton(brush.symmetry, state.canvas, choice.drawn, rects);
  }
  rects.note();
  ImGui::End();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar(3);
  return choice;
}

}  // namespace wp
