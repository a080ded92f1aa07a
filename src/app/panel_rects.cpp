#include "app/panel_rects.h"

namespace wp {

void PanelRects::note() {
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  rects_.push_back(ImVec4(p.x, p.y, p.x + s.x, p.y + s.y));
  // A click on a folded panel's title unfolds it (ImGui unfolds only on its arrow or a
  // double click, which a newcomer does not find); a drag still moves it.
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsWindowCollapsed() && ImGui::IsWindowHovered() &&
      ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < 9.0f)
    ImGui::SetWindowCollapsed(false);
}

bool PanelRects::contain(const Vec2& p) const {
  for (const ImVec4& r : rects_) {
    if (p.x() >= r.x && p.x() < r.z && p.y() >= r.y && p.y() < r.w) return true;
  }
  return false;
}

}  // namespace wp
