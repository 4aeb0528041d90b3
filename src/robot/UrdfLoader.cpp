// RobotModel::fromUrdf: urdfdom for the URDF, TinyXML for the SRDF's disabled pairs.
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "jitstar/Robot.h"
#include "robot/RobotBuilder.h"

namespace jitstar {

namespace {

using Link = RobotModel::Link;

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

/** Appends ul and its subtree. seen: the links added so far; urdfdom accepts a joint from a
 *  link to itself, which would otherwise recurse without end. */
void addLink(const urdf::LinkConstSharedPtr& ul, int parent, std::vector<Link>& links,
             std::set<const urdf::Link*>& seen) {
  if (!seen.insert(ul.get()).second) {
    throw RobotError("link '" + ul->name + "' is its own ancestor (a joint loop)");
  }
  Link l;
  l.name = ul->name;
  l.parent = parent;
  if (const auto& j = ul->parent_joint) {
    l.jointName = j->name;
    l.origin = toIsometry(j->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    switch (j->type) {
      case urdf::Joint::FIXED:
        l.type = RobotModel::JointType::Fixed;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
        l.type = j->type == urdf::Joint::PRISMATIC ? RobotModel::JointType::Prismatic
                                                   : RobotModel::JointType::Revolute;
        if (!(axis.norm() > 1e-9)) throw RobotError("joint '" + j->name + "' has a zero axis");
        l.axis = axis.normalized();
        if (j->type == urdf::Joint::CONTINUOUS) {
          l.lower = -M_PI;
          l.upper = M_PI;
        } else if (j->limits) {
          l.lower = j->limits->lower;
          l.upper = j->limits->upper;
        } else {
          throw RobotError("joint '" + j->name + "' has no <limit>");
        }
        break;
      default:
        throw RobotError("joint '" + j->name + "' is floating or planar (not supported)");
    }
  }
  for (const auto& c : ul->collision_array) {
    if (!c || !c->geometry || c->geometry->type != urdf::Geometry::SPHERE) continue;
    const auto* s = static_cast<const urdf::Sphere*>(c->geometry.get());
    if (!(s->radius >= 0.0) || !std::isfinite(s->radius)) {
      throw RobotError("link '" + ul->name + "' has a sphere with invalid radius");
    }
    l.spheres.push_back({toIsometry(c->origin).translation(), s->radius});
  }
  const int self = static_cast<int>(links.size());
  links.push_back(std::move(l));
  for (const auto& child : ul->child_links) addLink(child, self, links, seen);
}

std::vector<std::pair<std::string, std::string>> loadDisabledPairs(const std::string& srdfPath) {
  std::vector<std::pair<std::string, std::string>> pairs;
  if (srdfPath.empty()) return pairs;
  TiXmlDocument doc(srdfPath.c_str());
  if (!doc.LoadFile()) {
    throw RobotError("cannot read SRDF '" + srdfPath + "': " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw RobotError("SRDF '" + srdfPath + "' has no <robot> element");
  for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (!a || !b) {
      throw RobotError("SRDF '" + srdfPath + "': <disable_collisions> without link1/link2");
    }
    pairs.emplace_back(a, b);
  }
  return pairs;
}

}  // namespace

RobotModel RobotModel::fromUrdf(const std::string& urdfPath, const std::string& srdfPath,
                                std::vector<ArmSpec> arms) {
  std::ifstream in(urdfPath);
  if (!in) throw RobotError("cannot read URDF '" + urdfPath + "'");
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model || !model->getRoot()) throw RobotError("URDF '" + urdfPath + "' does not parse");
  std::vector<Link> links;
  std::set<const urdf::Link*> seen;
  try {
    addLink(model->getRoot(), -1, links, seen);
  } catch (const RobotError& e) {
    throw RobotError("URDF '" + urdfPath + "': " + e.what());
  }
  // Like MoveIt, pairs naming links the URDF lacks (e.g. of another variant) are skipped.
  std::set<std::string> names;
  for (const Link& l : links) names.insert(l.name);
  std::vector<std::pair<std::string, std::string>> disabled;
  for (auto& p : loadDisabledPairs(srdfPath)) {
    if (names.count(p.first) && names.count(p.second)) disabled.push_back(std::move(p));
  }
  std::string name = model->getName();
  if (name.empty()) {
    const auto slash = urdfPath.find_last_of('/');
    name = urdfPath.substr(slash == std::string::npos ? 0 : slash + 1);
    name = name.substr(0, name.find('.'));
  }
  return RobotBuilder::build(name, std::move(links), arms, disabled);
}

}  // namespace jitstar
