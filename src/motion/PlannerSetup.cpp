// Attaches the motion-performance module to a JIT* planner: the robot side builds the
// planner's hooks (a state penalty and a sample filter); the planner knows no robots.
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
    planner.setStatePenalty({});
    planner.setSampleFilter({});
    return;
  }
  options.manipulability.validate();
  planner.setAlpha(options.alpha);
  const auto space = planner.getSpaceInformation()->getStateSpace();
  planner.setStatePenalty(makeManipulabilityPenalty(model, space, options.manipulability));
  if (options.useDangerField) {
    planner.setSampleFilter(makeDangerFieldFilter(model, space, options.dangerField));
  } else {
    planner.setSampleFilter({});
  }
}

}  // namespace jitstar
