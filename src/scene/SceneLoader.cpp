// moveit_msgs/PlanningScene YAML -> Scene (world.collision_objects).
//
// Read through a YamlTree (scene/YamlTree.h): yaml-cpp's own tree made a scene of 10^5
// boxes take seconds per 10^4 objects and gigabytes.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <unordered_set>

#include "jitstar/Scene.h"
#include "scene/Yaml.h"
#include "scene/YamlTree.h"

namespace jitstar {

namespace {

using scene::YamlNode;

/** Nodes of a scene's YAML tree (some 60 per collision object as MoveIt writes them):
 *  this bounds a scene's memory (some 50 bytes a node, its text included). */
constexpr std::size_t kMaxSceneYamlNodes = 100 * kMaxSceneObjects;

/** A decimal number as yaml-cpp reads it ([-]digits[.digits][e[+-]digits]): the
 *  common case, read with strtod, which gives the value yaml-cpp's stream conversion
 *  gives. Other texts go through yaml-cpp. */
bool plainDecimal(const std::string& t) {
  std::size_t i = 0;
  const std::size_t n = t.size();
  if (i < n && t[i] == '-') ++i;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < n && t[i] >= '0' && t[i] <= '9') ++i;
    return i > from;
  };
  if (!digits()) return false;
  if (i < n && t[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == n;
}

}  // namespace
}  // namespace jitstar

// In the nodes' namespace, where scene/Yaml.h's helpers find them.
namespace jitstar::scene {

static double toNumber(const YamlNode& n, const std::string& where) {
  if (!n || !n.IsScalar()) throw SceneError(where + " must be a number");
  const std::string& text = n.Scalar();
  double v = 0.0;
  if (plainDecimal(text)) {
    v = std::strtod(text.c_str(), nullptr);
  } else {
    try {
      v = YAML::Node(text).as<double>();
    } catch (const YAML::Exception&) {
      throw SceneError(where + " must be a number (got '" + text + "')");
    }
  }
  if (!std::isfinite(v)) throw SceneError(where + " is not finite");
  return v;
}

static std::string toString(const YamlNode& n, const std::string& where) {
  if (!n || !n.IsScalar()) throw SceneError(where + " must be a string");
  return n.Scalar();
}

}  // namespace jitstar::scene

namespace jitstar {
namespace {

using scene::refuseNonEmpty;
using scene::toNumber;
using scene::toNumbers;
using scene::toString;
using scene::toVector;

Eigen::Isometry3d toPose(const YamlNode& n, const std::string& where) {
  if (!n || !n.IsMap()) throw SceneError(where + " must be a map with position and orientation");
  const auto p = toVector(n["position"], {"x", "y", "z"}, where + ".position");
  const auto q = toVector(n["orientation"], {"x", "y", "z", "w"}, where + ".orientation");
  return scenePose(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector4d(q[0], q[1], q[2], q[3]),
                   where);
}

ScenePrimitive::Type toType(const YamlNode& n, const std::string& where) {
  if (!n || !n.IsScalar()) throw SceneError(where + ".type is missing");
  const std::string t = n.Scalar();
  // shape_msgs/SolidPrimitive: names, or the message's constants 1 box, 2 sphere, 3 cylinder.
  if (t == "box" || t == "BOX" || t == "1") return ScenePrimitive::Type::Box;
  if (t == "sphere" || t == "SPHERE" || t == "2") return ScenePrimitive::Type::Sphere;
  if (t == "cylinder" || t == "CYLINDER" || t == "3") return ScenePrimitive::Type::Cylinder;
  throw SceneError(where + ".type '" + t + "' is not supported (box, cylinder, sphere)");
}

/** The scene's primitives as they are read: one that repeats an earlier one exactly (type,
 *  dimensions, pose and frame, bit for bit) is dropped, since a check's verdict is the
 *  same without it and a check's first hit is never it (the earlier one is tested
 *  first). At most kMaxScenePrimitives others. */
class PrimitiveList {
 public:
  explicit PrimitiveList(Scene& scene) : scene_(scene) {}
  void add(ScenePrimitive p, const std::string& where) {
    std::string key(1, static_cast<char>(p.type));
    const auto bytes = [&key](const double* v, std::size_t n) {
      key.append(reinterpret_cast<const char*>(v), n * sizeof(double));
    };
    bytes(p.dimensions.data(), p.dimensions.size());
    bytes(p.pose.matrix().data(), 16);
    key += p.frame;
    if (!seen_.insert(std::move(key)).second) {
      ++dropped_;
      return;
    }
    if (scene_.primitives.size() == kMaxScenePrimitives) {
      throw SceneError(where + ": the scene has more than the " +
                       std::to_string(kMaxScenePrimitives) + " primitives a scene may have");
    }
    scene_.primitives.push_back(std::move(p));
  }
  std::size_t dropped() const { return dropped_; }

 private:
  Scene& scene_;
  std::unordered_set<std::string> seen_;
  std::size_t dropped_{0};
};

void addObject(const YamlNode& obj, std::size_t index, const std::string& source,
               PrimitiveList& out) {
  std::string where = source + ": collision object " + std::to_string(index);
  if (!obj.IsMap()) throw SceneError(where + " must be a map");
  const std::string id = obj["id"] ? toString(obj["id"], where + ".id") : std::string();
  if (!id.empty()) where += " ('" + id + "')";
  for (const char* unsupported : {"meshes", "planes"}) {
    if (obj[unsupported] && obj[unsupported].IsSequence() && obj[unsupported].size() > 0) {
      throw SceneError(where + " has " + unsupported + ", which are not supported");
    }
  }
  if (const YamlNode op = obj["operation"]) {
    // moveit_msgs/CollisionObject: ADD 0, REMOVE 1, APPEND 2, MOVE 3. The file is read as
    // the whole world, not as changes to a world, so only ADD has a meaning here.
    const std::string o = toString(op, where + ".operation");
    if (o != "ADD" && o != "add" && o != "0") {
      throw SceneError(where + ".operation '" + o +
                       "' is not supported (only ADD: the scene is read as a whole world, not "
                       "as changes to one)");
    }
  }
  std::string frame;
  if (const YamlNode header = obj["header"]) {
    if (!header.IsMap()) throw SceneError(where + ".header must be a map");
    if (header["frame_id"]) frame = toString(header["frame_id"], where + ".header.frame_id");
  }
  const Eigen::Isometry3d objectPose =
      obj["pose"] ? toPose(obj["pose"], where + ".pose") : Eigen::Isometry3d::Identity();
  const YamlNode prims = obj["primitives"];
  const YamlNode poses = obj["primitive_poses"];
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
    p.objectPose = objectPose;
    p.local = toPose(poses[i], where + ".primitive_poses[" + std::to_string(i) + "]");
    p.pose = objectPose * p.local;
    p.object = id;
    p.frame = frame;
    out.add(std::move(p), pw);
  }
}

constexpr std::size_t kKeysShown = 8;

/** "'a', 'b'": the keys of a map, to show next to a missing key (a misspelling). */
std::string keysOf(const YamlNode& map) {
  std::string out;
  std::size_t n = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (n++ == kKeysShown) return out + ", ...";
    const YamlNode key = map.key(i);
    out += (out.empty() ? "'" : ", '") + (key.IsScalar() ? key.Scalar() : "?") + "'";
  }
  return out.empty() ? "none" : out;
}

constexpr const char* kEmptyWorld = "an empty world is written 'world: {collision_objects: []}'";

Scene parseScene(const std::string& text, const std::string& source) {
  std::unique_ptr<scene::YamlTree> tree;
  try {
    tree = std::make_unique<scene::YamlTree>(text, kMaxSceneYamlNodes);
  } catch (const YAML::Exception& e) {
    throw SceneError(source + " is not valid YAML: " + e.what());
  } catch (const scene::YamlTreeTooLarge& e) {
    throw SceneError(source + " has more than " + std::to_string(e.maxNodes) +
                     " YAML nodes, the limit for scenes (at most " +
                     std::to_string(kMaxSceneObjects) + " collision objects)");
  }
  const YamlNode root = tree->root();
  Scene out;
  out.source = source;
  if (!root || root.IsNull()) throw SceneError(source + " is empty; " + kEmptyWorld);
  if (!root.IsMap()) throw SceneError(source + ": top level must be a map (a PlanningScene)");
  const YamlNode world = root["world"];
  if (!world) {
    throw SceneError(source + " has no 'world' key (top-level keys: " + keysOf(root) + "); " +
                     kEmptyWorld);
  }
  if (world.IsNull()) throw SceneError(source + ": 'world' has no value; " + kEmptyWorld);
  if (!world.IsMap()) throw SceneError(source + ": 'world' must be a map");
  const YamlNode objects = world["collision_objects"];
  if (!objects) {
    throw SceneError(source + ": 'world' has no 'collision_objects' key (keys: " + keysOf(world) +
                     "); " + kEmptyWorld);
  }
  if (objects.IsNull()) {
    throw SceneError(source + ": world.collision_objects has no value; " + kEmptyWorld);
  }
  if (!objects.IsSequence()) throw SceneError(source + ": world.collision_objects must be a list");
  if (objects.size() > kMaxSceneObjects) {
    throw SceneError(source + " has " + std::to_string(objects.size()) +
                     " collision objects, more than the " + std::to_string(kMaxSceneObjects) +
                     " a scene may have");
  }
  if (const YamlNode octomap = world["octomap"]) {
    const YamlNode data = octomap.IsMap() && octomap["octomap"] && octomap["octomap"].IsMap()
                              ? octomap["octomap"]["data"]
                              : YamlNode();
    refuseNonEmpty(data, source + ": world.octomap.octomap.data", "octomaps are not supported");
  }
  if (const YamlNode state = root["robot_state"]; state && state.IsMap()) {
    refuseNonEmpty(state["attached_collision_objects"],
                   source + ": robot_state.attached_collision_objects",
                   "objects attached to the robot are not supported (the checker would not "
                   "move them with the robot)");
  }
  PrimitiveList list(out);
  for (std::size_t i = 0; i < objects.size(); ++i) addObject(objects[i], i, source, list);
  if (const std::size_t dropped = list.dropped()) {
    out.notes.push_back(source + ": " + std::to_string(dropped) + " of its " +
                        std::to_string(out.primitives.size() + dropped) +
                        " primitives repeat an earlier one exactly (type, size, pose and "
                        "frame) and are dropped: they change no check");
  }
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
