// Brush scripts: brush samples to apply at given steps, for batch runs and tests.
//   {"samples": [{"step": 0, "x": 100, "y": 80, "radius": 12, "mode": "push"}, ...]}
// Each sample acts in phase 2 of step `step` (0-based, counted from the start of the run),
// in list order. Paint and drop samples take an optional "color": "#RRGGBB", the ink of
// the water they lay. {"step": s, "mode": "tilt", "angle": a, "direction": d} tilts the
// card from step s on (degrees: 0 to 60, and downhill on the canvas, 0 = +x, 90 = +y).
#pragma once

#include "sim/brush.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace wp {

inline constexpr std::size_t kMaxBrushScriptBytes = std::size_t{256} << 20;

class BrushScript {
 public:
  // Appends a sample; samples of one step keep the order they were added in.
  void add(std::uint64_t step, const BrushSample& sample);
  // The samples of one step, in order (empty when there are none).
  std::span<const BrushSample> at(std::uint64_t step) const;
  std::size_t size() const { return brushes_.size(); }
  // The card's tilt from a step on: its angle and downhill direction, in degrees.
  struct Tilt {
    std::uint64_t step = 0;
    double angle = 0, direction = 90;
  };
  // The tilts, in the script's order: of those at one step, the last given holds.
  void setTilts(std::vector<Tilt> tilts);
  // The tilt set at `step`, if the script sets one there.
  const Tilt* tiltAt(std::uint64_t step) const;

 private:
  std::vector<Tilt> tilts_;           // sorted by step
  std::vector<std::uint64_t> steps_;  // sorted
  std::vector<BrushSample> brushes_;  // brushes_[i] acts at steps_[i]
};

// On failure returns false, says what is wrong and where, and leaves `out` untouched.
bool parseBrushScript(std::string_view text, BrushScript& out, std::string& error);
bool loadBrushScript(const std::string& path, BrushScript& out, std::string& error);

}  // namespace wp
