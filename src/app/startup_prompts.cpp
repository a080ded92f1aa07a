#include "app/startup_prompts.h"

#include <imgui.h>

#include <filesystem>

namespace wp {
namespace fs = std::filesystem;

void StartupPrompts::find(const std::string& recoveryFolder, const std::string& lastFile) {
  orphans_ = findOrphanedRecoveries(recoveryFolder);
  std::error_code ec;
  offeredLast_ = !lastFile.empty() && fs::exists(lastFile, ec) ? lastFile : std::string();
}

void StartupPrompts::dropRecoveries() {
  for (const RecoveryInfo& orphan : orphans_) {
    std::error_code ignored;
    fs::remove(orphan.path, ignored);
  }
  orphans_.clear();
}

void StartupPrompts::draw(bool otherQuestion, const std::function<void(Answer)>& answered) {
  if (!orphans_.empty() && !otherQuestion && !ImGui::IsPopupOpen("Restore painting"))
    ImGui::OpenPopup("Restore painting");
  if (ImGui::BeginPopupModal("Restore painting", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string& from = orphans_.empty() ? std::string() : orphans_.front().path;
    ImGui::TextUnformatted("Waterpaint did not close properly last time.");
    ImGui::Text("Its painting was kept in %s.", from.c_str());
    ImGui::TextUnformatted("Restore it? (Discard deletes it.)");
    if (ImGui::Button("Restore")) answered(Answer::Restore);
    ImGui::SameLine();
    if (ImGui::Button("Discard")) answered(Answer::Discard);
    if (orphans_.empty()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  // After the question about a crashed painting, which comes first.
  if (!offeredLast_.empty() && orphans_.empty() && !otherQuestion &&
      !ImGui::IsPopupOpen("Welcome back"))
    ImGui::OpenPopup("Welcome back");
  if (ImGui::BeginPopupModal("Welcome back", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string name = fs::path(offeredLast_).filename().string();
    ImGui::Text("Last time you worked on %s.", name.c_str());
    ImGui::TextDisabled("%s", offeredLast_.c_str());
    if (ImGui::Button(("Open " + name + " (Enter)").c_str()) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)))
      answered(Answer::OpenLast);
    ImGui::SameLine();
    // Escape, as in every other question: the demo painting stays.
    if (ImGui::Button("Not now") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      answered(Answer::NotNow);
    if (offeredLast_.empty()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace wp
