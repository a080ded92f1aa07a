#include "app/pointer_input.h"

#include "model/ink.h"

#include <algorithm>
#include <cmath>

namespace wp {
namespace {

// Brush centres, radii and motions on a grid of 1/16 canvas unit: far below what shows,
// and short to write in the painting's history ("1234.5625", not seventeen digits).
double onGrid(double v) {
  return std::round(v * 16.0) / 16.0;
}

BrushSample onGrid(BrushSample b) {
  b.center = Vec2(onGrid(b.center.x()), onGrid(b.center.y()));
  b.radius = std::max(onGrid(b.radius), 1.0 / 16);
  b.motion = Vec2(onGrid(b.motion.x()), onGrid(b.motion.y()));
  return b;
}

}  // namespace

std::size_t dropCount(double seconds, const BrushSettings& brush, const Params& params) {
  const double spacing = paintSpacing(brush, params);
  const double area = kPi * brush.radius * brush.radius;
  const auto cap = static_cast<std::size_t>(std::clamp(std::floor(area / (spacing * spacing)), 1.0,
                                                       static_cast<double>(kMaxDropParticles)));
  const double share = std::clamp(seconds / kDropGrowSeconds, 0.0, 1.0);
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::round(share * static_cast<double>(cap))));
}

// The samples in scratch_, on the grid and at every symmetric position, to the simulation.
// The one place every sample passes: a Paint sample lays water of the brush's colour.
void PointerInput::handOver(PointerId id, const Pointer& p, SimThread& sim) {
  copies_.clear();
  for (BrushSample& b : scratch_) {
    if (b.mode == BrushMode::Paint) b.pigment = p.pigment;
  }
  for (const BrushSample& b : scratch_) appendSymmetric(onGrid(b), p.brush.symmetry, copies_);
  sim.addSamples(id, copies_);
}

bool PointerInput::down(PointerId id, const Vec2& canvasPoint, const BrushSettings& brush,
                        const Params& params, SimThread& sim, double seconds) {
  const bool starts = pointers_.empty();
  if (has(id)) up(id, sim, seconds);
  const BrushMode mode = brushModeOf(brush.tool);
  auto [it, inserted] =
      pointers_.emplace(id, Pointer{brush, params, inkOfColour(brush.ink),
                                    StrokeSampler(mode, brush.radius, paintSpacing(brush, params)),
                                    canvasPoint, seconds});
  Pointer& p = it->second;
  scratch_.clear();
  if (beaded(brush)) {  // a beaded line: its first drop where it starts
    layBead(id, p, canvasPoint, sim);
    return starts && inserted;
  }
  // The needle acts only as it moves, the dropper when it is let go.
  if (brush.tool == Tool::Needle || brush.tool == Tool::Dropper) return starts && inserted;
  p.sampler.begin(canvasPoint, scratch_);
  handOver(id, p, sim);
  // Push (S9–S14) and erase act at the pointer in every step while it is held down.
  if (mode != BrushMode::Paint) {
    copies_.clear();
    appendSymmetric(onGrid(p.sampler.sampleAt(canvasPoint)), brush.symmetry, copies_);
    sim.holdBrush(id, copies_);
  }
  return starts && inserted;
}

void PointerInput::move(PointerId id, const Vec2& canvasPoint, SimThread& sim) {
  auto it = pointers_.find(id);
  if (it == pointers_.end()) return;
  Pointer& p = it->second;
  scratch_.clear();
  if (beaded(p.brush)) {
    // A drop every beadSpacing along the path, however it is cut into moves.
    std::vector<Vec2> beads;
    p.carried = pointsAlong(p.last, canvasPoint, p.brush.beadSpacing, p.carried, beads);
    for (const Vec2& at : beads) layBead(id, p, at, sim);
    p.last = canvasPoint;
    return;
  }
  switch (p.brush.tool) {
    case Tool::Dropper: return;  // the drop stays where it was pressed
    case Tool::Needle: {
      // The pointer's move, in pieces of at most a quarter of the radius, each a pull from
      // where the last one ended: the water under the needle goes along with it.
      const Vec2 move = canvasPoint - p.last;
      const double length = move.norm();
      if (length == 0) return;
      const int pieces = static_cast<int>(std::ceil(length / std::max(0.5, p.brush.radius * 0.25)));
      for (int k = 0; k < pieces; ++k) {
        const Vec2 from = p.last + move * (static_cast<double>(k) / pieces);
        scratch_.push_back(BrushSample{from, p.brush.radius, BrushMode::Pull, move / pieces});
      }
      p.last = canvasPoint;
      handOver(id, p, sim);
      return;
    }
    default: break;
  }
  p.sampler.moveTo(canvasPoint, scratch_);
  handOver(id, p, sim);
  if (brushModeOf(p.brush.tool) != BrushMode::Paint) {
    copies_.clear();
    appendSymmetric(onGrid(p.sampler.sampleAt(canvasPoint)), p.brush.symmetry, copies_);
    sim.holdBrush(id, copies_);
  }
}

void PointerInput::layDrop(PointerId id, const Pointer& p, SimThread& sim, double seconds) {
  const std::size_t n = dropCount(seconds - p.downSeconds, p.brush, p.params);
  scratch_.clear();
  for (const Vec2& c : dropPoints(p.last, n, p.params))
    scratch_.push_back(BrushSample{c, p.brush.radius, BrushMode::Paint});
  handOver(id, p, sim);
}

void PointerInput::layBead(PointerId id, const Pointer& p, const Vec2& at, SimThread& sim) {
  const std::size_t n = dropCount(kDropGrowSeconds, p.brush, p.params);  // the brush's disc
  scratch_.clear();
  for (const Vec2& c : dropPoints(at, n, p.params))
    scratch_.push_back(BrushSample{c, p.brush.radius, BrushMode::Paint});
  handOver(id, p, sim);
}

bool PointerInput::up(PointerId id, SimThread& sim, double seconds) {
  auto it = pointers_.find(id);
  if (it == pointers_.end()) return false;
  if (it->second.brush.tool == Tool::Dropper && !beaded(it->second.brush))
    layDrop(id, it->second, sim, seconds);
  sim.releaseBrush(id);
  pointers_.erase(it);
  return pointers_.empty();
}

void PointerInput::upAll(SimThread& sim, double seconds, bool lay) {
  for (const auto& [id, p] : pointers_) {
    if (lay && p.brush.tool == Tool::Dropper && !beaded(p.brush)) layDrop(id, p, sim, seconds);
    sim.releaseBrush(id);
  }
  pointers_.clear();
}

std::optional<PointerInput::DropPreview> PointerInput::dropPreview(double seconds) const {
  auto preview = [&](const Pointer& p) -> std::optional<DropPreview> {
    if (p.brush.tool != Tool::Dropper || beaded(p.brush)) return std::nullopt;
    const std::size_t n = dropCount(seconds - p.downSeconds, p.brush, p.params);
    return DropPreview{p.last, dropRadius(n, paintSpacing(p.brush, p.params))};
  };
  if (auto it = pointers_.find(kMousePointer); it != pointers_.end()) {
    if (auto d = preview(it->second)) return d;
  }
  for (const auto& [id, p] : pointers_) {
    if (auto d = preview(p)) return d;
  }
  return std::nullopt;
}

}  // namespace wp
