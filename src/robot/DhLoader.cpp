// RobotModel::fromDh: serial arms from standard or modified (Craig) DH tables.
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "jitstar/Robot.h"
#include "robot/InputFile.h"
#include "robot/RobotBuilder.h"

namespace jitstar {

namespace {

using Link = RobotModel::Link;

struct DhRow {
  double a{0}, d{0}, alpha{0}, theta{0};
};

double number(const YAML::Node& node, const std::string& key, const std::string& where,
              bool required, double fallback = 0.0) {
  const YAML::Node v = node[key];
  if (!v) {
    if (required) throw RobotError(where + ": missing '" + key + "'");
    return fallback;
  }
  try {
    const double x = v.as<double>();
    if (!std::isfinite(x)) throw RobotError(where + ": '" + key + "' is not finite");
    return x;
  } catch (const YAML::Exception&) {
    throw RobotError(where + ": '" + key + "' is not a number");
  }
}

DhRow row(const YAML::Node& n, const std::string& where) {
  return {number(n, "a", where, false), number(n, "d", where, false),
          number(n, "alpha", where, false), number(n, "theta", where, false)};
}

Eigen::Isometry3d rotX(double a) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
Eigen::Isometry3d rotZ(double a) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}
Eigen::Isometry3d trans(double x, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, 0.0, z));
}

}  // namespace

namespace {

RobotModel buildDh(const std::string& path);

}  // namespace

RobotModel RobotModel::fromDh(const std::string& path) {
  try {
    return buildDh(path);
  } catch (const YAML::Exception& e) {
    throw RobotError("DH file '" + path + "': " + e.what());
  }
}

namespace {

RobotModel buildDh(const std::string& path) {
  using JointType = RobotModel::JointType;
  std::string text;
  try {
    text = readInputFile(path, "DH file");
  } catch (const InputFileError& e) {
    throw RobotError(e.what());
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw RobotError("DH file '" + path + "' does not parse: " + e.what());
  }
  if (!root.IsMap()) throw RobotError("DH file '" + path + "': top level must be a map");
  const std::string convention =
      root["convention"] ? root["convention"].as<std::string>() : std::string("modified");
  if (convention != "modified" && convention != "standard") {
    throw RobotError("DH file '" + path + "': convention must be 'modified' or 'standard' (got '" +
                     convention + "')");
  }
  const bool modified = convention == "modified";
  const YAML::Node joints = root["joints"];
  if (!joints || !joints.IsSequence() || joints.size() == 0) {
    throw RobotError("DH file '" + path + "': 'joints' must be a non-empty list");
  }

  std::vector<Link> links;
  Link base;
  base.name = "base";
  links.push_back(base);
  // Standard DH: the transform after joint i's motion goes into link i+1's origin.
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string where = "DH file '" + path + "', joint " + std::to_string(i + 1);
    const YAML::Node j = joints[i];
    if (!j.IsMap()) throw RobotError(where + ": must be a map");
    const DhRow r = row(j, where);
    const std::string type = j["type"] ? j["type"].as<std::string>() : std::string("revolute");
    if (type != "revolute" && type != "prismatic") {
      throw RobotError(where + ": type must be 'revolute' or 'prismatic' (got '" + type + "')");
    }
    Link l;
    l.name = "link" + std::to_string(i + 1);
    l.jointName = j["name"] ? j["name"].as<std::string>() : "joint" + std::to_string(i + 1);
    l.parent = static_cast<int>(links.size()) - 1;
    l.type = type == "revolute" ? JointType::Revolute : JointType::Prismatic;
    l.axis = Eigen::Vector3d::UnitZ();
    l.lower = number(j, "lower", where, true);
    l.upper = number(j, "upper", where, true);
    if (modified) {
      // Craig: RotX(alpha) TransX(a) RotZ(theta + q) TransZ(d) (prismatic: d + q).
      l.origin = rotX(r.alpha) * trans(r.a, 0.0) * rotZ(r.theta) * trans(0.0, r.d);
    } else {
      // Standard: RotZ(theta + q) TransZ(d) TransX(a) RotX(alpha).
      l.origin = pending * rotZ(r.theta);
      pending = trans(0.0, r.d) * trans(r.a, 0.0) * rotX(r.alpha);
    }
    links.push_back(std::move(l));
  }
  Link flange;
  flange.name = "flange";
  flange.jointName = "flange_joint";
  flange.parent = static_cast<int>(links.size()) - 1;
  DhRow f;
  if (root["flange"]) f = row(root["flange"], "DH file '" + path + "', flange");
  flange.origin = modified
                      ? rotX(f.alpha) * trans(f.a, 0.0) * rotZ(f.theta) * trans(0.0, f.d)
                      : pending * rotZ(f.theta) * trans(0.0, f.d) * trans(f.a, 0.0) * rotX(f.alpha);
  links.push_back(std::move(flange));
  const std::string name = root["name"] ? root["name"].as<std::string>() : std::string("dh_robot");
  return RobotBuilder::build(name, std::move(links), {{"base", "flange"}}, {});
}

}  // namespace

}  // namespace jitstar
