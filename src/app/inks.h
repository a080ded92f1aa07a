// The brush's inks in the app: the palette of the colours last painted with (the tool
// bar's colour well offers them, with clear water), and the picker (Alt+click, or I), which
// takes the colour of the water under the pointer. The colour itself is BrushSettings::ink,
// saved with the painting; the palette is the app's, for as long as it runs.
#pragma once

#include "model/document.h"
#include "sim/particles.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace wp {

// Clear water's colour: white, no pigment (model/ink.h).
inline constexpr Rgb kClearWater{1.0f, 1.0f, 1.0f};

class InkPalette {
 public:
  static constexpr std::size_t kMaxColours = 8;
  // A stroke was painted in `colour`: it goes first, once (clear water is never listed:
  // the colour well always offers it).
  void use(const Rgb& colour);
  // The colours, the last used first.
  const std::vector<Rgb>& recent() const { return recent_; }

 private:
  std::vector<Rgb> recent_;
};

// The picker takes the mean pigment of the water within kPickRadii particle radii of the
// point it is used at.
inline constexpr double kPickRadii = 3.0;

// The mean pigment of the particles of `water` within `radius` of `at`, in their order;
// nothing where there is no water there.
std::optional<Pigment> meanPigmentNear(const Particles& water, const Vec2& at, double radius);

// The picker: the colour of that mean (colourOfInk), or nothing.
std::optional<Rgb> pickInk(const Particles& water, const Vec2& at, double particleRadius);

}  // namespace wp
