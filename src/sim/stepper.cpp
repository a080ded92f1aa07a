#include "sim/stepper.h"

#include "sim/internal/fast_stepper.h"
#include "sim/internal/reference_stepper.h"

namespace wp {
namespace {

class ReferenceStepper final : public Stepper {
 public:
  void step(Particles& water, const Params& params, std::span<const BrushSample> brushes) override {
    referenceStep(water, params, brushes);
  }
};

}  // namespace

const char* stepperName(StepperKind kind) {
  return kind == StepperKind::Reference ? "reference" : "fast";
}

std::optional<StepperKind> parseStepperKind(std::string_view name) {
  if (name == "reference") return StepperKind::Reference;
  if (name == "fast") return StepperKind::Fast;
  return std::nullopt;
}

std::unique_ptr<Stepper> makeStepper(StepperKind kind, unsigned threads) {
  if (kind == StepperKind::Reference) return std::make_unique<ReferenceStepper>();
  return std::make_unique<FastStepper>(Threading{.threads = threads});
}

}  // namespace wp
