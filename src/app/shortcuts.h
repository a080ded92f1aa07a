// The app's keyboard shortcuts, in one table: the key handler (App::handleKey) looks a key
// up here, and Help, the menus and the tool bar's tooltips show the keys from here, so what
// they say is what the keys do.
#pragma once

#include <SDL.h>

#include <optional>
#include <span>

namespace wp {

// Ctrl held, in an event's or SDL_GetModState()'s modifiers: the shortcuts' and Ctrl+wheel's.
inline bool ctrlDown(Uint16 mod) {
  return (mod & KMOD_CTRL) != 0;
}

enum class KeyCommand {
  New,
  Open,
  Save,
  SaveAs,
  Undo,
  Redo,
  FitView,
  PlayPause,
  LeaveReplay,
  SmallerBrush,
  LargerBrush,
  Help,
  TogglePanels,
  Paint,
  Push,
  Erase,
  Dropper,
  Needle,
  PickInk,
  TiltLeft,  // the card tilted by kTiltKeyStep towards -x, +x, -y (up the screen), +y
  TiltRight,
  TiltUp,
  TiltDown,
  Level,  // the card laid flat
};

// Ctrl: Ctrl held, with Shift or without; CtrlShift: both; Any: whatever is held.
enum class Mods { Any, Ctrl, CtrlShift };

struct KeyBinding {
  SDL_Keycode key = SDLK_UNKNOWN;  // SDLK_UNKNOWN: no second binding
  Mods mods = Mods::Any;
};

struct Shortcut {
  KeyCommand command;
  KeyBinding keys[2];
  const char* does;  // as Help says it
};

// Every shortcut, in Help's order.
std::span<const Shortcut> shortcuts();

// The command a key press runs, if any: the most specific binding that matches (Ctrl+Shift+S
// is Save As, Ctrl+S Save).
std::optional<KeyCommand> commandForKey(SDL_Keycode key, bool ctrl, bool shift);

// The keys of `command` as the user reads them: "Ctrl+Shift+Z, Ctrl+Y".
const char* keysOf(KeyCommand command);

}  // namespace wp
