// The Render panel's contents (Dear ImGui): sheet, light, water and view settings. The
// app calls it inside its own ImGui::Begin/End.
#pragma once

#include "model/document.h"

namespace wp {

// Draws the widgets; true when the user changed any setting this frame.
bool renderPanel(SheetSettings& sheet, RenderSettings& render, ViewSettings& view);

}  // namespace wp
