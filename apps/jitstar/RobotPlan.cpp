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
#include "jitstar/MeshCheck.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Run.h"
#include "jitstar/Scene.h"
#include "jitstar/Trajectory.h"
#include "jitstar/View.h"

namespace jitstar::cli {

namespace {

template <typename T>
std::string countString(const std::optional<T>& v) {
  return v ? std::to_string(*v) : std::string("n/a");
}

}  // namespace

CLI::Option* addRobotPlanOptions(CLI::App& app, RobotPlanOptions& o) {
  auto* robot = app.add_option("--robot", o.robot,
                               "Robot URDF (links without collision spheres are spherized, "
                               "cached), or a preset: panda, baxter, two-pandas (instead of "
                               "--problem/--type/--dim)");
  auto* srdf = app.add_option("--srdf", o.srdf, "SRDF with the disabled collision pairs");
  auto* scene = app.add_option("--scene", o.scene, "MoveIt PlanningScene YAML (with --robot)");
  auto* request =
      app.add_option("--request", o.request, "MoveIt MotionPlanRequest YAML (with --robot)");
  auto* res = app.add_option("--resolution", o.resolution,
                             "Joint-space collision checking resolution in radians (default "
                             "0.03; 1e-4 to 0.5)");
  auto* check = app.add_option(
      "--motion-check", o.motionCheck,
      "How motions are accepted: 'certified' (proven free between checked states too, the "
      "default) or 'resolution' (states checked --resolution apart, as OMPL, MoveIt and "
      "VAMP check them)");
  auto* noMp = app.add_flag_callback(
      "--no-motion-performance", [&o] { o.motionPerformance = false; },
      "JIT*: plan without the motion-performance module (manipulability in the keys, "
      "danger-field sampling, null-space refinement of the path)");
  auto* unspherized = app.add_flag(
      "--allow-unspherized", o.allowUnspherized,
      "Plan with a URDF whose links have mesh, box or cylinder collision geometry but no "
      "spheres without spherising them: those links are then not checked for collisions (a "
      "warning names them)");
  auto* packages = app.add_option(
      "--package-path", o.packagePath,
      "A folder of packages for the URDF's package://PKG/... mesh names (DIR/PKG/...; "
      "repeatable), searched before JITSTAR_PACKAGE_PATH and the URDF's folders");
  packages->allow_extra_args(false);
  auto* asPose = app.add_flag(
      "--goal-as-pose", o.goalAsPose,
      "Plan a joint-space request to the end-effector pose its goal reaches (within 1e-4 m "
      "and 1e-3 rad) instead: the goal configuration is found by IK and, with the "
      "motion-performance module, the null-space goal optimisation, never worse "
      "conditioned than the given goal");
  auto* mesh = app.add_flag(
      "--mesh-check", o.meshCheck,
      "Check the returned path against the robot's original collision geometry (its "
      "meshes, with FCL; a preset's mesh URDF) and the scene, every --mesh-step: a line "
      "of the summary and mesh_check in --out");
  auto* meshStep =
      app.add_option("--mesh-step", o.meshStep, "The mesh check's step in radians (default 0.002)");
  auto* meshUrdf =
      app.add_option("--mesh-urdf", o.meshUrdf,
                     "The URDF whose collision geometry --mesh-check uses (default: the robot's)");
  meshStep->needs(mesh);
  meshUrdf->needs(mesh);
  auto* trajectory = app.add_option(
      "--trajectory", o.trajectory,
      "Write the path timed for execution as a moveit_msgs/RobotTrajectory YAML file: "
      "corners blended within 0.01 rad of the path, time-optimal under the joints' velocity "
      "(URDF) and acceleration limits, sampled every 0.01 s, at rest at both ends");
  auto* limits = app.add_option(
      "--joint-limits", o.jointLimits,
      "MoveIt joint_limits.yaml with the joints' max_velocity and max_acceleration (with "
      "--trajectory; default: the URDF's velocities and 1 rad/s^2)");
  auto* vs = app.add_option("--velocity-scaling", o.velocityScaling,
                            "Scale the velocity limits, in (0, 1] (with --trajectory; "
                            "default: the limits file's default_velocity_scaling_factor, else 1)");
  auto* as = app.add_option(
      "--acceleration-scaling", o.accelerationScaling,
      "Scale the acceleration limits, in (0, 1] (with --trajectory; default: the limits "
      "file's default_acceleration_scaling_factor, else 1)");
  for (auto* opt :
       {srdf, scene, request, res, check, noMp, unspherized, packages, asPose, mesh, trajectory}) {
    opt->needs(robot);
  }
  for (auto* opt : {limits, vs, as}) opt->needs(trajectory);
  return robot;
}

namespace {

JointLimitsFile trajectoryLimitsFile(const RobotPlanOptions& o) {
  try {
    return o.jointLimits.empty() ? JointLimitsFile{} : loadJointLimits(o.jointLimits);
  } catch (const TrajectoryError& e) {
    throw UsageError(std::string("--joint-limits: ") + e.what());
  }
}

TrajectoryLimits limitsFor(const RobotPlanOptions& o, const RobotModel& robot,
                           const JointLimitsFile& file) {
  try {
    return trajectoryLimits(trajectoryJoints(robot), file, o.velocityScaling,
                            o.accelerationScaling);
  } catch (const TrajectoryError& e) {
    throw UsageError(std::string("--trajectory: ") + e.what());
  }
}

/** The path timed: blended within kDefaultMaxDeviation, else (when those samples fail
 *  the path's motion check: a planned path may pass obstacles closely) within a tenth and
 *  a hundredth of it, else exactly along the path, at rest at each waypoint. */
struct TimedPath {
  Trajectory trajectory;
  double lowerBound{0.0};
  double tolerance{0.0};  ///< the deviation allowed; 0: at rest at each waypoint
  double deviation{0.0};  ///< measured
  std::string rejected;   ///< why a wider blend was not kept
};

TimedPath timePath(const RobotPlanOptions& o, const bench::RobotPlanDetails& details) {
  const RobotModel& robot = *details.instance.robot;
  const TrajectoryLimits limits = limitsFor(o, robot, trajectoryLimitsFile(o));
  const std::vector<std::vector<double>>& waypoints = details.run.record.path;
  Eigen::MatrixXd path(static_cast<Eigen::Index>(waypoints.size()),
                       static_cast<Eigen::Index>(robot.dof()));
  for (std::size_t r = 0; r < waypoints.size(); ++r) {
    for (std::size_t c = 0; c < waypoints[r].size(); ++c) {
      path(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = waypoints[r][c];
    }
  }
  TimedPath out;
  const RobotProblem& problem = details.instance.problem;
  for (const double tolerance :
       {kDefaultMaxDeviation, 0.1 * kDefaultMaxDeviation, 0.01 * kDefaultMaxDeviation, 0.0}) {
    TrajectoryOptions options;
    options.maxDeviation = tolerance;
    if (tolerance == 0.0) options.blending = TrajectoryBlending::Stop;
    out.trajectory = timeParameterize(path, limits, options);
    out.tolerance = tolerance;
    if (tolerance == 0.0) break;  // along the checked path itself
    // The samples, joined by straight motions, pass the path's own check.
    std::vector<std::vector<double>> samples;
    for (Eigen::Index k = 0; k < out.trajectory.positions.rows(); ++k) {
      const Eigen::VectorXd q = out.trajectory.positions.row(k).transpose();
      samples.emplace_back(q.data(), q.data() + q.size());
    }
    const RobotPathCheck check =
        validateRobotPath(*problem.checker, problem.query, samples, problem.motionCheck);
    if (check.valid) break;
    out.rejected += (out.rejected.empty() ? "blended within " : ", within ") +
                    formatNumber(tolerance) + " rad failed the motion check (" + check.reason + ")";
  }
  out.deviation = pathDeviation(path, out.trajectory.positions);
  out.lowerBound = trajectoryLowerBound(path, limits, out.tolerance);
  return out;
}

}  // namespace

void checkTrajectoryOptions(const RobotPlanOptions& o) {
  if (o.trajectory.empty()) return;
  const JointLimitsFile file = trajectoryLimitsFile(o);
  std::optional<RobotModel> robot;
  try {
    UrdfLoadOptions load;
    load.allowUnspherized = o.allowUnspherized;
    robot = RobotModel::isPreset(o.robot) ? RobotModel::preset(o.robot)
                                          : RobotModel::fromUrdf(o.robot, o.srdf, {}, load);
  } catch (const std::exception&) {
    // The plan reports a robot that does not load; the scalings are checked alone.
  }
  if (robot) {
    limitsFor(o, *robot, file);
  } else {
    try {
      TrajectoryJoints none;
      none.velocityLimits.resize(0);
      trajectoryLimits(none, {}, o.velocityScaling, o.accelerationScaling);
    } catch (const TrajectoryError& e) {
      throw UsageError(std::string("--trajectory: ") + e.what());
    }
  }
}

int reportRobotPlan(const RobotPlanOptions& o, const std::string& planner,
                    const bench::PlanResult& result, const std::string& out) {
  const bench::RobotPlanDetails& details = *result.robot;
  const RobotModel& robot = details.robot;
  const std::optional<DangerFieldFit>& field = details.instance.dangerFieldFit;
  const std::size_t primitives = details.scene.primitives.size();
  const double res = details.instance.problem.resolution;
  const bench::RunRecord& r = details.run.record;
  const std::optional<RobotPathCheck>& check = details.run.check;
  const std::vector<double>& sigma = details.run.minSigmaMin;

  std::ostream& os = std::cout;
  os << std::setprecision(6);
  os << "robot:            " << printable(robot.name()) << ", " << robot.dof() << " joints, "
     << robot.numArms() << (robot.numArms() == 1 ? " arm\n" : " arms\n");
  os << "scene:            " << printable(o.scene) << " (" << primitives << " primitives)\n";
  os << "request:          " << printable(o.request) << "\n";
  os << "planner:          " << planner;
  if (result.plannerSource == "planner_id") os << " (the request's planner_id)";
  os << " (seed " << result.seed << "), time limit " << result.timeLimit << " s";
  if (result.timeSource == "allowed_planning_time") os << " (the request's allowed_planning_time)";
  if (result.attempts > 1) {
    os << " shared by " << result.attempts << " attempts (num_planning_attempts; seeds "
       << result.seed << " to " << result.seed + result.attempts - 1 << ", the best kept)";
  }
  if (result.maxIterations) os << ", at most " << *result.maxIterations << " iterations";
  os << ", motions " << motionCheckName(details.instance.problem.motionCheck.mode)
     << ", resolution " << res << " rad\n";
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
       << (r.approximate ? "approximate (not a solution)" +
                               (check->valid ? std::string() : ": " + check->reason)
           : check->valid ? "VALID (length " + formatNumber(check->length) + ")"
                          : "INVALID: " + check->reason)
       << "\n";
    os << "min sigma_min:   ";
    for (const double s : sigma) os << " " << s;
    os << "\n";
    const RobotQuery& query = details.instance.problem.query;
    const bench::RobotRun& run = details.run;
    if (query.hasPoseGoal()) {
      os << "pose goal:        ";
      for (std::size_t i = 0; i < run.goalPoseError.size(); ++i) {
        os << (i ? "; " : "") << printable(query.poseGoal[i].link) << " off by "
           << run.goalPoseError[i].position << " m, " << run.goalPoseError[i].orientation << " rad";
      }
      os << " (sigma_min there:";
      for (const double s : run.goalSigmaMin) os << " " << s;
      os << (run.goalOptimisation ? "; x*_goal on)\n" : "; x*_goal off)\n");
    }
  }

  if (o.meshCheck) {
    os << "mesh check:       ";
    if (!details.meshCheck) {
      os << "no path\n";
    } else {
      const MeshPathCheck& m = *details.meshCheck;
      os << m.states << " states every " << m.step << " rad against " << printable(details.meshUrdf)
         << ": ";
      if (m.valid()) {
        os << "no contact";
      } else {
        os << m.collidingStates << " with scene contacts";
        if (m.firstContact) {
          os << " (first " << printable(m.firstContact->link) << " and object '"
             << printable(m.firstContact->object) << "', segment " << m.firstContact->segment
             << ")";
        }
        os << ", " << m.selfCollidingStates << " with self contacts";
        if (m.firstSelfContact) {
          os << " (first " << printable(m.firstSelfContact->link) << " and "
             << printable(m.firstSelfContact->object) << ")";
        }
      }
      if (m.minDistance) os << ", min distance " << *m.minDistance << " m";
      os << "\n";
    }
  }
  if (!o.trajectory.empty() && bench::solved(r)) {
    const TimedPath timed = timePath(o, details);
    const Trajectory& t = timed.trajectory;
    os << "trajectory:       " << t.duration() << " s";
    if (timed.lowerBound > 0.0) {
      os << " (" << t.duration() / timed.lowerBound << " x the lower bound " << timed.lowerBound
         << " s)";
    }
    os << ", " << t.time.size() << " points, ";
    if (timed.tolerance > 0.0) {
      os << "corners blended within " << timed.tolerance << " rad (max deviation "
         << timed.deviation << " rad)";
    } else {
      os << "at rest at each waypoint";
    }
    if (!timed.rejected.empty()) os << "; the samples " << timed.rejected;
    os << "\n";
    writeFileAtomically(o.trajectory, trajectoryYaml(t));
  } else if (!o.trajectory.empty()) {
    std::cerr << "note: no exact path, so no trajectory written to '" << printable(o.trajectory)
              << "'\n";
  }
  if (!out.empty()) writeFileAtomically(out, formatJson(result.json));
  if (!o.view.empty() && !r.path.empty()) {
    PathViewOptions view;
    view.title = planner + " path: " + o.scene + ", " + o.request;
    try {
      writePathView(*details.instance.robot, details.scene, r.path, o.view, view);
    } catch (const ViewError& e) {
      throw UsageError(e.what());
    }
  } else if (!o.view.empty()) {
    std::cerr << "note: no path, so no view written to '" << printable(o.view) << "'\n";
  }
  return planExitStatus(std::cerr, r);
}

}  // namespace jitstar::cli
