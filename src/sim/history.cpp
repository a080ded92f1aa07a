#include "sim/history.h"

#include <cmath>
#include <utility>

namespace wp {
namespace {

bool takesTime(HistoryEventKind kind) {
  return kind == HistoryEventKind::Steps || kind == HistoryEventKind::Step ||
         kind == HistoryEventKind::Edit;
}

bool finite(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

// Empty when the event's own fields are usable.
std::string problemOf(const HistoryEvent& e) {
  switch (e.kind) {
    case HistoryEventKind::Steps: return e.count == 0 ? "a run of zero steps" : "";
    case HistoryEventKind::Step:
    case HistoryEventKind::Edit:
      for (std::size_t i = 0; i < e.brushes.size(); ++i) {
        const BrushSample& b = e.brushes[i];
        if (!finite(b.center) || !std::isfinite(b.radius) || !(b.radius > 0) || !finite(b.motion)) {
          return "brush " + std::to_string(i) +
                 " has a centre, radius or motion that is not usable";
        }
        if (!((b.pigment >= 0).all() && b.pigment.isFinite().all()))
          return "brush " + std::to_string(i) + " has a pigment that is negative or not finite";
      }
      return e.kind == HistoryEventKind::Edit && e.brushes.empty() ? "an edit with no brush" : "";
    case HistoryEventKind::Params: {
      const std::string problem = validate(e.params);
      return problem.empty() ? "" : "parameters: " + problem;
    }
    case HistoryEventKind::AddWater:
      if (!e.water) return "no water to add";
      for (const Vec2& p : e.water->position) {
        if (!finite(p)) return "added water with a position that is not finite";
      }
      return "";
    case HistoryEventKind::DryAll: return "";
  }
  return "an unknown event";
}

}  // namespace

PaintingHistory historyStartingAt(const Particles& water, const Params& params,
                                  std::uint64_t step) {
  PaintingHistory h;
  h.start.water = water;
  h.start.params = params;
  h.start.step = step;
  return h;
}

std::uint64_t historyEndStep(const PaintingHistory& history) {
  std::uint64_t step = history.start.step;
  for (const HistoryEvent& e : history.events) {
    if (e.kind == HistoryEventKind::Steps) {
      step += e.count;
    } else if (e.kind == HistoryEventKind::Step) {
      ++step;
    }
  }
  return step;
}

std::uint64_t replayTicks(const std::vector<HistoryEvent>& events) {
  std::uint64_t ticks = 0;
  for (const HistoryEvent& e : events) {
    if (e.kind == HistoryEventKind::Steps) {
      ticks += e.count;
    } else if (takesTime(e.kind)) {
      ++ticks;
    }
  }
  return ticks;
}

std::string checkHistory(const PaintingHistory& history) {
  if (const std::string problem = validate(history.start.params); !problem.empty()) {
    return "start.params: " + problem;
  }
  std::uint64_t step = history.start.step;
  for (std::size_t i = 0; i < history.events.size(); ++i) {
    const HistoryEvent& e = history.events[i];
    const std::string where = "events[" + std::to_string(i) + "]: ";
    if (e.step != step) {
      return where + "step " + std::to_string(e.step) +
             " is out of order: the painting is at step " + std::to_string(step) + " there";
    }
    if (const std::string problem = problemOf(e); !problem.empty()) return where + problem;
    if (e.kind == HistoryEventKind::Steps) {
      if (e.count > UINT64_MAX - step) return where + "too many steps";
      step += e.count;
    } else if (e.kind == HistoryEventKind::Step) {
      ++step;
    }
  }
  return {};
}

void appendStep(std::vector<HistoryEvent>& events, std::uint64_t step,
                std::span<const BrushSample> brushes) {
  if (brushes.empty() && !events.empty()) {
    HistoryEvent& last = events.back();
    if (last.kind == HistoryEventKind::Steps && last.step + last.count == step) {
      ++last.count;
      return;
    }
  }
  HistoryEvent e;
  e.kind = brushes.empty() ? HistoryEventKind::Steps : HistoryEventKind::Step;
  e.step = step;
  e.brushes.assign(brushes.begin(), brushes.end());
  events.push_back(std::move(e));
}

void appendParamsChange(std::vector<HistoryEvent>& events, std::uint64_t step,
                        const Params& params) {
  HistoryEvent e;
  e.kind = HistoryEventKind::Params;
  e.step = step;
  e.params = params;
  events.push_back(std::move(e));
}

void appendWater(Particles& water, const Particles& added) {
  const RegionId first = freshRegionId(water);
  for (std::size_t i = 0; i < added.size(); ++i) {
    water.add(added.position[i], first + added.region[i], added.pigment[i]);
  }
  for (std::size_t i = 0; i < added.stain.size(); ++i) {
    water.stain.add(added.stain.position[i], added.stain.pigment[i]);
  }
}

PaintingHistory withParams(PaintingHistory history,
                           const std::function<Params(const Params&)>& adjust) {
  history.start.params = adjust(history.start.params);
  for (HistoryEvent& e : history.events) {
    if (e.kind == HistoryEventKind::Params) e.params = adjust(e.params);
  }
  return history;
}

}  // namespace wp
