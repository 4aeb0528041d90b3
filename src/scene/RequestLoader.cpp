// moveit_msgs/MotionPlanRequest YAML -> MotionRequest, and its resolution on a robot.
#include <cctype>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "jitstar/MotionRequest.h"
#include "jitstar/Scene.h"
#include "scene/PoseConstraints.h"
#include "scene/Yaml.h"

namespace jitstar {

namespace {

using scene::refuseNonEmpty;

constexpr double kIdentityTolerance = 1e-9;

/** The base is fixed at the world origin: a virtual-joint transform must be the identity. */
void requireIdentityTransforms(const YAML::Node& mdof, const std::string& where) {
  if (!mdof || mdof.IsNull()) return;
  if (!mdof.IsMap()) throw SceneError(where + " must be a map");
  const YAML::Node transforms = mdof["transforms"];
  if (!transforms || transforms.IsNull()) return;
  if (!transforms.IsSequence()) throw SceneError(where + ".transforms must be a list");
  const YAML::Node names = mdof["joint_names"];
  for (std::size_t i = 0; i < transforms.size(); ++i) {
    const std::string w = where + ".transforms[" + std::to_string(i) + "]";
    if (!transforms[i].IsMap()) throw SceneError(w + " must be a map");
    const auto t =
        scene::toVector(transforms[i]["translation"], {"x", "y", "z"}, w + ".translation");
    const auto r =
        scene::toVector(transforms[i]["rotation"], {"x", "y", "z", "w"}, w + ".rotation");
    const bool identity =
        std::abs(t[0]) <= kIdentityTolerance && std::abs(t[1]) <= kIdentityTolerance &&
        std::abs(t[2]) <= kIdentityTolerance && std::abs(r[0]) <= kIdentityTolerance &&
        std::abs(r[1]) <= kIdentityTolerance && std::abs(r[2]) <= kIdentityTolerance &&
        std::abs(std::abs(r[3]) - 1.0) <= kIdentityTolerance;
    if (!identity) {
      const std::string joint =
          names && names.IsSequence() && i < names.size() && names[i].IsScalar()
              ? " (joint '" + names[i].Scalar() + "')"
              : std::string();
      throw SceneError(w + joint +
                       " is not the identity: the robot's base is fixed at the world origin, "
                       "moving it is not supported");
    }
  }
}

/** Parts of a moveit_msgs/Constraints the planner cannot honour. `what` tells why. */
void refuseConstraints(const YAML::Node& c, const std::string& where, bool goal) {
  if (!c || c.IsNull()) return;
  if (!c.IsMap()) throw SceneError(where + " must be a map");
  if (goal) {
    refuseNonEmpty(c["visibility_constraints"], where + ".visibility_constraints",
                   "visibility constraints are not supported");
    return;
  }
  for (const char* key : {"joint_constraints", "position_constraints", "orientation_constraints",
                          "visibility_constraints"}) {
    refuseNonEmpty(c[key], where + "." + key,
                   "path constraints are not supported (the planner would plan without them)");
  }
}

/** group_name, planner_id, allowed_planning_time and num_planning_attempts. */
void parseRequestFields(const YAML::Node& root, const std::string& source, MotionRequest& r) {
  const auto given = [&](const char* key) {
    const YAML::Node n = root[key];
    return n && !n.IsNull();
  };
  if (given("group_name")) {
    r.groupName = scene::toString(root["group_name"], source + ": group_name");
  }
  if (given("planner_id")) {
    r.plannerId = scene::toString(root["planner_id"], source + ": planner_id");
  }
  if (given("allowed_planning_time")) {
    const std::string where = source + ": allowed_planning_time";
    const double t = scene::toNumber(root["allowed_planning_time"], where);
    if (!(t > 0.0)) {
      throw SceneError(where + " must be a positive number of seconds (got " +
                       root["allowed_planning_time"].Scalar() + ")");
    }
    r.allowedPlanningTime = t;
  }
  if (given("num_planning_attempts")) {
    const std::string where = source + ": num_planning_attempts";
    const YAML::Node n = root["num_planning_attempts"];
    const double v = scene::toNumber(n, where);
    if (!(v >= 1.0 && v <= 4294967295.0 && std::floor(v) == v)) {
      throw SceneError(where + " must be an integer of at least 1 (got " + n.Scalar() + ")");
    }
    r.numPlanningAttempts = static_cast<unsigned>(v);
  }
}

MotionRequest parseMotionRequest(const std::string& text, const std::string& source) {
  const YAML::Node root = scene::parseYaml(text, source);
  if (!root || !root.IsMap()) throw SceneError(source + ": top level must be a map");
  MotionRequest r;
  const YAML::Node js = root["start_state"] ? root["start_state"]["joint_state"] : YAML::Node();
  if (!js || !js.IsMap()) throw SceneError(source + ": start_state.joint_state is missing");
  const YAML::Node names = js["name"];
  if (!names || !names.IsSequence()) {
    throw SceneError(source + ": start_state.joint_state.name must be a list");
  }
  const auto positions =
      scene::toNumbers(js["position"], source + ": start_state.joint_state.position");
  if (positions.size() != names.size()) {
    throw SceneError(source + ": start_state.joint_state has " + std::to_string(names.size()) +
                     " names but " + std::to_string(positions.size()) + " positions");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    r.start.emplace_back(scene::toName(names[i], source + ": start_state.joint_state.name[" +
                                                     std::to_string(i) + "]"),
                         positions[i]);
  }
  requireIdentityTransforms(root["start_state"]["multi_dof_joint_state"],
                            source + ": start_state.multi_dof_joint_state");
  refuseNonEmpty(root["start_state"]["attached_collision_objects"],
                 source + ": start_state.attached_collision_objects",
                 "objects attached to the robot are not supported (the checker would not move "
                 "them with the robot)");
  refuseConstraints(root["path_constraints"], source + ": path_constraints", false);
  if (const YAML::Node tc = root["trajectory_constraints"]; tc && !tc.IsNull()) {
    if (!tc.IsMap()) throw SceneError(source + ": trajectory_constraints must be a map");
    refuseNonEmpty(tc["constraints"], source + ": trajectory_constraints.constraints",
                   "trajectory constraints are not supported");
  }
  parseRequestFields(root, source, r);
  const YAML::Node goals = root["goal_constraints"];
  if (!goals || !goals.IsSequence() || goals.size() == 0) {
    throw SceneError(source + ": goal_constraints must be a non-empty list");
  }
  if (goals.size() > 1) {
    throw SceneError(source + ": " + std::to_string(goals.size()) +
                     " goal constraints; only one goal (joint-space or pose) is supported");
  }
  if (!goals[0].IsMap()) throw SceneError(source + ": goal_constraints[0] must be a map");
  refuseConstraints(goals[0], source + ": goal_constraints[0]", true);
  r.poseGoal = scene::parsePoseConstraints(goals[0], source + ": goal_constraints[0]");
  const YAML::Node jc = goals[0]["joint_constraints"];
  if (!r.poseGoal.empty()) {
    refuseNonEmpty(jc, source + ": goal_constraints[0].joint_constraints",
                   "a goal is either joint_constraints or a pose (position and orientation "
                   "constraints), not both");
    return r;
  }
  if (!jc || !jc.IsSequence() || jc.size() == 0) {
    throw SceneError(source +
                     ": goal_constraints[0] needs joint_constraints (a non-empty list) or "
                     "position and orientation constraints");
  }
  for (std::size_t i = 0; i < jc.size(); ++i) {
    const std::string where =
        source + ": goal_constraints[0].joint_constraints[" + std::to_string(i) + "]";
    if (!jc[i].IsMap()) throw SceneError(where + " must be a map");
    r.goal.emplace_back(scene::toName(jc[i]["joint_name"], where + ".joint_name"),
                        scene::toNumber(jc[i]["position"], where + ".position"));
  }
  return r;
}

}  // namespace

MotionRequest requestFromYaml(const std::string& text, const std::string& source) {
  return scene::withYamlErrors(source, [&] { return parseMotionRequest(text, source); });
}

MotionRequest loadRequest(const std::string& path) {
  return requestFromYaml(scene::readFile(path, "request"), "request '" + path + "'");
}

namespace {

/** The value a joint that is no state coordinate keeps during the plan. */
double heldValue(const RobotModel& robot, const std::string& joint) {
  for (const auto& l : robot.links()) {
    if (l.jointName == joint) return l.type == RobotModel::JointType::Fixed ? 0.0 : l.fixedValue;
  }
  return 0.0;
}

constexpr double kHeldJointTolerance = 1e-9;
constexpr double kMimicTolerance = 1e-6;

const RobotModel::Link* jointLink(const RobotModel& robot, const std::string& joint) {
  for (const auto& l : robot.links()) {
    if (l.jointName == joint) return &l;
  }
  return nullptr;
}

std::string mimicMaster(const RobotModel& robot, const std::string& joint) {
  const RobotModel::Link* l = jointLink(robot, joint);
  return l ? l->mimicJoint : std::string();
}

/** A start value of a joint that is no state coordinate: within its limits, it places the
 *  joint's links for the plan; a mimic joint's value is checked once its master is set. */
void setHeldJoint(RobotModel& robot, const std::string& name, double value,
                  std::vector<std::pair<std::string, double>>& mimics) {
  const RobotModel::Link* l = jointLink(robot, name);
  if (!l || l->type == RobotModel::JointType::Fixed) return;  // fixed in the model
  if (!l->mimicJoint.empty()) {
    mimics.emplace_back(name, value);
    return;
  }
  if (!(value >= l->lower && value <= l->upper)) {
    std::ostringstream os;
    os.precision(17);
    os << "start state: joint '" << name << "' = " << value << " is outside its limits ["
       << l->lower << ", " << l->upper << "] (it is not planned, and holds this value)";
    throw SceneError(os.str());
  }
  robot.setFixedJointValue(name, value);
}

/** startValues: null for the start state (its values set the robot's fixed joints); for the
 *  goal, the start state's values, which the joints that are no coordinates keep. */
Eigen::VectorXd resolve(RobotModel& robot, const std::vector<std::pair<std::string, double>>& in,
                        const char* what, const std::map<std::string, double>* startValues) {
  std::map<std::string, std::size_t> coordinate;
  for (std::size_t i = 0; i < robot.dof(); ++i) coordinate[robot.jointNames()[i]] = i;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(robot.dof()), NAN);
  std::set<std::string> seen;
  std::vector<std::pair<std::string, double>> mimics;  // start values of mimic joints
  for (const auto& [name, value] : in) {
    if (!seen.insert(name).second) {
      throw SceneError(std::string(what) + " names joint '" + name + "' twice");
    }
    const auto it = coordinate.find(name);
    if (it != coordinate.end()) {
      const auto i = static_cast<Eigen::Index>(it->second);
      if (!(value >= robot.lowerLimits()[i] && value <= robot.upperLimits()[i])) {
        std::ostringstream os;
        os.precision(17);  // a value just past a limit must not print as the limit
        os << what << ": joint '" << name << "' = " << value << " is outside its limits ["
           << robot.lowerLimits()[i] << ", " << robot.upperLimits()[i] << "]";
        throw SceneError(os.str());
      }
      q[i] = value;
    } else if (robot.hasJoint(name)) {
      if (!startValues) {
        setHeldJoint(robot, name, value, mimics);
        continue;
      }
      // Not planned: the joint keeps its start value, so a goal that moves it is refused.
      const auto start = startValues->find(name);
      const double held = start != startValues->end() ? start->second : heldValue(robot, name);
      if (std::abs(value - held) > kHeldJointTolerance) {
        std::ostringstream os;
        os << std::setprecision(12) << what << " sets joint '" << name << "' to " << value
           << ", but it is not a planning joint of robot '" << robot.name() << "' and stays at "
           << held << " during the plan";
        throw SceneError(os.str());
      }
    } else {
      throw SceneError(std::string(what) + " names joint '" + name + "', which robot '" +
                       robot.name() + "' does not have");
    }
  }
  // A mimic joint the start names must agree with the value it follows.
  for (const auto& [name, value] : mimics) {
    const double follows = heldValue(robot, name);
    if (!(std::abs(value - follows) <= kMimicTolerance)) {
      std::ostringstream os;
      os << std::setprecision(12) << what << " sets joint '" << name << "' to " << value
         << ", but it mimics joint '" << mimicMaster(robot, name) << "' and follows it at "
         << follows;
      throw SceneError(os.str());
    }
  }
  for (std::size_t i = 0; i < robot.dof(); ++i) {
    if (std::isnan(q[static_cast<Eigen::Index>(i)])) {
      throw SceneError(std::string(what) + " does not give joint '" + robot.jointNames()[i] + "'");
    }
  }
  return q;
}

}  // namespace

std::string plannerForId(const std::string& plannerId, const std::vector<std::string>& planners) {
  const auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  std::string id = lower(plannerId);
  const std::string suffix = "kconfigdefault";
  for (int pass = 0; pass < 2; ++pass) {
    for (const std::string& p : planners) {
      if (lower(p) == id) return p;
    }
    if (id.size() <= suffix.size() || id.compare(id.size() - suffix.size(), suffix.size(), suffix))
      break;
    id.resize(id.size() - suffix.size());
  }
  return {};
}

RobotQuery resolveRequest(RobotModel& robot, const MotionRequest& request) {
  if (!request.groupName.empty()) {
    try {
      robot.selectGroup(request.groupName);
    } catch (const RobotError& e) {
      throw SceneError(std::string("group_name: ") + e.what());
    }
  }
  RobotQuery q;
  q.start = resolve(robot, request.start, "start state", nullptr);
  if (request.poseGoal.empty()) {
    const std::map<std::string, double> startValues(request.start.begin(), request.start.end());
    q.goal = resolve(robot, request.goal, "goal", &startValues);
    return q;
  }
  q.poseGoal = request.poseGoal;
  for (const PoseTarget& t : q.poseGoal) {
    if (t.frame.empty() || robot.isWorldFrame(t.frame)) continue;
    std::string frames;
    for (const std::string& f : robot.worldFrames()) frames += ", '" + f + "'";
    throw SceneError("goal: the pose constraints of link '" + t.link + "' are in frame '" +
                     t.frame + "', not in the world frame of robot '" + robot.name() + "' (empty" +
                     frames + ")");
  }
  try {
    q.poseArms = resolvePoseTargets(robot, q.poseGoal);
  } catch (const std::invalid_argument& e) {
    throw SceneError(std::string("goal: ") + e.what());
  }
  return q;
}

}  // namespace jitstar
