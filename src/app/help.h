// The Help menu's window (F1): every tool, shortcut and parameter, in the app itself, so
// that a newcomer never needs the README.
#pragma once

#include <functional>

namespace wp {

// Draws the window while *open; its close button (or F1 again) clears *open. `inside` runs
// while the window is ImGui's current one (the app notes its rectangle as a panel's).
void drawHelpWindow(bool* open, const std::function<void()>& inside);

}  // namespace wp
