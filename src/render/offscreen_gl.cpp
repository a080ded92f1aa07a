#include "render/offscreen_gl.h"

#include "render/gl.h"

#include <SDL.h>

namespace wp {

OffscreenGl::~OffscreenGl() {
  if (context_) SDL_GL_DeleteContext(static_cast<SDL_GLContext>(context_));
  if (window_) SDL_DestroyWindow(static_cast<SDL_Window*>(window_));
  if (videoUp_) SDL_VideoQuit();
}

bool OffscreenGl::create(std::string& error, int windowWidth, int windowHeight) {
  // The offscreen driver by name, whatever SDL_VIDEODRIVER says: no display is needed.
  if (SDL_VideoInit("offscreen") != 0) {
    error = std::string("cannot start SDL's offscreen video driver: ") + SDL_GetError();
    return false;
  }
  videoUp_ = true;
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_Window* window = SDL_CreateWindow("waterpaint", 0, 0, windowWidth, windowHeight,
                                        SDL_WINDOW_OPENGL | SDL_WINDOW_HIDDEN);
  if (!window) {
    error = std::string("cannot make an offscreen GL window: ") + SDL_GetError();
    return false;
  }
  window_ = window;
  SDL_GLContext context = SDL_GL_CreateContext(window);
  if (!context) {
    error = std::string("cannot make an OpenGL 3.3 core context: ") + SDL_GetError();
    return false;
  }
  context_ = context;
  if (SDL_GL_MakeCurrent(window, context) != 0) {
    error = std::string("cannot make the GL context current: ") + SDL_GetError();
    return false;
  }
  return true;
}

void OffscreenGl::swap() {
  if (window_) SDL_GL_SwapWindow(static_cast<SDL_Window*>(window_));
}

std::string OffscreenGl::description() const {
  if (!context_) return "";
  auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_RENDERER) + ", " + text(GL_VERSION);
}

}  // namespace wp
