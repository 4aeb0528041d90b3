#include "bench/RobotProblems.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>

#include "jitstar/DangerField.h"
#include "jitstar/JITstar.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace fs = std::filesystem;

namespace jitstar::bench {
namespace {

/** Interpolation step of path metrics (rad), as fine as the motion checks. */
constexpr double kMetricResolution = 0.03;

struct Pair {
  fs::path scene, request;
};

std::vector<Pair> scanFolder(const fs::path& dir, const std::string& spec) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw BenchError("robot problem '" + spec + "': no folder '" + dir.string() + "'");
  }
  std::vector<Pair> pairs;
  const std::regex numbered("scene(\\d+)\\.yaml");
  std::vector<fs::path> stages;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (std::regex_match(name, m, numbered)) {
      const fs::path request = dir / ("request" + m[1].str() + ".yaml");
      if (!fs::exists(request, ec)) {
        throw BenchError("robot problem '" + spec + "': " + name + " has no " +
                         request.filename().string());
      }
      pairs.push_back({entry.path(), request});
    } else if (name.rfind("request", 0) == 0 && entry.path().extension() == ".yaml") {
      stages.push_back(entry.path());
    }
  }
  if (pairs.empty() && fs::exists(dir / "scene.yaml", ec)) {
    std::sort(stages.begin(), stages.end());
    for (const auto& r : stages) pairs.push_back({dir / "scene.yaml", r});
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.request < b.request; });
  if (pairs.empty()) {
    throw BenchError("robot problem '" + spec + "': '" + dir.string() +
                     "' holds no sceneNNNN.yaml + requestNNNN.yaml pairs and no scene.yaml "
                     "with request*.yaml");
  }
  return pairs;
}

RobotModel robotByName(const std::string& name, const std::string& spec) {
  if (name == "panda") return RobotModel::panda();
  if (name == "baxter") return RobotModel::baxter();
  if (name == "two-pandas") return RobotModel::twoPandas(0.8);
  throw BenchError("robot problem '" + spec + "': unknown robot '" + name +
                   "' (valid: panda, baxter, two-pandas)");
}

constexpr int kProfilePoints = 51;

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

/** Per-arm minimum sigma_min and the largest self-collision risk along a path, and each
 *  arm's sigma_min profile over the path's length (for figures like the paper's Fig. 4). */
nlohmann::json pathMetrics(const RobotModel& robot, const std::vector<std::vector<double>>& path) {
  std::vector<Eigen::VectorXd> q;
  for (const auto& p : path) q.push_back(Eigen::Map<const Eigen::VectorXd>(p.data(), p.size()));
  const std::vector<double> sigma = minSigmaMinPerArm(robot, q, kMetricResolution);
  double risk = 0.0;
  const DangerFieldParams danger;
  for (const auto& x : interpolatePath(q, kMetricResolution)) {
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

double defaultRobotBudget(std::size_t arms) { return arms > 1 ? 5.0 : 2.0; }

std::optional<NamedProblem> robotProblem(const std::string& spec, const BenchConfig& config) {
  std::string robotName;
  fs::path folder;
  if (spec.rfind("mbm:", 0) == 0) {
    const std::string rest = spec.substr(4);
    const auto slash = rest.find('/');
    if (slash == std::string::npos) {
      throw BenchError("robot problem '" + spec +
                       "': expected mbm:panda/FAMILY or mbm:baxter/FAMILY");
    }
    robotName = rest.substr(0, slash);
    folder = fs::path(RobotModel::dataDirectory()) / "mbm" / rest;
  } else {
    const auto colon = spec.find(':');
    if (colon == std::string::npos) return std::nullopt;
    robotName = spec.substr(0, colon);
    if (robotName != "panda" && robotName != "baxter" && robotName != "two-pandas") {
      return std::nullopt;
    }
    folder = spec.substr(colon + 1);
  }
  const auto pairs = scanFolder(folder, spec);
  std::shared_ptr<const RobotModel> robot;
  try {
    robot = std::make_shared<const RobotModel>(robotByName(robotName, spec));
  } catch (const BenchError&) {
    throw;
  } catch (const std::exception& e) {
    throw BenchError("robot problem '" + spec + "': cannot load the robot: " + e.what());
  }
  // The danger field fitted once per robot (the Panda keeps its calibration).
  const DangerFieldParams field = fitDangerField(*robot).params;
  // Load and check every instance now: a broken file fails the campaign before it runs.
  // An instance whose start or goal is invalid under our collision model (a sphere model
  // is coarser than the meshes the problem was made with) is left out, with a note.
  struct Loaded {
    Scene scene;
    MotionRequest request;
  };
  auto loaded = std::make_shared<std::vector<Loaded>>();
  std::size_t skipped = 0;
  for (const auto& p : pairs) {
    Loaded l;
    RobotModel copy = *robot;
    RobotQuery query;
    try {
      l = Loaded{loadScene(p.scene.string()), loadRequest(p.request.string())};
      query = resolveRequest(copy, l.request);
    } catch (const std::exception& e) {
      throw BenchError("robot problem '" + spec + "', " + p.request.filename().string() + ": " +
                       e.what());
    }
    try {
      makeRobotProblem(copy, l.scene, query);  // throws if start or goal is invalid
    } catch (const SceneError& e) {
      std::cerr << "note: " << spec << ": leaving out " << p.request.filename().string() << ": "
                << e.what() << "\n";
      ++skipped;
      continue;
    }
    loaded->push_back(std::move(l));
  }
  if (loaded->empty()) {
    throw BenchError("robot problem '" + spec + "': none of its " + std::to_string(skipped) +
                     " instances has a valid start and goal under our collision model");
  }
  NamedProblem np;
  np.name = problemName(spec);
  np.instances = loaded->size();
  np.timeLimit = config.time ? *config.time : defaultRobotBudget(robot->numArms());
  np.make = [robot, loaded, field](std::size_t index) {
    const Loaded& l = loaded->at(index);
    auto model = std::make_shared<RobotModel>(*robot);
    const RobotQuery query = resolveRequest(*model, l.request);
    RobotProblem problem = makeRobotProblem(*model, l.scene, query);
    Instance instance;
    instance.si = problem.si;
    instance.pdef = problem.pdef;
    const auto checker = problem.checker;
    const double resolution = problem.resolution;
    instance.validate = [checker, query, resolution](const std::vector<std::vector<double>>& path) {
      const RobotPathCheck c = validateRobotPath(*checker, query, path, resolution);
      return c.valid ? std::string() : c.reason;
    };
    instance.metrics = [model](const std::vector<std::vector<double>>& path) {
      return pathMetrics(*model, path);
    };
    instance.prepare = [model, checker, resolution, field](RunRequest& request) {
      addRobotMotionPerformance(request, model, checker, resolution, true, field);
    };
    return instance;
  };
  return np;
}

}  // namespace jitstar::bench
