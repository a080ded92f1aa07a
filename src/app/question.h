// A question in a modal window of its own, 36 ems wide, its text wrapped: opened while
// asking() says so (when `mayOpen`: no other question is up), `body` draws its text and its
// buttons, and an answer (asking() false after it) closes it. Every question the app asks
// is drawn so.
#pragma once

#include <imgui.h>

namespace wp {

template <class Asking, class Body>
void drawQuestion(const char* title, bool mayOpen, Asking asking, Body body) {
  if (mayOpen && asking() && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 36, 0), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr)) return;
  ImGui::PushTextWrapPos(0.0f);
  body();
  ImGui::PopTextWrapPos();
  if (!asking()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// A question's last button, the one that leaves things as they are: true when it is clicked
// or Escape is pressed (FramePacer::takeEvents makes sure ImGui sees a quick press), as Escape
// cancels the file browser.
inline bool leaveAsItIsButton(const char* label) {
  return ImGui::Button(label) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
}

}  // namespace wp
