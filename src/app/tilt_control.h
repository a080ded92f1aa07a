// The card's tilt in the app (docs/method.md, "The card's tilt"): a small card in the View
// panel, dragged to tilt it, with the angle shown and a Level button; Ctrl+arrows tilt it
// by steps; and, where SDL reports an accelerometer (a tablet PC's), the device's own tilt
// may drive it. The tilt is a parameter: every change goes into the history (replay, the
// time-lapse and re-flow tilt the card when it was tilted) and is undone as one.
#pragma once

#include "app/view.h"
#include "sim/params.h"
#include "sim/particles.h"

#include <SDL.h>

#include <optional>

namespace wp {

// The tilt as one vector on the canvas: its length the angle, its direction downhill
// (degrees along x and y).
Vec2 tiltVector(const Params& params);
// `params` tilted by `tilt` (as tiltVector), its length cut to kMaxTilt and both values
// rounded to a tenth of a degree; flat keeps the direction it had.
Params withTiltVector(Params params, const Vec2& tilt);
inline constexpr double kTiltKeyStep = 5.0;  // degrees a Ctrl+arrow tilts the card by

// The tilt an accelerometer's reading gives (SDL_SENSOR_ACCEL, m/s²: +x to the screen's
// right, +y to its top, +z out of it, gravity read as +9.8 upwards), the screen being the
// canvas seen from above: a device lying flat is a flat card; its bottom edge lowered, the
// water runs down the screen (+y on the canvas).
Vec2 tiltOfGravity(double x, double y, double z);

struct TiltChoice {
  bool apply = false;  // `params` hold a new tilt
  Params params;
  ScreenRect card, level;  // where the card and the Level button were drawn, for the tests
};
// The View panel's tilt: the card (dragged: the pointer's offset from its middle is the
// tilt, its rim 60°), the angle and direction in words, Level, and "follow the device's
// tilt" where `device` (then `followDevice` is its state).
TiltChoice drawTiltControl(const Params& live, bool replaying, bool device, bool& followDevice);

// The device's accelerometer, when SDL reports one; none on most desktops.
class TiltSensor {
 public:
  TiltSensor();
  ~TiltSensor();
  TiltSensor(const TiltSensor&) = delete;
  TiltSensor& operator=(const TiltSensor&) = delete;
  bool present() const { return sensor_ != nullptr; }
  // The tilt the device is held at now (tiltOfGravity), if it can be read.
  bool read(Vec2& tilt);

 private:
  SDL_Sensor* sensor_ = nullptr;
  bool initialized_ = false;
};

// The device's tilt, followed while the user asks (the View panel's "follow the device's
// tilt"; Level stops it): its accelerometer, and when it was read.
class DeviceTilt {
 public:
  bool follow = false;  // the View panel's "follow the device's tilt"
  bool present() const { return sensor_.present(); }

  // Each frame: the device's tilt to apply, when the user follows it (not during the
  // replay), it is time to read it again and it differs from `live`. `first`: the change
  // that begins the undo step all the following is.
  std::optional<Vec2> followed(const Params& live, bool replaying, bool& first);

 private:
  TiltSensor sensor_;  // the device's accelerometer, where SDL reports one
  bool following_ = false;
  double readSeconds_ = 0;
};

}  // namespace wp
