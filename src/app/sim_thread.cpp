#include "app/sim_thread.h"

#include "sim/ink.h"

#include <algorithm>
#include <set>

namespace wp {
namespace {

// Steps the accumulator may owe at most: a painting too big for the chosen speed runs as
// fast as it can instead of piling up steps it will never catch up with.
constexpr double kMaxOwedSteps = 2.0;

std::shared_ptr<SimState> makeState(Particles water, const Params& params, std::uint64_t step,
                                    std::uint64_t generation, std::size_t historyLength) {
  auto s = std::make_shared<SimState>();
  s->water = std::move(water);
  s->params = params;
  s->step = step;
  s->regions = countRegions(s->water);
  s->generation = generation;
  s->historyLength = historyLength;
  return s;
}

}  // namespace

SimThread::SimThread(const Painting& painting, PaintingHistory history, StepperKind stepper,
                     bool playing, unsigned threads)
    : previous_(
          makeState(painting.water, painting.params, painting.step, 0, history.events.size())),
      current_(previous_),
      start_(std::move(history.start)),
      log_(std::move(history.events)),
      playing_(playing),
      kind_(stepper),
      threads_(threads),
      stepper_(makeStepper(stepper, threads)),
      accumulatorTime_(Clock::now()),
      thread_([this] { run(); }) {}

SimThread::~SimThread() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::shared_ptr<const SimState> SimThread::current() const {
  std::lock_guard lock(mutex_);
  return current_;
}

std::shared_ptr<const SimState> SimThread::current(PaintingHistory& history) const {
  std::lock_guard lock(mutex_);
  history.start = start_;
  history.events = log_;  // log_ leads to current_, always
  return current_;
}

Snapshot SimThread::snapshot(std::size_t tailFrom) const {
  std::lock_guard lock(mutex_);
  Snapshot s{current_->water, current_->params, current_->step, current_->historyLength, {}};
  if (tailFrom < log_.size()) {
    s.tail.assign(log_.begin() + static_cast<std::ptrdiff_t>(tailFrom), log_.end());
  }
  return s;
}

SimFrame SimThread::frame() const {
  std::lock_guard lock(mutex_);
  SimFrame f{previous_, current_, 1.0};
  if (playing_) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - accumulatorTime_).count();
    f.blend = std::clamp(accumulator_ + elapsed * stepsPerSecond_, 0.0, 1.0);
  }
  return f;
}

void SimThread::addSamples(PointerId pointer, std::span<const BrushSample> samples) {
  if (samples.empty()) return;
  {
    std::lock_guard lock(mutex_);
    for (const BrushSample& s : samples) queued_.emplace_back(pointer, s);
  }
  wake_.notify_all();
}

void SimThread::holdBrush(PointerId pointer, std::span<const BrushSample> samples) {
  std::lock_guard lock(mutex_);
  held_[pointer].assign(samples.begin(), samples.end());
}

void SimThread::releaseBrush(PointerId pointer) {
  std::lock_guard lock(mutex_);
  held_.erase(pointer);
}

void SimThread::setParams(const Params& params) {
  std::lock_guard lock(mutex_);
  pendingParams_ = params;
  // A step running now was started with the old parameters: its state, and its event in
  // the history, come first.
  if (!busy_) applyPendingParamsLocked();
}

std::size_t SimThread::logBrushesLocked(HistoryEventKind kind, std::uint64_t step,
                                        std::vector<BrushSample> brushes) {
  HistoryEvent e;
  e.kind = kind;
  e.step = step;
  e.brushes = std::move(brushes);
  log_.push_back(std::move(e));
  return log_.size();
}

void SimThread::applyPendingParamsLocked() {
  if (!pendingParams_) return;
  const Params params = *pendingParams_;
  pendingParams_.reset();
  if (params == current_->params) return;
  appendParamsChange(log_, current_->step, params);
  auto next = std::make_shared<SimState>(*current_);
  next->params = params;
  next->historyLength = log_.size();
  current_ = next;  // no time passed: the previous state stays what it was
}

void SimThread::replaceLocked(Particles water, const Params& params, std::uint64_t step) {
  queued_.clear();
  held_.clear();
  pendingParams_.reset();
  previous_ = current_ = makeState(std::move(water), params, step, nextGeneration_++, log_.size());
}

void SimThread::reset(const Painting& painting, PaintingHistory history) {
  {
    std::lock_guard lock(mutex_);
    start_ = std::move(history.start);
    log_ = std::move(history.events);
    replaceLocked(painting.water, painting.params, painting.step);
  }
  idle_.notify_all();
}

void SimThread::restore(const Snapshot& snapshot) {
  {
    std::lock_guard lock(mutex_);
    // The snapshot was taken from this history: its first sharedLength() events are still
    // the first events of the log.
    const std::size_t keep = snapshot.sharedLength();
    log_.erase(log_.begin() + static_cast<std::ptrdiff_t>(std::min(keep, log_.size())), log_.end());
    log_.insert(log_.end(), snapshot.tail.begin(), snapshot.tail.end());
    replaceLocked(snapshot.water, snapshot.params, snapshot.step);
  }
  idle_.notify_all();
}

void SimThread::addWater(const Particles& added) {
  {
    std::lock_guard lock(mutex_);
    applyPendingParamsLocked();  // a step running now is dropped: its parameters stay
    Particles water = current_->water;
    appendWater(water, added);
    HistoryEvent e;
    e.kind = HistoryEventKind::AddWater;
    e.step = current_->step;
    e.water = std::make_shared<const Particles>(added);
    log_.push_back(std::move(e));
    replaceLocked(std::move(water), current_->params, current_->step);
  }
  idle_.notify_all();
}

void SimThread::dryAll() {
  {
    std::lock_guard lock(mutex_);
    applyPendingParamsLocked();  // as addWater: a step running now is dropped
    Particles water = current_->water;
    wp::dryAll(water);
    HistoryEvent e;
    e.kind = HistoryEventKind::DryAll;
    e.step = current_->step;
    log_.push_back(std::move(e));
    replaceLocked(std::move(water), current_->params, current_->step);
  }
  idle_.notify_all();
}

void SimThread::setPlaying(bool playing) {
  {
    std::lock_guard lock(mutex_);
    if (playing && !playing_) {
      accumulator_ = 0;
      accumulatorTime_ = Clock::now();
    }
    playing_ = playing;
    stepNow_ = false;
  }
  wake_.notify_all();
}

bool SimThread::playing() const {
  std::lock_guard lock(mutex_);
  return playing_;
}

void SimThread::setStepsPerSecond(double steps) {
  {
    std::lock_guard lock(mutex_);
    stepsPerSecond_ = std::max(0.0, steps);
  }
  wake_.notify_all();
}

double SimThread::stepsPerSecond() const {
  std::lock_guard lock(mutex_);
  return stepsPerSecond_;
}

void SimThread::setStepper(StepperKind kind) {
  std::lock_guard lock(mutex_);
  kind_ = kind;
  stepperChanged_ = true;
}

StepperKind SimThread::stepper() const {
  std::lock_guard lock(mutex_);
  return kind_;
}

void SimThread::requestSteps(unsigned n) {
  {
    std::lock_guard lock(mutex_);
    requested_ += n;
  }
  wake_.notify_all();
}

bool SimThread::idleLocked() const {
  return !busy_ && requested_ == 0 && (playing_ || queued_.empty());
}

void SimThread::waitIdle() {
  std::unique_lock lock(mutex_);
  // While playing, queued samples go with the next step: wait for it to take them.
  idle_.wait(lock, [this] { return idleLocked() && queued_.empty(); });
}

void SimThread::waitForSamples() {
  std::unique_lock lock(mutex_);
  if (playing_ && !queued_.empty()) {
    stepNow_ = true;
    wake_.notify_all();
  }
  idle_.wait(lock, [this] { return queued_.empty() && !samplesInStep_; });
}

double SimThread::msPerStep() const {
  std::lock_guard lock(mutex_);
  return msPerStep_;
}

void SimThread::publishLocked(std::shared_ptr<SimState> next) {
  previous_ = current_;
  current_ = std::move(next);
}

void SimThread::stepLocked(std::unique_lock<std::mutex>& lock) {
  // Phase 2's brushes: the queued samples in order, then each held brush whose pointer gave
  // no sample this step.
  std::vector<BrushSample> brushes;
  std::set<PointerId> moved;
  for (const auto& [pointer, sample] : queued_) {
    brushes.push_back(sample);
    moved.insert(pointer);
  }
  queued_.clear();
  for (const auto& [pointer, samples] : held_) {
    if (!moved.count(pointer)) brushes.insert(brushes.end(), samples.begin(), samples.end());
  }
  if (stepperChanged_) {
    stepper_ = makeStepper(kind_, threads_);
    stepperChanged_ = false;
  }
  const std::shared_ptr<const SimState> start = current_;
  busy_ = true;
  samplesInStep_ = !moved.empty();
  lock.unlock();

  const auto t0 = Clock::now();
  Particles water = start->water;
  stepper_->step(water, start->params, brushes);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  auto next = makeState(std::move(water), start->params, start->step + 1, start->generation, 0);

  lock.lock();
  busy_ = false;
  samplesInStep_ = false;
  msPerStep_ = msPerStep_ == 0 ? ms : 0.8 * msPerStep_ + 0.2 * ms;
  if (current_->generation != start->generation) return;  // replaced meanwhile: drop it
  next->historyLength = logBrushesLocked(HistoryEventKind::Step, start->step, std::move(brushes));
  publishLocked(std::move(next));
  applyPendingParamsLocked();  // parameters changed during the step apply from the next
}

void SimThread::applyNowLocked(std::unique_lock<std::mutex>& lock) {
  std::vector<BrushSample> brushes;
  for (const auto& entry : queued_) brushes.push_back(entry.second);
  queued_.clear();
  const std::shared_ptr<const SimState> start = current_;
  busy_ = true;
  samplesInStep_ = true;
  lock.unlock();

  Particles water = start->water;
  for (const BrushSample& b : brushes) applyBrush(water, b, start->params);
  auto next = makeState(std::move(water), start->params, start->step, start->generation, 0);

  lock.lock();
  busy_ = false;
  samplesInStep_ = false;
  if (current_->generation != start->generation) return;
  next->historyLength = logBrushesLocked(HistoryEventKind::Edit, start->step, std::move(brushes));
  // No time passed: nothing to blend from.
  current_ = next;
  previous_ = current_;
  applyPendingParamsLocked();
}

void SimThread::run() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    const auto now = Clock::now();
    if (playing_) {
      accumulator_ +=
          std::chrono::duration<double>(now - accumulatorTime_).count() * stepsPerSecond_;
      accumulator_ = std::min(accumulator_, kMaxOwedSteps);
    }
    accumulatorTime_ = now;

    if (requested_ > 0) {
      --requested_;
      stepLocked(lock);
    } else if (playing_ && (accumulator_ >= 1 || stepNow_)) {
      accumulator_ -= 1;  // below 0 after a step taken early: the next one waits longer
      stepNow_ = false;
      stepLocked(lock);
    } else if (!playing_ && !queued_.empty()) {
      applyNowLocked(lock);
    } else {
      idle_.notify_all();
      if (playing_ && stepsPerSecond_ > 0) {
        const double wait = (1 - accumulator_) / stepsPerSecond_;
        wake_.wait_for(lock, std::chrono::duration<double>(wait));
      } else {
        wake_.wait(lock);
      }
      continue;
    }
    idle_.notify_all();
  }
}

}  // namespace wp
