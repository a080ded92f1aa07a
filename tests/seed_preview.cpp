// A debug view for seeding, to judge by eye: the picture in grey, each seeded line in its
// own colour, a dot per particle, rings drawn closed. Not a test; not installed.
//   waterpaint_seed_preview IMAGE SPACING OUT.png [edges] [zoom] [dot radius, picture pixels]
#include "seed/seed.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s IMAGE SPACING OUT.png [edges] [zoom] [dot radius]\n", argv[0]);
    return 2;
  }
  wp::GreyImage image;
  std::string error;
  if (!wp::loadGreyImage(argv[1], image, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  wp::SeedOptions options;
  options.spacing = std::atof(argv[2]);
  options.canvas = {image.width, image.height};
  if (argc > 4 && std::string(argv[4]) == "edges") options.mode = wp::SeedMode::Edges;
  const double zoom = argc > 5 ? std::atof(argv[5]) : 1.0;
  const double dot = argc > 6 ? std::atof(argv[6]) : 1.5;
  wp::SeedResult seed;
  if (!wp::seedFromImage(image, options, seed, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  cv::Mat grey(image.height, image.width, CV_8U, image.pixels.data()), view;
  cv::resize(grey, view, cv::Size(), zoom, zoom, cv::INTER_NEAREST);
  cv::cvtColor(view, view, cv::COLOR_GRAY2BGR);
  view = view * 0.5 + cv::Scalar(110, 110, 110);
  const int shift = 4;  // sub-pixel drawing
  auto at = [&](const wp::Vec2& p) {
    return cv::Point(static_cast<int>(p.x() * zoom * (1 << shift)),
                     static_cast<int>(p.y() * zoom * (1 << shift)));
  };
  for (std::size_t i = 0; i < seed.lines.size(); ++i) {
    const auto& line = seed.lines[i];
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<double>((i * 47) % 180), 255, 220)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    const cv::Scalar colour(c[0], c[1], c[2]);
    for (std::size_t k = 0; k + 1 < line.particles.size(); ++k)
      cv::line(view, at(line.particles[k]), at(line.particles[k + 1]), colour, 1, cv::LINE_AA,
               shift);
    if (line.closed && line.particles.size() > 2)
      cv::line(view, at(line.particles.back()), at(line.particles.front()), colour, 1, cv::LINE_AA,
               shift);
    for (const wp::Vec2& p : line.particles)
      cv::circle(view, at(p), static_cast<int>(dot * zoom * (1 << shift)), colour, cv::FILLED,
                 cv::LINE_AA, shift);
  }
  cv::imwrite(argv[3], view);
  std::printf("{\"particles\":%zu,\"lines\":%zu}\n", seed.particleCount(), seed.lines.size());
  return 0;
}
