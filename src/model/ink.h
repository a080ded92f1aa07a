// An ink's colour and its pigment (sim/particles.h): what the colour well, the palette, the
// picker and brush scripts' "color" turn into absorbances, and back. A colour is the one
// the ink shows over a white sheet through water of a usual drop's thickness (the renderer
// measures thickness in those units: docs/rendering.md, "Inks"), so a colour chosen is the
// colour seen in a drop's middle; a thinner rim is paler, a thicker pool deeper.
#pragma once

#include "model/document.h"
#include "sim/particles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace wp {

// The deepest a channel of an ink's colour goes: one level of 255 (absorbance ln 255 ≈ 5.5);
// black ink is that dark, not infinitely so.
inline constexpr float kDeepestInkLevel = 1.0f / 255.0f;

inline Pigment inkOfColour(const Rgb& c) {
  // 0 - ln(c), not -ln(c): a full channel is +0, so clear water is Pigment::Zero() bit for
  // bit, as the file reader and every other clear particle have it.
  auto absorb = [](float v) {
    return 0.0 - std::log(static_cast<double>(std::clamp(v, kDeepestInkLevel, 1.0f)));
  };
  return Pigment(absorb(c.r), absorb(c.g), absorb(c.b));
}

inline Rgb colourOfInk(const Pigment& ink) {
  auto level = [](double a) { return static_cast<float>(std::exp(-std::max(0.0, a))); };
  return Rgb{level(ink[0]), level(ink[1]), level(ink[2])};
}

// "#RRGGBB" (either case) as a colour, or nothing.
inline std::optional<Rgb> parseHexColour(std::string_view text) {
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  int v[3];
  for (int k = 0; k < 3; ++k) {
    int byte = 0;
    for (int d = 0; d < 2; ++d) {
      const char ch = text[1 + 2 * k + d];
      int digit = -1;
      if (ch >= '0' && ch <= '9') digit = ch - '0';
      if (ch >= 'a' && ch <= 'f') digit = ch - 'a' + 10;
      if (ch >= 'A' && ch <= 'F') digit = ch - 'A' + 10;
      if (digit < 0) return std::nullopt;
      byte = byte * 16 + digit;
    }
    v[k] = byte;
  }
  return Rgb{v[0] / 255.0f, v[1] / 255.0f, v[2] / 255.0f};
}

inline std::string hexColour(const Rgb& c) {
  auto byte = [](float v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  char text[8];
  std::snprintf(text, sizeof text, "#%02X%02X%02X", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

}  // namespace wp
