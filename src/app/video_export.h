// File > Export time-lapse in the app: the painting's history replayed and encoded a few
// frames each UI frame (TimeLapse, src/replay/time_lapse.h), so that the window stays
// responsive, behind a progress bar with Cancel. Nothing is left on disk by a cancel or a
// failure (the video is written atomically).
#pragma once

#include "replay/time_lapse.h"

#include <memory>
#include <optional>
#include <string>

namespace wp {

class VideoExport {
 public:
  // `shading`: the window's choice of backend (AppOptions::shading), which every film is
  // drawn with, so that it shows the water as the window does.
  explicit VideoExport(ShadingChoice shading = ShadingChoice::Auto) : shading_(shading) {}
  // Starts the time-lapse of `document` (its pictures named from `folder`) into `file`.
  // False with the reason in `error` when it cannot start; one runs at a time.
  bool start(const Document& document, const std::string& folder, const std::string& file,
             const TimeLapseOptions& options, std::string& error);
  bool running() const { return video_ != nullptr; }
  void cancel();
  // The next frames, for at most about 40 ms. Once the export has ended, the message to
  // show (where the film is, or why it was not made); before that, nothing.
  std::optional<std::string> work();
  // Each frame while running: the progress bar; its Cancel (or Escape) cancels.
  void draw();

 private:
  std::unique_ptr<TimeLapse> video_;
  std::string path_;
  ShadingChoice shading_;
};

}  // namespace wp
