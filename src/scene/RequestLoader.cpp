// moveit_msgs/MotionPlanRequest YAML -> MotionRequest, and its resolution on a robot.
#include <map>
#include <set>
#include <sstream>

#include "jitstar/Scene.h"
#include "scene/Yaml.h"

namespace jitstar {

namespace {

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
  const YAML::Node goals = root["goal_constraints"];
  if (!goals || !goals.IsSequence() || goals.size() == 0) {
    throw SceneError(source + ": goal_constraints must be a non-empty list");
  }
  if (goals.size() > 1) {
    throw SceneError(source + ": " + std::to_string(goals.size()) +
                     " goal constraints; only one joint-space goal is supported");
  }
  const YAML::Node jc = goals[0]["joint_constraints"];
  if (!jc || !jc.IsSequence() || jc.size() == 0) {
    throw SceneError(source + ": goal_constraints[0].joint_constraints must be a non-empty list");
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

Eigen::VectorXd resolve(RobotModel& robot, const std::vector<std::pair<std::string, double>>& in,
                        const char* what, bool setFixed) {
  std::map<std::string, std::size_t> coordinate;
  for (std::size_t i = 0; i < robot.dof(); ++i) coordinate[robot.jointNames()[i]] = i;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(robot.dof()), NAN);
  std::set<std::string> seen;
  for (const auto& [name, value] : in) {
    if (!seen.insert(name).second) {
      throw SceneError(std::string(what) + " names joint '" + name + "' twice");
    }
    const auto it = coordinate.find(name);
    if (it != coordinate.end()) {
      const auto i = static_cast<Eigen::Index>(it->second);
      if (!(value >= robot.lowerLimits()[i] && value <= robot.upperLimits()[i])) {
        std::ostringstream os;
        os << what << ": joint '" << name << "' = " << value << " is outside its limits ["
           << robot.lowerLimits()[i] << ", " << robot.upperLimits()[i] << "]";
        throw SceneError(os.str());
      }
      q[i] = value;
    } else if (robot.hasJoint(name)) {
      if (setFixed) robot.setFixedJointValue(name, value);
    } else {
      throw SceneError(std::string(what) + " names joint '" + name + "', which robot '" +
                       robot.name() + "' does not have");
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

RobotQuery resolveRequest(RobotModel& robot, const MotionRequest& request) {
  RobotQuery q;
  q.start = resolve(robot, request.start, "start state", true);
  q.goal = resolve(robot, request.goal, "goal", false);
  return q;
}

}  // namespace jitstar
