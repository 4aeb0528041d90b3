// What to plan: a MoveIt MotionPlanRequest (start joint state, joint-space goal) and
// its start and goal in a robot's coordinates.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

/** A moveit_msgs/MotionPlanRequest: start joint state and one joint-space goal. Parts the
 *  planner cannot honour are refused, not ignored: pose goals (position_constraints,
 *  orientation_constraints), visibility constraints, path and trajectory constraints,
 *  start_state.attached_collision_objects, and a start multi_dof_joint_state transform
 *  other than the identity (the base is fixed at the world origin). */
struct MotionRequest {
  std::vector<std::pair<std::string, double>> start;  ///< start_state.joint_state
  std::vector<std::pair<std::string, double>> goal;   ///< goal_constraints[0].joint_constraints
};
MotionRequest loadRequest(const std::string& path);
MotionRequest requestFromYaml(const std::string& text, const std::string& source = "request");

/** Start and goal in the robot's coordinates. Every state coordinate must be given by
 *  both start and goal; names the robot does not know are an error; start values of
 *  joints that are no state coordinates (fingers, head) set the robot's fixed values when
 *  movable in the model and are ignored when fixed. Such joints do not move during the
 *  plan, so a goal value for one must equal its start value (or, when the start does not
 *  name it, the model's value): anything else is an error. Throws SceneError. */
struct RobotQuery {
  Eigen::VectorXd start, goal;
};
RobotQuery resolveRequest(RobotModel& robot, const MotionRequest& request);

}  // namespace jitstar
