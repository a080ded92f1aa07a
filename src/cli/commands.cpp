#include "cli/commands.h"

#include "io/brush_script.h"
#include "io/painting_file.h"
#include "model/limits.h"
#include "sim/history.h"
#include "sim/stepper.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

namespace wp::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"new", "[--width W] [--height H] [--cohesion second_action_distance|unbounded] -o OUT",
       runNew},
      {"simulate",
       "IN --steps N [--stepper reference|fast] [--threads N|auto] [--brush STROKES.json] "
       "[--strict] -o OUT",
       runSimulate},
      {"info", "IN [--strict]", runInfo},
      {"seed",
       "IMAGE --spacing S [--width W] [--height H] [--threshold T] [--invert] "
       "[--fill auto|outline|skeleton] [--edges] "
       "[--edge-strength E] [--scale S [--left X] [--top Y]] "
       "[--cohesion second_action_distance|unbounded] [-o OUT]",
       runSeed},
      {"render",
       "IN -o OUT.png [--width W] [--height H] [--scale S] [--frames N] [--preset P] "
       "[--shading auto|cpu|gpu] [--strict] [--allow-outside-pictures]",
       runRender},
      {"replay",
       "IN --check | IN --params PARAMS.json -o NEW.json | "
       "IN -o OUT.mp4|.webp|.gif [--fps F] [--speed S] [--width W] [--height H] "
       "[--shading auto|cpu|gpu] [--threads N|auto] [--strict] [--allow-outside-pictures]",
       runReplay},
  };
  return all;
}

Document loadOrThrow(const std::string& path, const CommandLine& cl) {
  Document d;
  std::string error, warning;
  if (!loadDocument(path, d, error, &warning)) throw InputError(error);
  if (!warning.empty()) {
    if (cl.flag("--strict"))
      throw InputError(warning + "; put it back, or leave out --strict to go on without it");
    std::fprintf(stderr, "warning: %s; the water is drawn on the bare sheet\n", warning.c_str());
  }
  return d;
}

void keepPicturesInside(Document& d, const std::string& path, const CommandLine& cl) {
  if (d.sheet.picture || cl.flag("--allow-outside-pictures") ||
      !underlayOutsideFolder(path, d.sheet.underlay))
    return;  // a picture carried inside the painting is read from nowhere else
  // A missing one was warned of already (loadOrThrow), and there is nothing to read.
  if (missingUnderlay(path, d.sheet).empty()) {
    std::fprintf(stderr,
                 "warning: %s: sheet.underlay: \"%s\" lies outside the painting's folder, so it "
                 "is not read (--allow-outside-pictures reads it); the water is drawn on the "
                 "bare sheet\n",
                 path.c_str(), d.sheet.underlay.c_str());
  }
  d.sheet.underlay.clear();
}

void saveOrThrow(const std::string& path, const Document& document) {
  std::string error;
  if (!saveDocument(path, document, error)) throw InputError(error);
}

Cohesion cohesionOption(const CommandLine& cl) {
  const auto text = cl.value("--cohesion");
  if (!text) return Params{}.cohesion;
  const auto cohesion = parseCohesion(*text);
  if (!cohesion) {
    throw InputError("--cohesion '" + *text + "' is not second_action_distance or unbounded");
  }
  return *cohesion;
}

unsigned threadsOption(const CommandLine& cl) {
  const auto text = cl.value("--threads");
  if (!text || *text == "auto") return std::min(hardwareThreads(), kMaxThreads);
  try {
    return static_cast<unsigned>(*cl.integer("--threads", 1, kMaxThreads));
  } catch (const InputError&) {
    throw InputError("--threads must be a count from 1 to " + std::to_string(kMaxThreads) +
                     ", or auto, not '" + *text + "'");
  }
}

ShadingChoice shadingOption(const CommandLine& cl) {
  const auto text = cl.value("--shading");
  if (!text) return ShadingChoice::Auto;
  const auto choice = parseShadingChoice(*text);
  if (!choice) throw InputError(badShadingChoice(*text));
  return *choice;
}

void printJsonLine(const std::string& json) {
  std::fputs(json.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

namespace {

// Every parameter (sim/params.h's table), the cohesion after the method's seven.
nlohmann::ordered_json paramsJson(const Params& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const ParamInfo& f : kParams) {
    if (f.group != ParamGroup::Method && !j.contains("cohesion"))
      j["cohesion"] = cohesionName(p.cohesion);
    j[f.key] = p.*f.member;
  }
  return j;
}

}  // namespace

int runNew(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"--width", "--height", "--cohesion", "-o"}, {});
  if (!cl.positional().empty()) throw UsageError("unexpected argument " + cl.positional()[0]);
  const std::string out = cl.required("-o");
  Document d;
  Painting& p = d.painting;
  p.params.cohesion = cohesionOption(cl);
  p.canvas.width =
      static_cast<int>(cl.integer("--width", 1, kMaxCanvasSide).value_or(p.canvas.width));
  p.canvas.height =
      static_cast<int>(cl.integer("--height", 1, kMaxCanvasSide).value_or(p.canvas.height));
  d.view.centerX = p.canvas.width / 2.0;
  d.view.centerY = p.canvas.height / 2.0;
  saveOrThrow(out, d);
  nlohmann::ordered_json line = {
      {"particles", 0},
      {"regions", 0},
      {"canvas", {{"width", p.canvas.width}, {"height", p.canvas.height}}}};
  printJsonLine(line.dump());
  return 0;
}

int runSimulate(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"--steps", "--stepper", "--threads", "--brush", "-o"}, {"--strict"});
  const std::string in = cl.onlyPositional("input painting IN");
  const std::string out = cl.required("-o");
  cl.required("--steps");
  const std::int64_t steps = *cl.integer("--steps", 0, std::numeric_limits<std::int64_t>::max());
  const std::string stepperText = cl.value("--stepper").value_or("fast");
  const auto kind = parseStepperKind(stepperText);
  if (!kind) throw InputError("unknown stepper '" + stepperText + "' (reference or fast)");

  Document document = loadOrThrow(in, cl);
  Painting& painting = document.painting;
  BrushScript script;
  if (const auto brush = cl.value("--brush")) {
    std::string error;
    if (!loadBrushScript(*brush, script, error)) throw InputError(error);
  }

  // What it does goes into the painting's history, so that a script makes a painting that
  // replays (waterpaint-cli replay) like one made in the app.
  document.history = historyOf(document);
  std::vector<HistoryEvent>& events = document.history.events;
  const unsigned threads = *kind == StepperKind::Fast ? threadsOption(cl) : 1;
  const auto stepper = makeStepper(*kind, threads);
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) {
    if (const BrushScript::Tilt* tilt = script.tiltAt(static_cast<std::uint64_t>(s))) {
      painting.params.tilt = tilt->angle;  // from this step on, in the history too
      painting.params.tiltDirection = tilt->direction;
      appendParamsChange(events, painting.step + static_cast<std::uint64_t>(s), painting.params);
    }
    const auto brushes = script.at(static_cast<std::uint64_t>(s));
    stepper->step(painting.water, painting.params, brushes);
    appendStep(events, painting.step + static_cast<std::uint64_t>(s), brushes);
  }
  const auto stop = std::chrono::steady_clock::now();
  painting.step += static_cast<std::uint64_t>(steps);
  saveOrThrow(out, document);

  const double ms = std::chrono::duration<double, std::milli>(stop - start).count();
  nlohmann::ordered_json line = {
      {"particles", painting.water.size()},
      {"regions", countRegions(painting.water)},
      {"steps", steps},
      {"stepper", stepperName(*kind)},
      {"threads", threads},
      {"ms_per_step", steps > 0 ? ms / static_cast<double>(steps) : 0.0}};
  printJsonLine(line.dump());
  return 0;
}

int runInfo(const std::vector<std::string>& args) {
  const CommandLine cl(args, {}, {"--strict"});
  const Painting p = loadOrThrow(cl.onlyPositional("input painting IN"), cl).painting;
  nlohmann::ordered_json line = {
      {"particles", p.water.size()},
      {"regions", countRegions(p.water)},
      {"canvas", {{"width", p.canvas.width}, {"height", p.canvas.height}}},
      {"params", paramsJson(p.params)},
      {"step", p.step},
      {"inked_particles", std::count_if(p.water.pigment.begin(), p.water.pigment.end(),
                                        [](const Pigment& ink) { return !isClear(ink); })},
      {"stain_dots", p.water.stain.size()}};
  printJsonLine(line.dump());
  return 0;
}

}  // namespace wp::cli
