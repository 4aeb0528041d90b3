#include "bench/campaign/RobotProblems.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <regex>

#include "jitstar/DangerField.h"
#include "jitstar/Log.h"
#include "jitstar/MeshCheck.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotGeometry.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Scene.h"

namespace fs = std::filesystem;

namespace jitstar::bench {
namespace {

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

}  // namespace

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
    if (!RobotModel::isPreset(robotName)) return std::nullopt;
    folder = spec.substr(colon + 1);
  }
  const auto pairs = scanFolder(folder, spec);
  std::shared_ptr<const RobotModel> robot;
  try {
    robot = std::make_shared<const RobotModel>(RobotModel::preset(robotName));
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
      logMessage(LogLevel::Note,
                 spec + ": leaving out " + p.request.filename().string() + ": " + e.what());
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
  RobotPlanOptions options;
  options.dangerField = field;
  options.motionCheck =
      config.motionCheck == "resolution" ? MotionCheckMode::Resolution : MotionCheckMode::Certified;
  options.fineCheckStep = kCampaignFineCheckStep;
  if (config.meshCheck) {
    try {
      options.meshGeometry = std::make_shared<const std::vector<LinkGeometry>>(
          loadCollisionGeometry(meshGeometryUrdf(robotName)));
    } catch (const RobotError& e) {
      throw BenchError("robot problem '" + spec + "': mesh_check: " + e.what());
    }
    options.meshCheckStep = kCampaignMeshCheckStep;
  }
  const bool goalAsPose = config.goalAsPose;
  np.make = [robot, loaded, options, goalAsPose](std::size_t index) {
    const Loaded& l = loaded->at(index);
    RobotPlanOptions o = options;
    o.goalAsPose = goalAsPose && l.request.poseGoal.empty();  // pose goals as given
    return makeRobotInstance(*robot, l.scene, l.request, o).instance;
  };
  return np;
}

}  // namespace jitstar::bench
