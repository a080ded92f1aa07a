// Replay against the bare stepper: `replay --check` of a 20,000-particle
// painting of 2,000 steps must run at the stepper's speed. The painting is made here, as the
// app would record it: a seeded picture (12,000 scattered drops), an imported contour
// picture (6,000 particles) at its first step, strokes of paint (2,000 drops), pushes, an
// eraser, edits made while paused and a parameter change; brushless steps between them. Each
// iteration replays it to its end with sim/history.h's Replay, as `--check` does, and runs
// the same steps, brushes and changes through a FastStepper of its own, in alternating
// order; the ratio of the two is reported from the same run. Then the time-lapse export of
// the same painting against its replay and its drawing alone (timeLapseExport, below).
//
// Run: build/release/bench/waterpaint_bench_replay (a painting of 200 steps, to be quick);
// the figure: --steps=2000. --steps=2000 --write_painting=PATH saves that painting
// (format 3, with its history) for `waterpaint-cli replay PATH --check` and `-o OUT.mp4`.
#include "io/painting_file.h"
#include "model/document.h"
#include "render/gl.h"
#include "render/offscreen_gl.h"
#include "render/render_image.h"
#include "render/water_renderer.h"
#include "replay/replay.h"
#include "replay/time_lapse.h"
#include "sim/history.h"
#include "sim/ink.h"
#include "sim/internal/fast_stepper.h"
#include "support/scenes.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

namespace {

using wp::BrushMode;
using wp::BrushSample;
using wp::HistoryEvent;
using wp::HistoryEventKind;
using wp::Vec2;

double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// As the app records brushes: centres and radii on a 1/16 canvas unit grid.
double onGrid(double v) {
  return std::round(v * 16) / 16;
}

BrushSample brush(double x, double y, double radius, BrushMode mode) {
  return {Vec2(onGrid(x), onGrid(y)), onGrid(radius), mode};
}

wp::Particles shifted(wp::Particles water, double dx, double dy) {
  for (Vec2& p : water.position) p += Vec2(dx, dy);
  return water;
}

// The painting of `steps` steps (its events spread over them in proportion) on the default
// 1280x800 canvas, ending with about 20,000 particles.
wp::Document makePainting(std::uint64_t steps) {
  wp::Document d;
  const wp::Params params = d.painting.params;
  // A seeded picture: 12,000 drops, each its own body, over the left of the canvas.
  d.history = wp::historyStartingAt(
      shifted(wp::makeScene(wp::SceneKind::Scattered, 12000, 3, params), 40, 70), params, 0);
  std::vector<HistoryEvent>& events = d.history.events;
  HistoryEvent contour;
  contour.kind = HistoryEventKind::AddWater;
  contour.step = 0;
  contour.water = std::make_shared<const wp::Particles>(
      shifted(wp::makeScene(wp::SceneKind::Contour, 6000, 5, params), 720, 60));
  events.push_back(std::move(contour));

  const auto at = [&](double share) { return static_cast<std::uint64_t>(share * steps); };
  const std::uint64_t paintFrom = at(0.05), paintTo = at(0.55);
  const std::uint64_t pushFrom = at(0.60), pushTo = at(0.65);
  const std::uint64_t eraseFrom = at(0.80), eraseTo = at(0.81);
  const std::uint64_t editAt = at(0.70), paramsAt = at(0.75);
  // 2,000 painted drops over [paintFrom, paintTo): a wave across the canvas and back.
  const std::uint64_t paintSteps = paintTo - paintFrom;
  const std::uint64_t drops = 2000;
  std::uint64_t painted = 0;
  std::vector<BrushSample> brushes;
  for (std::uint64_t s = 0; s < steps; ++s) {
    brushes.clear();
    if (s == editAt) {
      // Paused: twenty dabs of paint, then the time goes on.
      for (int k = 0; k < 20; ++k) {
        HistoryEvent edit;
        edit.kind = HistoryEventKind::Edit;
        edit.step = s;
        edit.brushes = {brush(300 + 8 * k, 720, 6, BrushMode::Paint)};
        events.push_back(std::move(edit));
      }
    }
    if (s == paramsAt) {
      HistoryEvent change;
      change.kind = HistoryEventKind::Params;
      change.step = s;
      change.params = params;
      change.params.stiffness = 8;
      events.push_back(std::move(change));
    }
    if (s >= paintFrom && s < paintTo) {
      const std::uint64_t due = (s - paintFrom + 1) * drops / paintSteps;
      for (; painted < due; ++painted) {
        const double t = static_cast<double>(painted) / drops;
        const double x = 60 + 1160 * (t < 0.5 ? 2 * t : 2 - 2 * t);
        const double y = 400 + 250 * std::sin(6 * std::numbers::pi * t) + (t < 0.5 ? 0 : 40);
        brushes.push_back(brush(x, y, 6, BrushMode::Paint));
      }
    }
    if (s >= pushFrom && s < pushTo) {
      const double t = static_cast<double>(s - pushFrom) / static_cast<double>(pushTo - pushFrom);
      brushes.push_back(brush(100 + 1000 * t, 300 + 100 * t, 20, BrushMode::Push));
    }
    if (s >= eraseFrom && s < eraseTo) {
      const double t =
          static_cast<double>(s - eraseFrom) / static_cast<double>(eraseTo - eraseFrom);
      brushes.push_back(brush(900, 200 + 300 * t, 10, BrushMode::Erase));
    }
    wp::appendStep(events, s, brushes);
  }
  wp::Replay replay(d.history);
  replay.runToEnd();
  d.painting.water = replay.water();
  d.painting.params = replay.params();
  d.painting.step = replay.step();
  return d;
}

// The same history, straight through a FastStepper: what the replay costs at the least.
wp::Particles bareSteps(const wp::PaintingHistory& h) {
  wp::FastStepper stepper;
  wp::Particles water = h.start.water;
  wp::Params params = h.start.params;
  for (const HistoryEvent& e : h.events) {
    switch (e.kind) {
      case HistoryEventKind::Steps:
        for (std::uint64_t i = 0; i < e.count; ++i) stepper.step(water, params, {});
        break;
      case HistoryEventKind::Step: stepper.step(water, params, e.brushes); break;
      case HistoryEventKind::Edit:
        for (const BrushSample& b : e.brushes) wp::applyBrush(water, b, params);
        break;
      case HistoryEventKind::Params: params = e.params; break;
      case HistoryEventKind::AddWater: wp::appendWater(water, *e.water); break;
      case HistoryEventKind::DryAll: wp::dryAll(water); break;
    }
  }
  return water;
}

// range(0) steps. Manual time: the replay's CPU time (this thread) per step.
void replayVsStepper(benchmark::State& state) {
  const auto steps = static_cast<std::uint64_t>(state.range(0));
  const wp::Document d = makePainting(steps);
  const wp::PaintingHistory h = wp::historyOf(d);
  double replaySeconds = 0, bareSeconds = 0;
  bool same = true;
  int iteration = 0;
  for (auto _ : state) {
    double replayTime = 0, bareTime = 0;
    // Alternating which goes first, so that neither always finds the caches warm.
    for (int pass = 0; pass < 2; ++pass) {
      const double start = threadSeconds();
      if ((pass + iteration) % 2 == 0) {
        wp::Replay replay(h);
        replay.runToEnd();
        replayTime = threadSeconds() - start;
        same = same && replay.water().position == d.painting.water.position;
      } else {
        const wp::Particles water = bareSteps(h);
        bareTime = threadSeconds() - start;
        same = same && water.position == d.painting.water.position;
      }
    }
    ++iteration;
    replaySeconds += replayTime;
    bareSeconds += bareTime;
    state.SetIterationTime(replayTime / static_cast<double>(steps));
  }
  const double perStep = 1e3 / static_cast<double>(steps * state.iterations());
  state.counters["replay_ms_per_step"] = replaySeconds * perStep;
  state.counters["stepper_ms_per_step"] = bareSeconds * perStep;
  state.counters["replay_over_stepper"] = replaySeconds / bareSeconds;
  state.counters["particles"] = static_cast<double>(d.painting.water.size());
  state.counters["events"] = static_cast<double>(h.events.size());
  if (!same) state.SkipWithError("the replay and the stepper disagree");
}

using Clock = std::chrono::steady_clock;

// CPU time of every thread of the process (the GL's, the encoder's), in ms.
double processCpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The time-lapse of the painting at 1280x800 (its canvas), 30 frames a second at 4x, as
// `waterpaint-cli replay IN -o OUT.mp4` exports it, timed by the wall clock (the GL and the
// encoder work on threads of their own). Each iteration times, per frame: the replay alone
// and the drawing alone (the frame drawn and read back), one after the other in one pass as
// TimeLapse::next does them but with no encoder; then the whole export (TimeLapse, its
// loop and its finish, as the command line times it), into a file that is then removed.
// The floor: export - replay <= render + 5 ms a frame.
void timeLapseExport(benchmark::State& state) {
  const auto steps = static_cast<std::uint64_t>(state.range(0));
  const wp::Document d = makePainting(steps);
  wp::OffscreenGl context;
  std::string error;
  if (!context.create(error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  const wp::PaintingHistory h = wp::historyOf(d);
  const wp::TimeLapseOptions options;
  const int width = d.painting.canvas.width, height = d.painting.canvas.height;
  const std::string path = "/tmp/waterpaint-bench-replay-" + std::to_string(::getpid()) + ".mp4";
  double replayMs = 0, renderMs = 0, exportMs = 0, drawingCpuMs = 0, exportCpuMs = 0;
  std::uint64_t frames = 0;
  // Replay and render, without encoding, as TimeLapse::next does them.
  const auto drawOnly = [&]() -> bool {
    wp::Replay replay(h);
    const wp::FrameSchedule schedule(wp::replayTicks(h.events), options);
    wp::WaterRenderer renderer;
    wp::RenderTarget target;
    if (!target.create(width, height, error)) return false;
    wp::Document shown = wp::exportView(d, width, height);
    shown.history = {};
    shown.painting.water = {};
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * 4);
    frames = schedule.frames();
    std::uint64_t drawnTick = 0;
    const double cpuStart = processCpuMs();
    for (std::uint64_t f = 0; f < frames; ++f) {
      const std::uint64_t tick = schedule.tickOf(f);
      auto start = Clock::now();
      if (f == 0 || tick != drawnTick) {  // a repeated tick is not drawn again
        while (replay.ticks() < tick && replay.tick()) {
        }
        if (tick == schedule.totalTicks) replay.runToEnd();
        shown.painting.params = replay.params();
        const auto replayed = Clock::now();
        replayMs += std::chrono::duration<double, std::milli>(replayed - start).count();
        start = replayed;
        target.bind();
        renderer.draw(replay.water(), replay.water(), 1.0f, shown, width, height);
        drawnTick = tick;
      }
      target.bind();
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      renderMs += msSince(start);
    }
    drawingCpuMs += processCpuMs() - cpuStart;
    benchmark::DoNotOptimize(pixels.data());
    return true;
  };
  // The export, timed as the command line times it: its frames and its finish.
  const auto exportAll = [&]() -> bool {
    wp::TimeLapse video;
    if (!video.open(d, ".", path, options, error)) return false;
    const auto start = Clock::now();
    const double cpuStart = processCpuMs();
    while (!video.done()) {
      if (!video.next(error)) return false;
    }
    if (!video.finish(error)) return false;
    exportMs += msSince(start);
    exportCpuMs += processCpuMs() - cpuStart;
    std::remove(path.c_str());
    return true;
  };
  int iteration = 0;
  for (auto _ : state) {
    // Alternating which goes first, so that a change in the neighbours' load is shared.
    const bool ok = iteration++ % 2 == 0 ? drawOnly() && exportAll() : exportAll() && drawOnly();
    if (!ok) {
      state.SkipWithError(error.c_str());
      return;
    }
  }
  const double perFrame = 1.0 / static_cast<double>(frames * state.iterations());
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["replay_ms"] = replayMs * perFrame;
  state.counters["render_ms"] = renderMs * perFrame;
  state.counters["export_ms"] = exportMs * perFrame;
  // CPU time of all threads: the encoder's share is the difference, whatever the neighbours do.
  state.counters["replay_render_cpu_ms"] = drawingCpuMs * perFrame;
  state.counters["export_cpu_ms"] = exportCpuMs * perFrame;
  state.counters["encoder_cpu_ms"] = (exportCpuMs - drawingCpuMs) * perFrame;
  // What the export adds to the replay beyond the drawing: at most 5 ms is the floor.
  state.counters["export_minus_replay_minus_render_ms"] =
      (exportMs - replayMs - renderMs) * perFrame;
}

}  // namespace

// The painting's length: 200 steps by default, to be quick; --steps=2000 for the issue's
// painting. --write_painting=PATH saves the painting (format 3, with its history) and exits.
int main(int argc, char** argv) {
  std::uint64_t steps = 200;
  std::string savePath;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--steps=", 0) == 0) {
      steps = std::stoull(arg.substr(8));
    } else if (arg.rfind("--write_painting=", 0) == 0) {
      savePath = arg.substr(17);
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!savePath.empty()) {
    const wp::Document d = makePainting(steps);
    std::string error;
    if (!wp::saveDocument(savePath, d, error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    std::printf("%s: %zu particles, %zu events, %llu steps\n", savePath.c_str(),
                d.painting.water.size(), d.history.events.size(),
                static_cast<unsigned long long>(d.painting.step));
    return 0;
  }
  const auto arg = static_cast<std::int64_t>(steps);
  // One iteration is 2 x `steps` steps; a few of them at 200 steps, one at 2,000.
  benchmark::RegisterBenchmark("replay_vs_stepper", replayVsStepper)
      ->Arg(arg)
      ->Iterations(steps >= 1000 ? 1 : 5)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("time_lapse_export", timeLapseExport)
      ->Arg(arg)
      ->Iterations(steps >= 1000 ? 1 : 2)
      ->Unit(benchmark::kMillisecond);
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(count, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
