// Milliseconds per step of each stepper on the scenes of src/sim/scenes.h, averaged over
// the first steps from a fresh scene (each iteration starts again from it), and the fast
// stepper's memory. Run: build/release/bench/waterpaint_bench (see README.md, "Benchmarks").
#include "sim/internal/fast_stepper.h"
#include "sim/stepper.h"
#include "support/scenes.h"

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <new>

// Every allocation of this program is counted, so the memory figure is what the stepper
// really asks for (its buffers and anything transient), not an estimate. (GCC sees the
// replaced new and delete inlined into malloc and free and would warn of a mismatch.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::size_t gLiveBytes = 0, gPeakBytes = 0;
}  // namespace

void* operator new(std::size_t size) {
  void* p = std::malloc(size ? size : 1);
  if (!p) throw std::bad_alloc();
  gLiveBytes += malloc_usable_size(p);
  if (gLiveBytes > gPeakBytes) gPeakBytes = gLiveBytes;
  return p;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  gLiveBytes -= malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  operator delete(p);
}

namespace {

// CPU seconds of this thread: the machine is shared, so wall time measures the neighbours
// too; the figures are for one core, which this is.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// range(0) particles, range(1) steps per iteration; the time reported (manual time) is
// this thread's CPU time per step; wall_ms_per_step is wall time, for comparison.
void stepFromFresh(benchmark::State& state, wp::SceneKind scene, wp::StepperKind kind,
                   wp::Cohesion cohesion) {
  const wp::Params params{.cohesion = cohesion};
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto steps = static_cast<int>(state.range(1));
  const wp::Particles fresh = wp::makeScene(scene, n, 1, params);
  const auto stepper = wp::makeStepper(kind);
  wp::Particles water;
  double wall = 0;
  for (auto _ : state) {
    water = fresh;  // not timed: manual time covers the steps only
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = threadSeconds();
    for (int s = 0; s < steps; ++s) stepper->step(water, params, {});
    const double cpu = threadSeconds() - cpuStart;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(water.position.data());
    state.SetIterationTime(cpu / steps);
  }
  state.counters["wall_ms_per_step"] =
      1e3 * wall / static_cast<double>(steps * static_cast<double>(state.iterations()));
  state.counters["particles"] = static_cast<double>(n);
  state.counters["regions_after"] = static_cast<double>(wp::countRegions(water));
}

// The fast stepper on a 20,000-particle scene, clear and default (`Clear`); or every
// particle inked (three inks and clear water in turn) with bleed 2 (`Inked`): what colour
// and bleed cost a step (drying is off, so both step the same positions); or the card
// tilted 30° (`Tilted`): what the tilt costs a step, the big bodies running.
enum class Variant { Clear, Inked, Tilted };
void stepVariant(benchmark::State& state, wp::SceneKind scene, Variant variant) {
  const bool inked = variant == Variant::Inked;
  wp::Params params;
  if (inked) params.bleed = 2;
  if (variant == Variant::Tilted) params.tilt = 30;
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto steps = static_cast<int>(state.range(1));
  wp::Particles fresh = wp::makeScene(scene, n, 1, params);
  const wp::Pigment inks[] = {wp::Pigment(2.08, 0.98, 0.29), wp::Pigment(0.06, 0.20, 2.08),
                              wp::Pigment(0.15, 2.3, 1.9), wp::Pigment::Zero()};
  if (inked) {
    for (std::size_t i = 0; i < n; ++i) fresh.pigment[i] = inks[(i / 50) % 4];
  }
  wp::FastStepper stepper;
  wp::Particles water;
  for (auto _ : state) {
    water = fresh;
    const double cpuStart = threadSeconds();
    for (int s = 0; s < steps; ++s) stepper.step(water, params, {});
    state.SetIterationTime((threadSeconds() - cpuStart) / steps);
    benchmark::DoNotOptimize(water.pigment.data());
  }
}

// Peak bytes allocated while the fast stepper runs `steps` steps on a fresh scene (the
// water itself, 20 bytes a particle, is allocated before and not counted), per particle.
void fastMemory(benchmark::State& state, wp::SceneKind scene, wp::Cohesion cohesion) {
  const wp::Params params{.cohesion = cohesion};
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto steps = static_cast<int>(state.range(1));
  double perParticle = 0, workspace = 0;
  for (auto _ : state) {
    wp::Particles water = wp::makeScene(scene, n, 1, params);
    const std::size_t before = gLiveBytes;
    gPeakBytes = gLiveBytes;
    {
      wp::FastStepper stepper;
      for (int s = 0; s < steps; ++s) stepper.step(water, params, {});
      workspace = static_cast<double>(stepper.workspaceBytes()) / static_cast<double>(n);
    }
    perParticle = static_cast<double>(gPeakBytes - before) / static_cast<double>(n);
  }
  state.counters["peak_bytes_per_particle"] = perParticle;
  state.counters["workspace_bytes_per_particle"] = workspace;
}

// The fast stepper on range(2) threads, 20 steps from fresh (range(1) steps an iteration),
// in wall time: several threads work, so one thread's CPU time says nothing. The 1- and
// 2-thread runs of a scene are in one run of the benchmark, for their ratio. `divided`,
// `redone` and `segmented` count phase 1's divisions, those that did not hold and ran
// again, and those kept in order in more than one segment (FastStepper::Divisions), per
// step.
void stepOnThreads(benchmark::State& state, wp::SceneKind scene) {
  const wp::Params params;
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto steps = static_cast<int>(state.range(1));
  const wp::Particles fresh = wp::makeScene(scene, n, 1, params);
  wp::FastStepper stepper(wp::Threading{.threads = static_cast<unsigned>(state.range(2))});
  wp::Particles water;
  for (auto _ : state) {
    water = fresh;
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) stepper.step(water, params, {});
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    benchmark::DoNotOptimize(water.position.data());
    state.SetIterationTime(wall.count() / steps);
  }
  const double done = static_cast<double>(steps) * static_cast<double>(state.iterations());
  state.counters["divided"] = static_cast<double>(stepper.divisions().divided) / done;
  state.counters["redone"] = static_cast<double>(stepper.divisions().redone) / done;
  state.counters["segmented"] = static_cast<double>(stepper.divisions().segmented) / done;
}

// A painting being laid on a 1280x800 card (support/scenes.h's laidPainting, 40 strokes at
// once, every other mirrored: about 60 samples a step, drops now and then), on range(0)
// threads: the 200 steps after the first 200 (some 5,000 to 10,000 particles), in wall time.
void layOnThreads(benchmark::State& state) {
  const wp::Params params;
  const auto laid = wp::laidPainting(1280, 800, 400, 1, 40);
  wp::FastStepper stepper(wp::Threading{.threads = static_cast<unsigned>(state.range(0))});
  auto run = [&](wp::Particles& water, std::size_t from, std::size_t to) {
    for (std::size_t s = from; s < to; ++s) {
      const auto region = static_cast<wp::RegionId>(water.size());
      for (const wp::Vec2& p : laid[s].drop) water.add(p, region);
      stepper.step(water, params, laid[s].brushes);
    }
  };
  wp::Particles start;
  run(start, 0, 200);
  wp::Particles water;
  for (auto _ : state) {
    water = start;
    const auto t0 = std::chrono::steady_clock::now();
    run(water, 200, 400);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - t0;
    state.SetIterationTime(wall.count() / 200);
  }
  state.counters["particles_at_end"] = static_cast<double>(water.size());
}

using wp::Cohesion;
using wp::SceneKind;
using wp::StepperKind;
constexpr Cohesion kWithinD2 = Cohesion::SecondActionDistance;
constexpr Cohesion kUnbounded = Cohesion::Unbounded;

}  // namespace

// The default cohesion (S8 within d2): the fast stepper on every scene, 20 steps from
// fresh. Every acting pair is closer than d1, so a step costs about n times the
// particles within reach of one, whatever the regions' sizes.
BENCHMARK_CAPTURE(stepFromFresh, scattered_fast, SceneKind::Scattered, StepperKind::Fast, kWithinD2)
    ->Args({2000, 20})
    ->Args({20000, 20})
    ->Args({100000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepFromFresh, contour_fast, SceneKind::Contour, StepperKind::Fast, kWithinD2)
    ->Args({2000, 20})
    ->Args({20000, 20})
    ->Args({100000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepFromFresh, pool_fast, SceneKind::Pool, StepperKind::Fast, kWithinD2)
    ->Args({2000, 20})
    ->Args({20000, 20})
    ->Args({100000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// Unbounded cohesion (version-1 paintings): 20 steps from fresh, except the pool beyond
// 2,000, which is one body of water after its first step and so costs n²/2 same-region
// springs a step in any exact stepper (S8 acts at any distance).
BENCHMARK_CAPTURE(stepFromFresh, scattered_fast_unbounded, SceneKind::Scattered, StepperKind::Fast,
                  kUnbounded)
    ->Args({2000, 20})
    ->Args({20000, 20})
    ->Args({100000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepFromFresh, contour_fast_unbounded, SceneKind::Contour, StepperKind::Fast,
                  kUnbounded)
    ->Args({2000, 20})
    ->Args({20000, 20})
    ->Args({100000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepFromFresh, pool_fast_unbounded, SceneKind::Pool, StepperKind::Fast,
                  kUnbounded)
    ->Args({2000, 20})
    ->Args({20000, 2})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// On one and two threads (and more where the machine has them: run with
// --benchmark_filter=OnThreads and add Args rows): docs/benchmarks.md, "Threads".
BENCHMARK_CAPTURE(stepOnThreads, scattered, SceneKind::Scattered)
    ->ArgsProduct({{20000, 100000}, {20}, {1, 2}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepOnThreads, pool, SceneKind::Pool)
    ->ArgsProduct({{20000, 100000}, {20}, {1, 2}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepOnThreads, contour, SceneKind::Contour)
    ->ArgsProduct({{20000, 100000}, {20}, {1, 2}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(layOnThreads)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(2)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The reference, where it finishes: every scene at 2,000, and once the 20,000 scattered
// drops for the ratio (seconds a step, so one iteration).
BENCHMARK_CAPTURE(stepFromFresh, scattered_reference, SceneKind::Scattered, StepperKind::Reference,
                  kWithinD2)
    ->Args({2000, 20})
    ->Args({20000, 20})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepFromFresh, contour_reference, SceneKind::Contour, StepperKind::Reference,
                  kWithinD2)
    ->Args({2000, 20})
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepFromFresh, pool_reference, SceneKind::Pool, StepperKind::Reference, kWithinD2)
    ->Args({2000, 20})
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
// Inks and the tilt: each scene at 20,000 particles, clear, inked with bleed, tilted, one
// after the other.
BENCHMARK_CAPTURE(stepVariant, scattered_clear, SceneKind::Scattered, Variant::Clear)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, scattered_inked, SceneKind::Scattered, Variant::Inked)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, scattered_tilted, SceneKind::Scattered, Variant::Tilted)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, contour_clear, SceneKind::Contour, Variant::Clear)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, contour_inked, SceneKind::Contour, Variant::Inked)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, contour_tilted, SceneKind::Contour, Variant::Tilted)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, pool_clear, SceneKind::Pool, Variant::Clear)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, pool_inked, SceneKind::Pool, Variant::Inked)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepVariant, pool_tilted, SceneKind::Pool, Variant::Tilted)
    ->Args({20000, 20})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(fastMemory, scattered, SceneKind::Scattered, kWithinD2)
    ->Args({100000, 20})
    ->Iterations(1);
BENCHMARK_CAPTURE(fastMemory, pool, SceneKind::Pool, kWithinD2)->Args({100000, 20})->Iterations(1);
BENCHMARK_CAPTURE(fastMemory, contour_unbounded, SceneKind::Contour, kUnbounded)
    ->Args({100000, 20})
    ->Iterations(1);

BENCHMARK_MAIN();
