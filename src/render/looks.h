// Looks: named sets of sheet and render settings that the Render panel offers and
// `waterpaint-cli render --preset` applies. A look is only a starting point: choosing one
// sets the values, which the painting saves like any other setting (no look's name is
// stored, so a tweaked look is simply the painting's own settings).
#pragma once

#include "model/document.h"

#include <array>
#include <string>

namespace wp {

struct Look {
  const char* name;         // on the command line
  const char* label;        // in the Render panel
  const char* description;  // its tooltip
  Rgb sheet;
  float texture;
  Rgb tint;
  float tintStrength;
};

// The first is the defaults of a new painting.
inline const std::array<Look, 4> kLooks = {{
    {"clear", "Clear water on paper", "no colour of its own: the warm paper seen through it",
     SheetSettings{}.color, SheetSettings{}.texture, RenderSettings{}.tint,
     RenderSettings{}.tintStrength},
    {"white",
     "Clear water on white",
     "a smooth white sheet, as in a studio photo",
     {0.97f, 0.97f, 0.96f},
     0.15f,
     RenderSettings{}.tint,
     0.0f},
    {"coloured",
     "Clear water on coloured card",
     "a blue-grey card seen through clear water",
     {0.55f, 0.66f, 0.74f},
     0.45f,
     RenderSettings{}.tint,
     0.0f},
    {"ink",
     "Ink-tinted water",
     "indigo ink in the water, deepest where the water is",
     SheetSettings{}.color,
     SheetSettings{}.texture,
     {0.16f, 0.24f, 0.55f},
     0.55f},
}};

// Sets the look's values; the light, refraction, drop size and the rest stay as they are.
inline void applyLook(const Look& look, SheetSettings& sheet, RenderSettings& render) {
  sheet.color = look.sheet;
  sheet.texture = look.texture;
  render.tint = look.tint;
  render.tintStrength = look.tintStrength;
}

// The look of that name, or nullptr.
inline const Look* findLook(const std::string& name) {
  for (const Look& look : kLooks)
    if (name == look.name) return &look;
  return nullptr;
}

}  // namespace wp
