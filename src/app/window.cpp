#include "app/window.h"

#include "render/gl.h"

#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

namespace wp {

Window::~Window() {
  close();
}

bool Window::open(const std::string& title, int width, int height, std::string& error) {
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
  ImGui::StyleColorsDark();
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

}  // namespace wp
