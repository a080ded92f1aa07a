#include "app/app_args.h"

#include <cstdlib>

namespace wp {

const char* const kAppVersion = "waterpaint " WATERPAINT_VERSION "\n";

const char* const kAppUsage =
    "usage: waterpaint [--shading auto|cpu|gpu] [--ui-scale auto|S] [FILE]\n"
    "       waterpaint --version\n"
    "  FILE: a painting to open (or to create when it does not exist), or a picture to import\n"
    "        as contours\n"
    "  --shading: where the water is shaded: on the GPU, on the CPU (fastest with a software\n"
    "        GL such as llvmpipe), or auto (the default: the CPU on a software GL, else the GPU)\n"
    "  --ui-scale: the size of the panels and their text, 0.5 to 4 (2: twice the usual);\n"
    "        auto (the default) follows the display's DPI\n";

std::optional<AppArgs> parseAppArgs(const std::vector<std::string>& args, std::string& error) {
  AppArgs parsed;
  bool shadingGiven = false, scaleGiven = false;
  std::size_t i = 0;
  // An option's value: the next argument, once per option (`given` notes it).
  auto takeValue = [&](const char* values, bool& given) {
    if (i + 1 >= args.size()) {
      error = args[i] + " needs a value: " + values;
      return false;
    }
    if (given) {
      error = args[i] + " given twice";
      return false;
    }
    given = true;
    ++i;
    return true;
  };
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      parsed.help = true;
    } else if (a == "--version") {
      parsed.version = true;
    } else if (a == "--shading") {
      if (!takeValue("auto, cpu or gpu", shadingGiven)) return std::nullopt;
      const std::string& value = args[i];
      const auto choice = parseShadingChoice(value);
      if (!choice) {
        error = badShadingChoice(value);
        return std::nullopt;
      }
      parsed.shading = *choice;
    } else if (a == "--ui-scale") {
      if (!takeValue("auto, or a number from 0.5 to 4", scaleGiven)) return std::nullopt;
      const std::string& value = args[i];
      if (value == "auto") continue;
      char* end = nullptr;
      const float scale = std::strtof(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(scale >= 0.5f && scale <= 4.f)) {
        error = "--ui-scale " + value + ": give auto, or a number from 0.5 to 4";
        return std::nullopt;
      }
      parsed.uiScale = scale;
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
