#include "app/app_args.h"

namespace wp {

const char* const kAppVersion = "waterpaint " WATERPAINT_VERSION "\n";

const char* const kAppUsage =
    "usage: waterpaint [--shading auto|cpu|gpu] [FILE]\n"
    "       waterpaint --version\n"
    "  FILE: a painting to open (or to create when it does not exist), or a picture to import\n"
    "        as contours\n"
    "  --shading: where the water is shaded: on the GPU, on the CPU (fastest with a software\n"
    "        GL such as llvmpipe), or auto (the default: the CPU on a software GL, else the GPU)\n";

std::optional<AppArgs> parseAppArgs(const std::vector<std::string>& args, std::string& error) {
  AppArgs parsed;
  bool shadingGiven = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      parsed.help = true;
    } else if (a == "--version") {
      parsed.version = true;
    } else if (a == "--shading") {
      if (i + 1 >= args.size()) {
        error = "--shading needs a value: auto, cpu or gpu";
        return std::nullopt;
      }
      if (shadingGiven) {
        error = "--shading given twice";
        return std::nullopt;
      }
      const std::string& value = args[++i];
      const auto choice = parseShadingChoice(value);
      if (!choice) {
        error = badShadingChoice(value);
        return std::nullopt;
      }
      parsed.shading = *choice;
      shadingGiven = true;
    } else if (a.size() > 1 && a[0] == '-') {  // "-" alone is a file name
      error = "unknown option " + a;
      return std::nullopt;
    } else if (!parsed.file.empty()) {
      error = "unexpected argument " + a + " (one FILE at most)";
      return std::nullopt;
    } else {
      parsed.file = a;
    }
  }
  return parsed;
}

}  // namespace wp
