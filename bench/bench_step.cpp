// Milliseconds per step of each stepper on scattered drops. Run: build/bench/waterpaint_bench
#include "sim/stepper.h"

#include <benchmark/benchmark.h>

#include <random>

namespace {

// n drops scattered uniformly, each its own region, with a mean spacing of about 6 units.
wp::Particles scatteredDrops(std::size_t n) {
  const double side = 6.0 * std::sqrt(static_cast<double>(n));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, side);
  wp::Particles w;
  for (std::size_t i = 0; i < n; ++i) w.add(wp::Vec2(u(rng), u(rng)), static_cast<wp::RegionId>(i));
  return w;
}

void stepScattered(benchmark::State& state, wp::StepperKind kind) {
  const wp::Params params;
  const wp::Particles start = scatteredDrops(static_cast<std::size_t>(state.range(0)));
  const auto stepper = wp::makeStepper(kind);
  wp::Particles water = start;
  for (auto _ : state) {
    stepper->step(water, params, {});
    benchmark::DoNotOptimize(water.position.data());
  }
  state.counters["particles"] = static_cast<double>(water.size());
}

}  // namespace

BENCHMARK_CAPTURE(stepScattered, reference, wp::StepperKind::Reference)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stepScattered, fast, wp::StepperKind::Fast)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
