// The view: which part of the canvas the window shows (ViewSettings: zoom, centre), and the
// one place of the arithmetic between screen and canvas: converting points, zooming about
// a point, panning, fitting. Screen points are window coordinates in SDL's units (not
// framebuffer pixels).
#pragma once

#include "model/document.h"

namespace wp {

struct ScreenSize {
  double width = 1280, height = 800;
};

Vec2 screenToCanvas(const ViewSettings& view, const ScreenSize& screen, const Vec2& s);
Vec2 canvasToScreen(const ViewSettings& view, const ScreenSize& screen, const Vec2& c);

inline constexpr double kMinZoom = 0.05, kMaxZoom = 40.0;

// Zooms by `factor`, keeping the canvas point under screen point `s` where it is.
void zoomAt(ViewSettings& view, const ScreenSize& screen, const Vec2& s, double factor);
// Moves the canvas with the pointer: what was under screen point s is under s + delta.
void panBy(ViewSettings& view, const Vec2& screenDelta);
// Shows the whole canvas, centred, with a small margin.
void fitToWindow(ViewSettings& view, const ScreenSize& screen, const Canvas& canvas);

}  // namespace wp
