// Named objects of a scene in memory: add, move, remove (jitstar/Scene.h).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "jitstar/Scene.h"

namespace jitstar {

namespace {

constexpr double kQuaternionTolerance = 1e-3;

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void requireSize(double v, const std::string& where) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw SceneError(where + " must be a positive finite number (got " + number(v) + ")");
  }
}

void requireFinite(const Eigen::Vector3d& v, const std::string& where) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) {
      throw SceneError(where + " must be finite (got " + number(v[i]) + " at index " +
                       std::to_string(i) + ")");
    }
  }
}

void requireFinite(const Eigen::Isometry3d& pose, const std::string& where) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(pose.matrix()(r, c))) throw SceneError(where + ": the pose is not finite");
    }
  }
}

}  // namespace

std::uint64_t nextSceneVersion() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

Eigen::Isometry3d scenePose(const Eigen::Vector3d& position, const Eigen::Vector4d& q,
                            const std::string& where) {
  requireFinite(position, where + ".position");
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(q[i])) throw SceneError(where + ".orientation is not finite");
  }
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > kQuaternionTolerance) {
    throw SceneError(where + ".orientation is not a unit quaternion (norm " + std::to_string(norm) +
                     ", tolerance 1e-3)");
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  t.translation() = position;
  return t;
}

namespace {

/** Refuses an empty name, a name in use, and a scene that would have too many
 *  primitives. */
void requireNew(const Scene& scene, const std::string& name, const std::string& what,
                std::size_t primitives) {
  if (name.empty()) throw SceneError(what + ": the object's name is empty");
  if (scene.has(name)) {
    throw SceneError(what + " '" + name + "': the scene has an object of that name already");
  }
  if (scene.primitives.size() + primitives > kMaxScenePrimitives) {
    throw SceneError(what + " '" + name + "': the scene would have more than the " +
                     std::to_string(kMaxScenePrimitives) + " primitives a scene may have");
  }
}

ScenePrimitive primitive(ScenePrimitive::Type type, std::vector<double> dimensions,
                         const Eigen::Isometry3d& pose, const std::string& name) {
  ScenePrimitive p;
  p.type = type;
  p.dimensions = std::move(dimensions);
  p.pose = pose;
  p.objectPose = pose;
  p.object = name;
  return p;
}

}  // namespace

bool Scene::has(const std::string& name) const {
  return !name.empty() && std::any_of(primitives.begin(), primitives.end(),
                                      [&](const ScenePrimitive& p) { return p.object == name; });
}

std::vector<std::string> Scene::names() const {
  std::vector<std::string> out;
  for (const ScenePrimitive& p : primitives) {
    if (!p.object.empty() && std::find(out.begin(), out.end(), p.object) == out.end()) {
      out.push_back(p.object);
    }
  }
  return out;
}

void Scene::addBox(const std::string& name, const Eigen::Vector3d& size,
                   const Eigen::Isometry3d& pose) {
  const std::string what = "box";
  requireNew(*this, name, what, 1);
  const char* axes[] = {"size[0]", "size[1]", "size[2]"};
  for (int i = 0; i < 3; ++i) requireSize(size[i], what + " '" + name + "': " + axes[i]);
  requireFinite(pose, what + " '" + name + "'");
  primitives.push_back(
      primitive(ScenePrimitive::Type::Box, {size.x(), size.y(), size.z()}, pose, name));
  touch();
}

void Scene::addCylinder(const std::string& name, double height, double radius,
                        const Eigen::Isometry3d& pose) {
  const std::string what = "cylinder";
  requireNew(*this, name, what, 1);
  requireSize(height, what + " '" + name + "': height");
  requireSize(radius, what + " '" + name + "': radius");
  requireFinite(pose, what + " '" + name + "'");
  primitives.push_back(primitive(ScenePrimitive::Type::Cylinder, {height, radius}, pose, name));
  touch();
}

void Scene::addSphere(const std::string& name, double radius, const Eigen::Vector3d& position) {
  const std::string what = "sphere";
  requireNew(*this, name, what, 1);
  requireSize(radius, what + " '" + name + "': radius");
  requireFinite(position, what + " '" + name + "': position");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  primitives.push_back(primitive(ScenePrimitive::Type::Sphere, {radius}, pose, name));
  touch();
}

void Scene::addPoints(const std::string& name, const double* xyz, std::size_t count,
                      double radius) {
  const std::string what = "points";
  requireNew(*this, name, what, count);
  requireSize(radius, what + " '" + name + "': radius");
  std::vector<ScenePrimitive> added;
  added.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d point(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    requireFinite(point, what + " '" + name + "': point " + std::to_string(i));
    ScenePrimitive p =
        primitive(ScenePrimitive::Type::Sphere, {radius}, Eigen::Isometry3d::Identity(), name);
    p.local.translation() = point;
    p.pose = p.local;
    added.push_back(std::move(p));
  }
  primitives.insert(primitives.end(), std::make_move_iterator(added.begin()),
                    std::make_move_iterator(added.end()));
  touch();
}

namespace {

[[noreturn]] void unknownObject(const Scene& scene, const std::string& what,
                                const std::string& name) {
  std::string list;
  for (const std::string& n : scene.names()) list += (list.empty() ? "'" : ", '") + n + "'";
  throw SceneError(what + ": no object '" + name +
                   "' in the scene (objects: " + (list.empty() ? std::string("none") : list) + ")");
}

}  // namespace

Eigen::Isometry3d Scene::objectPose(const std::string& name) const {
  for (const ScenePrimitive& p : primitives) {
    if (!name.empty() && p.object == name) return p.objectPose;
  }
  unknownObject(*this, "pose", name);
}

void Scene::move(const std::string& name, const Eigen::Isometry3d& pose) {
  if (!has(name)) unknownObject(*this, "move", name);
  requireFinite(pose, "move '" + name + "'");
  for (ScenePrimitive& p : primitives) {
    if (p.object != name) continue;
    p.objectPose = pose;
    p.pose = pose * p.local;
  }
  touch();
}

void Scene::remove(const std::string& name) {
  if (!has(name)) unknownObject(*this, "remove", name);
  primitives.erase(std::remove_if(primitives.begin(), primitives.end(),
                                  [&](const ScenePrimitive& p) { return p.object == name; }),
                   primitives.end());
  touch();
}

}  // namespace jitstar
