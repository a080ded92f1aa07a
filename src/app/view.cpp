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
  view.zoom = std::clamp(view.zoom * factor, kMinZoom, kMaxZoom);
  const Vec2 moved = screenToCanvas(view, screen, s);
  view.centerX += anchor.x() - moved.x();
  view.centerY += anchor.y() - moved.y();
}

void panBy(ViewSettings& view, const Vec2& screenDelta) {
  view.centerX -= screenDelta.x() / view.zoom;
  view.centerY -= screenDelta.y() / view.zoom;
}

void fitToWindow(ViewSettings& view, const ScreenSize& screen, const Canvas& canvas) {
  const double margin = 0.95;
  view.zoom =
      std::clamp(margin * std::min(screen.width / canvas.width, screen.height / canvas.height),
                 kMinZoom, kMaxZoom);
  view.centerX = canvas.width * 0.5;
  view.centerY = canvas.height * 0.5;
}

}  // namespace wp
