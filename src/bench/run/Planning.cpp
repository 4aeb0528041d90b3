// Planning in memory (jitstar/Planning.h): the robot and its cache of collision checkers,
// the checks of configurations, the planner's motion check, kinematics. planInMemory is
// in Plan.cpp, beside plan().
#include "jitstar/Planning.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>

#include "jitstar/RobotProblem.h"

namespace ob = ompl::base;

namespace jitstar::bench {

namespace {

/** Checkers kept per robot: the scenes used last (an edited scene's old version is
 *  dropped when it is the oldest). */
constexpr std::size_t kCachedCheckers = 4;

/** The values of the joints that are no state coordinates: what, besides the scene, a
 *  checker depends on. */
std::vector<double> fixedValues(const RobotModel& model) {
  std::vector<double> out;
  for (const RobotModel::Link& l : model.links()) out.push_back(l.fixedValue);
  return out;
}

}  // namespace

struct PlanningRobot::Cache {
  struct Entry {
    std::uint64_t version;
    std::shared_ptr<const CollisionChecker> checker;
  };
  std::mutex mutex;
  std::vector<Entry> entries;  ///< most recently used last
  std::size_t built{0};
  std::optional<DangerFieldFit> field;
  std::vector<double> fixed;
};

PlanningRobot::PlanningRobot(RobotModel model, std::string description)
    : model_(std::make_shared<const RobotModel>(std::move(model))),
      description_(std::move(description)),
      cache_(std::make_shared<Cache>()) {
  cache_->fixed = fixedValues(*model_);
}

PlanningRobot PlanningRobot::load(const std::string& robot, const std::string& srdf,
                                  const std::string& group,
                                  const std::vector<std::pair<std::string, double>>& fixedJoints,
                                  bool allowUnspherized) {
  if (robot.empty()) throw PlanError("robot: the name is empty");
  try {
    RobotModel model = [&] {
      if (RobotModel::isPreset(robot)) {
        if (!srdf.empty()) {
          throw PlanError("srdf goes with a URDF file, not the preset '" + robot + "'");
        }
        return RobotModel::preset(robot);
      }
      UrdfLoadOptions load;
      load.allowUnspherized = allowUnspherized;
      return RobotModel::fromUrdf(robot, srdf, {}, load);
    }();
    if (!group.empty()) model.selectGroup(group);
    // Mimic joints last: their value must be the one they follow.
    std::vector<std::pair<std::string, double>> mimics;
    for (const auto& [joint, value] : fixedJoints) {
      if (!std::isfinite(value)) {
        throw PlanError("fixed_joints: the value of '" + joint + "' is not finite");
      }
      if (!model.hasJoint(joint)) {
        throw PlanError("fixed_joints: robot '" + model.name() + "' has no joint '" + joint + "'");
      }
      const auto& names = model.jointNames();
      if (std::find(names.begin(), names.end(), joint) != names.end()) {
        throw PlanError("fixed_joints: '" + joint +
                        "' is a planned joint (its value is the start's)");
      }
      bool mimic = false;
      for (const RobotModel::Link& l : model.links()) {
        if (l.jointName == joint && l.type == RobotModel::JointType::Fixed) {
          throw PlanError("fixed_joints: '" + joint + "' is a fixed joint of robot '" +
                          model.name() + "' (it has no value to set)");
        }
        if (l.jointName != joint || l.type == RobotModel::JointType::Fixed) continue;
        mimic = !l.mimicJoint.empty();
        if (!(value >= l.lower && value <= l.upper)) {
          std::ostringstream os;
          os.precision(17);
          os << "fixed_joints: '" << joint << "' = " << value << " is outside its limits ["
             << l.lower << ", " << l.upper << "]";
          throw PlanError(os.str());
        }
      }
      if (mimic) {
        mimics.emplace_back(joint, value);
      } else {
        model.setFixedJointValue(joint, value);
      }
    }
    for (const auto& [joint, value] : mimics) {
      for (const RobotModel::Link& l : model.links()) {
        if (l.jointName == joint && std::abs(l.fixedValue - value) > 1e-9) {
          std::ostringstream os;
          os.precision(17);
          os << "fixed_joints: '" << joint << "' mimics '" << l.mimicJoint << "': its value is "
             << l.fixedValue << ", not " << value;
          throw PlanError(os.str());
        }
      }
    }
    return PlanningRobot(std::move(model), robot);
  } catch (const RobotError& e) {
    throw PlanError(e.what());
  } catch (const std::invalid_argument& e) {
    throw PlanError(std::string("fixed_joints: ") + e.what());
  }
}

std::shared_ptr<const CollisionChecker> PlanningRobot::cachedChecker(
    std::uint64_t sceneVersion) const {
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  auto& entries = cache_->entries;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].version != sceneVersion) continue;
    Cache::Entry e = entries[i];
    entries.erase(entries.begin() + static_cast<std::ptrdiff_t>(i));
    entries.push_back(e);
    return e.checker;
  }
  return nullptr;
}

std::shared_ptr<const CollisionChecker> PlanningRobot::checker(const Scene& scene) const {
  if (auto cached = cachedChecker(scene.version)) return cached;
  try {
    requireWorldFrame(*model_, scene);
  } catch (const SceneError& e) {
    throw PlanError(e.what());
  }
  // Built without the lock: a large scene takes a while, and other scenes need not wait.
  auto built = std::make_shared<const CollisionChecker>(*model_, scene);
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  ++cache_->built;
  auto& entries = cache_->entries;
  for (const Cache::Entry& e : entries) {
    if (e.version == scene.version) return e.checker;  // another thread built it meanwhile
  }
  if (entries.size() == kCachedCheckers) entries.erase(entries.begin());
  entries.push_back({scene.version, built});
  return built;
}

std::shared_ptr<const CollisionChecker> PlanningRobot::checkerFor(const RobotModel& resolved,
                                                                  const Scene& scene) const {
  if (resolved.dof() == model_->dof() && resolved.jointNames() == model_->jointNames() &&
      fixedValues(resolved) == cache_->fixed) {
    return checker(scene);
  }
  return std::make_shared<const CollisionChecker>(resolved, scene);
}

DangerFieldFit PlanningRobot::dangerField() const {
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  if (!cache_->field) cache_->field = fitDangerField(*model_);
  return *cache_->field;
}

std::size_t PlanningRobot::checkersBuilt() const {
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  return cache_->built;
}

void checkConfiguration(const RobotModel& robot, const double* q, std::size_t size,
                        const std::string& what) {
  if (size != robot.dof()) {
    std::string joints;
    for (const std::string& j : robot.jointNames()) joints += (joints.empty() ? "" : ", ") + j;
    throw PlanError(what + " has " + std::to_string(size) + " values, robot '" + robot.name() +
                    "' has " + std::to_string(robot.dof()) + " joints (" + joints + ")");
  }
  for (std::size_t i = 0; i < size; ++i) {
    if (!std::isfinite(q[i])) {
      std::ostringstream os;
      os << what << ": the value of joint '" << robot.jointNames()[i] << "' is not finite (" << q[i]
         << ")";
      throw PlanError(os.str());
    }
  }
}

bool motionValid(const std::shared_ptr<const CollisionChecker>& checker, const MotionCheck& check,
                 const double* a, const double* b) {
  // The validator makeRobotProblem gives the planner, on a space of the robot's bounds.
  const RobotModel& robot = checker->robot();
  const auto n = static_cast<unsigned int>(robot.dof());
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned int i = 0; i < n; ++i) {
    bounds.setLow(i, robot.lowerLimits()[i]);
    bounds.setHigh(i, robot.upperLimits()[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const RobotMotionValidator validator(si, checker, check);
  ob::ScopedState<ob::RealVectorStateSpace> s1(space), s2(space);
  for (unsigned int i = 0; i < n; ++i) {
    s1[i] = a[i];
    s2[i] = b[i];
  }
  return validator.checkMotion(s1.get(), s2.get());
}

std::vector<std::pair<std::string, Eigen::Isometry3d>> forwardKinematics(const RobotModel& robot,
                                                                         const Eigen::VectorXd& q) {
  checkConfiguration(robot, q.data(), static_cast<std::size_t>(q.size()), "q");
  const std::vector<Eigen::Isometry3d> poses = robot.linkPoses(q);
  std::vector<std::pair<std::string, Eigen::Isometry3d>> out;
  out.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) out.emplace_back(robot.links()[i].name, poses[i]);
  return out;
}

WorldSpheres worldSpheres(const RobotModel& robot, const Eigen::VectorXd& q) {
  checkConfiguration(robot, q.data(), static_cast<std::size_t>(q.size()), "q");
  const std::vector<Eigen::Isometry3d> poses = robot.linkPoses(q);
  std::size_t count = 0;
  for (const RobotModel::Link& l : robot.links()) count += l.spheres.size();
  WorldSpheres out;
  out.spheres.resize(static_cast<Eigen::Index>(count), 4);
  out.links.reserve(count);
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    for (const LinkSphere& s : robot.links()[i].spheres) {
      const Eigen::Vector3d c = poses[i] * s.center;
      out.spheres.row(row++) << c.x(), c.y(), c.z(), s.radius;
      out.links.push_back(i);
    }
  }
  return out;
}

std::vector<double> sigmaMinPerArm(const RobotModel& robot, const Eigen::VectorXd& q) {
  checkConfiguration(robot, q.data(), static_cast<std::size_t>(q.size()), "q");
  std::vector<double> out;
  for (std::size_t a = 0; a < robot.numArms(); ++a) out.push_back(robot.sigmaMin(a, q));
  return out;
}

}  // namespace jitstar::bench
