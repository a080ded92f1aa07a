// The simulation on its own thread. It steps at a fixed interval of real time (an
// accumulator: `stepsPerSecond` steps per second, whatever the frame rate), takes the brush
// samples the UI hands it for the next step (they act in phase 2, in the order given), and
// publishes every finished state as an immutable snapshot. The UI only ever reads
// published snapshots, so a slow step never blocks input, panels or drawing.
//
// It also keeps the painting's history (sim/history.h): every step with the brushes it
// applied, every paused edit, parameter change, added water and Dry now, appended as it is
// published, so that the history always leads exactly to the published state.
#pragma once

#include "app/snapshot.h"
#include "sim/brush.h"
#include "sim/history.h"
#include "sim/painting.h"
#include "sim/stepper.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <thread>
#include <utility>
#include <vector>

namespace wp {

struct SimState {
  Particles water;
  Params params;
  std::uint64_t step = 0;         // steps simulated since the painting was made
  std::size_t regions = 0;        // bodies of water (countRegions)
  std::uint64_t generation = 0;   // changes when the painting is replaced: never blend across
  std::size_t historyLength = 0;  // the events of the history that lead to this state
};

// What the renderer needs: the last two states and how far real time has moved from the
// first towards the second (the accumulator's fraction).
struct SimFrame {
  std::shared_ptr<const SimState> previous, current;
  double blend = 1;
};

using PointerId = std::int64_t;

class SimThread {
 public:
  // `history` leads to `painting` (historyStartingAt it, for a painting without one).
  // `threads`: the stepper's (makeStepper).
  SimThread(const Painting& painting, PaintingHistory history, StepperKind stepper,
            bool playing = false, unsigned threads = 1);
  ~SimThread();
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;

  std::shared_ptr<const SimState> current() const;
  // The current state and the history that leads to it, read together (for saving).
  std::shared_ptr<const SimState> current(PaintingHistory& history) const;
  // The current state for the undo history; with `tailFrom`, also the events from there on
  // (a redo step's tail).
  Snapshot snapshot(std::size_t tailFrom = SIZE_MAX) const;
  SimFrame frame() const;

  // Samples of one pointer's stroke, for the next step. While paused they act at once
  // (phase 2 alone: the water is edited, no time passes).
  void addSamples(PointerId pointer, std::span<const BrushSample> samples);
  // A brush held down (push, erase): acts in every step in which its pointer gave no sample,
  // as `samples` (the brush and its symmetric copies).
  void holdBrush(PointerId pointer, std::span<const BrushSample> samples);
  void releaseBrush(PointerId pointer);

  // New parameters for the next steps (the caller has validated them). While a step is
  // running they take effect when it is published, so that the history has them after it.
  void setParams(const Params& params);
  // Replaces the painting and its history (open, new): pending samples are dropped.
  void reset(const Painting& painting, PaintingHistory history);
  // Goes back or forward to a snapshot (undo, redo): the history is cut back to its
  // length and its tail, if any, appended.
  void restore(const Snapshot& snapshot);
  // Adds water as new bodies (an imported contour picture), as an event of the history.
  void addWater(const Particles& added);
  // "Dry now": all the water dried at once, its pigment laid into the stain where it lies
  // (sim/ink.h's dryAll), as an event of the history. Like addWater, it replaces the
  // state: samples not yet taken and a step running now are dropped (the caller takes its
  // undo snapshot first, which waits for them).
  void dryAll();

  void setPlaying(bool playing);
  bool playing() const;
  void setStepsPerSecond(double steps);
  double stepsPerSecond() const;
  void setStepper(StepperKind kind);
  StepperKind stepper() const;
  unsigned threads() const { return threads_; }
  // Runs `n` more steps as soon as possible, playing or not (the single-step button).
  void requestSteps(unsigned n);

  // Blocks until every sample, requested step and replacement handed over so far is done.
  void waitIdle();
  // Blocks until every sample handed over so far is in the published water. While playing,
  // samples wait for the next step: that step is taken now (a little early, so later steps
  // come a little later: the pace stays the same), not at its time, which at a slow speed
  // may be seconds away.
  void waitForSamples();
  double msPerStep() const;

 private:
  void run();
  bool idleLocked() const;
  void publishLocked(std::shared_ptr<SimState> next);
  void stepLocked(std::unique_lock<std::mutex>& lock);
  void applyNowLocked(std::unique_lock<std::mutex>& lock);
  void applyPendingParamsLocked();
  // Appends a step or edit with its brushes to the history; returns the history's length.
  std::size_t logBrushesLocked(HistoryEventKind kind, std::uint64_t step,
                               std::vector<BrushSample> brushes);
  void replaceLocked(Particles water, const Params& params, std::uint64_t step);

  using Clock = std::chrono::steady_clock;

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::shared_ptr<const SimState> previous_, current_;
  std::vector<std::pair<PointerId, BrushSample>> queued_;
  std::map<PointerId, std::vector<BrushSample>> held_;
  HistoryStart start_;
  std::vector<HistoryEvent> log_;        // the history's events, up to current_
  std::optional<Params> pendingParams_;  // set while a step ran: applied when it is published
  bool playing_;
  double stepsPerSecond_ = 20;
  StepperKind kind_;
  unsigned threads_;
  std::unique_ptr<Stepper> stepper_;  // used by the thread only
  bool stepperChanged_ = false;
  unsigned requested_ = 0;
  bool busy_ = false;           // a step or brush edit is running outside the lock
  bool samplesInStep_ = false;  // and it has taken samples, not yet published
  bool stepNow_ = false;        // waitForSamples asks for the next step at once
  double accumulator_ = 0;      // steps owed, in [0, 1) while the thread keeps up
  Clock::time_point accumulatorTime_;
  double msPerStep_ = 0;
  std::uint64_t nextGeneration_ = 1;
  bool stop_ = false;
  std::thread thread_;  // last: starts after everything above is ready
};

}  // namespace wp
