// The app's look, in one place: a calm dark style of our own (the paper and the water are
// the subject, the panels stay quiet around them), a real UI font (DejaVu Sans, Debian's
// fonts-dejavu-core) and the scale of both for the display's DPI.
#pragma once

#include <SDL.h>
#include <imgui.h>

#include <optional>
#include <string>

namespace wp {

// What the UI is drawn at: `scale` screen points per design point (1 at 96 DPI, 2 on a
// 192 DPI display), and `pixels` framebuffer pixels per screen point (above 1 where the
// system scales windows itself: Wayland, macOS). Text is rasterised at scale * pixels, so
// that it stays sharp either way.
struct UiScale {
  float scale = 1;
  float pixels = 1;
};

// Points per design point on `display`: its DPI over 96 (the X11 and Windows convention),
// rounded to a quarter and kept within 1 to 4. Where SDL knows no DPI (an X server that
// reports no physical size), GDK_SCALE, as GNOME sets it for HiDPI screens; else 1.
float displayScale(int display);
// The scale for `window`: displayScale, or 1 where the system scales points to pixels
// itself; `override` (waterpaint --ui-scale) wins.
UiScale uiScaleFor(SDL_Window* window, std::optional<float> override);

// Sets the style and loads the fonts for `scale` into the current ImGui context. Returns
// the font file used, or empty when none of the known paths has DejaVu Sans (ImGui's own
// font is used then, scaled: smaller and blurrier, but everything works).
std::string applyTheme(const UiScale& scale);

// The colours of the tool bar's icons, drawn by the app itself.
namespace theme {
inline constexpr ImU32 kIcon = IM_COL32(222, 226, 230, 255);
inline constexpr ImU32 kIconDim = IM_COL32(140, 146, 152, 255);
// Sizes in design points (times UiScale::scale on screen).
inline constexpr float kFontSize = 15;       // the UI text: a desktop app's
inline constexpr float kPanelWidth = 360;    // a docked column's width, by default
inline constexpr float kLabelWidth = 12.5f;  // room for a field's label in a panel, in ems
inline constexpr float kToolButton = 30;     // a tool bar button, square
inline constexpr float kToolBarPadding = 5;  // above and below the buttons
}  // namespace theme

}  // namespace wp
