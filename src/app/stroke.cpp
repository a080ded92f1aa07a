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
  const double flow = clampBrushFlow(brush.flow);  // model/document.h's one range
  return 2.0 * params.particleRadius / std::sqrt(flow);
}

StrokeSampler::StrokeSampler(BrushMode mode, double radius, double spacing)
    : mode_(mode), radius_(radius), spacing_(spacing) {}

void StrokeSampler::begin(const Vec2& start, std::vector<BrushSample>& out) {
  origin_ = last_ = start;
  carried_ = 0;
  laid_.clear();
  if (mode_ == BrushMode::Paint) {
    sweepPaint(start, start, out);
  } else {
    out.push_back(sampleAt(start));
  }
}

void StrokeSampler::moveTo(const Vec2& to, std::vector<BrushSample>& out) {
  const Vec2 from = last_;
  const double length = (to - from).norm();
  last_ = to;
  if (length == 0) return;
  if (mode_ == BrushMode::Paint) {
    sweepPaint(from, to, out);
    return;
  }
  points_.clear();
  carried_ = pointsAlong(from, to, std::max(0.5, radius_ * 0.25), carried_, points_);
  for (const Vec2& p : points_) out.push_back(sampleAt(p));
}

double pointsAlong(const Vec2& from, const Vec2& to, double spacing, double carried,
                   std::vector<Vec2>& out) {
  const double length = (to - from).norm();
  if (length == 0) return carried;
  const Vec2 dir = (to - from) / length;
  double at = spacing - carried;
  while (at <= length) {
    out.push_back(from + dir * at);
    at += spacing;
  }
  return length - (at - spacing);
}

void StrokeSampler::sweepPaint(const Vec2& from, const Vec2& to, std::vector<BrushSample>& out) {
  // The lattice points within the radius of the path (the disc swept along it), each once,
  // in order along the path: the same points however the path is cut into moves. A brush
  // narrower than the lattice lays one line of water along its centre.
  const double r = std::max(radius_, spacing_ * 0.5) + kReach;
  const Vec2 lo = from.cwiseMin(to) - Vec2(r, r), hi = from.cwiseMax(to) + Vec2(r, r);
  const Vec2 ab = to - from;
  const double ab2 = ab.squaredNorm();
  struct Found {
    double t;
    long long i, j;
    Vec2 p;
  };
  std::vector<Found> found;
  const auto i0 = static_cast<long long>(std::floor((lo.x() - origin_.x()) / spacing_));
  const auto i1 = static_cast<long long>(std::ceil((hi.x() - origin_.x()) / spacing_));
  const auto j0 = static_cast<long long>(std::floor((lo.y() - origin_.y()) / spacing_));
  const auto j1 = static_cast<long long>(std::ceil((hi.y() - origin_.y()) / spacing_));
  for (long long j = j0; j <= j1; ++j) {
    for (long long i = i0; i <= i1; ++i) {
      const Vec2 p = origin_ + Vec2(static_cast<double>(i), static_cast<double>(j)) * spacing_;
      const double t = ab2 > 0 ? std::clamp((p - from).dot(ab) / ab2, 0.0, 1.0) : 0.0;
      if ((p - (from + t * ab)).squaredNorm() > r * r) continue;
      if (laid_.count(latticeKey(i, j))) continue;
      found.push_back(Found{t, i, j, p});
    }
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    return a.t != b.t ? a.t < b.t : (a.j != b.j ? a.j < b.j : a.i < b.i);
  });
  for (const Found& f : found) {
    laid_.insert(latticeKey(f.i, f.j));
    out.push_back(BrushSample{f.p, radius_, BrushMode::Paint});
  }
}

}  // namespace wp
