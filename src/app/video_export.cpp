#include "app/video_export.h"

#include <SDL.h>
#include <imgui.h>

namespace wp {

bool VideoExport::start(const Document& document, const std::string& folder,
                        const std::string& file, const TimeLapseOptions& options,
                        std::string& error) {
  if (video_) {
    error = "a time-lapse is being exported already";
    return false;
  }
  TimeLapseOptions drawn = options;
  drawn.shading = shading_;  // drawn as the window draws
  auto video = std::make_unique<TimeLapse>();
  if (!video->open(document, folder, file, drawn, error)) return false;
  video_ = std::move(video);
  path_ = file;
  return true;
}

void VideoExport::cancel() {
  if (!video_) return;
  video_->cancel();
  video_.reset();
}

std::optional<std::string> VideoExport::work() {
  if (!video_) return std::nullopt;
  const Uint64 start = SDL_GetTicks64();
  std::string error;
  while (!video_->done() && SDL_GetTicks64() - start < 40) {
    if (!video_->next(error)) {
      cancel();
      return "The time-lapse was not exported. " + error;
    }
  }
  if (!video_->done()) return std::nullopt;
  const std::uint64_t frames = video_->framesDone();
  const bool ok = video_->finish(error);
  video_.reset();
  if (!ok) return "The time-lapse was not exported. " + error;
  return "The time-lapse is in " + path_ + " (" + std::to_string(frames) + " frames).";
}

void VideoExport::draw() {
  if (!video_) return;
  if (!ImGui::IsPopupOpen("Exporting")) ImGui::OpenPopup("Exporting");
  if (ImGui::BeginPopupModal("Exporting", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const auto total = video_->schedule().frames();
    const auto done = video_->framesDone();
    ImGui::Text("The time-lapse, frame %llu of %llu", static_cast<unsigned long long>(done),
                static_cast<unsigned long long>(total));
    ImGui::ProgressBar(static_cast<float>(done) / static_cast<float>(total),
                       ImVec2(ImGui::GetFontSize() * 21, 0));
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      cancel();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace wp
