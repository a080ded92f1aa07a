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

// A rectangle in screen points.
struct ScreenRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(const Vec2& p) const {
    return p.x() >= x0 && p.x() < x1 && p.y() >= y0 && p.y() < y1;
  }
};

Vec2 screenToCanvas(const ViewSettings& view, const ScreenSize& screen, const Vec2& s);
Vec2 canvasToScreen(const ViewSettings& view, const ScreenSize& screen, const Vec2& c);

// Zooms by `factor`, keeping the canvas point under screen point `s` where it is.
void zoomAt(ViewSettings& view, const ScreenSize& screen, const Vec2& s, double factor);
// Moves the canvas with the pointer: what was under screen point s is under s + delta.
void panBy(ViewSettings& view, const Vec2& screenDelta);
// Shows the whole canvas centred in `area` (the part of the window the panels leave free,
// Workspace::freeArea), with a small margin.
void fitToWindow(ViewSettings& view, const ScreenSize& screen, const ScreenRect& area,
                 const Canvas& canvas);

}  // namespace wp
