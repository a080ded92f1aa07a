// Pictures with known lines for the seeding tests, drawn with OpenCV, and the measures of
// what seeding promises (distance to a line, gaps between neighbours, closest pairs).
#pragma once

#include "seed/seed.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wp::test {

// A white sheet to draw dark lines on.
inline cv::Mat whiteSheet(int width, int height) {
  return cv::Mat(height, width, CV_8U, cv::Scalar(255));
}

inline GreyImage toGrey(const cv::Mat& m) {
  GreyImage g;
  g.width = m.cols;
  g.height = m.rows;
  g.pixels.assign(m.datastart, m.dataend);
  return g;
}

// OpenCV draws with integer pixel centres at integers; the seed puts pixel (x, y)'s centre
// at (x + 0.5, y + 0.5). This converts a point given to OpenCV into seed coordinates.
inline Vec2 drawn(double x, double y) {
  return {x + 0.5, y + 0.5};
}

inline double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Every particle of a seed, line after line.
inline std::vector<Vec2> allParticles(const SeedResult& r) {
  std::vector<Vec2> all;
  for (const SeedLine& line : r.lines)
    all.insert(all.end(), line.particles.begin(), line.particles.end());
  return all;
}

// Distances between neighbours along each line (the closure of a ring included).
inline std::vector<double> neighbourGaps(const SeedLine& line) {
  std::vector<double> gaps;
  for (std::size_t k = 1; k < line.particles.size(); ++k)
    gaps.push_back((line.particles[k] - line.particles[k - 1]).norm());
  if (line.closed && line.particles.size() > 2)
    gaps.push_back((line.particles.front() - line.particles.back()).norm());
  return gaps;
}

// The smallest distance between two particles that are not neighbours on one line.
inline double closestNonNeighbours(const SeedResult& r) {
  struct Q {
    Vec2 p;
    std::size_t line, index;
  };
  std::vector<Q> all;
  for (std::size_t l = 0; l < r.lines.size(); ++l)
    for (std::size_t k = 0; k < r.lines[l].particles.size(); ++k)
      all.push_back({r.lines[l].particles[k], l, k});
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].line == all[j].line) {
        const std::size_t n = r.lines[all[i].line].particles.size();
        const std::size_t d = all[j].index - all[i].index;
        if (d == 1 || (r.lines[all[i].line].closed && d == n - 1)) continue;
      }
      best = std::min(best, (all[i].p - all[j].p).norm());
    }
  }
  return best;
}

}  // namespace wp::test
