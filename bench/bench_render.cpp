// Milliseconds per frame of the droplet renderer at 1280x800 through Mesa's llvmpipe (an
// offscreen context: no display needed). Each frame interpolates between two states, as
// the app does, and waits for the GL to finish. It draws into a framebuffer object, as
// `waterpaint-cli render` does, or into the context's own window (hidden, 1280x800) and
// presents it, as the app does: on llvmpipe copying into a window costs more than into a
// framebuffer object. Run: build/release/bench/waterpaint_render_bench
#include "render/gl.h"
#include "render/offscreen_gl.h"
#include "render/render_image.h"
#include "render/water_field.h"
#include "render/water_renderer.h"
#include "tests/render_scenes.h"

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

enum class Scene { Beaded, Scattered, BeadedCovering, PaintedCovering };
// Inks (docs/rendering.md, "Inks"): clear water; the water in three inks and clear water,
// by region; or clear water over a stain of a dot per four particles, on the same places.
enum class Inks { Clear, Water, Stain };
// Panning: into the window, the view moved by a pixel each frame (one way, then back), as
// while the painting is dragged, so that the sheet is drawn (and read back) every frame.
enum class Target { FramebufferObject, Window, Panning };

// The share of the frame's pixels that show water: rendered once with the water and once
// without, and compared.
double wetShare(const wp::Document& doc) {
  wp::WaterRenderer renderer;
  wp::Image wet, dry;
  std::string error;
  wp::Document empty = doc;
  empty.painting.water.clear();
  if (!wp::renderToImage(renderer, doc, kWidth, kHeight, wet, error) ||
      !wp::renderToImage(renderer, empty, kWidth, kHeight, dry, error))
    return -1;
  std::size_t changed = 0;
  for (std::size_t i = 0; i < wet.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(wet.rgba[i + c]) - int(dry.rgba[i + c])) > 8) {
        ++changed;
        break;
      }
  return static_cast<double>(changed) / static_cast<double>(wet.rgba.size() / 4);
}

void renderFrame(benchmark::State& state, Scene scene, Target into, Inks inks = Inks::Clear) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  wp::OffscreenGl context;
  std::string error;
  if (!context.create(error, kWidth, kHeight)) {
    state.SkipWithError(error.c_str());
    return;
  }
  wp::Document doc;
  // The covering scenes put the water on a canvas as large as it covers at the density it
  // is painted at (16 units² a particle), fitted into the frame: water over most of it,
  // the canvas zoomed in (20,000) or out (100,000).
  const double side = std::sqrt(16.0 * static_cast<double>(n) / (kWidth * kHeight));
  if (scene == Scene::BeadedCovering || scene == Scene::PaintedCovering)
    doc.painting.canvas = {static_cast<int>(kWidth * side), static_cast<int>(kHeight * side)};
  const double cw = doc.painting.canvas.width, ch = doc.painting.canvas.height;
  switch (scene) {
    case Scene::Beaded:
    case Scene::BeadedCovering: doc.painting.water = wp::test::beadedWater(n, cw, ch, 3); break;
    case Scene::PaintedCovering: doc.painting.water = wp::test::paintedWater(n, cw, ch, 3); break;
    case Scene::Scattered: {  // every particle a drop of its own, as just painted
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> x(0, cw), y(0, ch);
      for (std::size_t i = 0; i < n; ++i)
        doc.painting.water.add(wp::Vec2(x(rng), y(rng)), static_cast<wp::RegionId>(i));
      break;
    }
  }
  const wp::Pigment pigments[] = {wp::Pigment(2.08, 0.98, 0.28), wp::Pigment(0.06, 0.2, 2.08),
                                  wp::Pigment(0.22, 1.6, 1.2), wp::Pigment::Zero()};
  wp::Particles& water = doc.painting.water;
  if (inks == Inks::Water)
    for (std::size_t i = 0; i < water.size(); ++i) water.pigment[i] = pigments[water.region[i] % 4];
  if (inks == Inks::Stain)
    for (std::size_t i = 0; i < water.size(); i += 4)
      water.stain.add(water.position[i] + wp::Vec2(1, 1), pigments[i % 3]);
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
    if (into == Target::Panning)
      doc.view.centerX += (state.iterations() % 2 == 0 ? 1.0 : -1.0) / doc.view.zoom;
    if (into != Target::FramebufferObject)
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    else
      target.bind();
    renderer.draw(before, doc.painting.water, blend, doc, kWidth, kHeight);
    if (into != Target::FramebufferObject) context.swap();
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
  state.counters["wet_share"] = wetShare(doc);
  state.counters["regions"] = static_cast<double>(wp::countRegions(doc.painting.water));
  state.SetLabel(renderer.path() == wp::RenderPath::Water ? "water" : "discs");
}

// 20,000 and 100,000 particles, frames timed by the wall clock (the GL works on other
// threads), each case long enough for a few dozen frames.
void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
}

// The CPU half alone (WaterField::build, on its two threads): the painted covering scene's
// 20,000 particles as splats of spread water (support 5.4 units, as the renderer gives
// them at the default parameters), at the zoom that scene is drawn at.
void fieldBuild(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const double side = std::sqrt(16.0 * static_cast<double>(n) / (kWidth * kHeight));
  const wp::Particles water = wp::test::paintedWater(n, kWidth * side, kHeight * side, 3);
  std::vector<wp::FieldSplat> splats;
  for (const wp::Vec2& p : water.position)
    splats.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), 5.4f, 1.0f, 5.0f});
  wp::WaterField field;
  const int fw = kWidth / 2 + 32, fh = kHeight / 2 + 32;
  field.resize(fw, fh);
  wp::FieldMapping map;
  map.scale = static_cast<float>(0.5 / side);
  map.offsetX = map.offsetY = 16;
  for (auto _ : state) field.build(splats, map, 5.0f);
  state.counters["splats"] = static_cast<double>(splats.size());
}

}  // namespace

// The renderer's own CPU work per frame, apart from the GL driver's (WaterRenderer::
// frameTimes): its stages (positions, bodies, splats; for the CPU backend also the field,
// tiles and shading) and the time spent in its GL calls (uploads, draws; on a real GPU
// these only queue work, on llvmpipe some also rasterise). Args: particles, frame width,
// height, backend (0 CPU, 1 GPU). With the GPU backend the stages must not grow with the
// frame: 1280x800 against 3840x2160.
void rendererCpuStages(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const int width = static_cast<int>(state.range(1)), height = static_cast<int>(state.range(2));
  const bool gpu = state.range(3) != 0;
  wp::OffscreenGl context;
  std::string error;
  if (!context.create(error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  wp::Document doc;
  // As the painted covering scene: water over most of the frame at the density it is
  // painted at, the same painting at both sizes (the larger frame zoomed in on it).
  const double side = std::sqrt(16.0 * static_cast<double>(n) / (kWidth * kHeight));
  doc.painting.canvas = {static_cast<int>(kWidth * side), static_cast<int>(kHeight * side)};
  doc.painting.water =
      wp::test::paintedWater(n, doc.painting.canvas.width, doc.painting.canvas.height, 3);
  const wp::Particles before = jittered(doc.painting.water);
  doc.view = wp::fitCanvasView(doc.painting.canvas, width, height);
  wp::WaterRenderer renderer(wp::loadShaderSources(),
                             gpu ? wp::ShadingChoice::Gpu : wp::ShadingChoice::Cpu);
  wp::RenderTarget target;
  if (!target.create(width, height, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  double stages = 0, calls = 0;
  float blend = 0;
  for (auto _ : state) {
    target.bind();
    renderer.draw(before, doc.painting.water, blend, doc, width, height);
    stages += renderer.frameTimes().stagesMs;
    calls += renderer.frameTimes().callsMs;
    glFinish();
    blend = blend > 0.9f ? 0.0f : blend + 0.25f;
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["stages_ms"] = stages / frames;
  state.counters["calls_ms"] = calls / frames;
  state.counters["particles"] = static_cast<double>(n);
  state.SetLabel(wp::shadingName(renderer.shading()));
}

BENCHMARK(rendererCpuStages)
    ->ArgsProduct({{20000, 100000}, {1280}, {800}, {0, 1}})
    ->ArgsProduct({{20000, 100000}, {3840}, {2160}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(20);

BENCHMARK(fieldBuild)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(renderFrame, beaded, Scene::Beaded, Target::FramebufferObject)->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, scattered, Scene::Scattered, Target::FramebufferObject)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, beaded_covering, Scene::BeadedCovering, Target::FramebufferObject)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, painted_covering, Scene::PaintedCovering, Target::FramebufferObject)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, beaded_window, Scene::Beaded, Target::Window)->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, covering_window, Scene::BeadedCovering, Target::Window)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, scattered_window, Scene::Scattered, Target::Window)->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, painted_panning, Scene::PaintedCovering, Target::Panning)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, beaded_inked, Scene::Beaded, Target::FramebufferObject, Inks::Water)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, painted_covering_inked, Scene::PaintedCovering,
                  Target::FramebufferObject, Inks::Water)
    ->Apply(sizes);
BENCHMARK_CAPTURE(renderFrame, painted_covering_stained, Scene::PaintedCovering,
                  Target::FramebufferObject, Inks::Stain)
    ->Apply(sizes);
// The sheet and its stain drawn every frame (a stain that changes as water dries costs
// the same, once per step).
BENCHMARK_CAPTURE(renderFrame, painted_panning_stained, Scene::PaintedCovering, Target::Panning,
                  Inks::Stain)
    ->Apply(sizes);

BENCHMARK_MAIN();
