// The app's command line, `waterpaint [--shading auto|cpu|gpu] [--ui-scale S] [FILE]`, parsed apart
// from main() so that the tests check it.
#pragma once

#include "render/water_renderer.h"

#include <optional>
#include <string>
#include <vector>

namespace wp {

struct AppArgs {
  std::string file;                             // empty: the demo painting (App::start)
  ShadingChoice shading = ShadingChoice::Auto;  // the renderer's backend (chooseShading)
  std::optional<float> uiScale;  // --ui-scale: the UI's size (theme.h); else the DPI's
  bool help = false;             // -h or --help: the usage, and nothing else
  bool version = false;          // --version: "waterpaint X.Y.Z", and nothing else
};

// The arguments after the program's name. nullopt, with `error` saying what is wrong, for
// an unknown option, --shading without a value or with one not auto, cpu or gpu,
// --ui-scale not a number from 0.5 to 4 (or auto), an option given twice, or a second FILE: main()
// prints it and exits 2 before opening a window.
std::optional<AppArgs> parseAppArgs(const std::vector<std::string>& args, std::string& error);

// The usage text that -h and --help print, and what --version prints.
extern const char* const kAppUsage;
extern const char* const kAppVersion;

}  // namespace wp
