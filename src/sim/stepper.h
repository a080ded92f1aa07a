// Steppers advance the water by one interval. `reference` is the method as written;
// `fast` must give the same bits (issue: "An exact stepper that is fast").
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

// `threads`: how many the fast stepper's phase 1 may use (the same bits on any number);
// the reference steps on one.
std::unique_ptr<Stepper> makeStepper(StepperKind kind, unsigned threads = 1);

}  // namespace wp
