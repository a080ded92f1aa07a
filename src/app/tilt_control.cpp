#include "app/tilt_control.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace wp {
namespace {

constexpr double kDegrees = 180.0 / kPi;

double tenths(double v) {
  return std::round(v * 10.0) / 10.0;
}

}  // namespace

Vec2 tiltVector(const Params& params) {
  const double d = params.tiltDirection / kDegrees;
  return Vec2(params.tilt * std::cos(d), params.tilt * std::sin(d));
}

Params withTiltVector(Params params, const Vec2& tilt) {
  const double angle = std::min(tilt.norm(), kMaxTilt);
  params.tilt = tenths(angle);
  if (params.tilt > 0) {
    double direction = std::atan2(tilt.y(), tilt.x()) * kDegrees;
    if (direction < 0) direction += 360;
    params.tiltDirection = tenths(direction) >= 360 ? 0 : tenths(direction);
  } else {
    params.tilt = 0;
  }
  return params;
}

Vec2 tiltOfGravity(double x, double y, double z) {
  // Gravity along the screen points opposite to the reading's part in it; the canvas's y
  // runs down the screen.
  const double along = std::hypot(x, y);
  if (!(along > 1e-9) || !std::isfinite(along) || !std::isfinite(z)) return Vec2::Zero();
  const double angle = std::atan2(along, std::max(z, 0.0)) * kDegrees;
  return Vec2(-x / along, y / along) * std::min(angle, kMaxTilt);
}

TiltChoice drawTiltControl(const Params& live, bool replaying, bool device, bool& followDevice) {
  TiltChoice choice;
  choice.params = live;
  ImGui::BeginDisabled(replaying || followDevice);
  ImGui::TextUnformatted("Tilt the card");
  // The card, seen from above: a dot where downhill is, as far out as it is tilted.
  const float side = ImGui::GetFrameHeight() * 5;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("tilt card", ImVec2(side, side));
  choice.card = ScreenRect{at.x, at.y, at.x + side, at.y + side};
  const ImVec2 middle(at.x + side / 2, at.y + side / 2);
  const float reach = side / 2 - 6;
  if (ImGui::IsItemActive()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const Vec2 pointer((m.x - middle.x) / reach, (m.y - middle.y) / reach);
    const Params tilted = withTiltVector(live, pointer * kMaxTilt);
    if (tilted != live) {
      choice.params = tilted;
      choice.apply = true;
    }
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 edge = ImGui::GetColorU32(ImGuiCol_Border);
  draw->AddRectFilled(ImVec2(at.x + 2, at.y + 2), ImVec2(at.x + side - 2, at.y + side - 2),
                      ImGui::GetColorU32(ImGuiCol_FrameBg), 6);
  draw->AddRect(ImVec2(at.x + 2, at.y + 2), ImVec2(at.x + side - 2, at.y + side - 2), edge, 6);
  draw->AddCircle(middle, reach * 0.5f, edge, 32);  // 30°
  const Vec2 v = tiltVector(choice.params) / kMaxTilt * reach;
  const ImVec2 dot(middle.x + static_cast<float>(v.x()), middle.y + static_cast<float>(v.y()));
  const ImU32 ink = ImGui::GetColorU32(ImGuiCol_SliderGrabActive);
  draw->AddLine(middle, dot, ink, 2);
  draw->AddCircleFilled(dot, 5, ink);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Drag to tilt the card: the water runs towards the dot, farther out is steeper\n"
        "(the rim is 60 degrees, the ring 30). Big drops run and leave small ones behind;\n"
        "small drops hold on. Ctrl+arrows tilt it by 5 degrees, Ctrl+L lays it flat.");
  if (choice.params.tilt > 0) {
    ImGui::Text("%.1f degrees, downhill %.0f", choice.params.tilt, choice.params.tiltDirection);
  } else {
    ImGui::TextDisabled("flat");
  }
  ImGui::BeginDisabled(choice.params.tilt == 0);
  if (ImGui::Button("Level")) {
    choice.params = withTiltVector(live, Vec2::Zero());
    choice.apply = live.tilt != 0;
  }
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  choice.level = ScreenRect{a.x, a.y, b.x, b.y};
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  if (device) {
    ImGui::BeginDisabled(replaying);
    ImGui::Checkbox("follow the device's tilt", &followDevice);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("Tilt the tablet itself: its accelerometer tilts the card");
  }
  return choice;
}

TiltSensor::TiltSensor() {
  if (SDL_InitSubSystem(SDL_INIT_SENSOR) != 0) return;
  initialized_ = true;
  for (int i = 0; i < SDL_NumSensors(); ++i) {
    if (SDL_SensorGetDeviceType(i) == SDL_SENSOR_ACCEL) {
      sensor_ = SDL_SensorOpen(i);
      if (sensor_) break;
    }
  }
}

TiltSensor::~TiltSensor() {
  if (sensor_) SDL_SensorClose(sensor_);
  if (initialized_) SDL_QuitSubSystem(SDL_INIT_SENSOR);
}

bool TiltSensor::read(Vec2& tilt) {
  if (!sensor_) return false;
  SDL_SensorUpdate();
  float g[3] = {0, 0, 0};
  if (SDL_SensorGetData(sensor_, g, 3) != 0) return false;
  tilt = tiltOfGravity(g[0], g[1], g[2]);
  return true;
}

std::optional<Vec2> DeviceTilt::followed(const Params& live, bool replaying, bool& first) {
  if (!follow || replaying) {
    following_ = false;
    return std::nullopt;
  }
  // Read a few times a second, and changed only by a degree or more: the history holds a
  // parameter change each time. All of it one undo step, from when the user turned it on.
  const double now = static_cast<double>(SDL_GetTicks64()) / 1000.0;
  if (following_ && now - readSeconds_ < 0.2) return std::nullopt;
  readSeconds_ = now;
  Vec2 tilt;
  if (!sensor_.read(tilt)) return std::nullopt;
  if ((tilt - tiltVector(live)).norm() < 1.0) return std::nullopt;
  first = !following_;
  following_ = true;
  return tilt;
}

}  // namespace wp
