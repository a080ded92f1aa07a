// waterpaint [FILE]: the painting app. Everything but this loop is in waterpaint_app_core.
#include "app/app.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc > 2 ||
      (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))) {
    std::fprintf(stderr,
                 "usage: waterpaint [FILE]\n  FILE: a painting to open (or to create when it does "
                 "not exist), or a picture to import as contours\n");
    return argc > 2 ? 2 : 0;
  }
  wp::Window window;
  std::string error;
  if (!window.open("Waterpaint", 1280, 800, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  wp::App app(window);
  app.start(argc == 2 ? argv[1] : "");
  while (app.running()) app.frame();
  return 0;
}
