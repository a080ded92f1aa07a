// The frame's pace: which events a frame takes, whether it waits for them, and how long
// frames take. When nothing moves and nothing is asked (paused, no stroke, no job, no events
// for a few frames), the next frame waits for input instead of drawing the same picture
// again at full speed, which on a CPU rasterizer keeps every core busy; a frame woken by
// nothing, with nothing new to show, is not drawn at all (App::frame). Apart from the App so
// that the rule of when to wait is in one place, and the frame only asks it.
#pragma once

#include "app/sim_thread.h"

#include <SDL.h>

#include <functional>
#include <memory>
#include <vector>

namespace wp {

class FramePacer {
 public:
  static constexpr int kQuietFrames = 3;  // frames with nothing new before waiting (ImGui
                                          // settles hover and popups within two)

  // `waitWhenIdle`: AppOptions::waitWhenIdle.
  explicit FramePacer(bool waitWhenIdle = true);

  // The frame's events, each handed to `handle`: first the key releases held back from the
  // frame before, then what SDL has, after waiting for it (up to a tenth of a second) when
  // idle() and waiting is on.
  void takeEvents(const std::function<void(const SDL_Event&)>& handle);
  // Whether this frame took any event, and whether it waited for them.
  bool hadEvents() const { return events_; }
  bool waited() const { return waited_; }

  // As a frame is drawn: the time since the last one (ms), kept as the drawing time's
  // average unless the frame waited.
  double tick();
  // The frame drawn, showing `state`; `still`: nothing moved in it or was being edited.
  void shown(std::shared_ptr<const SimState> state, bool still);
  // Whether `newest` is what the last frame showed (its address: the state is held).
  bool showing(const SimState* newest) const { return newest == lastShown_.get(); }

  // Nothing has moved or been asked for a few frames: the next takeEvents() waits for input
  // when waiting is on.
  bool idle() const { return quietFrames_ >= kQuietFrames; }
  bool waitsWhenIdle() const { return waitWhenIdle_; }
  double frameMs() const { return frameMs_; }

 private:
  bool waitWhenIdle_ = true;
  bool events_ = false, waited_ = false;
  int quietFrames_ = 0;
  double frameMs_ = 0;
  Uint64 lastFrame_ = 0;
  std::shared_ptr<const SimState> lastShown_;  // held, so that its address stays its own
  std::vector<SDL_Event> keyUpsHeldBack_;      // for the next frame (takeEvents)
};

}  // namespace wp
