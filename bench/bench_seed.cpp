// Seconds to seed a 4000x3000 picture (the aim: under 2 s). Run:
//   build/release/bench/waterpaint_bench_seed
#include "seed/seed.h"

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include <random>

namespace {

constexpr int kWidth = 4000, kHeight = 3000;

wp::GreyImage toGrey(const cv::Mat& m) {
  wp::GreyImage g;
  g.width = m.cols;
  g.height = m.rows;
  g.pixels.assign(m.datastart, m.dataend);
  return g;
}

// An outline drawing: rings, crossing strokes and curves, lines 4 to 12 pixels thick.
wp::GreyImage drawing() {
  cv::Mat m(kHeight, kWidth, CV_8U, cv::Scalar(255));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> x(0, kWidth - 1), y(0, kHeight - 1), r(30, 400), t(4, 12);
  for (int i = 0; i < 120; ++i) cv::circle(m, {x(rng), y(rng)}, r(rng), cv::Scalar(0), t(rng));
  for (int i = 0; i < 120; ++i)
    cv::line(m, {x(rng), y(rng)}, {x(rng), y(rng)}, cv::Scalar(0), t(rng));
  for (int i = 0; i < 60; ++i) {
    cv::ellipse(m, {x(rng), y(rng)}, {r(rng), r(rng)}, x(rng) % 360, 0, 250, cv::Scalar(0), t(rng));
  }
  return toGrey(m);
}

// A photo: soft-edged shapes of many greys with noise.
wp::GreyImage photo() {
  cv::Mat m(kHeight, kWidth, CV_8U, cv::Scalar(128));
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> x(0, kWidth - 1), y(0, kHeight - 1), r(40, 500), g(0, 255);
  for (int i = 0; i < 150; ++i)
    cv::circle(m, {x(rng), y(rng)}, r(rng), cv::Scalar(g(rng)), cv::FILLED);
  cv::GaussianBlur(m, m, cv::Size(0, 0), 3);
  cv::Mat noisy, noise(m.size(), CV_16S);
  cv::RNG(5).fill(noise, cv::RNG::NORMAL, 0, 6);  // its own generator: the same every run
  m.convertTo(noisy, CV_16S);
  noisy += noise;
  noisy.convertTo(m, CV_8U);
  return toGrey(m);
}

void seed(benchmark::State& state, wp::SeedMode mode) {
  const wp::GreyImage image = mode == wp::SeedMode::Outline ? drawing() : photo();
  wp::SeedOptions options;
  options.spacing = 8;
  options.mode = mode;
  options.canvas = {kWidth, kHeight};
  std::size_t particles = 0, lines = 0;
  for (auto _ : state) {
    wp::SeedResult result;
    std::string error;
    if (!wp::seedFromImage(image, options, result, error)) state.SkipWithError(error.c_str());
    particles = result.particleCount();
    lines = result.lines.size();
    benchmark::DoNotOptimize(result.lines.data());
  }
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["lines"] = static_cast<double>(lines);
}

}  // namespace

BENCHMARK_CAPTURE(seed, outline_4000x3000, wp::SeedMode::Outline)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(seed, edges_4000x3000, wp::SeedMode::Edges)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
