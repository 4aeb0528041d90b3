// One plan (jitstar/Plan.h): the checks of `jitstar plan` and `jitstar problem`, the run
// on an abstract problem or a robot, and the result JSON of `jitstar plan --out`.
#include "jitstar/Plan.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "bench/run/StopRule.h"
#include "jitstar/Files.h"
#include "jitstar/MeshCheck.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Planners.h"
#include "jitstar/Planning.h"
#include "jitstar/RobotGeometry.h"

namespace jitstar::bench {

namespace {

/** Joint-space checking resolution limits: below 1e-4 rad one edge takes tens of
 *  thousands of checks and the re-validation of a path (which no time limit bounds)
 *  takes minutes; above 0.5 rad a check certifies nothing about the motion between. */
constexpr double kMinResolution = 1e-4;
constexpr double kMaxResolution = 0.5;

/** A value, or JSON null when there is none. */
template <typename T>
nlohmann::ordered_json orNull(const std::optional<T>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

/** The result fields that abstract and robot problems share (after "problem" and
 *  "seed"): the outcome with the path. */
void addRunFields(nlohmann::ordered_json& j, const RunRecord& r) {
  addOutcomeFields(j, r, true);
  // Non-optimising planners' paths are simplified within the budget (PlannerTraits).
  j["simplified"] = r.simplified;
  j["unsimplified_cost"] = orNull(r.unsimplifiedCost);
}

/** The stop criteria as the result records them. */
nlohmann::ordered_json stopJson(const StopCriteria& stop) {
  nlohmann::ordered_json j;
  j["rule"] = stopRuleName(stop.rule);
  j["cost_threshold"] = orNull(stop.costThreshold);
  if (stop.rule == StopRule::Converged) {
    j["converge_fraction"] = stop.convergeFraction;
    j["converge_window"] = stop.convergeWindow;
  }
  return j;
}

nlohmann::ordered_json abstractJson(const Problem& problem, const std::string& planner,
                                    std::uint32_t seed, const StopCriteria& stop,
                                    const RunRecord& r) {
  nlohmann::ordered_json j;
  j["planner"] = planner;
  j["problem"] = toOrderedJson(problem);
  j["seed"] = seed;
  j["stop"] = stopJson(stop);
  addRunFields(j, r);
  return j;
}

/** What a robot plan's result names as its inputs: files, or null for objects given in
 *  memory. */
struct RobotInputNames {
  nlohmann::ordered_json robot, srdf, scene, request;
};

nlohmann::ordered_json robotJson(const PlanOptions& o, const RobotInputNames& names,
                                 const std::string& planner, std::uint32_t seed,
                                 const StopCriteria& stop, const RobotPlanDetails& d) {
  using nlohmann::ordered_json;
  const RunRecord& r = d.run.record;
  const RobotQuery& query = d.instance.problem.query;
  const std::optional<DangerFieldFit>& field = d.instance.dangerFieldFit;
  const std::vector<double>& sigma = d.run.minSigmaMin;
  ordered_json j;
  j["planner"] = planner;
  ordered_json p;
  p["type"] = "robot";
  p["robot"] = names.robot;
  p["srdf"] = names.srdf;
  p["scene"] = names.scene;
  p["request"] = names.request;
  p["resolution"] = d.instance.problem.resolution;
  p["motion_check"] = motionCheckName(d.instance.problem.motionCheck.mode);
  p["start"] = std::vector<double>(query.start.data(), query.start.data() + query.start.size());
  if (query.hasPoseGoal()) {
    const Eigen::VectorXd& given = d.instance.jointGoal;  // the joint goal --goal-as-pose took
    p["goal"] = given.size() == 0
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
      target["parameterization"] = t.parameterization == OrientationParameterization::RotationVector
                                       ? "rotation_vector"
                                       : "xyz_euler_angles";
      targets.push_back(target);
    }
    p["goal_pose"] = targets;
    p["goal_as_pose"] = o.goalAsPose;
  } else {
    p["goal"] = std::vector<double>(query.goal.data(), query.goal.data() + query.goal.size());
  }
  j["problem"] = p;
  j["seed"] = seed;
  j["stop"] = stopJson(stop);
  addRunFields(j, r);
  j["motion_performance"] = d.run.motionPerformance;
  if (field) {
    ordered_json f;
    f["kappa_links"] = field->params.kappaLinks;
    f["kappa_arms"] = field->params.kappaArms;
    f["lambda"] = field->params.lambda;
    f["refitted"] = field->refittedWithin || field->refittedBetween;
    j["danger_field"] = f;
  } else {
    j["danger_field"] = nullptr;
  }
  j["refine_time"] = orNull(r.refineTime);
  j["unrefined_cost"] = orNull(r.unrefinedCost);
  j["joint_names"] = d.instance.robot->jointNames();
  if (sigma.empty()) {
    j["min_sigma_min"] = nullptr;
  } else if (sigma.size() == 1) {
    j["min_sigma_min"] = sigma[0];
  } else {
    j["min_sigma_min"] = sigma;
  }
  if (query.hasPoseGoal()) {
    const RobotRun& run = d.run;
    ordered_json errors = ordered_json::array();
    for (std::size_t i = 0; i < run.goalPoseError.size(); ++i) {
      ordered_json e;
      e["link"] = query.poseGoal[i].link;
      e["position"] = run.goalPoseError[i].position;
      e["orientation"] = run.goalPoseError[i].orientation;
      errors.push_back(e);
    }
    j["goal_pose_error"] = run.goalPoseError.empty() ? ordered_json(nullptr) : errors;
    j["goal_sigma_min"] =
        run.goalSigmaMin.empty() ? ordered_json(nullptr) : ordered_json(run.goalSigmaMin);
    j["goal_optimisation"] = run.goalOptimisation;
  }
  return j;
}

nlohmann::ordered_json contactJson(const std::optional<MeshContact>& c) {
  if (!c) return nullptr;
  nlohmann::ordered_json j;
  j["state"] = c->state;
  j["segment"] = c->segment;
  j["t"] = c->t;
  j["link"] = c->link;
  j["object"] = c->object;
  return j;
}

/** The result's mesh_check: null fields without a path. */
nlohmann::ordered_json meshCheckJson(const RobotPlanDetails& d) {
  nlohmann::ordered_json j;
  j["urdf"] = d.meshUrdf;
  const std::optional<MeshPathCheck>& c = d.meshCheck;
  j["step"] = c ? nlohmann::ordered_json(c->step) : nlohmann::ordered_json(nullptr);
  j["states"] = c ? nlohmann::ordered_json(c->states) : nlohmann::ordered_json(nullptr);
  j["colliding_states"] =
      c ? nlohmann::ordered_json(c->collidingStates) : nlohmann::ordered_json(nullptr);
  j["self_colliding_states"] =
      c ? nlohmann::ordered_json(c->selfCollidingStates) : nlohmann::ordered_json(nullptr);
  j["min_distance"] = c ? orNull(c->minDistance) : nlohmann::ordered_json(nullptr);
  j["first_contact"] = c ? contactJson(c->firstContact) : nlohmann::ordered_json(nullptr);
  j["first_self_contact"] = c ? contactJson(c->firstSelfContact) : nlohmann::ordered_json(nullptr);
  j["valid"] = c ? nlohmann::ordered_json(c->valid()) : nlohmann::ordered_json(nullptr);
  return j;
}

RobotModel loadRobot(const PlanOptions& o) {
  if (RobotModel::isPreset(o.robot)) {
    if (!o.srdf.empty()) {
      throw PlanError("srdf", "goes with a URDF file, not the preset '" + o.robot + "'");
    }
    return RobotModel::preset(o.robot);
  }
  UrdfLoadOptions load;
  load.allowUnspherized = o.allowUnspherized;
  load.autoSelfCollisionPairs = true;  // used without an SRDF only
  load.packagePath = o.packagePath;
  return RobotModel::fromUrdf(o.robot, o.srdf, {}, load);
}

/** The robot options of a plan (--resolution and --motion-check checked). */
RobotPlanOptions robotPlanOptions(const PlanOptions& o, const std::string& planner) {
  RobotPlanOptions options;
  const MotionCheck check = motionCheckOf(o.motionCheck, o.resolution);
  options.resolution = check.resolution;
  options.motionCheck = check.mode;
  options.motionPerformance = o.motionPerformance;
  options.goalAsPose = o.goalAsPose;
  // The danger field fitted to the robot (only when the module runs: it costs a few
  // thousand self checks).
  options.fitDangerField = o.motionPerformance && usesMotionPerformance(planner);
  return options;
}

/** Loads the robot, scene and request and builds the instance; bad input throws
 *  PlanError. */
RobotPlanDetails prepareRobot(const PlanOptions& o, const std::string& planner,
                              const PlanHooks& hooks) {
  if (o.scene.empty()) {
    throw PlanError("scene", {PlanError::option("robot"), " needs ", PlanError::option("scene")});
  }
  if (o.request.empty()) {
    throw PlanError("request",
                    {PlanError::option("robot"), " needs ", PlanError::option("request")});
  }
  const RobotPlanOptions options = robotPlanOptions(o, planner);
  RobotPlanDetails d;
  MotionRequest motion;
  try {
    d.robot = loadRobot(o);
    if (hooks.warn) {
      for (const std::string& w : d.robot.warnings()) hooks.warn(w);
    }
    d.scene = loadScene(o.scene);
    if (hooks.warn) {
      for (const std::string& note : d.scene.notes) hooks.warn(note);
    }
    motion = loadRequest(o.request);
  } catch (const RobotError& e) {
    throw PlanError(e.what());
  } catch (const SceneError& e) {
    throw PlanError(e.what());
  }
  if (o.meshCheck) {
    const double step = o.meshCheckStep.value_or(MeshCheckOptions{}.step);
    if (!(std::isfinite(step) && step > 0.0 && step <= kMaxResolution)) {
      throw PlanError("mesh_step", "must be a positive number of radians, at most " +
                                       formatNumber(kMaxResolution) + " (got " +
                                       formatNumber(step) + ")");
    }
    d.meshUrdf = o.meshUrdf.empty() ? meshGeometryUrdf(o.robot) : o.meshUrdf;
    try {
      d.meshGeometry =
          std::make_shared<const std::vector<LinkGeometry>>(loadCollisionGeometry(d.meshUrdf));
    } catch (const RobotError& e) {
      throw PlanError("mesh_check", {PlanError::option("mesh_check"), ": ", e.what()});
    }
  } else if (!o.meshUrdf.empty() || o.meshCheckStep) {
    const std::string field = o.meshCheckStep ? "mesh_step" : "mesh_urdf";
    throw PlanError(field,
                    {PlanError::option(field), " goes with ", PlanError::option("mesh_check")});
  }
  try {
    d.instance = makeRobotInstance(d.robot, d.scene, motion, options);
  } catch (const RobotError& e) {
    throw PlanError(e.what());
  } catch (const SceneError& e) {
    throw PlanError(e.what());
  }
  return d;
}

/** What a robot request asks of the plan itself (planner_id, allowed_planning_time,
 *  num_planning_attempts), read before the robot is loaded; empty for abstract problems
 *  and for a request that does not load (reported where the robot's inputs are
 *  checked). */
std::optional<MotionRequest> requestSettings(const PlanOptions& o) {
  if (!o.robotGiven() || o.request.empty()) return std::nullopt;
  try {
    return loadRequest(o.request);
  } catch (const SceneError&) {
    return std::nullopt;
  }
}

/** The planner of a plan: options.planner when given (it overrides a request's
 *  planner_id); else the request's planner_id when it names a planner of ours (an exact
 *  name or a MoveIt id, plannerForId); else JITstar, with a warning when planner_id names
 *  a planner we do not have (as MoveIt falls back to its default planner). */
std::string choosePlanner(const PlanOptions& o, const std::optional<MotionRequest>& request,
                          const PlanHooks& hooks, std::string& source) {
  if (!o.planner.empty()) {
    source = "option";
    return o.planner;
  }
  const std::string id = request ? request->plannerId : std::string();
  source = "default";
  if (id.empty()) return kDefaultPlanner;
  const std::vector<std::string> names = plannerNames();
  const std::string named = plannerForId(id, names);
  if (named.empty()) {
    if (hooks.warn) {
      hooks.warn("request '" + printable(o.request) + "': planner_id '" + printable(id) +
                 "' names no planner here: planning with " + kDefaultPlanner +
                 " (give a planner to choose another)");
    }
    return kDefaultPlanner;
  }
  source = "planner_id";
  return named;
}

/** --param NAME=VALUE texts as (name, value) pairs. */
PlannerParams parseParams(const std::vector<std::string>& texts) {
  PlannerParams params;
  for (const auto& t : texts) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw PlanError("params", "expects NAME=VALUE (got '" + printable(t) + "')");
    }
    params.emplace_back(t.substr(0, eq), t.substr(eq + 1));
  }
  return params;
}

}  // namespace

std::uint64_t parseSeed(const std::string& text, std::uint64_t max) {
  const auto bad = [&] {
    return PlanError("seed", "must be an integer between 0 and " + std::to_string(max) + " (got '" +
                                 text + "')");
  };
  if (text.empty() || text.size() > 20) throw bad();
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') throw bad();
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (max - digit) / 10) throw bad();
    value = value * 10 + digit;
  }
  return value;
}

Problem generateProblem(const std::string& type, std::int64_t dimension, const std::string& seed) {
  if (dimension < 2) {
    throw PlanError("dimension", "must be at least 2 (got " + std::to_string(dimension) + ")");
  }
  return makeProblem(type, static_cast<std::size_t>(dimension),
                     parseSeed(seed, std::numeric_limits<std::uint64_t>::max()));
}

namespace {

/** The checks and settings every plan shares: the seed (OMPL's global seed set), the
 *  budget, the stop rule, the planner and its parameters; fills result and request and
 *  returns the planner. settingsOf: the request's planner_id, allowed_planning_time and
 *  num_planning_attempts, when there is a request (read after the seed and the budget's
 *  options are checked). */
std::string preparePlan(const PlanOptions& o,
                        const std::function<std::optional<MotionRequest>()>& settingsOf,
                        const PlanHooks& hooks, PlanResult& result, RunRequest& request) {
  result.seed =
      static_cast<std::uint32_t>(parseSeed(o.seed, std::numeric_limits<std::uint32_t>::max()));
  // Before anything creates an OMPL RNG. OMPL cannot use seed 0: that run is unseeded.
  // (A second plan in one process reseeds: OMPL's complaint that generation already
  // started is silenced, as in a campaign's runs.)
  if (result.seed != 0) {
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(result.seed));
    ompl::msg::setLogLevel(level);
  }

  // OMPL's time limits overflow its clock's nanoseconds beyond about 7e9 s (undefined
  // behaviour that in practice stops the planner at once), so the limit is capped.
  if (o.time && !(std::isfinite(*o.time) && *o.time > 0.0 && *o.time <= kIterationsOnlyTimeLimit)) {
    throw PlanError("time", "must be a positive number of seconds, at most " +
                                formatNumber(kIterationsOnlyTimeLimit) + " (got " +
                                formatNumber(*o.time) + ")");
  }
  if (o.maxIterations &&
      (*o.maxIterations < 1 || *o.maxIterations > std::numeric_limits<unsigned int>::max())) {
    throw PlanError("max_iterations", "must be between 1 and " +
                                          std::to_string(std::numeric_limits<unsigned int>::max()) +
                                          " (got " + std::to_string(*o.maxIterations) + ")");
  }
  if (o.attempts && (*o.attempts < 1 || *o.attempts > kMaxPlanAttempts)) {
    throw PlanError("attempts must be between 1 and " + std::to_string(kMaxPlanAttempts) +
                    " (got " + std::to_string(*o.attempts) + ")");
  }
  const std::optional<MotionRequest> settings = settingsOf();
  // The budget: --time, else the request's allowed_planning_time, else 0.3 s (10^6 s with
  // an iteration limit alone).
  if (o.time) {
    result.timeLimit = *o.time;
    result.timeSource = "option";
  } else if (o.maxIterations) {
    result.timeLimit = kIterationsOnlyTimeLimit;
    result.timeSource = "iterations";
  } else if (settings && settings->allowedPlanningTime) {
    result.timeLimit = std::min(*settings->allowedPlanningTime, kIterationsOnlyTimeLimit);
    result.timeSource = "allowed_planning_time";
  } else {
    result.timeLimit = 0.3;
    result.timeSource = "default";
  }
  result.attempts = settings && settings->numPlanningAttempts ? *settings->numPlanningAttempts : 1;
  if (o.attempts) result.attempts = static_cast<unsigned>(*o.attempts);
  try {
    result.stop.rule = parseStopRule(o.stop);
    result.stop.costThreshold = o.costThreshold;
    if (o.convergeFraction) result.stop.convergeFraction = *o.convergeFraction;
    if (o.convergeWindow) result.stop.convergeWindow = *o.convergeWindow;
    checkStopCriteria(result.stop);
  } catch (const StopRuleError& e) {
    throw PlanError(e.field(), e.rest());
  }
  if ((o.convergeFraction || o.convergeWindow) && result.stop.rule != StopRule::Converged) {
    throw PlanError("converge_fraction", {PlanError::option("converge_fraction"), " and ",
                                          PlanError::option("converge_window"), " go with ",
                                          PlanError::option("stop"), " converged"});
  }
  if (o.maxIterations) result.maxIterations = static_cast<std::uint64_t>(*o.maxIterations);

  if (o.problem) {
    result.problem = *o.problem;
  } else if (!o.problemFile.empty()) {
    result.problem = loadProblem(o.problemFile);
  } else {
    if (o.dimension < 2) {
      throw PlanError("dimension", "must be at least 2 (got " + std::to_string(o.dimension) + ")");
    }
    result.problem = makeProblem(o.type, static_cast<std::size_t>(o.dimension), result.seed);
  }
  // Fail on an unknown planner name before doing any work.
  const std::string planner = choosePlanner(o, settings, hooks, result.plannerSource);
  {
    const auto names = plannerNames();
    if (std::find(names.begin(), names.end(), planner) == names.end()) {
      std::string valid;
      for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
      throw PlanError("planner", std::vector<PlanError::Part>{"unknown planner '" + planner +
                                                              "' (valid planners: " + valid + ")"});
    }
  }
  // Parameters are checked on a fresh planner before planning (an unknown name or a value
  // the planner refuses is an error naming both).
  const PlannerParams params = parseParams(o.params);
  checkPlannerParams(planner, params);
  if (hooks.checked) hooks.checked(result.problem);

  request.planner = planner;
  request.seed = result.seed;
  request.timeLimit = result.timeLimit;
  request.maxIterations = result.maxIterations;
  request.params = params;
  request.stop = result.stop;
  request.interrupted = hooks.interrupted;
  return planner;
}

/** The attempts of a robot plan on its instance, and the result JSON. */
void planRobot(const PlanOptions& o, const RobotInputNames& names, const std::string& planner,
               RobotPlanDetails d, const RunRequest& request, const PlanHooks& hooks,
               PlanResult& result) {
  // num_planning_attempts: that many attempts with seeds seed, seed + 1, ..., sharing
  // the budget, and the best kept (solved before not solved, then the shortest).
  RunRequest shared = request;
  shared.timeLimit = result.timeLimit / result.attempts;
  for (unsigned k = 0; k < result.attempts; ++k) {
    RunRequest attempt = shared;
    if (result.seed != 0) attempt.seed = result.seed + k;  // 0: every attempt unseeded
    d.instance.instance.pdef->clearSolutionPaths();
    RobotRun run = runRobotPlanner(d.instance, attempt);
    result.attemptRecords.push_back(run.record);
    const bool better =
        k == 0 || (run.record.exact && !d.run.record.exact) ||
        (run.record.exact && d.run.record.exact && *run.record.finalCost < *d.run.record.finalCost);
    if (better) d.run = std::move(run);
  }
  result.record = d.run.record;
  if (d.meshGeometry && !d.run.record.path.empty()) {
    MeshChecker mesh(*d.instance.robot, *d.meshGeometry, d.scene);
    if (hooks.warn) {
      for (const std::string& w : mesh.warnings()) hooks.warn(w);
    }
    MeshCheckOptions check;
    check.step = o.meshCheckStep.value_or(check.step);
    check.distance = MeshCheckOptions::Distance::Waypoints;  // a distance costs ~20 checks
    d.meshCheck = mesh.checkPath(d.run.record.path, check);
  }
  result.json = robotJson(o, names, planner, result.seed, result.stop, d);
  if (d.meshGeometry) result.json["mesh_check"] = meshCheckJson(d);
  result.json["planner_source"] = result.plannerSource;
  result.json["time_source"] = result.timeSource;
  result.json["planning_time"] = result.timeLimit;
  nlohmann::ordered_json attempts = nlohmann::ordered_json::array();
  for (const RunRecord& a : result.attemptRecords) {
    nlohmann::ordered_json e;
    e["seed"] = a.seed;
    e["outcome"] = outcomeName(outcome(a));
    e["final_cost"] = orNull(a.finalCost);
    e["elapsed"] = a.elapsed;
    attempts.push_back(e);
  }
  result.json["attempts"] = attempts;
  result.robot = std::move(d);
}

}  // namespace

PlanResult plan(const PlanOptions& o, const PlanHooks& hooks) {
  PlanResult result;
  RunRequest request;
  const std::string planner = preparePlan(
      o, [&o] { return requestSettings(o); }, hooks, result, request);
  if (o.robotGiven()) {
    RobotInputNames names;
    names.robot = o.robot;
    names.srdf = o.srdf.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(o.srdf);
    names.scene = o.scene;
    names.request = o.request;
    planRobot(o, names, planner, prepareRobot(o, planner, hooks), request, hooks, result);
    return result;
  }
  request.inspect = hooks.inspect;
  result.record = runPlanner(result.problem, request);
  result.json = abstractJson(result.problem, planner, result.seed, result.stop, result.record);
  result.json["planner_source"] = result.plannerSource;
  result.json["time_source"] = result.timeSource;
  return result;
}

MotionCheck motionCheckOf(const std::string& mode, double resolution) {
  if (!(std::isfinite(resolution) && resolution >= kMinResolution &&
        resolution <= kMaxResolution)) {
    throw PlanError("resolution", "must be between " + formatNumber(kMinResolution) + " and " +
                                      formatNumber(kMaxResolution) + " radians (got " +
                                      formatNumber(resolution) + ")");
  }
  if (mode != "certified" && mode != "resolution") {
    throw PlanError("motion_check",
                    "must be 'certified' or 'resolution' (got '" + printable(mode) + "')");
  }
  MotionCheck check;
  check.mode = parseMotionCheck(mode);
  check.resolution = resolution;
  return check;
}

PlanResult planInMemory(const PlanningRobot& robot, const Scene& scene, const PlanQuery& query,
                        const PlanOptions& o, const PlanHooks& hooks) {
  if (o.robotGiven() || !o.srdf.empty() || !o.scene.empty() || !o.request.empty() || o.problem ||
      !o.problemFile.empty()) {
    throw PlanError(
        "planInMemory: the robot, scene, start and goal are given as objects, "
        "not as files");
  }
  PlanResult result;
  RunRequest request;
  const std::string planner = preparePlan(
      o, [] { return std::optional<MotionRequest>(); }, hooks, result, request);
  RobotPlanOptions options = robotPlanOptions(o, planner);
  const RobotModel& model = robot.model();
  checkConfiguration(model, query.start.data(), static_cast<std::size_t>(query.start.size()),
                     "start");
  const bool poseGoal = !query.poseGoal.empty();
  if (poseGoal == (query.goal.size() > 0)) {
    throw PlanError("goal: give a joint goal or pose targets (one of them)");
  }
  if (!poseGoal) {
    checkConfiguration(model, query.goal.data(), static_cast<std::size_t>(query.goal.size()),
                       "goal");
  }
  MotionRequest motion;
  for (std::size_t i = 0; i < model.dof(); ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    motion.start.emplace_back(model.jointNames()[i], query.start[e]);
    if (!poseGoal) motion.goal.emplace_back(model.jointNames()[i], query.goal[e]);
  }
  motion.poseGoal = query.poseGoal;
  options.checkerFor = [&robot](const RobotModel& resolved, const Scene& world) {
    return robot.checkerFor(resolved, world);
  };
  // The robot's own fit: a request in memory sets no joint of it.
  options.dangerFieldFor = [&robot](const RobotModel&) { return robot.dangerField(); };
  RobotPlanDetails d;
  d.robot = model;
  d.scene = scene;
  try {
    d.instance = makeRobotInstance(d.robot, d.scene, motion, options);
  } catch (const RobotError& e) {
    throw PlanError(e.what());
  } catch (const SceneError& e) {
    throw PlanError(e.what());
  } catch (const std::invalid_argument& e) {
    throw PlanError(std::string("goal: ") + e.what());
  }
  RobotInputNames names;
  names.robot = robot.description();
  names.srdf = nullptr;
  names.scene = nullptr;
  names.request = nullptr;
  planRobot(o, names, planner, std::move(d), request, hooks, result);
  return result;
}

}  // namespace jitstar::bench
