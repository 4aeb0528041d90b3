// The robot planning pipeline (see include/jitstar/RobotRun.h).
#include "jitstar/RobotRun.h"

#include <algorithm>
#include <functional>
#include <utility>

#include "jitstar/JITstar.h"
#include "jitstar/MotionPerformance.h"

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
  return planner == "JITstar" || planner == "JITstar-shortcut" || planner == "JITstar-edge" ||
         planner == "JITstar-sample";
}

void addRobotMotionPerformance(RunRequest& request, std::shared_ptr<const RobotModel> model,
                               std::shared_ptr<const CollisionChecker> checker, double resolution,
                               bool enabled, const DangerFieldParams& dangerField) {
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
  request.refine = [checker, resolution, refinement](const RunRequest::Path& path,
                                                     const std::function<bool()>& stop) {
    PathRefinementOptions o = refinement;
    o.stop = stop;
    const PathRefinementResult result = refineRobotPath(*checker, path, resolution, o);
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
  const RobotQuery query = resolveRequest(*model, request);
  RobotInstance out;
  out.robot = model;
  out.problem = makeRobotProblem(*model, scene, query, options.resolution);
  out.options = options;
  if (options.fitDangerField) {
    out.dangerFieldFit = jitstar::fitDangerField(*model);
    out.options.dangerField = out.dangerFieldFit->params;
  }
  Instance& instance = out.instance;
  instance.si = out.problem.si;
  instance.pdef = out.problem.pdef;
  const auto checker = out.problem.checker;
  const double resolution = out.problem.resolution;
  instance.validate = [checker, query, resolution](const std::vector<std::vector<double>>& path) {
    const RobotPathCheck c = validateRobotPath(*checker, query, path, resolution);
    return c.valid ? std::string() : c.reason;
  };
  instance.metrics = [model, resolution](const std::vector<std::vector<double>>& path) {
    return robotPathMetrics(*model, path, resolution);
  };
  instance.prepare = [model, checker, resolution, options = out.options](RunRequest& run) {
    addRobotMotionPerformance(run, model, checker, resolution, options.motionPerformance,
                              options.dangerField);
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
    out.check = validateRobotPath(*p.checker, p.query, r.path, p.resolution);
    out.minSigmaMin = minSigmaMinPerArm(*instance.robot, toVectors(r.path), p.resolution);
  }
  return out;
}

}  // namespace jitstar::bench
