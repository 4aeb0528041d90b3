// A robot's world: the solid primitives of a MoveIt PlanningScene YAML file.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace jitstar {

/** Thrown for malformed or inconsistent scenes and requests; what() names the fault. */
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** A solid primitive in the world frame. */
struct ScenePrimitive {
  enum class Type { Box, Cylinder, Sphere };
  Type type{Type::Box};
  /** Box: full side lengths x, y, z. Cylinder: height (along local z), radius. Sphere:
   *  radius. (MoveIt's `dimensions` order.) */
  std::vector<double> dimensions;
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< centre and orientation
  std::string object;                                     ///< id of its collision object
  /** The object's header.frame_id; empty when not given. The pose is in this frame, which
   *  makeRobotProblem requires to be the robot's world frame (RobotModel::worldFrames). */
  std::string frame;
  /** The pose of its object and its pose in the object's frame (pose = objectPose *
   *  local): what Scene::move moves. Identity both unless the loader or Scene's editing
   *  functions set them. */
  Eigen::Isometry3d objectPose{Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d local{Eigen::Isometry3d::Identity()};
};

/** A new scene version: a process-wide counter, so that two scenes have the same version
 *  only when one is an unedited copy of the other. */
std::uint64_t nextSceneVersion();

/** A pose from a position and a quaternion (x, y, z, w) as the scene loader reads them:
 *  every value finite and the quaternion of unit norm within 1e-3 (then normalised).
 *  Throws SceneError naming `where` ("where.position", "where.orientation"). */
Eigen::Isometry3d scenePose(const Eigen::Vector3d& position, const Eigen::Vector4d& xyzw,
                            const std::string& where);

struct Scene {
  std::vector<ScenePrimitive> primitives;
  std::string source;  ///< the file it came from, for messages ("scene 'x.yaml'")
  /** What loading changed without changing the world (exact duplicates dropped), one
   *  sentence each, for warnings. */
  std::vector<std::string> notes{};
  /** Changed by every edit below (nextSceneVersion): caches of what is built from a scene
   *  (a robot's collision checker) compare it. Code that edits primitives itself calls
   *  touch(). */
  std::uint64_t version{nextSceneVersion()};

  // Named objects, in memory. Names are non-empty and unique (add refuses a name in use;
  // move and remove refuse one that is not); sizes positive and finite, poses as
  // scenePose reads them. Each throws SceneError naming the object and the argument at
  // fault and leaves the scene unchanged.
  /** A box of full side lengths size (x, y, z). */
  void addBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose);
  /** A cylinder along its local z. */
  void addCylinder(const std::string& name, double height, double radius,
                   const Eigen::Isometry3d& pose);
  void addSphere(const std::string& name, double radius, const Eigen::Vector3d& position);
  /** A point cloud: `count` points (x, y, z each, world frame) as spheres of `radius`,
   *  one object (its pose the identity). */
  void addPoints(const std::string& name, const double* xyz, std::size_t count, double radius);
  /** Moves an object: its pose becomes `pose` (every primitive keeps its pose within the
   *  object). */
  void move(const std::string& name, const Eigen::Isometry3d& pose);
  /** The pose of an object (its first primitive's objectPose). */
  Eigen::Isometry3d objectPose(const std::string& name) const;
  void remove(const std::string& name);
  /** The objects' names (non-empty ones), in the order they were added, each once. */
  std::vector<std::string> names() const;
  bool has(const std::string& name) const;
  /** A new version (after editing primitives directly). */
  void touch() { version = nextSceneVersion(); }
};

/** A scene has at most this many collision objects and this many primitives: the
 *  collision checker's setup and memory grow with them (loadScene refuses more). */
constexpr std::size_t kMaxSceneObjects = 100000;
constexpr std::size_t kMaxScenePrimitives = 100000;

/** Loads world.collision_objects of a moveit_msgs/PlanningScene YAML file. Each object
 *  has primitives[] and primitive_poses[] (position, orientation x y z w) and may have an
 *  object `pose` that the primitive poses are relative to. Quaternions must have unit
 *  norm within 1e-3 (then normalised). Throws SceneError naming the object at fault.
 *  Nothing that would change the world is ignored: an empty world must be written as
 *  `world: {collision_objects: []}` (an empty file, a missing or misspelled `world` or
 *  `collision_objects` key, or one without a value is an error naming the key); an
 *  object `operation` other than ADD, `robot_state.attached_collision_objects`, meshes,
 *  planes and octomaps are refused. The file is read with readInputFile's limits
 *  (kMaxInputFileBytes, regular files only); more than kMaxSceneObjects objects or
 *  kMaxScenePrimitives primitives are refused. Primitives that repeat an earlier one
 *  exactly (type, dimensions, pose, frame) are dropped, with a note in Scene::notes. */
Scene loadScene(const std::string& path);
Scene sceneFromYaml(const std::string& text, const std::string& source = "scene");

}  // namespace jitstar
