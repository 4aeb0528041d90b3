// Planning for a robot in a scene: the one pipeline that `jitstar plan --robot` and the
// robot problems of benchmark campaigns share. From a MoveIt request it resolves start
// and goal, builds the OMPL problem, sets up JIT*'s motion-performance module for the
// run's planner (manipulability keys, danger-field sampling, null-space refinement of
// the solution within the budget), runs, re-validates the path and measures it.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "jitstar/CollisionChecker.h"
#include "jitstar/DangerField.h"
#include "jitstar/MeshCheck.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Run.h"
#include "jitstar/Scene.h"

namespace jitstar::bench {

/** Whether a planner runs with JIT*'s motion-performance module on robots: JIT* and its
 *  JIT ablations do; JITstar-noMP, our EIT* (JITstar-noJIT) and OMPL's planners do not. */
bool usesMotionPerformance(const std::string& planner);

/** Sets up a run of request.planner on a robot problem: for a planner that
 *  usesMotionPerformance (and with enabled), JIT*'s manipulability keys and danger-field
 *  sampling (applyMotionPerformance) and the null-space refinement of its solution
 *  within the budget (refineRobotPath under the problem's motion check); other JIT* variants
 *  get the module switched off. Keeps a configure hook already in the request.
 *  dangerField: the sample filter's parameters (fitDangerField gives them for a robot). */
void addRobotMotionPerformance(RunRequest& request, std::shared_ptr<const RobotModel> model,
                               std::shared_ptr<const CollisionChecker> checker,
                               const MotionCheck& motionCheck, bool enabled = true,
                               const DangerFieldParams& dangerField = {});

/** JIT*'s first batches on a robot problem (every JIT* variant that keeps the batch
 *  schedule before the first solution, i.e. batch_size_before_solution > 0, and has no
 *  first_batch_size of its own): first_batch_size kRobotFirstBatchSize. Parameters the
 *  request gives still override it. Keeps a configure hook already in the request. */
inline constexpr unsigned int kRobotFirstBatchSize = 15;
void addRobotPlannerDefaults(RunRequest& request);

/** Whether a planner's pose-goal samples are improved by x*_goal (the null-space goal
 *  optimisation): the planners that usesMotionPerformance, except JITstar-noGoalOpt (the
 *  module without x*_goal, for ablations). */
bool usesGoalOptimisation(const std::string& planner);

/** --goal-as-pose: the tolerances of the pose goal made of a joint goal. */
constexpr double kGoalAsPosePositionTolerance = 1e-4;     ///< m
constexpr double kGoalAsPoseOrientationTolerance = 1e-3;  ///< rad, angle of the rotation

/** The pose goal of a joint goal: per arm, its tip link's pose at `goal` (world frame),
 *  within kGoalAsPosePositionTolerance and, as a rotation vector, within
 *  kGoalAsPoseOrientationTolerance in angle. */
std::vector<PoseTarget> poseGoalOf(const RobotModel& robot, const Eigen::VectorXd& goal);

/** How a robot request is planned. */
struct RobotPlanOptions {
  double resolution{kDefaultJointResolution};  ///< joint-space checking resolution (rad)
  /** How motions are accepted, by every planner and by the re-validation: certified free
   *  (the default) or checked at the resolution (MotionCheckMode, OmplCheckers.h). */
  MotionCheckMode motionCheck{MotionCheckMode::Certified};
  /** When positive, the metrics of every exact path add an independent fine check
   *  (finePathCheck, ReferenceCheck.h) at this step (rad): fine_colliding_states and
   *  fine_min_clearance (m). Campaigns set 0.001. */
  double fineCheckStep{0.0};
  /** When positive, and with meshGeometry, the metrics of every exact path add a check
   *  against the robot's original collision geometry (MeshChecker::checkPath, MeshCheck.h)
   *  at this step (rad): mesh_check_step, mesh_colliding_states (scene contacts),
   *  mesh_self_colliding_states and mesh_valid (neither). A bench config's mesh_check. */
  double meshCheckStep{0.0};
  std::shared_ptr<const std::vector<LinkGeometry>> meshGeometry;
  /** JIT*'s motion-performance module, for the planners that usesMotionPerformance. */
  bool motionPerformance{true};
  /** The danger field's parameters (fitDangerField fits them to a robot) ... */
  DangerFieldParams dangerField;
  /** ... or, when set, the parameters fitDangerField fits to the request's robot (with
   *  its fixed joints at the request's values). */
  bool fitDangerField{false};
  /** Plan a joint-space request to the pose its goal puts the end effectors in
   *  (poseGoalOf) instead of to the goal itself: IK starts from the given goal, and goal
   *  samples whose sigma_min is below the given goal's on any arm are not used. */
  bool goalAsPose{false};
  PoseGoalOptions poseGoal;  ///< the goal region of pose goals (seeded per run)
  /** What repeated plans on one robot and scene share (PlanningRobot, Planning.h), given
   *  the request's robot (with its fixed joint values): the collision checker of that
   *  robot in the scene, and fitDangerField's fit of it. Unset: built for each instance. */
  std::function<std::shared_ptr<const CollisionChecker>(const RobotModel&, const Scene&)>
      checkerFor;
  std::function<DangerFieldFit(const RobotModel&)> dangerFieldFor;
};

/** One robot request, ready for runs. */
struct RobotInstance {
  /** The robot with the request's values of the joints that are no state coordinates. */
  std::shared_ptr<const RobotModel> robot;
  RobotProblem problem;
  /** The request's joint goal (kept when goalAsPose plans to its pose); empty for a
   *  request with a pose goal. */
  Eigen::VectorXd jointGoal;
  /** The options, with the fitted field's parameters when fitDangerField is set. */
  RobotPlanOptions options;
  std::optional<DangerFieldFit> dangerFieldFit;  ///< the fit, when fitDangerField is set
  /** Runs on problem: its paths are re-validated (validateRobotPath), exact ones measured
   *  (robotPathMetrics at the resolution), and each run's planner gets
   *  addRobotMotionPerformance with the options. */
  Instance instance;
};

/** Resolves the request on a copy of robot (resolveRequest), builds its problem
 *  (makeRobotProblem under options.motionCheck at options.resolution) and fits the danger field if
 * asked to. Throws RobotError or SceneError for a request that cannot be planned (unknown joints,
 * start or goal invalid, an unreachable pose, ...). Each run on a pose goal restarts the goal
 * region with the run's seed and x*_goal as usesGoalOptimisation says (off without the module). */
RobotInstance makeRobotInstance(const RobotModel& robot, const Scene& scene,
                                const MotionRequest& request, const RobotPlanOptions& options = {});

/** Path metrics of a robot path interpolated at resolution: path_length, min_sigma_min
 *  (per arm), max_self_collision_risk (the default danger field's) and sigma_profile (each
 *  arm's sigma_min at evenly spaced fractions of the length, start and goal included). */
nlohmann::json robotPathMetrics(const RobotModel& robot,
                                const std::vector<std::vector<double>>& path, double resolution);

/** Where a path ends, against a pose goal: goal_pose_error (per target: link, position
 *  error in m, orientation error in rad) and goal_sigma_min (per arm, at the end). An
 *  empty object for a joint goal or an empty path. */
nlohmann::json poseGoalMetrics(const RobotModel& robot, const RobotQuery& query,
                               const std::vector<std::vector<double>>& path);

/** A run on a robot instance, with its path checked again for the report. */
struct RobotRun {
  RunRecord record;
  /** validateRobotPath of the returned path (empty when there is none). */
  std::optional<RobotPathCheck> check;
  /** Per arm, the smallest sigma_min over the returned path at the resolution (empty
   *  when there is no path). */
  std::vector<double> minSigmaMin;
  /** The planner ran with the motion-performance module. */
  bool motionPerformance{false};
  /** Pose goals: the errors of the path's end against each target and each arm's
   *  sigma_min there (empty for a joint goal or without a path), and whether the goal
   *  samples had x*_goal. */
  std::vector<PoseError> goalPoseError;
  std::vector<double> goalSigmaMin;
  bool goalOptimisation{false};
};

/** runPlanner(instance.instance, request), then the path checks of RobotRun. */
RobotRun runRobotPlanner(const RobotInstance& instance, const RunRequest& request);

}  // namespace jitstar::bench
