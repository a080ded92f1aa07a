#include "replay/replay.h"

#include "sim/brush.h"
#include "sim/ink.h"

namespace wp {

Replay::Replay(const PaintingHistory& history, StepperKind stepper, unsigned threads)
    : events_(history.events),
      stepper_(makeStepper(stepper, threads)),
      water_(history.start.water),
      params_(history.start.params),
      step_(history.start.step) {}

bool Replay::applyTimeless() {
  const HistoryEvent& e = events_[next_];
  if (e.kind == HistoryEventKind::Params) {
    params_ = e.params;
  } else if (e.kind == HistoryEventKind::AddWater) {
    appendWater(water_, *e.water);
  } else if (e.kind == HistoryEventKind::DryAll) {
    dryAll(water_);
  } else {
    return false;
  }
  ++next_;
  return true;
}

bool Replay::tick() {
  while (!done() && applyTimeless()) {
  }
  if (done()) return false;
  const HistoryEvent& e = events_[next_];
  switch (e.kind) {
    case HistoryEventKind::Steps:
      stepper_->step(water_, params_, {});
      ++step_;
      if (++stepsDone_ == e.count) {
        stepsDone_ = 0;
        ++next_;
      }
      break;
    case HistoryEventKind::Step:
      stepper_->step(water_, params_, e.brushes);
      ++step_;
      ++next_;
      break;
    default:  // Edit: phase 2 alone
      for (const BrushSample& b : e.brushes) applyBrush(water_, b, params_);
      ++next_;
      break;
  }
  ++ticks_;
  // What follows the last tick (a parameter change at the very end) belongs to it.
  while (!done() && applyTimeless()) {
  }
  return true;
}

void Replay::moveTo(const Position& p) {
  water_ = p.water;
  params_ = p.params;
  step_ = p.step;
  ticks_ = p.ticks;
  stepsDone_ = p.stepsDone;
  next_ = p.next;
}

void Replay::runToEnd() {
  while (tick()) {
  }
}

}  // namespace wp
