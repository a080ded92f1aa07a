// waterpaint-cli replay: a painting's history (replay/replay.h) replayed, to check it
// against the saved water (--check), to re-flow it under other parameters (--params, into
// a new painting), or to export it as a time-lapse video (-o OUT.mp4|.webp|.gif).
#include "cli/commands.h"
#include "io/painting_file.h"
#include "render/offscreen_gl.h"
#include "replay/reflow.h"
#include "replay/replay.h"
#include "replay/time_lapse.h"
#include "sim/history.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace wp::cli {
namespace {

namespace fs = std::filesystem;

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t interrupted = 0;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The history of IN, refused with the event named when it cannot be replayed (the file
// reader checks that already; a history made in memory is checked the same way).
PaintingHistory replayableHistory(const Document& d) {
  PaintingHistory h = historyOf(d);
  if (const std::string problem = checkHistory(h); !problem.empty()) {
    throw InputError("the history cannot be replayed: " + problem);
  }
  return h;
}

// Bit for bit: every position, and the same bodies of water (the file's region IDs are
// relabelled on reading, so the partition is what is compared).
bool sameWater(const Particles& a, const Particles& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 &p = a.position[i], &q = b.position[i];
    if (std::memcmp(p.data(), q.data(), sizeof(double) * 2) != 0) return false;
  }
  return samePartition(a.region, b.region);
}

int check(const Document& d, unsigned threads) {
  const PaintingHistory h = replayableHistory(d);
  const auto start = Clock::now();
  Replay replay(h, StepperKind::Fast, threads);
  replay.runToEnd();
  const double seconds = secondsSince(start);
  const std::uint64_t steps = replay.step() - h.start.step;
  const bool matches = sameWater(replay.water(), d.painting.water) &&
                       replay.params() == d.painting.params && replay.step() == d.painting.step;
  nlohmann::ordered_json line = {{"matches_saved", matches},
                                 {"events", h.events.size()},
                                 {"steps", steps},
                                 {"ticks", replay.ticks()},
                                 {"particles", replay.water().size()},
                                 {"threads", threads},
                                 {"seconds", seconds},
                                 {"ms_per_step", steps ? 1000 * seconds / steps : 0.0}};
  printJsonLine(line.dump());
  return matches ? 0 : 1;
}

int reflowCommand(const std::string& in, Document d, const std::string& paramsFile,
                  const std::string& out, unsigned threads) {
  std::error_code ec;
  if (fs::weakly_canonical(in, ec) == fs::weakly_canonical(out, ec)) {
    throw InputError("-o must name a new painting: a re-flow leaves " + in + " as it is");
  }
  ParamsChange change;
  std::string error;
  if (!loadParamsChange(paramsFile, change, error)) throw InputError(error);
  const auto start = Clock::now();
  if (!reflow(
          d, [&](const Params& p) { return change.applied(p); }, error, threads))
    throw InputError(paramsFile + ": " + error);
  const double seconds = secondsSince(start);
  saveOrThrow(out, d);
  nlohmann::ordered_json line = {{"particles", d.painting.water.size()},
                                 {"regions", countRegions(d.painting.water)},
                                 {"steps", d.painting.step - d.history.start.step},
                                 {"seconds", seconds},
                                 {"path", out}};
  printJsonLine(line.dump());
  return 0;
}

int exportVideo(const std::string& in, Document d, const CommandLine& cl, const std::string& out) {
  keepPicturesInside(d, in, cl);
  TimeLapseOptions options;
  options.fps = cl.number("--fps").value_or(options.fps);
  options.speed = cl.number("--speed").value_or(options.speed);
  options.width = static_cast<int>(cl.integer("--width", 1, kMaxVideoSide).value_or(0));
  options.height = static_cast<int>(cl.integer("--height", 1, kMaxVideoSide).value_or(0));
  options.shading = shadingOption(cl);
  options.threads = threadsOption(cl);
  if (!videoFormatOf(out)) {
    throw InputError("-o " + out + ": a video must end in .mp4, .webp or .gif (or use --check " +
                     "or --params)");
  }

  std::string error;
  OffscreenGl context;
  if (!context.create(error)) throw InputError(error);
  TimeLapse video;
  if (!video.open(d, fs::path(in).parent_path().string(), out, options, error)) {
    throw InputError(error);
  }
  // Ctrl+C cancels: the partial file is removed, nothing is left.
  interrupted = 0;
  auto* previous = std::signal(SIGINT, [](int) { interrupted = 1; });
  const auto start = Clock::now();
  auto lastReport = start;
  const std::uint64_t total = video.schedule().frames();
  while (!video.done()) {
    if (interrupted || !video.next(error)) {
      video.cancel();
      std::signal(SIGINT, previous);
      throw InputError(interrupted ? std::string("cancelled; no file was written")
                                   : "the video was not written: " + error);
    }
    if (secondsSince(lastReport) >= 1) {
      lastReport = Clock::now();
      std::fprintf(stderr, "replay: frame %llu of %llu (%.0f%%)\n",
                   static_cast<unsigned long long>(video.framesDone()),
                   static_cast<unsigned long long>(total), 100.0 * video.framesDone() / total);
    }
  }
  std::signal(SIGINT, previous);
  if (!video.finish(error)) throw InputError("the video was not written: " + error);
  const double seconds = secondsSince(start);
  nlohmann::ordered_json line = {{"frames", video.framesDone()},
                                 {"steps", video.steps()},
                                 {"seconds", seconds},
                                 {"ms_per_frame", 1000 * seconds / video.framesDone()},
                                 {"shading", shadingName(video.shading())},
                                 {"path", out}};
  printJsonLine(line.dump());
  return 0;
}

}  // namespace

int runReplay(const std::vector<std::string>& args) {
  const CommandLine cl(
      args, {"-o", "--params", "--fps", "--speed", "--width", "--height", "--shading", "--threads"},
      {"--check", "--strict", "--allow-outside-pictures"});
  const std::string in = cl.onlyPositional("input painting IN");
  const Document d = loadOrThrow(in, cl);
  if (cl.flag("--check")) {
    if (cl.value("-o") || cl.value("--params")) {
      throw UsageError("--check replays without writing: no -o or --params with it");
    }
    return check(d, threadsOption(cl));
  }
  const std::string out = cl.required("-o");
  if (const auto params = cl.value("--params"))
    return reflowCommand(in, d, *params, out, threadsOption(cl));
  return exportVideo(in, d, cl, out);
}

}  // namespace wp::cli
