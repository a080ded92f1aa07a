// The tool bar, along the top under the menu bar: the tools (Paint, Push, Erase, Dropper,
// Needle), the brush's ink (a colour well: a picker, clear water and the colours last
// painted with), play and pause, undo and redo, the brush's radius and flow, and its
// symmetry. Its icons are vector shapes drawn with ImGui's draw list: sharp at any UI
// scale, and no icon font to install. Every item's tooltip gives its shortcut.
#pragma once

#include "app/view.h"
#include "model/document.h"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace wp {

class PanelRects;

struct ToolBarState {
  bool playing = false;
  bool replaying = false;  // the painting waits: play, undo and redo are off
  std::size_t undoCount = 0, redoCount = 0;
  Canvas canvas;                 // for the symmetry's "Centre of the canvas"
  std::span<const Rgb> palette;  // the colours last painted with, the last first (inks.h)
};
enum class ToolButton { Paint, Push, Erase, Dropper, Needle, Ink, Play, Undo, Redo, Symmetry };
inline constexpr int kToolButtonCount = 10;
// Where the bar drew its items, for the tests (and the canvas's input: PanelRects).
struct ToolBarRects {
  std::array<ScreenRect, kToolButtonCount> buttons{};  // where each was drawn, by ToolButton
  // While the ink's pop-up is open: where its swatches were drawn (clear water first, then
  // the palette's colours in order), and the picker's saturation and value square.
  std::vector<ScreenRect> swatches;
  ScreenRect inkSquare;
  ScreenRect& button(ToolButton b) { return buttons[static_cast<int>(b)]; }
  const ScreenRect& button(ToolButton b) const { return buttons[static_cast<int>(b)]; }
};
struct ToolBarChoice {
  bool togglePlay = false, undo = false, redo = false;
  ToolBarRects drawn;
};

// Draws the bar at `top` (screen points), the window's `width` wide and `height` high;
// the tool, ink, radius and flow are edited in `brush` directly.
ToolBarChoice drawToolBar(BrushSettings& brush, const ToolBarState& state, float top, float width,
                          float height, PanelRects& rects);

}  // namespace wp
