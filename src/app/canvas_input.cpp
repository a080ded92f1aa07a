#include "app/canvas_input.h"

#include "app/shortcuts.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace wp {

bool CanvasInput::handle(const SDL_Event& e, CanvasTarget& to) {
  switch (e.type) {
    case SDL_WINDOWEVENT:
      // Another window took the keyboard and, from now on, the pointer: strokes end here,
      // and a release that then comes elsewhere, or never, costs nothing.
      if (e.window.event != SDL_WINDOWEVENT_FOCUS_LOST) return false;
      panning_ = false;
      return endAll(to.sim);
    case SDL_MOUSEBUTTONDOWN:
      if (e.button.which != SDL_TOUCH_MOUSEID) mouseDown(e.button, to);  // a touch: a finger too
      return false;
    case SDL_MOUSEBUTTONUP:
      if (e.button.which == SDL_TOUCH_MOUSEID) return false;
      if (e.button.button == SDL_BUTTON_MIDDLE) panning_ = false;
      return e.button.button == SDL_BUTTON_LEFT && up(kMousePointer, to);
    case SDL_MOUSEMOTION: return e.motion.which != SDL_TOUCH_MOUSEID && mouseMotion(e.motion, to);
    case SDL_MOUSEWHEEL:
      if (e.wheel.which != SDL_TOUCH_MOUSEID) wheel(e.wheel, to);
      return false;
    case SDL_FINGERDOWN:
    case SDL_FINGERMOTION:
    case SDL_FINGERUP:
      // The mouse's own touch events: the mouse is handled already.
      return e.tfinger.touchId != SDL_MOUSE_TOUCHID && finger(e.tfinger, to);
    default: return false;
  }
}

bool CanvasInput::endAll(SimThread& sim, bool lay) {
  if (!strokes_.active()) return false;
  strokes_.upAll(sim, seconds(), lay);
  return true;
}

// Over a panel's rectangle, while a popup or modal is open, or while a widget is held. Not
// io.WantCaptureMouse: ImGui sets it from the last frame's mouse position, so after a
// stroke released over a panel it still said "panel" for a press on open canvas that came
// in the same frame as the move there, and the stroke after it was lost.
bool CanvasInput::takenByPanels(const Vec2& p, const PanelRects& panels, bool modalOpen) {
  return panels.contain(p) || modalOpen || ImGui::IsAnyItemActive();
}

std::optional<Vec2> CanvasInput::hover() const {
  if (hover_.x() > -1e8) return hover_;
  return std::nullopt;
}

double CanvasInput::seconds() {
  return static_cast<double>(SDL_GetTicks64()) / 1000.0;
}

void CanvasInput::mouseDown(const SDL_MouseButtonEvent& b, CanvasTarget& to) {
  const Vec2 p(b.x, b.y);
  if (takenByPanels(p, to.panels, to.modalOpen)) return;
  if (b.button == SDL_BUTTON_LEFT && (SDL_GetModState() & KMOD_ALT) && !strokes_.active()) {
    // Alt+click: the picker, which paints nothing.
    if (to.pickInk) to.pickInk(screenToCanvas(to.view, to.screen, p));
    return;
  }
  if (b.button == SDL_BUTTON_LEFT) {
    // Shift+click: a straight stroke from where the last one ended, with the tool.
    if ((SDL_GetModState() & KMOD_SHIFT) && lastStrokeEnd_ && !strokes_.active()) {
      down(kMousePointer, canvasToScreen(to.view, to.screen, *lastStrokeEnd_), to);
      move(kMousePointer, p, to);
    } else {
      down(kMousePointer, p, to);
    }
  }
  if (b.button == SDL_BUTTON_MIDDLE) panning_ = true;
}

bool CanvasInput::mouseMotion(const SDL_MouseMotionEvent& m, CanvasTarget& to) {
  hover_ = Vec2(m.x, m.y);
  // The button came up where the app could not see it (outside the window while another
  // program held the pointer): the stroke, or the pan, ended there.
  bool ended = false;
  if (!(m.state & SDL_BUTTON_LMASK) && strokes_.has(kMousePointer)) ended = up(kMousePointer, to);
  if (!(m.state & SDL_BUTTON_MMASK)) panning_ = false;
  if (panning_) panBy(to.view, Vec2(m.xrel, m.yrel));
  move(kMousePointer, hover_, to);
  return ended;
}

void CanvasInput::wheel(const SDL_MouseWheelEvent& w, CanvasTarget& to) {
  if (takenByPanels(hover_, to.panels, to.modalOpen)) return;
  const double steps = w.preciseY != 0 ? w.preciseY : w.y;
  if (ctrlDown(SDL_GetModState())) {
    zoomAt(to.view, to.screen, hover_, std::pow(1.15, steps));
  } else {
    scaleBrushRadius(to.brush, std::pow(1.1, steps));
  }
}

bool CanvasInput::finger(const SDL_TouchFingerEvent& f, CanvasTarget& to) {
  const Vec2 p(f.x * to.screen.width, f.y * to.screen.height);
  if (fingersNavigate_) {
    navigate(f, p, to);
    return false;
  }
  // Each finger is its own brush. ImGui 1.86 does not see fingers, so the panels' rectangles
  // decide what is over a panel. A device's pressure counts once it has varied: one that
  // reports a fixed value (1, or anything else) changes nothing.
  const PointerId id = f.fingerId;
  auto [first, seen] = firstPressure_.emplace(f.touchId, f.pressure);
  if (!seen && first->second != f.pressure) pressureVaries_.insert(f.touchId);
  const double pressure = pressureVaries_.count(f.touchId)
                              ? std::clamp(static_cast<double>(f.pressure), 0.0, 1.0)
                              : 1.0;
  if (f.type == SDL_FINGERDOWN) {
    if (!to.panels.contain(p) && !to.modalOpen) down(id, p, to, pressure);
    return false;
  }
  if (f.type == SDL_FINGERMOTION) {
    move(id, p, to);
    return false;
  }
  return up(id, to);
}

// One finger pans; two pinch (zoom about their midpoint) and pan together.
void CanvasInput::navigate(const SDL_TouchFingerEvent& f, const Vec2& p, CanvasTarget& to) {
  const PointerId id = f.fingerId;
  if (f.type == SDL_FINGERDOWN) {
    if (!to.panels.contain(p)) touches_[id] = p;
  } else if (f.type == SDL_FINGERUP) {
    touches_.erase(id);
  } else if (auto it = touches_.find(id); it != touches_.end()) {
    if (touches_.size() == 1) {
      panBy(to.view, p - it->second);
    } else if (touches_.size() == 2) {
      auto other = touches_.begin();
      if (other->first == id) ++other;
      const Vec2 q = other->second;
      const double before = (it->second - q).norm(), after = (p - q).norm();
      const Vec2 mid0 = (it->second + q) * 0.5, mid1 = (p + q) * 0.5;
      if (before > 1 && after > 1) zoomAt(to.view, to.screen, mid0, after / before);
      panBy(to.view, mid1 - mid0);
    }
    it->second = p;
  }
}

void CanvasInput::down(PointerId id, const Vec2& screenPoint, CanvasTarget& to, double pressure) {
  if (to.replaying) return;
  if (!strokes_.active() && to.beforeStroke) to.beforeStroke();  // one undo step a stroke
  const Vec2 c = screenToCanvas(to.view, to.screen, screenPoint);
  BrushSettings b = to.brush;
  // A pen's or finger's pressure, where the device reports one that varies: the radius or
  // the flow times the pressure (the View panel's choice), within their ranges.
  if (pressure < 1 && pressureScales_ == PressureScales::Radius)
    b.radius = clampBrushRadius(b.radius * std::max(pressure, 0.1));
  if (pressure < 1 && pressureScales_ == PressureScales::Flow)
    b.flow = clampBrushFlow(b.flow * std::max(pressure, 0.1));
  strokes_.down(id, c, b, to.sim.current()->params, to.sim, seconds());
}

void CanvasInput::move(PointerId id, const Vec2& screenPoint, CanvasTarget& to) {
  if (!strokes_.has(id)) return;
  strokes_.move(id, screenToCanvas(to.view, to.screen, screenPoint), to.sim);
}

bool CanvasInput::up(PointerId id, CanvasTarget& to) {
  if (id == kMousePointer && strokes_.has(id) && hover())
    lastStrokeEnd_ = screenToCanvas(to.view, to.screen, hover_);
  return strokes_.up(id, to.sim, seconds());
}

}  // namespace wp
