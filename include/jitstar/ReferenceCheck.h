// An independent check of robot states and paths, written from the model alone: every
// sphere placed by RobotModel::linkPoses, every primitive by its pose, every link pair that
// the model does not disable. It shares no code with CollisionChecker (its own kinematics
// path, distances and pair list), so that paths the planners return can be checked by a
// rule they were not planned with: sampled finely, a path that passes between checked
// states through an obstacle shows here.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar {

/** Smallest signed clearance of the robot at q: distance minus radii over all
 *  sphere-primitive and non-disabled sphere-sphere pairs (<= 0 is a contact). Infinity
 *  for a robot without spheres. */
double referenceClearance(const RobotModel& robot, const Scene& scene, const Eigen::VectorXd& q);

/** What a fine check of a path found. */
struct FinePathCheck {
  std::size_t samples{0};    ///< states checked
  std::size_t colliding{0};  ///< of them, with a clearance <= 0
  /** The smallest clearance seen (m); negative: the deepest penetration. */
  double minClearance{0.0};
  /** The first colliding sample: segment and parameter on it (valid when colliding > 0). */
  std::size_t firstSegment{0};
  double firstT{0.0};
};

/** referenceClearance at every waypoint and at points at most `step` (L2, rad) apart on
 *  every segment. Throws std::invalid_argument for a step that is not positive or for
 *  waypoints of the wrong size. */
FinePathCheck finePathCheck(const RobotModel& robot, const Scene& scene,
                            const std::vector<std::vector<double>>& path, double step = 1e-3);

}  // namespace jitstar
