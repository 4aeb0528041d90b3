// Attaches the motion-performance module to a JIT* planner.
#include <stdexcept>

#include "jitstar/JITstar.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"

namespace jitstar {

void applyMotionPerformance(JITstar& planner, std::shared_ptr<const RobotModel> model,
                            const MotionPerformanceOptions& options) {
  if (!model) throw std::invalid_argument("motion performance: no robot model");
  if (!options.enabled) {
    planner.setAlpha(1.0);
    planner.setManipulabilityModel(nullptr);
    planner.setSampleFilter({});
    return;
  }
  options.manipulability.validate();
  planner.setAlpha(options.alpha);
  planner.setManipulabilityEta(options.manipulability.eta);
  planner.setManipulabilityEps(options.manipulability.eps);
  planner.setManipulabilityAggregate(options.manipulability.aggregate == ArmAggregate::Max ? "max"
                                                                                           : "sum");
  planner.setManipulabilityModel(model);
  if (options.useDangerField) {
    planner.setSampleFilter(makeDangerFieldFilter(
        model, planner.getSpaceInformation()->getStateSpace(), options.dangerField));
  } else {
    planner.setSampleFilter({});
  }
}

}  // namespace jitstar
