#include "app/inks.h"

#include "model/ink.h"

#include <algorithm>

namespace wp {

void InkPalette::use(const Rgb& colour) {
  if (colour == kClearWater) return;
  recent_.erase(std::remove(recent_.begin(), recent_.end(), colour), recent_.end());
  recent_.insert(recent_.begin(), colour);
  if (recent_.size() > kMaxColours) recent_.resize(kMaxColours);
}

std::optional<Pigment> meanPigmentNear(const Particles& water, const Vec2& at, double radius) {
  Pigment sum = Pigment::Zero();
  std::size_t count = 0;
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < water.size(); ++i) {
    if ((water.position[i] - at).squaredNorm() > r2) continue;
    sum += water.pigment[i];
    ++count;
  }
  if (count == 0) return std::nullopt;
  return Pigment(sum / static_cast<double>(count));
}

std::optional<Rgb> pickInk(const Particles& water, const Vec2& at, double particleRadius) {
  const std::optional<Pigment> mean = meanPigmentNear(water, at, kPickRadii * particleRadius);
  if (!mean) return std::nullopt;
  return colourOfInk(*mean);
}

}  // namespace wp
