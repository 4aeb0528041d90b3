// The limits of a trajectory: a MoveIt joint_limits.yaml, the robot model's velocity
// limits, the default acceleration and the scaling factors.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "jitstar/Robot.h"
#include "jitstar/Trajectory.h"
#include "robot/InputFile.h"

namespace jitstar {

namespace {

std::string number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

/** The pairs of a map, a key given twice an error. */
std::vector<std::pair<std::string, YAML::Node>> pairs(const YAML::Node& map,
                                                      const std::string& where) {
  if (!map.IsMap()) throw TrajectoryError(where + " must be a map");
  std::vector<std::pair<std::string, YAML::Node>> out;
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) throw TrajectoryError(where + ": a key is not a name");
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) throw TrajectoryError(where + ": '" + key + "' is given twice");
    out.emplace_back(key, kv.second);
  }
  return out;
}

double toNumber(const YAML::Node& n, const std::string& where) {
  if (!n.IsScalar()) throw TrajectoryError(where + " must be a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw TrajectoryError(where + " must be a number (got '" + n.Scalar() + "')");
  }
  if (!std::isfinite(v)) throw TrajectoryError(where + " is not finite");
  return v;
}

bool toBool(const YAML::Node& n, const std::string& where) {
  if (!n.IsScalar()) throw TrajectoryError(where + " must be true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw TrajectoryError(where + " must be true or false (got '" + n.Scalar() + "')");
  }
}

double positive(const YAML::Node& n, const std::string& where) {
  const double v = toNumber(n, where);
  if (!(v > 0.0)) throw TrajectoryError(where + " must be positive (got " + number(v) + ")");
  return v;
}

double scaling(double v, const std::string& where) {
  if (!(std::isfinite(v) && v > 0.0 && v <= 1.0)) {
    throw TrajectoryError(where + " must be in (0, 1] (got " + number(v) + ")");
  }
  return v;
}

JointLimitsFile::Joint readJoint(const std::string& name, const YAML::Node& node,
                                 const std::string& where) {
  static const std::set<std::string> kUnused = {
      "has_position_limits", "min_position", "max_position", "has_jerk_limits", "max_jerk",
      "has_effort_limits",   "max_effort",   "angle_wraps"};
  JointLimitsFile::Joint j;
  j.name = name;
  if (node.IsNull()) return j;
  std::optional<bool> hasVelocity, hasAcceleration;
  std::optional<YAML::Node> velocity, acceleration;
  for (const auto& [key, value] : pairs(node, where)) {
    const std::string at = where + "." + key;
    if (key == "has_velocity_limits") {
      hasVelocity = toBool(value, at);
    } else if (key == "has_acceleration_limits") {
      hasAcceleration = toBool(value, at);
    } else if (key == "max_velocity") {
      toNumber(value, at);
      velocity = value;
    } else if (key == "max_acceleration") {
      toNumber(value, at);
      acceleration = value;
    } else if (!kUnused.count(key)) {
      throw TrajectoryError(at +
                            ": unknown key (known: has_velocity_limits, max_velocity, "
                            "has_acceleration_limits, max_acceleration, and the position, "
                            "jerk and effort limits, which are not used)");
    }
  }
  const auto read = [&](const std::optional<bool>& has, const std::optional<YAML::Node>& value,
                        const char* key) -> std::optional<double> {
    if (!has || !*has) return std::nullopt;
    if (!value) {
      throw TrajectoryError(where + ": has_" + std::string(key) + "_limits is true but max_" + key +
                            " is not given");
    }
    return positive(*value, where + ".max_" + key);
  };
  j.maxVelocity = read(hasVelocity, velocity, "velocity");
  j.maxAcceleration = read(hasAcceleration, acceleration, "acceleration");
  return j;
}

}  // namespace

JointLimitsFile parseJointLimits(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw TrajectoryError("joint limits '" + source + "' is not valid YAML: " + e.what());
  }
  const std::string where = "joint limits '" + source + "'";
  JointLimitsFile file;
  file.source = source;
  bool limitsGiven = false;
  for (const auto& [key, value] : pairs(root, where)) {
    if (key == "joint_limits") {
      limitsGiven = true;
      if (value.IsNull()) continue;
      for (const auto& [name, joint] : pairs(value, where + ": joint_limits")) {
        file.joints.push_back(readJoint(name, joint, where + ": joint_limits." + name));
      }
    } else if (key == "default_velocity_scaling_factor") {
      file.defaultVelocityScaling =
          scaling(toNumber(value, where + ": " + key), where + ": " + key);
    } else if (key == "default_acceleration_scaling_factor") {
      file.defaultAccelerationScaling =
          scaling(toNumber(value, where + ": " + key), where + ": " + key);
    } else {
      throw TrajectoryError(where + ": unknown key '" + key +
                            "' (known: joint_limits, default_velocity_scaling_factor, "
                            "default_acceleration_scaling_factor)");
    }
  }
  if (!limitsGiven) throw TrajectoryError(where + " has no joint_limits");
  return file;
}

JointLimitsFile loadJointLimits(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path, "joint limits");
  } catch (const InputFileError& e) {
    throw TrajectoryError(e.what());
  }
  return parseJointLimits(text, path);
}

TrajectoryJoints trajectoryJoints(const RobotModel& robot) {
  TrajectoryJoints j;
  j.names = robot.jointNames();
  j.velocityLimits = robot.velocityLimits();
  // The predicate owns a copy of the names (the model may not outlive it).
  std::set<std::string> all;
  for (const RobotModel::Link& l : robot.links()) {
    if (!l.jointName.empty()) all.insert(l.jointName);
  }
  j.hasJoint = [all](const std::string& name) { return all.count(name) > 0; };
  return j;
}

TrajectoryLimits trajectoryLimits(const TrajectoryJoints& joints, const JointLimitsFile& file,
                                  std::optional<double> velocityScaling,
                                  std::optional<double> accelerationScaling) {
  const double vs = scaling(velocityScaling.value_or(file.defaultVelocityScaling.value_or(1.0)),
                            "the velocity scaling");
  const double as =
      scaling(accelerationScaling.value_or(file.defaultAccelerationScaling.value_or(1.0)),
              "the acceleration scaling");
  const auto n = static_cast<Eigen::Index>(joints.names.size());
  if (joints.velocityLimits.size() != n) {
    throw TrajectoryError(std::to_string(n) + " joints but " +
                          std::to_string(joints.velocityLimits.size()) + " velocity limits");
  }
  TrajectoryLimits out;
  out.jointNames = joints.names;
  out.maxVelocity = joints.velocityLimits;
  out.maxAcceleration = Eigen::VectorXd::Constant(n, kDefaultMaxAcceleration);
  std::vector<bool> fromFile(static_cast<std::size_t>(n), false);
  for (const JointLimitsFile::Joint& j : file.joints) {
    const auto it = std::find(joints.names.begin(), joints.names.end(), j.name);
    if (it == joints.names.end()) {
      if (joints.hasJoint && joints.hasJoint(j.name)) continue;  // a joint not planned
      throw TrajectoryError("joint limits '" + file.source + "': the robot has no joint '" +
                            j.name + "'");
    }
    const auto i = static_cast<std::size_t>(it - joints.names.begin());
    if (j.maxVelocity) {
      out.maxVelocity[static_cast<Eigen::Index>(i)] = *j.maxVelocity;
      fromFile[i] = true;
    }
    if (j.maxAcceleration) out.maxAcceleration[static_cast<Eigen::Index>(i)] = *j.maxAcceleration;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double v = out.maxVelocity[i];
    if (!fromFile[static_cast<std::size_t>(i)] && !(std::isfinite(v) && v > 0.0)) {
      throw TrajectoryError("joint '" + joints.names[static_cast<std::size_t>(i)] +
                            "' has no velocity limit (the robot model gives " + number(v) +
                            "): give its max_velocity in a joint limits file");
    }
  }
  out.maxVelocity *= vs;
  out.maxAcceleration *= as;
  return out;
}

}  // namespace jitstar
