#include "app/frame_pacer.h"

#include <algorithm>

namespace wp {

FramePacer::FramePacer(bool waitWhenIdle)
    : waitWhenIdle_(waitWhenIdle), lastFrame_(SDL_GetPerformanceCounter()) {}

void FramePacer::takeEvents(const std::function<void(const SDL_Event&)>& handle) {
  SDL_Event e;
  // Keys released in the frame they were pressed in, held back from that frame: ImGui 1.86
  // reads each key's state once a frame, so a quick press and release (Enter, Escape or
  // Backspace typed fast, or sent by a tool) would never be seen. They come first now.
  std::vector<SDL_Event> releases;
  releases.swap(keyUpsHeldBack_);
  for (const SDL_Event& up : releases) handle(up);
  events_ = !releases.empty();
  std::vector<SDL_Scancode> pressed;
  auto take = [&](const SDL_Event& event) {
    events_ = true;
    if (event.type == SDL_KEYDOWN) pressed.push_back(event.key.keysym.scancode);
    if (event.type == SDL_KEYUP &&
        std::find(pressed.begin(), pressed.end(), event.key.keysym.scancode) != pressed.end()) {
      keyUpsHeldBack_.push_back(event);
      return;
    }
    handle(event);
  };
  // Idle: wait for input rather than draw the same picture again, which on a CPU
  // rasterizer keeps every core busy. Never long, so that what runs on the clock
  // (autosave, a step the simulation finishes while paused) still shows soon.
  waited_ = waitWhenIdle_ && idle() && releases.empty();
  if (waited_ && SDL_WaitEventTimeout(&e, 100)) take(e);
  while (SDL_PollEvent(&e)) take(e);
}

double FramePacer::tick() {
  const Uint64 now = SDL_GetPerformanceCounter();
  const double ms = 1000.0 * static_cast<double>(now - lastFrame_) /
                    static_cast<double>(SDL_GetPerformanceFrequency());
  lastFrame_ = now;
  if (!waited_) frameMs_ = frameMs_ == 0 ? ms : 0.9 * frameMs_ + 0.1 * ms;  // drawing time
  return ms;
}

void FramePacer::shown(std::shared_ptr<const SimState> state, bool still) {
  quietFrames_ = still ? quietFrames_ + 1 : 0;
  lastShown_ = std::move(state);
}

}  // namespace wp
