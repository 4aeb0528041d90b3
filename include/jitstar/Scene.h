// A robot's world: the solid primitives of a MoveIt PlanningScene YAML file.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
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
};

struct Scene {
  std::vector<ScenePrimitive> primitives;
  std::string source;  ///< the file it came from, for messages ("scene 'x.yaml'")
  /** What loading changed without changing the world (exact duplicates dropped), one
   *  sentence each, for warnings. */
  std::vector<std::string> notes{};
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
