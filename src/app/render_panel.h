// The Render panel's contents (Dear ImGui): sheet, light, water and view settings. The
// app calls it inside its own ImGui::Begin/End.
#pragma once

#include "model/document.h"

#include <functional>

namespace wp {

// Draws the widgets; true when the user changed any setting this frame. `aboutUnderlay`,
// when given, draws more about the underlay picture, after its own settings.
bool renderPanel(SheetSettings& sheet, RenderSettings& render, ViewSettings& view,
                 const std::function<void()>& aboutUnderlay = nullptr);

}  // namespace wp
