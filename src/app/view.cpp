#include "app/view.h"

#include <algorithm>

namespace wp {

Vec2 screenToCanvas(const ViewSettings& view, const ScreenSize& screen, const Vec2& s) {
  return Vec2(view.centerX + (s.x() - screen.width * 0.5) / view.zoom,
              view.centerY + (s.y() - screen.height * 0.5) / view.zoom);
}

Vec2 canvasToScreen(const ViewSettings& view, const ScreenSize& screen, const Vec2& c) {
  return Vec2((c.x() - view.centerX) * view.zoom + screen.width * 0.5,
              (c.y() - view.centerY) * view.zoom + screen.height * 0.5);
}

void zoomAt(ViewSettings& view, const ScreenSize& screen, const Vec2& s, double factor) {
  const Vec2 anchor = screenToCanvas(view, screen, s);
  view.zoom = std::clamp(view.zoom * factor, kZoomRange.lo, kZoomRange.hi);
  const Vec2 moved = screenToCanvas(view, screen, s);
  view.centerX += anchor.x() - moved.x();
  view.centerY += anchor.y() - moved.y();
}

void panBy(ViewSettings& view, const Vec2& screenDelta) {
  view.centerX -= screenDelta.x() / view.zoom;
  view.centerY -= screenDelta.y() / view.zoom;
}

void fitToWindow(ViewSettings& view, const ScreenSize& screen, const ScreenRect& area,
                 const Canvas& canvas) {
  const double margin = 0.95;
  const double w = std::max(area.width(), 1.0), h = std::max(area.height(), 1.0);
  view.zoom = std::clamp(margin * fittingZoom(canvas, w, h), kZoomRange.lo, kZoomRange.hi);
  // The canvas's centre on the area's: canvasToScreen(centre) = area's centre.
  view.centerX = canvas.width * 0.5 - ((area.x0 + area.x1) * 0.5 - screen.width * 0.5) / view.zoom;
  view.centerY =
      canvas.height * 0.5 - ((area.y0 + area.y1) * 0.5 - screen.height * 0.5) / view.zoom;
}

}  // namespace wp
