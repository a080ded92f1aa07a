#include "app/pointer_input.h"

#include <cmath>

namespace wp {
namespace {

// Brush centres and radii on a grid of 1/16 canvas unit: far below what shows, and short
// to write in the painting's history ("1234.5625", not seventeen digits).
double onGrid(double v) {
  return std::round(v * 16.0) / 16.0;
}

BrushSample onGrid(BrushSample b) {
  b.center = Vec2(onGrid(b.center.x()), onGrid(b.center.y()));
  b.radius = std::max(onGrid(b.radius), 1.0 / 16);
  return b;
}

void handOver(PointerId id, std::vector<BrushSample>& samples, SimThread& sim) {
  for (BrushSample& b : samples) b = onGrid(b);
  sim.addSamples(id, samples);
}

}  // namespace

bool PointerInput::down(PointerId id, const Vec2& canvasPoint, const BrushSettings& brush,
                        const Params& params, SimThread& sim) {
  const bool starts = pointers_.empty();
  if (has(id)) up(id, sim);
  auto [it, inserted] = pointers_.emplace(
      id,
      Pointer{brush.tool, StrokeSampler(brush.tool, brush.radius, paintSpacing(brush, params))});
  scratch_.clear();
  it->second.sampler.begin(canvasPoint, scratch_);
  handOver(id, scratch_, sim);
  // Push (S9–S14) and erase act at the pointer in every step while it is held down.
  if (brush.tool != BrushMode::Paint)
    sim.holdBrush(id, onGrid(it->second.sampler.sampleAt(canvasPoint)));
  return starts && inserted;
}

void PointerInput::move(PointerId id, const Vec2& canvasPoint, SimThread& sim) {
  auto it = pointers_.find(id);
  if (it == pointers_.end()) return;
  scratch_.clear();
  it->second.sampler.moveTo(canvasPoint, scratch_);
  handOver(id, scratch_, sim);
  if (it->second.mode != BrushMode::Paint)
    sim.holdBrush(id, onGrid(it->second.sampler.sampleAt(canvasPoint)));
}

bool PointerInput::up(PointerId id, SimThread& sim) {
  auto it = pointers_.find(id);
  if (it == pointers_.end()) return false;
  sim.releaseBrush(id);
  pointers_.erase(it);
  return pointers_.empty();
}

void PointerInput::upAll(SimThread& sim) {
  for (const auto& entry : pointers_) sim.releaseBrush(entry.first);
  pointers_.clear();
}

}  // namespace wp
