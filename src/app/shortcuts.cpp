#include "app/shortcuts.h"

#include <array>
#include <string>

namespace wp {
namespace {

constexpr Shortcut kShortcuts[] = {
    {KeyCommand::Paint, {{SDLK_1}}, "the Paint tool"},
    {KeyCommand::Push, {{SDLK_2}}, "the Push tool"},
    {KeyCommand::Erase, {{SDLK_3}}, "the Erase tool"},
    {KeyCommand::Dropper, {{SDLK_4}}, "the Dropper tool"},
    {KeyCommand::Needle, {{SDLK_5}}, "the Needle tool"},
    {KeyCommand::PickInk,
     {{SDLK_i}},
     "pick the colour of the water under the pointer into the brush (Alt+click does too)"},
    {KeyCommand::SmallerBrush, {{SDLK_LEFTBRACKET}}, "a smaller brush"},
    {KeyCommand::LargerBrush, {{SDLK_RIGHTBRACKET}}, "a larger brush"},
    {KeyCommand::FitView,
     {{SDLK_0, Mods::Ctrl}},
     "fit the painting into the space the panels leave"},
    {KeyCommand::PlayPause,
     {{SDLK_SPACE}},
     "play / pause the simulation (the replay, in File > Replay)"},
    {KeyCommand::LeaveReplay, {{SDLK_ESCAPE}}, "leave the replay"},
    {KeyCommand::Undo, {{SDLK_z, Mods::Ctrl}}, "undo (a stroke, or a parameter change)"},
    {KeyCommand::Redo, {{SDLK_z, Mods::CtrlShift}, {SDLK_y, Mods::Ctrl}}, "redo"},
    {KeyCommand::New, {{SDLK_n, Mods::Ctrl}}, "new painting"},
    {KeyCommand::Open,
     {{SDLK_o, Mods::Ctrl}},
     "open a painting (File > Open Recent: the last ones)"},
    {KeyCommand::Save, {{SDLK_s, Mods::Ctrl}}, "save"},
    {KeyCommand::SaveAs, {{SDLK_s, Mods::CtrlShift}}, "save as"},
    {KeyCommand::TiltLeft, {{SDLK_LEFT, Mods::Ctrl}}, "tilt the card: the water runs left"},
    {KeyCommand::TiltRight, {{SDLK_RIGHT, Mods::Ctrl}}, "tilt the card: the water runs right"},
    {KeyCommand::TiltUp, {{SDLK_UP, Mods::Ctrl}}, "tilt the card: the water runs up"},
    {KeyCommand::TiltDown, {{SDLK_DOWN, Mods::Ctrl}}, "tilt the card: the water runs down"},
    {KeyCommand::Level, {{SDLK_l, Mods::Ctrl}}, "lay the card flat"},
    {KeyCommand::Help, {{SDLK_F1}}, "this window"},
    {KeyCommand::TogglePanels,
     {{SDLK_TAB}},
     "hide or show the panels, the tool bar and the menu bar: the painting alone"},
};
constexpr int kCommandCount = static_cast<int>(KeyCommand::Level) + 1;

bool matches(const KeyBinding& b, SDL_Keycode key, bool ctrl, bool shift) {
  if (b.key != key) return false;
  switch (b.mods) {
    case Mods::Any: return true;
    case Mods::Ctrl: return ctrl;
    case Mods::CtrlShift: return ctrl && shift;
  }
  return false;
}

std::string text(const KeyBinding& b) {
  std::string s = b.mods == Mods::Any ? "" : b.mods == Mods::Ctrl ? "Ctrl+" : "Ctrl+Shift+";
  return s + SDL_GetKeyName(b.key);  // SDL's own names: "Z", "[", "Space", "F1"
}

}  // namespace

std::span<const Shortcut> shortcuts() {
  return kShortcuts;
}

std::optional<KeyCommand> commandForKey(SDL_Keycode key, bool ctrl, bool shift) {
  std::optional<KeyCommand> found;
  Mods foundMods = Mods::Any;
  for (const Shortcut& s : kShortcuts) {
    for (const KeyBinding& b : s.keys) {
      if (!matches(b, key, ctrl, shift)) continue;
      // The most specific match wins: Mods are declared from the least specific.
      if (!found || static_cast<int>(b.mods) > static_cast<int>(foundMods)) {
        found = s.command;
        foundMods = b.mods;
      }
    }
  }
  return found;
}

const char* keysOf(KeyCommand command) {
  static const std::array<std::string, kCommandCount> names = [] {
    std::array<std::string, kCommandCount> n;
    for (const Shortcut& s : kShortcuts) {
      std::string& out = n[static_cast<std::size_t>(s.command)];
      for (const KeyBinding& b : s.keys) {
        if (b.key == SDLK_UNKNOWN) continue;
        if (!out.empty()) out += ", ";
        out += text(b);
      }
    }
    return n;
  }();
  return names[static_cast<std::size_t>(command)].c_str();
}

}  // namespace wp
