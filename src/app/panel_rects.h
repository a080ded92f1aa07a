// Where the panels were drawn this frame, which every panel notes and the canvas's input
// asks (a press over a panel is the panel's).
#pragma once

#include "sim/particles.h"

#include <imgui.h>

#include <vector>

namespace wp {

// Where the panels were drawn this frame: a press or a finger over one goes to the panel,
// not the canvas (ImGui 1.86 does not see fingers).
class PanelRects {
 public:
  void clear() { rects_.clear(); }
  // Notes the current ImGui window's rectangle (call it before its End). A click on a
  // folded panel's title also unfolds it.
  void note();
  bool contain(const Vec2& screenPoint) const;

 private:
  std::vector<ImVec4> rects_;  // x0, y0, x1, y1
};

}  // namespace wp
