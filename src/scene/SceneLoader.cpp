// moveit_msgs/PlanningScene YAML -> Scene (world.collision_objects).
#include <cmath>

#include "jitstar/Scene.h"
#include "scene/Yaml.h"

namespace jitstar {

namespace {

using scene::refuseNonEmpty;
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
  if (const YAML::Node op = obj["operation"]) {
    // moveit_msgs/CollisionObject: ADD 0, REMOVE 1, APPEND 2, MOVE 3. The file is read as
    // the whole world, not as changes to a world, so only ADD has a meaning here.
    const std::string o = scene::toString(op, where + ".operation");
    if (o != "ADD" && o != "add" && o != "0") {
      throw SceneError(where + ".operation '" + o +
                       "' is not supported (only ADD: the scene is read as a whole world, not "
                       "as changes to one)");
    }
  }
  std::string frame;
  if (const YAML::Node header = obj["header"]) {
    if (!header.IsMap()) throw SceneError(where + ".header must be a map");
    if (header["frame_id"]) frame = scene::toString(header["frame_id"], where + ".header.frame_id");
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
    p.frame = frame;
    out.primitives.push_back(std::move(p));
  }
}

constexpr std::size_t kKeysShown = 8;

/** "'a', 'b'": the keys of a map, to show next to a missing key (a misspelling). */
std::string keysOf(const YAML::Node& map) {
  std::string out;
  std::size_t n = 0;
  for (const auto& kv : map) {
    if (n++ == kKeysShown) return out + ", ...";
    out += (out.empty() ? "'" : ", '") + (kv.first.IsScalar() ? kv.first.Scalar() : "?") + "'";
  }
  return out.empty() ? "none" : out;
}

constexpr const char* kEmptyWorld = "an empty world is written 'world: {collision_objects: []}'";

Scene parseScene(const std::string& text, const std::string& source) {
  const YAML::Node root = scene::parseYaml(text, source);
  Scene out;
  out.source = source;
  if (!root || root.IsNull()) throw SceneError(source + " is empty; " + kEmptyWorld);
  if (!root.IsMap()) throw SceneError(source + ": top level must be a map (a PlanningScene)");
  const YAML::Node world = root["world"];
  if (!world) {
    throw SceneError(source + " has no 'world' key (top-level keys: " + keysOf(root) + "); " +
                     kEmptyWorld);
  }
  if (world.IsNull()) throw SceneError(source + ": 'world' has no value; " + kEmptyWorld);
  if (!world.IsMap()) throw SceneError(source + ": 'world' must be a map");
  const YAML::Node objects = world["collision_objects"];
  if (!objects) {
    throw SceneError(source + ": 'world' has no 'collision_objects' key (keys: " + keysOf(world) +
                     "); " + kEmptyWorld);
  }
  if (objects.IsNull()) {
    throw SceneError(source + ": world.collision_objects has no value; " + kEmptyWorld);
  }
  if (!objects.IsSequence()) throw SceneError(source + ": world.collision_objects must be a list");
  if (const YAML::Node octomap = world["octomap"]) {
    const YAML::Node data = octomap.IsMap() && octomap["octomap"] && octomap["octomap"].IsMap()
                                ? octomap["octomap"]["data"]
                                : YAML::Node();
    refuseNonEmpty(data, source + ": world.octomap.octomap.data", "octomaps are not supported");
  }
  if (const YAML::Node state = root["robot_state"]; state && state.IsMap()) {
    refuseNonEmpty(state["attached_collision_objects"],
                   source + ": robot_state.attached_collision_objects",
                   "objects attached to the robot are not supported (the checker would not "
                   "move them with the robot)");
  }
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
