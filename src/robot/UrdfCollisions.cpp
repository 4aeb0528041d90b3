#include "robot/UrdfCollisions.h"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace jitstar {

namespace {

/** Whitespace-separated numbers, each parsed to its end and finite; false otherwise. */
bool parseNumbers(const char* text, std::size_t count, std::vector<double>& out) {
  std::istringstream in(text);
  out.clear();
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || !std::isfinite(v)) return false;
    out.push_back(v);
  }
  return out.size() == count;
}

std::vector<double> attributeNumbers(const TiXmlElement& e, const char* attribute,
                                     std::size_t count, const std::string& where,
                                     std::vector<double> fallback) {
  const char* text = e.Attribute(attribute);
  if (!text) return fallback;
  std::vector<double> out;
  if (!parseNumbers(text, count, out)) {
    throw RobotError(where + ": <" + std::string(e.Value()) + " " + attribute + "=\"" + text +
                     "\"> must be " + std::to_string(count) + " finite number" +
                     (count == 1 ? "" : "s"));
  }
  return out;
}

/** URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z. */
Eigen::Matrix3d rpyRotation(const std::vector<double>& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/** The shape's size attributes (box size; cylinder, capsule radius and length). */
std::vector<double> shapeDims(const TiXmlElement& shape, const std::string& kind,
                              const std::string& where) {
  if (kind == "box") return attributeNumbers(shape, "size", 3, where, {});
  if (kind == "cylinder" || kind == "capsule") {
    const auto radius = attributeNumbers(shape, "radius", 1, where, {});
    const auto length = attributeNumbers(shape, "length", 1, where, {});
    if (radius.empty() || length.empty()) return {};
    return {radius[0], length[0]};
  }
  return {};
}

void addCollision(const TiXmlElement& collision, const std::string& where, LinkCollisions& out) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (const TiXmlElement* origin = collision.FirstChildElement("origin")) {
    const auto xyz = attributeNumbers(*origin, "xyz", 3, where, {0.0, 0.0, 0.0});
    const auto rpy = attributeNumbers(*origin, "rpy", 3, where, {0.0, 0.0, 0.0});
    centre = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);  // a sphere ignores the rotation
    pose.linear() = rpyRotation(rpy);
    pose.translation() = centre;
  }
  const TiXmlElement* geometry = collision.FirstChildElement("geometry");
  const TiXmlElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
  if (!shape) throw RobotError(where + ": <collision> without <geometry> shape");
  const std::string kind = shape->Value();
  if (kind == "sphere") {
    if (!shape->Attribute("radius")) throw RobotError(where + ": <sphere> without a radius");
    const double radius = attributeNumbers(*shape, "radius", 1, where, {})[0];
    if (radius < 0.0) throw RobotError(where + ": <sphere> with a negative radius");
    out.spheres.push_back({centre, radius});
  } else if (kind == "mesh" || kind == "box" || kind == "cylinder" || kind == "capsule") {
    out.unchecked.push_back(kind);
    CollisionShape s;
    s.kind = kind;
    s.origin = pose;
    s.dims = shapeDims(*shape, kind, where);
    if (kind == "mesh") {
      if (const char* file = shape->Attribute("filename")) s.filename = file;
      const auto scale = attributeNumbers(*shape, "scale", 3, where, {1.0, 1.0, 1.0});
      s.scale = Eigen::Vector3d(scale[0], scale[1], scale[2]);
    }
    out.shapes.push_back(std::move(s));
  } else {
    throw RobotError(where + ": collision geometry <" + kind + "> is not a URDF shape");
  }
}

}  // namespace

std::map<std::string, LinkCollisions> readUrdfCollisions(const std::string& urdfText) {
  TiXmlDocument doc;
  doc.Parse(urdfText.c_str());
  if (doc.Error()) throw RobotError(std::string("not valid XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw RobotError("no <robot> element");
  std::map<std::string, LinkCollisions> out;
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (!name) continue;  // urdfdom refuses it
    const std::string where = "link '" + std::string(name) + "'";
    const bool first = out.count(name) == 0;  // urdfdom refuses a repeated name
    LinkCollisions& c = out[name];
    if (first) c.order = out.size() - 1;
    for (const TiXmlElement* e = link->FirstChildElement("collision"); e;
         e = e->NextSiblingElement("collision")) {
      addCollision(*e, where, c);
    }
  }
  return out;
}

}  // namespace jitstar
