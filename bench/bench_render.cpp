// Milliseconds per frame of the droplet renderer at 1280x800 through Mesa's llvmpipe (an
// offscreen context: no display needed). Each frame interpolates between two states, as
// the app does, and waits for the GL to finish. It draws into a framebuffer object, as
// `waterpaint-cli render` does, or into the context's own window (hidden, 1280x800) and
// presents it, as the app does: on llvmpipe copying into a window costs more than into a
// framebuffer object. Run: build/release/bench/waterpaint_render_bench
#include "../tests/render_scenes.h"
#include "render/gl.h"
#include "render/offscreen_gl.h"
#include "render/render_image.h"
#include "render/water_renderer.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

namespace {

constexpr int kWidth = 1280, kHeight = 800;

// Every particle of `water` nudged by up to half a unit: the state one step earlier.
wp::Particles jittered(const wp::Particles& water) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  wp::Particles before = water;
  for (wp::Vec2& p : before.position) p += wp::Vec2(u(rng), u(rng));
  return before;
}

double processCpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

enum class Scene { Beaded, Scattered };
enum class Target { FramebufferObject, Window };

void renderFrame(benchmark::State& state, Scene scene, Target into) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  wp::OffscreenGl context;
  std::string error;
  if (!context.create(error, kWidth, kHeight)) {
    state.SkipWithError(error.c_str());
    return;
  }
  wp::Document doc;
  doc.painting.water = scene == Scene::Beaded
                           ? wp::test::beadedWater(n, kWidth, kHeight, 3)
                           : [&] {  // every particle a drop of its own, as just painted
                               wp::Particles w;
                               std::mt19937 rng(3);
                               std::uniform_real_distribution<double> x(0, kWidth), y(0, kHeight);
                               for (std::size_t i = 0; i < n; ++i)
                                 w.add(wp::Vec2(x(rng), y(rng)), static_cast<wp::RegionId>(i));
                               return w;
                             }();
  const wp::Particles before = jittered(doc.painting.water);
  doc.view = wp::fitCanvasView(doc.painting.canvas, kWidth, kHeight);
  wp::WaterRenderer renderer;
  wp::RenderTarget target;
  if (!target.create(kWidth, kHeight, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  float blend = 0;
  const double cpuStart = processCpuMs();
  double fastest = 1e9;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    if (into == Target::Window)
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    else
      target.bind();
    renderer.draw(before, doc.painting.water, blend, doc, kWidth, kHeight);
    if (into == Target::Window) context.swap();
    glFinish();
    fastest = std::min(
        fastest, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    blend = blend > 0.9f ? 0.0f : blend + 0.25f;
  }
  // CPU time of every thread (GL's rasterizer threads included) per frame: what a frame
  // costs, less disturbed than wall time when other processes share the cores.
  state.counters["cpu_ms_all_threads"] =
      (processCpuMs() - cpuStart) / static_cast<double>(state.iterations());
  // The fastest frame: what a frame costs with the least disturbance from the other
  // processes on these shared cores, for comparing two versions run one after the other.
  state.counters["fastest_ms"] = fastest;
  state.counters["particles"] = static_cast<double>(n);
  state.counters["regions"] = static_cast<double>(wp::countRegions(doc.painting.water));
  state.SetLabel(renderer.path() == wp::RenderPath::Water ? "water" : "discs");
}

// 20,000 and 100,000 particles, frames timed by the wall clock (the GL works on other
// threads), each case long enough for a few dozen frames.
void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
}

}  // namespace

BENCHMARK_CAPTURE(renderFrame, beaded, Scene::Beaded, Target::FramebufferObject)->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, scattered, Scene::Scattered, Target::FramebufferObject)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, beaded_window, Scene::Beaded, Target::Window)->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, scattered_window, Scene::Scattered, Target::Window)->Apply(sizes);

BENCHMARK_MAIN();
