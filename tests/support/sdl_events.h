// SDL events as the window system sends them, for driving the real app through its own
// event loop: the app's tests (tests/test_app.cpp) and the soak (tests/soak) build every
// event they push here. Positions are screen points (SDL's window units).
#pragma once

#include "sim/particles.h"

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace wp::events {

inline Sint32 point(double v) {
  return static_cast<Sint32>(std::lround(v));
}

inline SDL_Event mouseButton(Uint32 window, Uint32 type, const Vec2& at,
                             Uint8 button = SDL_BUTTON_LEFT, Uint32 which = 0) {
  SDL_Event e{};
  e.type = type;
  e.button.windowID = window;
  e.button.which = which;
  e.button.button = button;
  e.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED;
  e.button.clicks = 1;
  e.button.x = point(at.x());
  e.button.y = point(at.y());
  return e;
}

// `buttons`: those held during the move, as SDL reports them; `from`: where the pointer was.
inline SDL_Event mouseMotion(Uint32 window, const Vec2& at, Uint32 buttons, Uint32 which = 0,
                             const Vec2* from = nullptr) {
  SDL_Event e{};
  e.type = SDL_MOUSEMOTION;
  e.motion.windowID = window;
  e.motion.which = which;
  e.motion.state = buttons;
  e.motion.x = point(at.x());
  e.motion.y = point(at.y());
  if (from != nullptr) {
    e.motion.xrel = e.motion.x - point(from->x());
    e.motion.yrel = e.motion.y - point(from->y());
  }
  return e;
}

// The wheel turned `notches` clicks (positive away from the user), or a touchpad's scroll of
// `precise` notches, with the pointer at `at`.
inline SDL_Event wheel(Uint32 window, const Vec2& at, int notches, float precise) {
  SDL_Event e{};
  e.type = SDL_MOUSEWHEEL;
  e.wheel.windowID = window;
  e.wheel.y = notches;
  e.wheel.preciseY = precise;
  e.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
  e.wheel.mouseX = point(at.x());
  e.wheel.mouseY = point(at.y());
  return e;
}

inline SDL_Event key(Uint32 window, Uint32 type, SDL_Keycode sym, Uint16 mod = 0) {
  SDL_Event e{};
  e.type = type;
  e.key.windowID = window;
  e.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
  e.key.keysym.sym = sym;
  e.key.keysym.scancode = SDL_GetScancodeFromKey(sym);
  e.key.keysym.mod = mod;
  return e;
}

// A finger at `at` on a window of `width` x `height` points (SDL gives fingers as fractions).
inline SDL_Event finger(Uint32 window, Uint32 type, SDL_FingerID id, const Vec2& at, double width,
                        double height, SDL_TouchID touch = 1, float pressure = 1) {
  SDL_Event e{};
  e.type = type;
  e.tfinger.touchId = touch;
  e.tfinger.fingerId = id;
  e.tfinger.x = static_cast<float>(at.x() / width);
  e.tfinger.y = static_cast<float>(at.y() / height);
  e.tfinger.pressure = pressure;
  e.tfinger.windowID = window;
  return e;
}

inline SDL_Event windowEvent(Uint32 window, SDL_WindowEventID what) {
  SDL_Event e{};
  e.type = SDL_WINDOWEVENT;
  e.window.windowID = window;
  e.window.event = static_cast<Uint8>(what);
  return e;
}

// Typed text; at most 31 bytes (SDL's event holds 32 with the terminating zero).
inline SDL_Event text(Uint32 window, const std::string& typed) {
  SDL_Event e{};
  e.type = SDL_TEXTINPUT;
  e.text.windowID = window;
  std::copy_n(typed.begin(), std::min(typed.size(), sizeof(e.text.text) - 1), e.text.text);
  return e;
}

// A file dropped on the window; the app frees the name, as SDL's own events ask.
inline SDL_Event dropFile(Uint32 window, const std::string& file) {
  SDL_Event e{};
  e.type = SDL_DROPFILE;
  e.drop.windowID = window;
  e.drop.file = SDL_strdup(file.c_str());
  return e;
}

}  // namespace wp::events
