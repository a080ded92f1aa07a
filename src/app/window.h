// The SDL2 window with its OpenGL 3.3 core context and Dear ImGui (its SDL and OpenGL 3
// backends): set up in the order of ImGui's SDL2 + OpenGL 3 example, torn down in reverse.
#pragma once

#include "app/theme.h"

#include <SDL.h>

#include <optional>
#include <string>

namespace wp {

class Window {
 public:
  Window() = default;
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // A resizable, high-DPI-aware window, `width` x `height` design points (larger on a
  // display of more than 96 DPI, within its usable area), with the app's theme
  // (theme.h; `uiScale`: waterpaint --ui-scale, else from the DPI). False with SDL's
  // reason when anything fails.
  bool open(const std::string& title, int width, int height, std::string& error,
            std::optional<float> uiScale = std::nullopt);
  void close();

  SDL_Window* sdl() const { return window_; }
  // Window size in SDL's units (what mouse events use) and in framebuffer pixels.
  void size(int& width, int& height) const;
  void framebufferSize(int& width, int& height) const;
  const UiScale& uiScale() const { return ui_; }
  // The UI font's file (empty: ImGui's own font, DejaVu Sans was not found).
  const std::string& fontFile() const { return fontFile_; }

  // The backends' part of a new ImGui frame (before ImGui::NewFrame()).
  void newFrame();
  // Draws ImGui's draw data over the frame and shows it.
  void present();
  // Sets the window's title; true when it changed (SDL is told only then).
  bool setTitle(const std::string& title);

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
  bool sdl_ = false, imgui_ = false;
  UiScale ui_;
  std::string fontFile_;
  std::string title_;  // as SDL was last told
};

}  // namespace wp
