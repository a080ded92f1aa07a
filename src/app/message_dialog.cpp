#include "app/message_dialog.h"

#include <imgui.h>

namespace wp {

void MessageDialog::show(const std::string& text, bool offerSaveAs) {
  text_ = text;
  opened_ = false;
  offersSaveAs_ = offerSaveAs;
}

bool MessageDialog::answer(bool saveAs) {
  const bool offered = offersSaveAs();
  text_.clear();
  return saveAs && offered;
}

void MessageDialog::draw(const std::function<void(bool saveAs)>& answered) {
  if (!text_.empty() && !opened_) {
    ImGui::OpenPopup("Waterpaint");
    opened_ = true;
  }
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 36, 0), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Waterpaint", nullptr)) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(text_.c_str());
    ImGui::PopTextWrapPos();
    if (offersSaveAs_ && ImGui::Button("Save As... (Ctrl+Shift+S)")) answered(true);
    if (offersSaveAs_) ImGui::SameLine();
    if (ImGui::Button("OK")) answered(false);
    if (text_.empty()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace wp
