// Saving and loading big paintings: issue "Editable paintings" asks for 1,000,000
// particles each way in under 3 seconds; a recovery file of that size is read once too.
// Run: build/release/bench/waterpaint_bench_file
#include "io/painting_file.h"
#include "io/recovery.h"

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

namespace {

wp::Document bigDocument(std::size_t n) {
  wp::Document d;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(0, 1280), y(0, 800);
  for (std::size_t i = 0; i < n; ++i) {
    d.painting.water.add(wp::Vec2(x(rng), y(rng)), static_cast<wp::RegionId>(i / 7));
  }
  return d;
}

std::string scratchPath() {
  return "/tmp/waterpaint-bench-" + std::to_string(::getpid()) + ".json";
}

void saveBig(benchmark::State& state) {
  const wp::Document d = bigDocument(static_cast<std::size_t>(state.range(0)));
  const std::string path = scratchPath();
  std::string error;
  for (auto _ : state) {
    if (!wp::saveDocument(path, d, error)) state.SkipWithError(error.c_str());
  }
  std::remove(path.c_str());
}

void loadBig(benchmark::State& state) {
  const std::string path = scratchPath();
  std::string error;
  if (!wp::saveDocument(path, bigDocument(static_cast<std::size_t>(state.range(0))), error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto _ : state) {
    wp::Document d;
    if (!wp::loadDocument(path, d, error)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(d.painting.water.position.data());
  }
  std::remove(path.c_str());
}

// Restoring after a crash: the same painting as a recovery file.
void loadRecoveryBig(benchmark::State& state) {
  const std::string folder = scratchPath() + ".d";
  const wp::RecoveryFile file(folder);
  std::string error;
  if (!file.write(bigDocument(static_cast<std::size_t>(state.range(0))), "/somewhere/big.json",
                  true, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto _ : state) {
    wp::Document d;
    wp::RecoveryInfo info;
    if (!wp::loadRecovery(file.path(), d, info, error)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(d.painting.water.position.data());
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
}

}  // namespace

BENCHMARK(saveBig)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(loadBig)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK(loadRecoveryBig)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
