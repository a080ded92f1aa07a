// An OpenGL 3.3 core context without a display: SDL's offscreen video driver on Mesa's
// EGL (llvmpipe), no X server needed. For the command line, tests and benchmarks; the app
// renders into its window's context instead.
#pragma once

#include <string>

namespace wp {

class OffscreenGl {
 public:
  OffscreenGl() = default;
  ~OffscreenGl();  // destroys the context; everything made in it must be gone by then
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;

  // Makes the context and makes it current, with a hidden window of that many pixels as
  // its default framebuffer (what the benchmark draws into to measure what the app's
  // window costs). False with SDL's message on failure.
  bool create(std::string& error, int windowWidth = 16, int windowHeight = 16);
  void swap();  // presents the default framebuffer, as the app does each frame
  // "Mesa ... llvmpipe ..., 4.5 (Core Profile) Mesa 22.3.6": what renders.
  std::string description() const;

 private:
  void* window_ = nullptr;   // SDL_Window*
  void* context_ = nullptr;  // SDL_GLContext
  bool videoUp_ = false;
};

}  // namespace wp
