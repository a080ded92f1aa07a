// The shortcuts' table (app/shortcuts.h): what a key runs, and the keys Help shows.
#include "app/shortcuts.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace wp {
namespace {

TEST(Shortcuts, EachKeyRunsItsCommandAndTheMostSpecificWins) {
  EXPECT_EQ(commandForKey(SDLK_s, true, false), KeyCommand::Save);
  EXPECT_EQ(commandForKey(SDLK_s, true, true), KeyCommand::SaveAs);
  EXPECT_EQ(commandForKey(SDLK_z, true, false), KeyCommand::Undo);
  EXPECT_EQ(commandForKey(SDLK_z, true, true), KeyCommand::Redo);
  EXPECT_EQ(commandForKey(SDLK_y, true, false), KeyCommand::Redo);
  EXPECT_EQ(commandForKey(SDLK_0, true, false), KeyCommand::FitView);
  EXPECT_EQ(commandForKey(SDLK_3, false, false), KeyCommand::Erase);
  EXPECT_EQ(commandForKey(SDLK_SPACE, false, true), KeyCommand::PlayPause);
  EXPECT_EQ(commandForKey(SDLK_TAB, false, false), KeyCommand::TogglePanels);
  EXPECT_EQ(commandForKey(SDLK_i, false, false), KeyCommand::PickInk);
  // A Ctrl shortcut's letter alone does nothing (it is typed into fields, or ignored).
  EXPECT_EQ(commandForKey(SDLK_s, false, false), std::nullopt);
  EXPECT_EQ(commandForKey(SDLK_z, false, true), std::nullopt);
  EXPECT_EQ(commandForKey(SDLK_q, true, false), std::nullopt);
}

TEST(Shortcuts, HelpShowsEachCommandOnceWithItsKeys) {
  EXPECT_STREQ(keysOf(KeyCommand::Redo), "Ctrl+Shift+Z, Ctrl+Y");
  EXPECT_STREQ(keysOf(KeyCommand::SaveAs), "Ctrl+Shift+S");
  EXPECT_STREQ(keysOf(KeyCommand::SmallerBrush), "[");
  EXPECT_STREQ(keysOf(KeyCommand::PlayPause), "Space");
  EXPECT_STREQ(keysOf(KeyCommand::Help), "F1");
  EXPECT_STREQ(keysOf(KeyCommand::PickInk), "I");
  std::set<KeyCommand> commands;
  std::set<std::pair<SDL_Keycode, Mods>> bindings;
  for (const Shortcut& s : shortcuts()) {
    EXPECT_TRUE(commands.insert(s.command).second) << keysOf(s.command) << " listed twice";
    EXPECT_STRNE(keysOf(s.command), "") << s.does;
    for (const KeyBinding& b : s.keys) {
      if (b.key == SDLK_UNKNOWN) continue;
      EXPECT_TRUE(bindings.insert({b.key, b.mods}).second) << keysOf(s.command) << " bound twice";
      // Every binding, pressed, runs its own command.
      const bool ctrl = b.mods != Mods::Any, shift = b.mods == Mods::CtrlShift;
      EXPECT_EQ(commandForKey(b.key, ctrl, shift), s.command) << keysOf(s.command);
    }
  }
  EXPECT_EQ(commands.size(), static_cast<std::size_t>(KeyCommand::Level) + 1)
      << "every command has a row";
}

}  // namespace
}  // namespace wp
