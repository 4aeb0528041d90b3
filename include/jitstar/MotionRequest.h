// What to plan: a MoveIt MotionPlanRequest (start joint state, and a joint-space goal or
// a pose goal) and its start and goal in a robot's coordinates.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "jitstar/PoseGoal.h"
#include "jitstar/Robot.h"

namespace jitstar {

/** A moveit_msgs/MotionPlanRequest: start joint state and one goal, either joint-space
 *  (joint_constraints) or a pose goal (position_constraints with a SPHERE region and
 *  orientation_constraints, one pair per arm's tip link; scene::parsePoseConstraints),
 *  not both. Parts the planner cannot honour are refused, not ignored: visibility
 *  constraints, path and trajectory constraints, start_state.attached_collision_objects,
 *  and a start multi_dof_joint_state transform other than the identity (the base is fixed
 *  at the world origin). */
struct MotionRequest {
  std::vector<std::pair<std::string, double>> start;  ///< start_state.joint_state
  std::vector<std::pair<std::string, double>> goal;   ///< goal_constraints[0].joint_constraints
  std::vector<PoseTarget> poseGoal;  ///< goal_constraints[0]'s pose constraints, per link
  /** group_name: the SRDF group to plan (RobotModel::selectGroup); empty: the robot's
   *  default arms. */
  std::string groupName;
  /** planner_id as written (empty when absent); plannerForId maps it to a planner. */
  std::string plannerId;
  /** allowed_planning_time in seconds: finite and > 0 when given. */
  std::optional<double> allowedPlanningTime;
  /** num_planning_attempts: an integer >= 1 when given. */
  std::optional<unsigned> numPlanningAttempts;
};
MotionRequest loadRequest(const std::string& path);

/** The planner a MoveIt planner_id names among `planners`: an exact name, or a MoveIt id
 *  of the form NAME followed by "kConfigDefault" (RRTConnectkConfigDefault: RRTConnect),
 *  compared without regard to case. Empty when it names none. */
std::string plannerForId(const std::string& plannerId, const std::vector<std::string>& planners);
MotionRequest requestFromYaml(const std::string& text, const std::string& source = "request");

/** Start and goal in the robot's coordinates. A non-empty group_name first selects that
 *  SRDF group's joints as the planned ones (RobotModel::selectGroup; an unknown group is
 *  an error). Every state coordinate must be given by
 *  the start and by a joint-space goal; names the robot does not know are an error; start values of
 *  joints that are no state coordinates (fingers, head) set the robot's fixed values when
 *  movable in the model (within the joint's limits, else an error naming it; a mimic joint's
 *  value must be the one it follows) and are ignored when fixed. Such joints do not move during the
 *  plan, so a goal value for one must equal its start value (or, when the start does not
 *  name it, the model's value): anything else is an error. A pose goal's links must be
 *  arm tips (or fixed to one), one per arm, in the robot's world frame. Throws
 *  SceneError. */
struct RobotQuery {
  RobotQuery() = default;
  /** A joint-space query. */
  RobotQuery(Eigen::VectorXd start_, Eigen::VectorXd goal_)
      : start(std::move(start_)), goal(std::move(goal_)) {}
  Eigen::VectorXd start;
  Eigen::VectorXd goal;  ///< the joint-space goal; empty for a pose goal
  /** A pose goal: its targets resolved to arms (resolvePoseTargets; frames empty or the
   *  robot's world frame), poseArms[i] the arm of poseGoal[i]. Empty for a joint goal. */
  std::vector<PoseTarget> poseGoal;
  std::vector<std::size_t> poseArms;
  bool hasPoseGoal() const { return !poseGoal.empty(); }
};
RobotQuery resolveRequest(RobotModel& robot, const MotionRequest& request);

}  // namespace jitstar
