// moveit_msgs/PlanningScene YAML -> Scene (world.collision_objects).
#include <cmath>

#include "jitstar/Scene.h"
#include "scene/Yaml.h"

namespace jitstar {

namespace {

using scene::toNumber;
using scene::toNumbers;
using scene::toVector;

constexpr double kQuaternionTolerance = 1e-3;

Eigen::Isometry3d toPose(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsMap()) throw SceneError(where + " must be a map with position and orientation");
  const auto p = toVector(n["position"], {"x", "y", "z"}, where + ".position");
  const auto q = toVector(n["orientation"], {"x", "y", "z", "w"}, where + ".orientation");
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > kQuaternionTolerance) {
    throw SceneError(where + ".orientation is not a unit quaternion (norm " + std::to_string(norm) +
                     ", tolerance 1e-3)");
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return t;
}

ScenePrimitive::Type toType(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsScalar()) throw SceneError(where + ".type is missing");
  const std::string t = n.Scalar();
  // shape_msgs/SolidPrimitive: names, or the message's constants 1 box, 2 sphere, 3 cylinder.
  if (t == "box" || t == "BOX" || t == "1") return ScenePrimitive::Type::Box;
  if (t == "sphere" || t == "SPHERE" || t == "2") return ScenePrimitive::Type::Sphere;
  if (t == "cylinder" || t == "CYLINDER" || t == "3") return ScenePrimitive::Type::Cylinder;
  throw SceneError(where + ".type '" + t + "' is not supported (box, cylinder, sphere)");
}

void addObject(const YAML::Node& obj, std::size_t index, const std::string& source, Scene& out) {
  std::string where = source + ": collision object " + std::to_string(index);
  if (!obj.IsMap()) throw SceneError(where + " must be a map");
  const std::string id = obj["id"] ? scene::toString(obj["id"], where + ".id") : std::string();
  if (!id.empty()) where += " ('" + id + "')";
  for (const char* unsupported : {"meshes", "planes"}) {
    if (obj[unsupported] && obj[unsupported].IsSequence() && obj[unsupported].size() > 0) {
      throw SceneError(where + " has " + unsupported + ", which are not supported");
    }
  }
  const Eigen::Isometry3d objectPose =
      obj["pose"] ? toPose(obj["pose"], where + ".pose") : Eigen::Isometry3d::Identity();
  const YAML::Node prims = obj["primitives"];
  const YAML::Node poses = obj["primitive_poses"];
  if (!prims) return;  // an object without primitives adds nothing
  if (!prims.IsSequence()) throw SceneError(where + ".primitives must be a list");
  if (!poses || !poses.IsSequence() || poses.size() != prims.size()) {
    throw SceneError(where + " needs one primitive_poses entry per primitive (" +
                     std::to_string(prims.size()) + " primitives, " +
                     std::to_string(poses && poses.IsSequence() ? poses.size() : 0) + " poses)");
  }
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const std::string pw = where + ".primitives[" + std::to_string(i) + "]";
    if (!prims[i].IsMap()) throw SceneError(pw + " must be a map");
    ScenePrimitive p;
    p.type = toType(prims[i]["type"], pw);
    p.dimensions = toNumbers(prims[i]["dimensions"], pw + ".dimensions");
    const std::size_t expected = p.type == ScenePrimitive::Type::Box        ? 3
                                 : p.type == ScenePrimitive::Type::Cylinder ? 2
                                                                            : 1;
    const char* form = p.type == ScenePrimitive::Type::Box        ? "[x, y, z]"
                       : p.type == ScenePrimitive::Type::Cylinder ? "[height, radius]"
                                                                  : "[radius]";
    if (p.dimensions.size() != expected) {
      throw SceneError(pw + ".dimensions must be " + form + " (got " +
                       std::to_string(p.dimensions.size()) + " numbers)");
    }
    for (const double d : p.dimensions) {
      if (!(d > 0.0)) throw SceneError(pw + ".dimensions must be positive");
    }
    p.pose = objectPose * toPose(poses[i], where + ".primitive_poses[" + std::to_string(i) + "]");
    p.object = id;
    out.primitives.push_back(std::move(p));
  }
}

Scene parseScene(const std::string& text, const std::string& source) {
  const YAML::Node root = scene::parseYaml(text, source);
  Scene out;
  if (!root || root.IsNull()) return out;
  if (!root.IsMap()) throw SceneError(source + ": top level must be a map (a PlanningScene)");
  const YAML::Node world = root["world"];
  if (!world || world.IsNull()) return out;
  if (!world.IsMap()) throw SceneError(source + ": 'world' must be a map");
  const YAML::Node objects = world["collision_objects"];
  if (!objects || objects.IsNull()) return out;
  if (!objects.IsSequence()) throw SceneError(source + ": world.collision_objects must be a list");
  for (std::size_t i = 0; i < objects.size(); ++i) addObject(objects[i], i, source, out);
  return out;
}

}  // namespace

Scene sceneFromYaml(const std::string& text, const std::string& source) {
  return scene::withYamlErrors(source, [&] { return parseScene(text, source); });
}

Scene loadScene(const std::string& path) {
  return sceneFromYaml(scene::readFile(path, "scene"), "scene '" + path + "'");
}

}  // namespace jitstar
