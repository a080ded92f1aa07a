#include "replay/time_lapse.h"

#include "render/gl.h"

#include <algorithm>
#include <cmath>

namespace wp {

FrameSchedule::FrameSchedule(std::uint64_t ticks, const TimeLapseOptions& options)
    : totalTicks(ticks), ticksPerFrame(kReplayTicksPerSecond * options.speed / options.fps) {
  replayFrames =
      1 + static_cast<std::uint64_t>(std::ceil(static_cast<double>(ticks) / ticksPerFrame));
  holdFrames = static_cast<std::uint64_t>(std::lround(options.holdSeconds * options.fps));
}

std::uint64_t FrameSchedule::tickOf(std::uint64_t frame) const {
  if (frame + 1 >= replayFrames) return totalTicks;
  const double t = std::ceil(static_cast<double>(frame) * ticksPerFrame);
  return std::min(totalTicks, static_cast<std::uint64_t>(t));
}

bool TimeLapse::open(const Document& doc, const std::string& folder, const std::string& path,
                     const TimeLapseOptions& options, std::string& error) {
  if (!(options.fps > 0 && options.fps <= kMaxVideoFps)) {
    error = "the frame rate must be above 0 and at most " + std::to_string(int(kMaxVideoFps));
    return false;
  }
  if (!(options.speed > 0 && options.speed <= 10000)) {
    error = "the speed must be above 0 and at most 10000";
    return false;
  }
  if (!(options.holdSeconds >= 0 && options.holdSeconds <= 60)) {
    error = "the hold at the end must be 0 to 60 seconds";
    return false;
  }
  history_ = historyOf(doc);
  if (const std::string problem = checkHistory(history_); !problem.empty()) {
    error = "the history cannot be replayed: " + problem;
    return false;
  }
  const Canvas& c = doc.painting.canvas;
  width_ = options.width > 0 ? options.width : c.width;
  height_ = options.height > 0 ? options.height : c.height;
  if (options.width > 0 && options.height <= 0) {
    height_ =
        static_cast<int>(std::lround(static_cast<double>(options.width) * c.height / c.width));
  } else if (options.height > 0 && options.width <= 0) {
    width_ =
        static_cast<int>(std::lround(static_cast<double>(options.height) * c.width / c.height));
  }
  // An MP4 needs even sides: a size taken from the canvas is rounded down to them. A size
  // given outright is the user's, and the writer says if it will not do.
  if (videoFormatOf(path) == VideoFormat::Mp4) {
    if (options.width <= 0) width_ = std::max(2, width_ & ~1);
    if (options.height <= 0) height_ = std::max(2, height_ & ~1);
  }
  if (width_ > kMaxRenderSide || height_ > kMaxRenderSide) {
    error = "a frame would be " + std::to_string(width_) + "x" + std::to_string(height_) +
            "; each side must be at most " + std::to_string(kMaxRenderSide);
    return false;
  }
  renderer_ = std::make_unique<WaterRenderer>(loadShaderSources(), options.shading);
  renderer_->setDocumentFolder(folder);
  if (!target_.create(width_, height_, error)) return false;
  if (!writer_.open(path, width_, height_, options.fps, error)) return false;

  shown_ = exportView(doc, width_, height_);
  shown_.history = {};
  shown_.painting.water = {};  // drawn from the replay's water
  replay_ = std::make_unique<Replay>(history_, StepperKind::Fast, options.threads);
  schedule_ = std::make_unique<FrameSchedule>(replayTicks(history_.events), options);
  frame_ = 0;
  return true;
}

bool TimeLapse::done() const {
  return !schedule_ || frame_ >= schedule_->frames();
}

bool TimeLapse::next(std::string& error) {
  if (done() || !writer_.isOpen()) return false;
  const std::uint64_t tick = schedule_->tickOf(frame_);
  // A frame that shows the tick the last one showed (the hold at the end, or a speed of
  // less than a tick a frame) is the same picture, which the target still holds.
  const bool moved = frame_ == 0 || tick != drawnTick_;
  if (moved) {
    while (replay_->ticks() < tick && replay_->tick()) {
    }
    if (tick == schedule_->totalTicks) replay_->runToEnd();  // and what follows the last tick
    shown_.painting.params = replay_->params();
    target_.bind();
    // The renderer takes the water as an argument; the document gives it the rest.
    renderer_->draw(replay_->water(), replay_->water(), 1.0f, shown_, width_, height_);
    drawnTick_ = tick;
  }
  // The pixels go straight into the writer's buffer, bottom row first as GL gives them; the
  // writer encodes them on its own thread while the next frame is replayed and drawn.
  std::uint8_t* pixels = writer_.frameBuffer(error);
  if (pixels == nullptr) return false;
  target_.bind();  // the renderer may have left another framebuffer bound
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!writer_.addFrame(RowOrder::BottomUp, error)) return false;
  ++frame_;
  return true;
}

bool TimeLapse::finish(std::string& error) {
  return writer_.finish(error);
}

void TimeLapse::cancel() {
  writer_.cancel();
}

std::uint64_t TimeLapse::steps() const {
  return replay_ ? replay_->step() - history_.start.step : 0;
}

}  // namespace wp
