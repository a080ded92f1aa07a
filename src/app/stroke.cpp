#include "app/stroke.h"

#include <algorithm>
#include <cmath>

namespace wp {
namespace {

std::uint64_t latticeKey(long long i, long long j) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
         static_cast<std::uint32_t>(j);
}

}  // namespace

double paintSpacing(const BrushSettings& brush, const Params& params) {
  const double flow = std::clamp(brush.flow, 0.05, 16.0);
  return 2.0 * params.particleRadius / std::sqrt(flow);
}

StrokeSampler::StrokeSampler(BrushMode mode, double radius, double spacing)
    : mode_(mode), radius_(radius), spacing_(spacing) {}

void StrokeSampler::begin(const Vec2& start, std::vector<BrushSample>& out) {
  origin_ = last_ = start;
  carried_ = 0;
  laid_.clear();
  if (mode_ == BrushMode::Paint) {
    stampPaint(start, out);
  } else {
    out.push_back(sampleAt(start));
  }
}

void StrokeSampler::moveTo(const Vec2& to, std::vector<BrushSample>& out) {
  const Vec2 from = last_;
  const double length = (to - from).norm();
  last_ = to;
  if (length == 0) return;
  const Vec2 dir = (to - from) / length;
  if (mode_ == BrushMode::Paint) {
    // The disc swept along the path fills the lattice points it covers, each once.
    const double h = std::max(0.5, std::min(spacing_, radius_) * 0.5);
    const int n = static_cast<int>(std::ceil(length / h));
    for (int k = 1; k <= n; ++k) stampPaint(k == n ? to : Vec2(from + dir * (k * h)), out);
    return;
  }
  const double spacing = std::max(0.5, radius_ * 0.25);
  double at = spacing - carried_;
  while (at <= length) {
    out.push_back(sampleAt(from + dir * at));
    at += spacing;
  }
  carried_ = length - (at - spacing);
}

void StrokeSampler::stampPaint(const Vec2& c, std::vector<BrushSample>& out) {
  // A brush narrower than the lattice lays one line of water along its centre.
  const double r = std::max(radius_, spacing_ * 0.5);
  const Vec2 rel = (c - origin_) / spacing_;
  const double rr = r / spacing_;
  const long long i0 = static_cast<long long>(std::floor(rel.x() - rr));
  const long long i1 = static_cast<long long>(std::ceil(rel.x() + rr));
  const long long j0 = static_cast<long long>(std::floor(rel.y() - rr));
  const long long j1 = static_cast<long long>(std::ceil(rel.y() + rr));
  for (long long j = j0; j <= j1; ++j) {
    for (long long i = i0; i <= i1; ++i) {
      const Vec2 p = origin_ + Vec2(static_cast<double>(i), static_cast<double>(j)) * spacing_;
      if ((p - c).squaredNorm() > r * r) continue;
      if (!laid_.insert(latticeKey(i, j)).second) continue;
      out.push_back(BrushSample{p, radius_, BrushMode::Paint});
    }
  }
}

}  // namespace wp
