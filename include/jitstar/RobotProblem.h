// The OMPL problem of a robot request in a scene, and independent re-validation of its
// paths.
#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <string>
#include <vector>

#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/PoseGoal.h"

namespace jitstar {

/** The OMPL problem of a robot in a scene: RealVectorStateSpace bounded by the joint
 *  limits, validity checker, motion validator under the MotionCheck (certified by
 *  default) and the space's checking resolution set to its resolution in radians, start
 *  and goal, path-length objective. A pose goal becomes a
 *  PoseGoalRegion (IK solutions that are collision-free and within the limits, improved
 *  by x*_goal as poseGoalOptions say; IK starts from poseGoalSeeds, then from the start,
 *  then from random configurations); a start already within every target's tolerances
 *  is the goal itself (a joint goal at the start: a path of length 0, poseGoal stays
 *  null). Throws SceneError when start or goal are outside the limits
 *  or in collision (naming the contact), when a pose goal has no valid IK solution (naming
 *  the contact of a seed that collides, such as --goal-as-pose's joint goal), or
 *  when a scene object is in a frame that is not the robot's world frame
 *  (requireWorldFrame). */
struct RobotProblem {
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  std::shared_ptr<const CollisionChecker> checker;
  RobotQuery query;
  double resolution{0.0};  ///< motionCheck.resolution
  MotionCheck motionCheck;
  std::shared_ptr<PoseGoalRegion> poseGoal;  ///< the goal region of a pose goal
};
/** Throws SceneError naming the object and frame when a primitive's frame is neither
 *  empty nor one of robot.worldFrames(): objects in other frames (a link of the robot, a
 *  camera) would need transforms the scene does not carry. */
void requireWorldFrame(const RobotModel& robot, const Scene& scene);
constexpr double kDefaultJointResolution = 0.03;  ///< radians (L2 in joint space)
/** checker: one already built for this robot (its fixed joint values included) and scene,
 *  which repeated problems on one scene share; null: one is built. */
RobotProblem makeRobotProblem(const RobotModel& robot, const Scene& scene, const RobotQuery& query,
                              const MotionCheck& motionCheck,
                              const PoseGoalOptions& poseGoalOptions = {},
                              const std::vector<Eigen::VectorXd>& poseGoalSeeds = {},
                              std::shared_ptr<const CollisionChecker> checker = nullptr);
/** The same with certified motions at that resolution. */
RobotProblem makeRobotProblem(const RobotModel& robot, const Scene& scene, const RobotQuery& query,
                              double resolution = kDefaultJointResolution,
                              const PoseGoalOptions& poseGoalOptions = {},
                              const std::vector<Eigen::VectorXd>& poseGoalSeeds = {});

/** Independent re-validation of a robot path (no OMPL motion validator involved). */
struct RobotPathCheck {
  bool valid{false};
  std::string reason;  ///< empty when valid
  double length{0.0};  ///< joint-space L2 length
};
/** Checks the path starts at the start (within tol) and ends at the goal (within tol; for
 *  a pose goal, within every target's tolerances by poseError), every waypoint
 *  is within the joint limits, and every segment passes the motion check: certified
 *  free, or collision-free at the resolution (all segmentSteps points, both ends
 *  included). A segment that fails names where it collides (sampled at a tenth of the
 *  resolution) or, when no sample collides, that it is not proven free. */
RobotPathCheck validateRobotPath(const CollisionChecker& checker, const RobotQuery& query,
                                 const std::vector<std::vector<double>>& path,
                                 const MotionCheck& motionCheck, double tol = 1e-9);
/** The same in resolution mode at that resolution. */
RobotPathCheck validateRobotPath(const CollisionChecker& checker, const RobotQuery& query,
                                 const std::vector<std::vector<double>>& path, double resolution,
                                 double tol = 1e-9);

}  // namespace jitstar
