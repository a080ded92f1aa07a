// A painting's time-lapse: its history replayed (replay.h), each frame drawn by the
// droplet renderer into an offscreen target in the current GL context (as `render` and
// Export PNG draw), and encoded (video/video_writer.h). Frame by frame, so that the app
// can show a progress bar and stay responsive, and cancel; the command line just loops.
#pragma once

#include "model/document.h"
#include "render/render_image.h"
#include "render/water_renderer.h"
#include "replay/replay.h"
#include "sim/history.h"
#include "video/video_writer.h"

#include <cstdint>
#include <memory>
#include <string>

namespace wp {

// Speed 1 is the pace the app paints at by default: 20 ticks (steps or paused edits) a
// second. The app's speed is not recorded, so this is what "as painted" means.
inline constexpr double kReplayTicksPerSecond = 20;

struct TimeLapseOptions {
  double fps = 30;
  double speed = 4;           // times kReplayTicksPerSecond: a time-lapse
  int width = 0, height = 0;  // 0: from the canvas (as `render` sizes its image)
  double holdSeconds = 1;     // the finished painting stays on screen this long at the end
  ShadingChoice shading = ShadingChoice::Auto;  // the renderer's backend (chooseShading)
  unsigned threads = 1;                         // the stepper's (makeStepper)
};

// Which tick each frame shows: frame 0 the start, then one every `ticksPerFrame`, the last
// showing the end; then the hold frames, which show the end too.
struct FrameSchedule {
  std::uint64_t totalTicks = 0;
  double ticksPerFrame = 1;
  std::uint64_t replayFrames = 1;  // frames that show the replay, the start and end included
  std::uint64_t holdFrames = 0;

  FrameSchedule(std::uint64_t ticks, const TimeLapseOptions& options);
  std::uint64_t frames() const { return replayFrames + holdFrames; }
  std::uint64_t tickOf(std::uint64_t frame) const;
};

class TimeLapse {
 public:
  // Starts the video of `doc`'s history at `path`. `folder` is where the painting's file is
  // (for its underlay). False with the reason when the options or the file will not do;
  // nothing is created then.
  bool open(const Document& doc, const std::string& folder, const std::string& path,
            const TimeLapseOptions& options, std::string& error);
  // Replays up to the next frame, draws and encodes it. False when the video has failed
  // (`error` says why; nothing is left behind) or has no frames left.
  bool next(std::string& error);
  bool done() const;
  // Writes the video's end and puts the file in place.
  bool finish(std::string& error);
  void cancel();

  std::uint64_t framesDone() const { return frame_; }
  const FrameSchedule& schedule() const { return *schedule_; }
  std::uint64_t steps() const;  // steps replayed so far
  // The backend that draws the frames (after open; Cpu before).
  Shading shading() const { return renderer_ ? renderer_->shading() : Shading::Cpu; }

 private:
  PaintingHistory history_;
  Document shown_;  // the document's settings, with no history and no water: the replay's is drawn
  std::unique_ptr<Replay> replay_;
  std::unique_ptr<FrameSchedule> schedule_;
  std::unique_ptr<WaterRenderer> renderer_;
  RenderTarget target_;
  VideoWriter writer_;
  int width_ = 0, height_ = 0;
  std::uint64_t frame_ = 0;
  std::uint64_t drawnTick_ = 0;  // the tick the target shows
};

}  // namespace wp
