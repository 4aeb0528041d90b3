// The robot planning pipeline (see include/jitstar/RobotRun.h).
#include "jitstar/RobotRun.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "jitstar/JITstar.h"
#include "jitstar/MeshCheck.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/Planners.h"
#include "jitstar/ReferenceCheck.h"
#include "jitstar/RobotGeometry.h"

namespace jitstar::bench {
namespace {

/** Points of a sigma_min profile along a path (the paper's Fig. 4). */
constexpr int kProfilePoints = 51;

std::vector<Eigen::VectorXd> toVectors(const std::vector<std::vector<double>>& path) {
  std::vector<Eigen::VectorXd> q;
  q.reserve(path.size());
  for (const auto& p : path) q.push_back(Eigen::Map<const Eigen::VectorXd>(p.data(), p.size()));
  return q;
}

/** sigma_min of each arm at kProfilePoints evenly spaced fractions of the path's length
 *  (start and goal included): [arm][point]. */
std::vector<std::vector<double>> sigmaProfile(const RobotModel& robot,
                                              const std::vector<Eigen::VectorXd>& q) {
  std::vector<std::vector<double>> profile(robot.numArms());
  std::vector<double> at(q.size(), 0.0);  // arc length at each waypoint
  for (std::size_t i = 1; i < q.size(); ++i) at[i] = at[i - 1] + (q[i] - q[i - 1]).norm();
  std::size_t segment = 0;
  for (int k = 0; k < kProfilePoints; ++k) {
    const double s = at.back() * k / (kProfilePoints - 1);
    while (segment + 2 < q.size() && at[segment + 1] < s) ++segment;
    Eigen::VectorXd x = q[segment];
    if (segment + 1 < q.size()) {
      const double len = at[segment + 1] - at[segment];
      const double t = len > 0.0 ? std::clamp((s - at[segment]) / len, 0.0, 1.0) : 0.0;
      x = q[segment] + t * (q[segment + 1] - q[segment]);
    }
    for (std::size_t a = 0; a < robot.numArms(); ++a) profile[a].push_back(robot.sigmaMin(a, x));
  }
  return profile;
}

}  // namespace

bool usesMotionPerformance(const std::string& planner) {
  const PlannerVariant* v = findPlannerVariant(planner);
  return v != nullptr && v->motionPerformance;
}

bool usesGoalOptimisation(const std::string& planner) {
  const PlannerVariant* v = findPlannerVariant(planner);
  return v != nullptr && v->motionPerformance && v->goalOptimisation;
}

std::vector<PoseTarget> poseGoalOf(const RobotModel& robot, const Eigen::VectorXd& goal) {
  std::vector<PoseTarget> targets;
  for (std::size_t a = 0; a < robot.numArms(); ++a) {
    const Eigen::Isometry3d tip = robot.endEffectorPose(a, goal);
    PoseTarget t;
    t.link = robot.arm(a).tipLink;
    t.position = tip.translation();
    t.orientation = Eigen::Quaterniond(tip.linear()).normalized();
    t.positionTolerance = kGoalAsPosePositionTolerance;
    // Per-axis bounds of the rotation vector whose norm (the angle) stays within the bound.
    t.orientationTolerance =
        Eigen::Vector3d::Constant(kGoalAsPoseOrientationTolerance / std::sqrt(3.0));
    t.parameterization = OrientationParameterization::RotationVector;
    targets.push_back(t);
  }
  return targets;
}

namespace {

/** A pose goal's errors at the path's end and each arm's sigma_min there; false (nothing
 *  measured) for a joint goal or an empty path. */
bool measureGoal(const RobotModel& robot, const RobotQuery& query,
                 const std::vector<std::vector<double>>& path, std::vector<PoseError>& errors,
                 std::vector<double>& sigma) {
  if (!query.hasPoseGoal() || path.empty() || path.back().size() != robot.dof()) return false;
  const Eigen::Map<const Eigen::VectorXd> end(path.back().data(),
                                              static_cast<Eigen::Index>(path.back().size()));
  for (std::size_t i = 0; i < query.poseGoal.size(); ++i) {
    errors.push_back(poseError(robot, query.poseArms.at(i), query.poseGoal[i], end));
  }
  for (std::size_t a = 0; a < robot.numArms(); ++a) sigma.push_back(robot.sigmaMin(a, end));
  return true;
}

}  // namespace

nlohmann::json poseGoalMetrics(const RobotModel& robot, const RobotQuery& query,
                               const std::vector<std::vector<double>>& path) {
  nlohmann::json j = nlohmann::json::object();
  std::vector<PoseError> errors;
  std::vector<double> sigma;
  if (!measureGoal(robot, query, path, errors, sigma)) return j;
  nlohmann::json e = nlohmann::json::array();
  for (std::size_t i = 0; i < errors.size(); ++i) {
    e.push_back({{"link", query.poseGoal[i].link},
                 {"position", errors[i].position},
                 {"orientation", errors[i].orientation}});
  }
  j["goal_pose_error"] = e;
  j["goal_sigma_min"] = sigma;
  return j;
}

void addRobotPlannerDefaults(RunRequest& request) {
  // Most robot problems of the benchmark are solved within the first batch or two: a
  // first batch of batch_size (100) samples costs them more collision checks and
  // neighbour scans than the search needs (docs/planner.md, "First batches").
  auto previous = std::move(request.configure);
  request.configure = [previous](ompl::base::Planner& planner) {
    if (previous) previous(planner);
    auto* jit = dynamic_cast<JITstar*>(&planner);
    if (jit != nullptr && jit->getBatchSizeBeforeSolution() > 0 && jit->getFirstBatchSize() == 0)
      jit->setFirstBatchSize(kRobotFirstBatchSize);
  };
}

void addRobotMotionPerformance(RunRequest& request, std::shared_ptr<const RobotModel> model,
                               std::shared_ptr<const CollisionChecker> checker,
                               const MotionCheck& motionCheck, bool enabled,
                               const DangerFieldParams& dangerField) {
  MotionPerformanceOptions options;
  options.enabled = enabled && usesMotionPerformance(request.planner);
  options.dangerField = dangerField;
  auto previous = std::move(request.configure);
  request.configure = [previous, model, options](ompl::base::Planner& planner) {
    if (previous) previous(planner);
    if (auto* jit = dynamic_cast<JITstar*>(&planner)) applyMotionPerformance(*jit, model, options);
  };
  if (!options.enabled) return;
  PathRefinementOptions refinement = options.refinement;
  refinement.seed = request.seed;
  // The paper's refinement moves every interior state.
  if (plannerVariant(request.planner).refinement == PathRefinementPolicy::AllInterior)
    refinement.belowEnds = false;
  request.refine = [checker, motionCheck, refinement](const RunRequest::Path& path,
                                                      const std::function<bool()>& stop) {
    PathRefinementOptions o = refinement;
    o.stop = stop;
    const PathRefinementResult result = refineRobotPath(*checker, path, motionCheck, o);
    RunRequest::Path out;
    out.reserve(result.path.size());
    for (const auto& q : result.path) out.emplace_back(q.data(), q.data() + q.size());
    return out;
  };
}

nlohmann::json robotPathMetrics(const RobotModel& robot,
                                const std::vector<std::vector<double>>& path, double resolution) {
  const std::vector<Eigen::VectorXd> q = toVectors(path);
  const std::vector<double> sigma = minSigmaMinPerArm(robot, q, resolution);
  double risk = 0.0;
  const DangerFieldParams danger;
  for (const auto& x : interpolatePath(q, resolution)) {
    const auto d = assessDanger(robot, x, danger);
    risk = std::max({risk, d.maxWithinArm, d.maxBetweenArms});
  }
  nlohmann::json j;
  j["path_length"] = pathLength(q);
  j["min_sigma_min"] = sigma;
  j["max_self_collision_risk"] = risk;
  j["sigma_profile"] = sigmaProfile(robot, q);
  return j;
}

RobotInstance makeRobotInstance(const RobotModel& robot, const Scene& scene,
                                const MotionRequest& request, const RobotPlanOptions& options) {
  auto model = std::make_shared<RobotModel>(robot);
  RobotQuery query = resolveRequest(*model, request);
  PoseGoalOptions poseGoal = options.poseGoal;
  std::vector<Eigen::VectorXd> seeds;
  if (options.goalAsPose) {
    if (query.hasPoseGoal()) {
      throw SceneError("--goal-as-pose: the request's goal is a pose goal already");
    }
    query.poseGoal = poseGoalOf(*model, query.goal);
    query.poseArms = resolvePoseTargets(*model, query.poseGoal);
    poseGoal.minArmSigma.clear();
    for (std::size_t a = 0; a < model->numArms(); ++a) {
      poseGoal.minArmSigma.push_back(model->sigmaMin(a, query.goal));
    }
    seeds.push_back(query.goal);
    query.goal.resize(0);
  }
  RobotInstance out;
  out.robot = model;
  out.jointGoal = options.goalAsPose ? seeds.front() : query.goal;
  MotionCheck motionCheck;
  motionCheck.mode = options.motionCheck;
  motionCheck.resolution = options.resolution;
  out.problem = makeRobotProblem(*model, scene, query, motionCheck, poseGoal, seeds,
                                 options.checkerFor ? options.checkerFor(*model, scene) : nullptr);
  out.options = options;
  if (options.fitDangerField) {
    out.dangerFieldFit =
        options.dangerFieldFor ? options.dangerFieldFor(*model) : jitstar::fitDangerField(*model);
    out.options.dangerField = out.dangerFieldFit->params;
  }
  Instance& instance = out.instance;
  instance.si = out.problem.si;
  instance.pdef = out.problem.pdef;
  const auto checker = out.problem.checker;
  const double resolution = out.problem.resolution;
  instance.validate = [checker, query, motionCheck](const std::vector<std::vector<double>>& path) {
    const RobotPathCheck c = validateRobotPath(*checker, query, path, motionCheck);
    return c.valid ? std::string() : c.reason;
  };
  const auto world = std::make_shared<const Scene>(scene);
  const double fine = options.fineCheckStep;
  const double meshStep = options.meshGeometry ? options.meshCheckStep : 0.0;
  const auto meshGeometry = options.meshGeometry;
  instance.metrics = [model, query, resolution, world, fine, meshStep,
                      meshGeometry](const std::vector<std::vector<double>>& path) {
    nlohmann::json m = robotPathMetrics(*model, path, resolution);
    m.update(poseGoalMetrics(*model, query, path));
    if (fine > 0.0) {
      const FinePathCheck c = finePathCheck(*model, *world, path, fine);
      m["fine_check_step"] = fine;
      m["fine_colliding_states"] = c.colliding;
      m["fine_min_clearance"] = c.minClearance;
    }
    if (meshStep > 0.0) {
      // One checker per path: its FCL objects are moved, and runs may be concurrent.
      MeshChecker mesh(*model, *meshGeometry, *world);
      MeshCheckOptions check;
      check.step = meshStep;
      const MeshPathCheck c = mesh.checkPath(path, check);
      m["mesh_check_step"] = meshStep;
      m["mesh_colliding_states"] = c.collidingStates;
      m["mesh_self_colliding_states"] = c.selfCollidingStates;
      m["mesh_valid"] = c.valid();
    }
    return m;
  };
  instance.prepare = [model, checker, motionCheck, options = out.options,
                      region = out.problem.poseGoal](RunRequest& run) {
    addRobotPlannerDefaults(run);
    addRobotMotionPerformance(run, model, checker, motionCheck, options.motionPerformance,
                              options.dangerField);
    if (region) {
      region->restart(options.motionPerformance && usesGoalOptimisation(run.planner), run.seed);
    }
  };
  return out;
}

RobotRun runRobotPlanner(const RobotInstance& instance, const RunRequest& request) {
  RobotRun out;
  out.motionPerformance =
      instance.options.motionPerformance && usesMotionPerformance(request.planner);
  out.record = runPlanner(instance.instance, request);
  const RunRecord& r = out.record;
  if (!r.path.empty()) {
    const RobotProblem& p = instance.problem;
    out.check = validateRobotPath(*p.checker, p.query, r.path, p.motionCheck);
    out.minSigmaMin = minSigmaMinPerArm(*instance.robot, toVectors(r.path), p.resolution);
    measureGoal(*instance.robot, p.query, r.path, out.goalPoseError, out.goalSigmaMin);
  }
  out.goalOptimisation = instance.problem.poseGoal && instance.problem.poseGoal->optimises();
  return out;
}

}  // namespace jitstar::bench
