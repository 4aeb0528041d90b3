// Preset robots from the shared data directory.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "jitstar/DataFiles.h"
#include "jitstar/Robot.h"

namespace jitstar {

namespace {

std::string robotFile(const std::string& relative) {
  const std::string path = RobotModel::dataDirectory() + "/robots/" + relative;
  if (!std::ifstream(path)) {
    throw RobotError("robot file '" + path +
                     "' not found (set JITSTAR_DATA_DIR to the shared data directory)");
  }
  return path;
}

}  // namespace

std::string RobotModel::dataDirectory() { return sharedDataDirectory(); }

const std::vector<std::string>& RobotModel::presetNames() {
  static const std::vector<std::string> kNames = {"panda", "baxter", "two-pandas"};
  return kNames;
}

bool RobotModel::isPreset(const std::string& name) {
  const auto& names = presetNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

RobotModel RobotModel::preset(const std::string& name) {
  if (name == "panda") return panda();
  if (name == "baxter") return baxter();
  if (name == "two-pandas") return twoPandas();
  std::string valid;
  for (const auto& n : presetNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw RobotError("unknown robot '" + name + "' (valid: " + valid + ")");
}

RobotModel RobotModel::panda() {
  return fromUrdf(robotFile("panda/panda_spherized.urdf"), robotFile("panda/panda.srdf"));
}

RobotModel RobotModel::twoPandas(double separation) {
  if (!(std::isfinite(separation) && separation > 0.0)) {
    throw RobotError("two-Panda separation must be a positive distance");
  }
  const RobotModel p = panda();
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity();
  left.translation().x() = -0.5 * separation;
  Eigen::Isometry3d right(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  right.translation().x() = 0.5 * separation;
  RobotModel m = combine({p, p}, {left, right}, {"left_", "right_"});
  // Both arms (the group the two-Panda tasks' requests name).
  Group both;
  for (const ArmChain& c : m.arms_) both.arms.push_back(c.spec);
  m.groups_.emplace_back("dual_arm", std::move(both));
  return m;
}

RobotModel RobotModel::baxter() {
  return fromUrdf(robotFile("baxter/baxter_spherized.urdf"), robotFile("baxter/baxter.srdf"));
}

}  // namespace jitstar
