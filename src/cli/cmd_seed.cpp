// waterpaint-cli seed: a new painting from a contour picture (docs/seeding.md).
#include "cli/commands.h"
#include "io/painting_file.h"
#include "model/limits.h"
#include "seed/seed.h"
#include "sim/history.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace wp::cli {
namespace {

// Where --scale and --left/--top may put a picture: far enough for any use, near enough
// that every particle stays within what a painting file holds.
constexpr double kMaxSeedScale = 1000, kMaxSeedOffset = 1e6;

// The seeding's options from --spacing, --edges, --invert, --threshold, --fill,
// --edge-strength and --scale with --left and --top (the canvas is set later).
SeedOptions seedOptions(const CommandLine& cl) {
  cl.required("--spacing");
  SeedOptions options;
  options.spacing = *cl.number("--spacing");
  options.mode = cl.flag("--edges") ? SeedMode::Edges : SeedMode::Outline;
  options.polarity = cl.flag("--invert") ? LinePolarity::LightOnDark : LinePolarity::Auto;
  options.threshold = static_cast<int>(cl.integer("--threshold", 0, 254).value_or(-1));
  if (cl.value("--threshold") && options.mode == SeedMode::Edges)
    throw UsageError("--threshold is for outline drawings, not with --edges");
  if (const std::optional<std::string> fill = cl.value("--fill")) {
    if (options.mode == SeedMode::Edges)
      throw UsageError("--fill is for outline drawings, not with --edges");
    const std::optional<SeedFill> parsed = parseSeedFill(*fill);
    if (!parsed) throw InputError("--fill must be auto, outline or skeleton, not '" + *fill + "'");
    options.fill = *parsed;
  }
  options.edgeStrength = cl.number("--edge-strength").value_or(options.edgeStrength);
  if (cl.value("--edge-strength") && options.mode != SeedMode::Edges)
    throw UsageError("--edge-strength goes with --edges");
  // By default the picture is fitted into the canvas; --scale places it instead, its
  // top-left corner at (--left, --top), as the app's import does.
  if ((cl.value("--left") || cl.value("--top")) && !cl.value("--scale"))
    throw UsageError("--left and --top go with --scale");
  if (const std::optional<double> scale = cl.number("--scale")) {
    if (!(*scale > 0 && *scale <= kMaxSeedScale))
      throw InputError("--scale must be more than 0 and at most " +
                       std::to_string(static_cast<int>(kMaxSeedScale)) +
                       " canvas units a picture pixel");
    const double left = cl.number("--left").value_or(0), top = cl.number("--top").value_or(0);
    if (std::abs(left) > kMaxSeedOffset || std::abs(top) > kMaxSeedOffset)
      throw InputError("--left and --top must be within " +
                       std::to_string(static_cast<int>(kMaxSeedOffset)) + " of the canvas");
    options.placement.fit = false;
    options.placement.scale = *scale;
    options.placement.offset = Vec2(left, top);
  }
  return options;
}

// What the command prints: the seeding's figures as one JSON line.
void printSeeded(const Painting& painting, const GreyImage& image, const SeedOptions& options,
                 const SeedResult& seed, bool written) {
  std::size_t rings = 0;
  for (const SeedLine& line : seed.lines) rings += line.closed ? 1 : 0;
  nlohmann::ordered_json line = {
      {"particles", painting.water.size()},
      {"lines", seed.lines.size()},
      {"rings", rings},
      {"regions", countRegions(painting.water)},
      {"canvas", {{"width", painting.canvas.width}, {"height", painting.canvas.height}}},
      {"image", {{"width", image.width}, {"height", image.height}}},
      {"scale", seed.scale},
      {"mode", options.mode == SeedMode::Edges ? "edges" : "outline"}};
  if (options.mode == SeedMode::Outline) {
    line["threshold"] = seed.threshold;
    line["lines_are"] = seed.lightLines ? "light" : "dark";
    line["light_evened"] = seed.lightEvened;
    line["fill"] = seedFillName(options.fill);
  }
  line["written"] = written;
  printJsonLine(line.dump());
}

}  // namespace

int runSeed(const std::vector<std::string>& args) {
  const CommandLine cl(args,
                       {"--spacing", "--width", "--height", "--threshold", "--edge-strength",
                        "--scale", "--left", "--top", "--cohesion", "--fill", "-o"},
                       {"--invert", "--edges"});
  const std::string in = cl.onlyPositional("picture IMAGE");
  SeedOptions options = seedOptions(cl);
  const std::optional<std::string> out = cl.value("-o");
  const Cohesion cohesion = cohesionOption(cl);

  GreyImage image;
  std::string error;
  if (!loadGreyImage(in, image, error)) throw InputError(error);
  Document document;
  Painting& painting = document.painting;
  painting.params.cohesion = cohesion;
  // By default the canvas is the picture's size, shrunk to fit the largest canvas allowed.
  const double shrink =
      std::min(1.0, static_cast<double>(kMaxCanvasSide) / std::max(image.width, image.height));
  painting.canvas.width =
      static_cast<int>(cl.integer("--width", 1, kMaxCanvasSide)
                           .value_or(std::max(1, static_cast<int>(image.width * shrink))));
  painting.canvas.height =
      static_cast<int>(cl.integer("--height", 1, kMaxCanvasSide)
                           .value_or(std::max(1, static_cast<int>(image.height * shrink))));
  document.view.centerX = painting.canvas.width / 2.0;
  document.view.centerY = painting.canvas.height / 2.0;
  options.canvas = painting.canvas;

  SeedResult seed;
  if (!seedFromImage(image, options, seed, error)) throw InputError(in + ": " + error);
  appendWater(painting.water, seedWater(seed));
  if (out) saveOrThrow(*out, document);

  printSeeded(painting, image, options, seed, out.has_value());
  return 0;
}

}  // namespace wp::cli
