#include "app/pointer_input.h"

namespace wp {

bool PointerInput::down(PointerId id, const Vec2& canvasPoint, const BrushSettings& brush,
                        const Params& params, SimThread& sim) {
  const bool starts = pointers_.empty();
  if (has(id)) up(id, sim);
  auto [it, inserted] = pointers_.emplace(
      id,
      Pointer{brush.tool, StrokeSampler(brush.tool, brush.radius, paintSpacing(brush, params))});
  scratch_.clear();
  it->second.sampler.begin(canvasPoint, scratch_);
  sim.addSamples(id, scratch_);
  // Push (S9–S14) and erase act at the pointer in every step while it is held down.
  if (brush.tool != BrushMode::Paint) sim.holdBrush(id, it->second.sampler.sampleAt(canvasPoint));
  return starts && inserted;
}

void PointerInput::move(PointerId id, const Vec2& canvasPoint, SimThread& sim) {
  auto it = pointers_.find(id);
  if (it == pointers_.end()) return;
  scratch_.clear();
  it->second.sampler.moveTo(canvasPoint, scratch_);
  sim.addSamples(id, scratch_);
  if (it->second.mode != BrushMode::Paint)
    sim.holdBrush(id, it->second.sampler.sampleAt(canvasPoint));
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
