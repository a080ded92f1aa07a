// waterpaint-cli render: the painting drawn by the droplet renderer through an offscreen
// GL context, written as PNG (the same path as the app's "Export PNG").
#include "cli/commands.h"
#include "render/looks.h"
#include "render/offscreen_gl.h"
#include "render/render_image.h"
#include "render/water_renderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

namespace wp::cli {

int runRender(const std::vector<std::string>& args) {
  const CommandLine cl(
      args, {"-o", "--width", "--height", "--scale", "--frames", "--preset", "--shading"},
      {"--strict", "--allow-outside-pictures"});
  const std::string in = cl.onlyPositional("input painting IN");
  const std::string out = cl.required("-o");
  const int frames = static_cast<int>(cl.integer("--frames", 1, 1000).value_or(5));
  const double scale = cl.number("--scale").value_or(1.0);
  if (!(scale > 0 && scale <= 64)) throw InputError("--scale must be above 0 and at most 64");

  const Look* look = nullptr;
  if (const auto name = cl.value("--preset"); name && !(look = findLook(*name))) {
    std::string names;
    for (const Look& l : kLooks) names += std::string(names.empty() ? "" : ", ") + l.name;
    throw InputError("--preset must be one of " + names + ", not '" + *name + "'");
  }
  const ShadingChoice shading = shadingOption(cl);

  Document doc = loadOrThrow(in, cl);
  keepPicturesInside(doc, in, cl);
  if (look) applyLook(*look, doc.sheet, doc.render);
  const Canvas& canvas = doc.painting.canvas;
  const auto width = cl.integer("--width", 1, kMaxRenderSide);
  const auto height = cl.integer("--height", 1, kMaxRenderSide);
  // Unset sides follow the canvas: its size times --scale, or the given side's aspect.
  auto side = [&](std::optional<std::int64_t> given, std::optional<std::int64_t> other, int own,
                  int others) -> double {
    if (given) return static_cast<double>(*given);
    if (other) return static_cast<double>(*other) * own / others;
    return own * scale;
  };
  const double w = std::round(side(width, height, canvas.width, canvas.height));
  const double h = std::round(side(height, width, canvas.height, canvas.width));
  if (!(w >= 1 && h >= 1 && w <= kMaxRenderSide && h <= kMaxRenderSide)) {
    throw InputError("the image would be " + std::to_string(static_cast<long long>(w)) + "x" +
                     std::to_string(static_cast<long long>(h)) + "; each side must be 1 to " +
                     std::to_string(kMaxRenderSide));
  }
  const int iw = static_cast<int>(w), ih = static_cast<int>(h);

  std::string error;
  OffscreenGl context;
  if (!context.create(error)) throw InputError(error);
  WaterRenderer renderer(loadShaderSources(), shading);
  renderer.setDocumentFolder(std::filesystem::path(in).parent_path().string());
  RenderTarget target;
  if (!target.create(iw, ih, error)) throw InputError(error);
  const Document view = exportView(doc, iw, ih);

  // Several frames, each waited for, so that ms_per_frame is a median, not one sample.
  // Wall time is what a user waits; CPU time (all of GL's threads) is what the frame costs,
  // and is less disturbed by other processes on a busy machine.
  std::vector<double> ms, cpuMs;
  Image image;
  for (int f = 0; f < frames; ++f) {
    const std::clock_t cpuStart = std::clock();
    const auto start = std::chrono::steady_clock::now();
    drawExport(renderer, target, view, image);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    cpuMs.push_back(1000.0 * static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC);
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpuMs.begin(), cpuMs.end());
  if (!writePng(image, out, error)) throw InputError(error);

  nlohmann::ordered_json line = {{"width", iw},
                                 {"height", ih},
                                 {"particles", doc.painting.water.size()},
                                 {"regions", countRegions(doc.painting.water)},
                                 {"frames", frames},
                                 {"ms_per_frame", ms[ms.size() / 2]},
                                 {"cpu_ms_per_frame", cpuMs[cpuMs.size() / 2]},
                                 {"path", renderer.path() == RenderPath::Water ? "water" : "discs"},
                                 {"shading", shadingName(renderer.shading())},
                                 {"gl", context.description()}};
  if (!renderer.shaderLog().empty()) line["shader_log"] = renderer.shaderLog();
  if (!renderer.underlayError().empty()) line["underlay_error"] = renderer.underlayError();
  printJsonLine(line.dump());
  return 0;
}

}  // namespace wp::cli
