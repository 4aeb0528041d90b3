// Planning for a robot in a scene: the one pipeline that `jitstar plan --robot` and the
// robot problems of benchmark campaigns share. From a MoveIt request it resolves start
// and goal, builds the OMPL problem, sets up JIT*'s motion-performance module for the
// run's planner (manipulability keys, danger-field sampling, null-space refinement of
// the solution within the budget), runs, re-validates the path and measures it.
#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "jitstar/CollisionChecker.h"
#include "jitstar/DangerField.h"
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
 *  within the budget (refineRobotPath at the problem's resolution); other JIT* variants
 *  get the module switched off. Keeps a configure hook already in the request.
 *  dangerField: the sample filter's parameters (fitDangerField gives them for a robot). */
void addRobotMotionPerformance(RunRequest& request, std::shared_ptr<const RobotModel> model,
                               std::shared_ptr<const CollisionChecker> checker, double resolution,
                               bool enabled = true, const DangerFieldParams& dangerField = {});

/** How a robot request is planned. */
struct RobotPlanOptions {
  double resolution{kDefaultJointResolution};  ///< joint-space checking resolution (rad)
  /** JIT*'s motion-performance module, for the planners that usesMotionPerformance. */
  bool motionPerformance{true};
  /** The danger field's parameters (fitDangerField fits them to a robot) ... */
  DangerFieldParams dangerField;
  /** ... or, when set, the parameters fitDangerField fits to the request's robot (with
   *  its fixed joints at the request's values). */
  bool fitDangerField{false};
};

/** One robot request, ready for runs. */
struct RobotInstance {
  /** The robot with the request's values of the joints that are no state coordinates. */
  std::shared_ptr<const RobotModel> robot;
  RobotProblem problem;
  /** The options, with the fitted field's parameters when fitDangerField is set. */
  RobotPlanOptions options;
  std::optional<DangerFieldFit> dangerFieldFit;  ///< the fit, when fitDangerField is set
  /** Runs on problem: its paths are re-validated (validateRobotPath), exact ones measured
   *  (robotPathMetrics at the resolution), and each run's planner gets
   *  addRobotMotionPerformance with the options. */
  Instance instance;
};

/** Resolves the request on a copy of robot (resolveRequest), builds its problem
 *  (makeRobotProblem at options.resolution) and fits the danger field if asked to. Throws
 * RobotError or SceneError for a request that cannot be planned (unknown joints, start or goal
 * invalid, ...). */
RobotInstance makeRobotInstance(const RobotModel& robot, const Scene& scene,
                                const MotionRequest& request, const RobotPlanOptions& options = {});

/** Path metrics of a robot path interpolated at resolution: path_length, min_sigma_min
 *  (per arm), max_self_collision_risk (the default danger field's) and sigma_profile (each
 *  arm's sigma_min at evenly spaced fractions of the length, start and goal included). */
nlohmann::json robotPathMetrics(const RobotModel& robot,
                                const std::vector<std::vector<double>>& path, double resolution);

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
};

/** runPlanner(instance.instance, request), then the path checks of RobotRun. */
RobotRun runRobotPlanner(const RobotInstance& instance, const RunRequest& request);

}  // namespace jitstar::bench
