#include "app/background_job.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace wp {

void BackgroundJob::start(std::string label, double expectedSeconds,
                          std::function<std::function<void()>()> work) {
  if (job_) return;
  job_ = Job{std::move(label), std::max(0.2, expectedSeconds), SDL_GetTicks64(),
             std::async(std::launch::async, std::move(work))};
}

void BackgroundJob::draw() {
  if (!job_) return;
  if (!ImGui::IsPopupOpen("Working")) ImGui::OpenPopup("Working");
  if (ImGui::BeginPopupModal("Working", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const double elapsed = static_cast<double>(SDL_GetTicks64() - job_->started) / 1000.0;
    ImGui::TextUnformatted((job_->label + "...").c_str());
    // The readers report no progress of their own: the bar follows the expected time.
    ImGui::ProgressBar(static_cast<float>(std::min(0.95, elapsed / job_->expectedSeconds)),
                       ImVec2(ImGui::GetFontSize() * 21, 0));
    const bool ready = job_->done.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    std::function<void()> finish;
    if (ready) {
      finish = job_->done.get();
      job_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    if (finish) finish();
  }
}

}  // namespace wp
