// The mouse and the fingers on the canvas: strokes (through PointerInput), the middle
// button's pan, the wheel's brush size and Ctrl+wheel zoom, Shift+click straight strokes,
// Alt+click's picker, touch pressure, and fingers that pan and pinch instead of painting.
// The panels take a press before the canvas does (takenByPanels). The App hands it the
// pointer's SDL events and what they act on (CanvasTarget); ImGui has seen each event first.
#pragma once

#include "app/panel_rects.h"
#include "app/pointer_input.h"
#include "app/sim_thread.h"
#include "app/view.h"
#include "model/document.h"

#include <SDL.h>

#include <functional>
#include <map>
#include <optional>
#include <set>

namespace wp {

// What one event acts on, the App's as it is now.
struct CanvasTarget {
  ViewSettings& view;
  ScreenSize screen;
  BrushSettings& brush;
  SimThread& sim;
  const PanelRects& panels;            // every panel drawn last frame
  bool modalOpen = false;              // a popup or modal is open: it takes the pointer
  bool replaying = false;              // the replay is to watch: the painting waits unchanged
  std::function<void()> beforeStroke;  // the state before a stroke becomes an undo step
  // Alt+click: the picker takes the colour of the water at this canvas point (no stroke).
  std::function<void(const Vec2&)> pickInk;
};

class CanvasInput {
 public:
  // A mouse button, the mouse's motion, the wheel or a finger; any other event is left
  // alone. True when a stroke of the painting ended (the last pointer came up).
  bool handle(const SDL_Event& e, CanvasTarget& to);
  // Every stroke ended now, each keeping what it painted (`lay`: a drop held is laid; not
  // when the painting under it is being replaced), and the pan let go. True when a stroke
  // was under way.
  bool endAll(SimThread& sim, bool lay = true);

  // Whether the panels, not the canvas, take a press (or the wheel) at screen point p.
  static bool takenByPanels(const Vec2& p, const PanelRects& panels, bool modalOpen);

  bool strokeActive() const { return strokes_.active(); }
  std::optional<PointerInput::DropPreview> dropPreview() const {
    return strokes_.dropPreview(seconds());
  }
  // The mouse, in screen points, once it has moved over the window.
  std::optional<Vec2> hover() const;
  // The View panel's "fingers pan and pinch", and "pressure scales".
  bool& fingersNavigate() { return fingersNavigate_; }
  PressureScales& pressureScales() { return pressureScales_; }
  // Where the last mouse stroke ended, a canvas point (Shift+click starts from there).
  const std::optional<Vec2>& lastStrokeEnd() const { return lastStrokeEnd_; }

 private:
  static double seconds();  // now, for the dropper
  void mouseDown(const SDL_MouseButtonEvent& b, CanvasTarget& to);
  bool mouseMotion(const SDL_MouseMotionEvent& m, CanvasTarget& to);
  void wheel(const SDL_MouseWheelEvent& w, CanvasTarget& to);
  bool finger(const SDL_TouchFingerEvent& f, CanvasTarget& to);
  void navigate(const SDL_TouchFingerEvent& f, const Vec2& p, CanvasTarget& to);
  // `pressure`: 1, or a touch's pressure where its device reports one that varies.
  void down(PointerId id, const Vec2& screenPoint, CanvasTarget& to, double pressure = 1);
  void move(PointerId id, const Vec2& screenPoint, CanvasTarget& to);
  bool up(PointerId id, CanvasTarget& to);

  PointerInput strokes_;
  Vec2 hover_ = Vec2(-1e9, -1e9);  // the mouse, screen points; far off until it moves
  bool panning_ = false;           // the middle button held
  bool fingersNavigate_ = false;
  std::map<PointerId, Vec2> touches_;  // fingers down while navigating, screen points
  PressureScales pressureScales_ = PressureScales::Radius;
  std::map<SDL_TouchID, float> firstPressure_;  // each touch device's first pressure
  std::set<SDL_TouchID> pressureVaries_;        // devices whose pressure has varied
  std::optional<Vec2> lastStrokeEnd_;
};

}  // namespace wp
