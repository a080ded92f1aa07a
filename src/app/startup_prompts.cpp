#include "app/startup_prompts.h"

#include "app/question.h"

#include <imgui.h>

#include <filesystem>

namespace wp {
namespace fs = std::filesystem;

void StartupPrompts::find(const std::string& lastFile) {
  orphans_ = findOrphanedRecoveries(recoveryFolder_);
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
  drawQuestion(
      "Restore painting", !otherQuestion, [this] { return !orphans_.empty(); },
      [&] {
        if (orphans_.empty()) return;  // answered elsewhere (App::answerRestore): it closes
        const std::string& from = orphans_.front().path;
        ImGui::TextUnformatted(
            "Waterpaint closed last time before its painting was saved (it crashed, or was "
            "told to quit by the system).");
        ImGui::Text("Its painting was kept in %s.", from.c_str());
        ImGui::TextUnformatted("Restore it? (Discard deletes it.)");
        if (ImGui::Button("Restore")) answered(Answer::Restore);
        ImGui::SameLine();
        if (ImGui::Button("Discard")) answered(Answer::Discard);
      });
  // After the question about a crashed painting, which comes first.
  drawQuestion(
      "Welcome back", !otherQuestion && orphans_.empty(), [this] { return !offeredLast_.empty(); },
      [&] {
        const std::string name = fs::path(offeredLast_).filename().string();
        ImGui::Text("Last time you worked on %s.", name.c_str());
        ImGui::TextDisabled("%s", offeredLast_.c_str());
        if (ImGui::Button(("Open " + name + " (Enter)").c_str()) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
          answered(Answer::OpenLast);
          return;
        }
        ImGui::SameLine();
        if (leaveAsItIsButton("Not now"))  // the demo painting stays
          answered(Answer::NotNow);
      });
}

}  // namespace wp
