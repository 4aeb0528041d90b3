// jitstar plan --robot URDF|panda|baxter|two-pandas --scene SCENE --request REQUEST:
// loads the robot, the MoveIt scene and request, plans with the chosen planner, re-validates
// the path and writes the abstract problems' result JSON plus joint_names and
// min_sigma_min.
#include "RobotPlan.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "Commands.h"
#include "RunSummary.h"
#include "jitstar/DangerField.h"
#include "jitstar/Files.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Run.h"
#include "jitstar/Scene.h"
#include "jitstar/View.h"

namespace jitstar::cli {

namespace {

/** Joint-space checking resolution limits: below 1e-4 rad one edge takes tens of
 *  thousands of checks and the re-validation of a path (which no time limit bounds)
 *  takes minutes; above 0.5 rad a check certifies nothing about the motion between. */
constexpr double kMinResolution = 1e-4;
constexpr double kMaxResolution = 0.5;

RobotModel loadRobot(const RobotPlanOptions& o) {
  if (RobotModel::isPreset(o.robot)) {
    if (!o.srdf.empty()) {
      throw UsageError("--srdf goes with a URDF file, not the preset '" + o.robot + "'");
    }
    return RobotModel::preset(o.robot);
  }
  UrdfLoadOptions load;
  load.allowUnspherized = o.allowUnspherized;
  return RobotModel::fromUrdf(o.robot, o.srdf, {}, load);
}

template <typename T>
std::string countString(const std::optional<T>& v) {
  return v ? std::to_string(*v) : std::string("n/a");
}

}  // namespace

CLI::Option* addRobotPlanOptions(CLI::App& app, RobotPlanOptions& o) {
  auto* robot = app.add_option("--robot", o.robot,
                               "Robot URDF (spherized collision model), or a preset: panda, "
                               "baxter, two-pandas (instead of --problem/--type/--dim)");
  auto* srdf = app.add_option("--srdf", o.srdf, "SRDF with the disabled collision pairs");
  auto* scene = app.add_option("--scene", o.scene, "MoveIt PlanningScene YAML (with --robot)");
  auto* request =
      app.add_option("--request", o.request, "MoveIt MotionPlanRequest YAML (with --robot)");
  auto* res = app.add_option("--resolution", o.resolution,
                             "Joint-space collision checking resolution in radians (default "
                             "0.03; 1e-4 to 0.5)");
  auto* noMp = app.add_flag_callback(
      "--no-motion-performance", [&o] { o.motionPerformance = false; },
      "JIT*: plan without the motion-performance module (manipulability in the keys, "
      "danger-field sampling, null-space refinement of the path)");
  auto* unspherized = app.add_flag(
      "--allow-unspherized", o.allowUnspherized,
      "Plan with a URDF whose links have mesh, box or cylinder collision geometry but no "
      "spheres: those links are then not checked for collisions (a warning names them)");
  auto* asPose = app.add_flag(
      "--goal-as-pose", o.goalAsPose,
      "Plan a joint-space request to the end-effector pose its goal reaches (within 1e-4 m "
      "and 1e-3 rad) instead: the goal configuration is found by IK and, with the "
      "motion-performance module, the null-space goal optimisation, never worse "
      "conditioned than the given goal");
  for (auto* opt : {srdf, scene, request, res, noMp, unspherized, asPose}) opt->needs(robot);
  return robot;
}

int runRobotPlan(const RobotPlanOptions& o, const RobotRunSettings& run) {
  if (o.scene.empty()) throw UsageError("--robot needs --scene");
  if (o.request.empty()) throw UsageError("--robot needs --request");
  if (!(std::isfinite(o.resolution) && o.resolution >= kMinResolution &&
        o.resolution <= kMaxResolution)) {
    throw UsageError("--resolution must be between " + formatNumber(kMinResolution) + " and " +
                     formatNumber(kMaxResolution) + " radians (got " + formatNumber(o.resolution) +
                     ")");
  }
  RobotModel robot;
  Scene scene;
  MotionRequest motion;
  try {
    robot = loadRobot(o);
    for (const std::string& w : robot.warnings()) std::cerr << "warning: " << w << "\n";
    scene = loadScene(o.scene);
    motion = loadRequest(o.request);
  } catch (const RobotError& e) {
    throw UsageError(e.what());
  } catch (const SceneError& e) {
    throw UsageError(e.what());
  }
  bench::RobotPlanOptions options;
  options.resolution = o.resolution;
  options.motionPerformance = o.motionPerformance;
  options.goalAsPose = o.goalAsPose;
  options.poseGoal.seed = run.seed;
  // The danger field fitted to the robot (only when the module runs: it costs a few
  // thousand self checks).
  options.fitDangerField = o.motionPerformance && bench::usesMotionPerformance(run.planner);
  bench::RobotInstance instance;
  try {
    instance = bench::makeRobotInstance(robot, scene, motion, options);
  } catch (const RobotError& e) {
    throw UsageError(e.what());
  } catch (const SceneError& e) {
    throw UsageError(e.what());
  }
  const std::optional<DangerFieldFit>& field = instance.dangerFieldFit;
  const std::size_t primitives = scene.primitives.size();
  const RobotQuery& query = instance.problem.query;
  const double res = instance.problem.resolution;

  bench::RunRequest request;
  request.planner = run.planner;
  request.seed = run.seed;
  request.timeLimit = run.timeLimit;
  request.maxIterations = run.maxIterations;
  request.params = run.params;
  const bench::RobotRun result = bench::runRobotPlanner(instance, request);
  const bench::RunRecord& r = result.record;
  const std::optional<RobotPathCheck>& check = result.check;
  const std::vector<double>& sigma = result.minSigmaMin;

  std::ostream& os = std::cout;
  os << std::setprecision(6);
  os << "robot:            " << printable(robot.name()) << ", " << robot.dof() << " joints, "
     << robot.numArms() << (robot.numArms() == 1 ? " arm\n" : " arms\n");
  os << "scene:            " << printable(o.scene) << " (" << primitives << " primitives)\n";
  os << "request:          " << printable(o.request) << "\n";
  os << "planner:          " << run.planner << " (seed " << run.seed << "), time limit "
     << run.timeLimit << " s";
  if (run.maxIterations) os << ", at most " << *run.maxIterations << " iterations";
  os << ", resolution " << res << " rad\n";
  if (field && (field->refittedWithin || field->refittedBetween)) {
    os << "danger field:     kappa refitted for this robot (kappa_links "
       << field->params.kappaLinks << ", kappa_arms " << field->params.kappaArms << "; "
       << 100.0 * field->rejectedWithin << " % / " << 100.0 * field->rejectedBetween
       << " % of collision-free configurations rejected)\n";
  }
  printOutcome(os, r);
  os << "final cost:       " << (r.finalCost ? formatNumber(*r.finalCost) : "none");
  if (r.unrefinedCost && r.refineTime) {
    os << " (null-space refined in " << *r.refineTime << " s; " << formatNumber(*r.unrefinedCost)
       << " before)";
  }
  os << "\n";
  os << "collision checks: " << countString(r.stateChecks) << " states, "
     << countString(r.edgeChecks) << " edges\n";
  if (!check) {
    os << "path:             none\n";
  } else {
    os << "path:             " << r.path.size() << " waypoints, "
       << (check->valid ? "VALID (length " + formatNumber(check->length) + ")"
                        : "INVALID: " + check->reason)
       << "\n";
    os << "min sigma_min:   ";
    for (const double s : sigma) os << " " << s;
    os << "\n";
    if (query.hasPoseGoal()) {
      os << "pose goal:        ";
      for (std::size_t i = 0; i < result.goalPoseError.size(); ++i) {
        os << (i ? "; " : "") << printable(query.poseGoal[i].link) << " off by "
           << result.goalPoseError[i].position << " m, " << result.goalPoseError[i].orientation
           << " rad";
      }
      os << " (sigma_min there:";
      for (const double s : result.goalSigmaMin) os << " " << s;
      os << (result.goalOptimisation ? "; x*_goal on)\n" : "; x*_goal off)\n");
    }
  }

  if (!run.out.empty()) {
    using nlohmann::ordered_json;
    ordered_json j;
    j["planner"] = run.planner;
    ordered_json p;
    p["type"] = "robot";
    p["robot"] = o.robot;
    p["srdf"] = o.srdf.empty() ? ordered_json(nullptr) : ordered_json(o.srdf);
    p["scene"] = o.scene;
    p["request"] = o.request;
    p["resolution"] = res;
    p["start"] = std::vector<double>(query.start.data(), query.start.data() + query.start.size());
    if (query.hasPoseGoal()) {
      const Eigen::VectorXd& given = instance.jointGoal;  // the joint goal --goal-as-pose took
      p["goal"] =
          given.size() == 0
              ? ordered_json(nullptr)
              : ordered_json(std::vector<double>(given.data(), given.data() + given.size()));
      ordered_json targets = ordered_json::array();
      for (const PoseTarget& t : query.poseGoal) {
        ordered_json target;
        target["link"] = t.link;
        target["position"] = {t.position.x(), t.position.y(), t.position.z()};
        target["orientation"] = {t.orientation.x(), t.orientation.y(), t.orientation.z(),
                                 t.orientation.w()};
        target["position_tolerance"] = t.positionTolerance;
        target["orientation_tolerance"] = {t.orientationTolerance.x(), t.orientationTolerance.y(),
                                           t.orientationTolerance.z()};
        target["parameterization"] =
            t.parameterization == OrientationParameterization::RotationVector ? "rotation_vector"
                                                                              : "xyz_euler_angles";
        targets.push_back(target);
      }
      p["goal_pose"] = targets;
      p["goal_as_pose"] = o.goalAsPose;
    } else {
      p["goal"] = std::vector<double>(query.goal.data(), query.goal.data() + query.goal.size());
    }
    j["problem"] = p;
    j["seed"] = run.seed;
    addRunFields(j, r);
    j["motion_performance"] = result.motionPerformance;
    if (field) {
      ordered_json d;
      d["kappa_links"] = field->params.kappaLinks;
      d["kappa_arms"] = field->params.kappaArms;
      d["lambda"] = field->params.lambda;
      d["refitted"] = field->refittedWithin || field->refittedBetween;
      j["danger_field"] = d;
    } else {
      j["danger_field"] = nullptr;
    }
    j["refine_time"] = orNull(r.refineTime);
    j["unrefined_cost"] = orNull(r.unrefinedCost);
    j["joint_names"] = instance.robot->jointNames();
    if (sigma.empty()) {
      j["min_sigma_min"] = nullptr;
    } else if (sigma.size() == 1) {
      j["min_sigma_min"] = sigma[0];
    } else {
      j["min_sigma_min"] = sigma;
    }
    if (query.hasPoseGoal()) {
      ordered_json errors = ordered_json::array();
      for (std::size_t i = 0; i < result.goalPoseError.size(); ++i) {
        ordered_json e;
        e["link"] = query.poseGoal[i].link;
        e["position"] = result.goalPoseError[i].position;
        e["orientation"] = result.goalPoseError[i].orientation;
        errors.push_back(e);
      }
      j["goal_pose_error"] = result.goalPoseError.empty() ? ordered_json(nullptr) : errors;
      j["goal_sigma_min"] =
          result.goalSigmaMin.empty() ? ordered_json(nullptr) : ordered_json(result.goalSigmaMin);
      j["goal_optimisation"] = result.goalOptimisation;
    }
    writeFileAtomically(run.out, formatJson(j));
  }
  if (!o.view.empty() && !r.path.empty()) {
    PathViewOptions view;
    view.title = run.planner + " path: " + o.scene + ", " + o.request;
    try {
      writePathView(*instance.robot, scene, r.path, o.view, view);
    } catch (const ViewError& e) {
      throw UsageError(e.what());
    }
  } else if (!o.view.empty()) {
    std::cerr << "note: no path, so no view written to '" << printable(o.view) << "'\n";
  }
  if (bench::plannerFailed(r)) {
    std::cerr << "error: the planner returned status '" << r.status << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace jitstar::cli
