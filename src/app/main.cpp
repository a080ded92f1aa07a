// waterpaint [--shading auto|cpu|gpu] [--ui-scale S] [FILE]: the painting app. Everything but this
// loop is in waterpaint_app_core (the arguments: app_args.h).
#include "app/app.h"
#include "app/app_args.h"
#include "app/termination.h"

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::string error;
  const auto args = wp::parseAppArgs(std::vector<std::string>(argv + 1, argv + argc), error);
  if (!args) {  // wrong usage: one line, exit 2, no window
    std::fprintf(stderr, "waterpaint: %s (waterpaint --help for usage)\n", error.c_str());
    return 2;
  }
  if (args->help) {
    std::fputs(wp::kAppUsage, stdout);
    return 0;
  }
  if (args->version) {  // the version, then where the demo painting and pictures are
    std::fputs(wp::kAppVersion, stdout);
    const std::string assets = wp::assetsFolder();
    std::printf("assets: %s\n", assets.empty() ? "not found" : assets.c_str());
    return 0;
  }
  // TERM, INT and HUP keep the painting and quit (termination.h), in place of SDL's Quit.
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  wp::catchTerminationSignals();
  wp::Window window;
  if (!window.open("Waterpaint", 1280, 800, error, args->uiScale)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  wp::AppOptions options;
  options.shading = args->shading;
  wp::App app(window, options);
  app.start(args->file);
  while (app.running()) app.frame();
  return 0;
}
