// Steppers advance the water by one interval. `reference` is the method as written;
// `fast` must give the same bits (docs/method.md, "The steppers").
#pragma once

#include "sim/brush.h"
#include "sim/params.h"
#include "sim/particles.h"

#include <memory>
#include <optional>
#include <span>
#include <string_view>

namespace wp {

enum class StepperKind { Reference, Fast };

const char* stepperName(StepperKind kind);
std::optional<StepperKind> parseStepperKind(std::string_view name);

class Stepper {
 public:
  virtual ~Stepper() = default;
  // One interval: phase 1, phase 2 (the brush samples in order), phase 3. The water may
  // have been changed by anyone since the last call; a stepper trusts no cached state.
  virtual void step(Particles& water, const Params& params,
                    std::span<const BrushSample> brushes) = 0;
};

// The fast stepper: water with a coordinate beyond this (or not finite) is stepped by the reference
// itself, so that `fast` is exact for every input: the sweep grid's arithmetic assumes finite,
// moderate coordinates. Not a limit of paintings: files hold coordinates within
// kMaxCanvasCoordinate (model/limits.h, 1e9), a thousand times less, so in practice the
// fast path is always taken. Within one step positions stay finite: a spring moves each
// end by at most half the distance towards the other, or by at most L/2 apart.
inline constexpr double kMaxFastPathCoordinate = 1e12;

// The most threads a fast stepper divides its phase 1 between.
inline constexpr unsigned kMaxThreads = 32;

// The threads a stepper uses when asked for "auto": every core the machine reports (1 when
// it reports none). Defined with the fast stepper's team (worker_pool.cpp).
unsigned hardwareThreads();

// `threads`: how many the fast stepper's phase 1 may use (the same bits on any number);
// the reference steps on one.
std::unique_ptr<Stepper> makeStepper(StepperKind kind, unsigned threads = 1);

}  // namespace wp
