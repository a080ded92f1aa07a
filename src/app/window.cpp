#include "app/window.h"

#include "render/gl.h"

#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <algorithm>

namespace wp {

Window::~Window() {
  close();
}

bool Window::open(const std::string& title, int width, int height, std::string& error,
                  std::optional<float> uiScale) {
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) {
    error = std::string("SDL_Init: ") + SDL_GetError();
    return false;
  }
  sdl_ = true;
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  // Touches arrive as finger events only; the app ignores SDL's mouse copies of them anyway.
  SDL_SetHint(SDL_HINT_TOUCH_MOUSE_EVENTS, "0");
  const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
  const float scale = uiScale ? *uiScale : displayScale(0);
  // The window grows with the UI on a dense display, and with the screen on a large one
  // (most of it for the canvas, as painting apps open), but never past the usable area.
  width = static_cast<int>(static_cast<float>(width) * std::max(scale, 1.f));
  height = static_cast<int>(static_cast<float>(height) * std::max(scale, 1.f));
  SDL_Rect usable{};
  if (SDL_GetDisplayUsableBounds(0, &usable) == 0 && usable.w > 0 && usable.h > 0) {
    if (usable.w * 85 / 100 > width && usable.h * 85 / 100 > height) {
      width = usable.w * 85 / 100;
      height = usable.h * 85 / 100;
    } else if (scale > 1) {
      width = std::min(width, usable.w * 9 / 10);
      height = std::min(height, usable.h * 9 / 10);
    }
  }
  window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                             height, flags);
  if (!window_) {
    error = std::string("SDL_CreateWindow: ") + SDL_GetError();
    close();
    return false;
  }
  context_ = SDL_GL_CreateContext(window_);
  if (!context_) {
    error = std::string("SDL_GL_CreateContext (OpenGL 3.3 core): ") + SDL_GetError();
    close();
    return false;
  }
  SDL_GL_MakeCurrent(window_, context_);
  SDL_GL_SetSwapInterval(1);  // may fail (Xvfb): then frames are simply not synced

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imgui_ = true;
  ImGui::GetIO().IniFilename = nullptr;  // the layout is the app's, not a file in the cwd
  ui_ = uiScaleFor(window_, uiScale);
  fontFile_ = applyTheme(ui_);
  if (!ImGui_ImplSDL2_InitForOpenGL(window_, context_) ||
      !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    error = "Dear ImGui's SDL2/OpenGL3 backends failed to start";
    close();
    return false;
  }
  return true;
}

void Window::close() {
  if (imgui_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    imgui_ = false;
  }
  if (context_) SDL_GL_DeleteContext(context_);
  if (window_) SDL_DestroyWindow(window_);
  if (sdl_) SDL_Quit();
  sdl_ = false;
  context_ = nullptr;
  window_ = nullptr;
}

void Window::size(int& width, int& height) const {
  SDL_GetWindowSize(window_, &width, &height);
}

void Window::framebufferSize(int& width, int& height) const {
  SDL_GL_GetDrawableSize(window_, &width, &height);
}

void Window::newFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
}

void Window::present() {
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  SDL_GL_SwapWindow(window_);
}

bool Window::setTitle(const std::string& title) {
  if (title == title_) return false;
  SDL_SetWindowTitle(window_, title.c_str());
  title_ = title;
  return true;
}

}  // namespace wp
