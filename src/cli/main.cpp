// waterpaint-cli: the headless command line. Exit 0 on success, 1 with one `error:` line
// on bad input, 2 with the usage text on wrong usage.
#include "cli/commands.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

void printUsage(std::FILE* to) {
  std::fprintf(to, "usage:\n");
  std::fprintf(to, "  waterpaint-cli --version\n");
  for (const wp::cli::Command& c : wp::cli::commands()) {
    std::fprintf(to, "  waterpaint-cli %s %s\n", c.name, c.synopsis);
  }
  std::fprintf(to, "See README.md, \"The command line\", for what each option does.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(stdout);
    return 0;
  }
  if (name == "--version") {
    std::printf("waterpaint-cli %s\n", WATERPAINT_VERSION);
    return 0;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const wp::cli::Command& c : wp::cli::commands()) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const wp::cli::UsageError& e) {
      std::fprintf(stderr, "waterpaint-cli %s: %s\n", c.name, e.what());
      printUsage(stderr);
      return 2;
    } catch (const wp::cli::InputError& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    } catch (const std::exception& e) {  // e.g. out of memory
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "waterpaint-cli: unknown command '%s'\n", name.c_str());
  printUsage(stderr);
  return 2;
}
