// Robots in scenes: MoveIt PlanningScene / MotionPlanRequest YAML, the sphere-based
// collision checker (scene and self), OMPL validity checking and motion validation at a
// joint-space resolution, the OMPL problem of a request, and path re-validation.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"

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
};

/** Loads world.collision_objects of a moveit_msgs/PlanningScene YAML file. Each object
 *  has primitives[] and primitive_poses[] (position, orientation x y z w) and may have an
 *  object `pose` that the primitive poses are relative to. Quaternions must have unit
 *  norm within 1e-3 (then normalised). Throws SceneError naming the object at fault.
 *  Nothing that would change the world is ignored: an empty world must be written as
 *  `world: {collision_objects: []}` (an empty file, a missing or misspelled `world` or
 *  `collision_objects` key, or one without a value is an error naming the key); an
 *  object `operation` other than ADD, `robot_state.attached_collision_objects`, meshes,
 *  planes and octomaps are refused. The file is read with readInputFile's limits
 *  (kMaxInputFileBytes, regular files only). */
Scene loadScene(const std::string& path);
Scene sceneFromYaml(const std::string& text, const std::string& source = "scene");

/** A moveit_msgs/MotionPlanRequest: start joint state and one joint-space goal. Parts the
 *  planner cannot honour are refused, not ignored: pose goals (position_constraints,
 *  orientation_constraints), visibility constraints, path and trajectory constraints,
 *  start_state.attached_collision_objects, and a start multi_dof_joint_state transform
 *  other than the identity (the base is fixed at the world origin). */
struct MotionRequest {
  std::vector<std::pair<std::string, double>> start;  ///< start_state.joint_state
  std::vector<std::pair<std::string, double>> goal;   ///< goal_constraints[0].joint_constraints
};
MotionRequest loadRequest(const std::string& path);
MotionRequest requestFromYaml(const std::string& text, const std::string& source = "request");

/** Start and goal in the robot's coordinates. Every state coordinate must be given by
 *  both start and goal; names the robot does not know are an error; start values of
 *  joints that are no state coordinates (fingers, head) set the robot's fixed values when
 *  movable in the model and are ignored when fixed. Such joints do not move during the
 *  plan, so a goal value for one must equal its start value (or, when the start does not
 *  name it, the model's value): anything else is an error. Throws SceneError. */
struct RobotQuery {
  Eigen::VectorXd start, goal;
};
RobotQuery resolveRequest(RobotModel& robot, const MotionRequest& request);

/** Sphere-based collision checking of a robot against a scene and itself.
 *  A robot sphere collides with a primitive when their distance is <= 0 (touching counts
 *  as collision); two robot spheres when |c1 - c2| <= r1 + r2. Self checks cover link
 *  pairs that are not disabled (adjacent, rigidly joined or SRDF pairs). Thread-safe. */
class CollisionChecker {
 public:
  CollisionChecker(const RobotModel& robot, const Scene& scene);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  const RobotModel& robot() const;
  /** Scene or self collision of state q (robot().dof() values). */
  bool inCollision(const double* q) const;
  bool inCollision(const Eigen::VectorXd& q) const;
  /** True when any of `count` states (count * robot().dof() values, state after state)
   *  is in collision: inCollision of each, checked laneWidth() states at a time in SIMD
   *  lanes, in the given order, stopping at the first group with a contact. */
  bool anyInCollision(const double* states, std::size_t count) const;
  /** The states anyInCollision checks together. */
  static std::size_t laneWidth();
  bool sceneCollision(const Eigen::VectorXd& q) const;
  bool selfCollision(const Eigen::VectorXd& q) const;
  /** Within joint limits (and finite) and collision-free. */
  bool isValid(const double* q) const;
  bool isValid(const Eigen::VectorXd& q) const;
  /** A description of the first contact found ("panda_link5 and object 'shelf'"), or an
   *  empty string when q is collision-free. For messages; slower than inCollision. */
  std::string describeCollision(const Eigen::VectorXd& q) const;
  /** Number of link pairs the self check covers. */
  std::size_t selfPairCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/** OMPL state validity: joint limits and collision. */
class RobotValidityChecker : public ompl::base::StateValidityChecker {
 public:
  RobotValidityChecker(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const CollisionChecker> checker);
  bool isValid(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const CollisionChecker> checker_;
};

/** How RobotMotionValidator orders and batches the points of a segment. Both check the
 *  same points with the same verdicts. */
enum class MotionCheckOrder {
  /** One state at a time: q2, then the interior points coarse to fine (midpoints). */
  Scalar,
  /** CollisionChecker::laneWidth() states at a time in SIMD lanes, as a rake: the segment
   *  cut into one block per lane, first the block ends (evenly spaced, q2 among them),
   *  then each block refined coarse to fine, all blocks together. Not the default: with
   *  the library's SSE2 baseline it measures slower than Scalar (see
   *  docs/results/manipulation.md, "SIMD-lane motion validation"). */
  Rake,
};

/** OMPL motion validation of straight joint-space segments: ceil(|q2 - q1| / resolution)
 *  steps (like OMPL's discretisation); q2 and the interior points are checked coarse to
 *  fine, q1 is assumed valid (as in OMPL's DiscreteMotionValidator). The motion counters
 *  are incremented atomically (the validator may be shared by threads). */
class RobotMotionValidator : public ompl::base::MotionValidator {
 public:
  RobotMotionValidator(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const CollisionChecker> checker, double resolution,
                       MotionCheckOrder order = MotionCheckOrder::Scalar);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;
  double resolution() const { return resolution_; }
  MotionCheckOrder order() const { return order_; }

 private:
  bool checkScalar(const double* a, const double* b, std::size_t steps) const;
  bool checkRake(const double* a, const double* b, std::size_t steps) const;
  void count(bool valid) const;

  std::shared_ptr<const CollisionChecker> checker_;
  double resolution_;
  MotionCheckOrder order_;
};

/** Steps of a straight segment at a joint-space resolution: max(1, ceil(dist / res)). */
std::size_t segmentSteps(double distance, double resolution);

/** The OMPL problem of a robot in a scene: RealVectorStateSpace bounded by the joint
 *  limits, validity checker, motion validator and the space's checking resolution set to
 *  `resolution` radians, start and goal, path-length objective. Throws SceneError when
 *  start or goal are outside the limits or in collision (naming the contact), or when a
 *  scene object is in a frame that is not the robot's world frame (requireWorldFrame). */
struct RobotProblem {
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  std::shared_ptr<const CollisionChecker> checker;
  RobotQuery query;
  double resolution{0.0};
};
/** Throws SceneError naming the object and frame when a primitive's frame is neither
 *  empty nor one of robot.worldFrames(): objects in other frames (a link of the robot, a
 *  camera) would need transforms the scene does not carry. */
void requireWorldFrame(const RobotModel& robot, const Scene& scene);
constexpr double kDefaultJointResolution = 0.03;  ///< radians (L2 in joint space)
RobotProblem makeRobotProblem(const RobotModel& robot, const Scene& scene, const RobotQuery& query,
                              double resolution = kDefaultJointResolution);

/** Independent re-validation of a robot path (no OMPL motion validator involved). */
struct RobotPathCheck {
  bool valid{false};
  std::string reason;  ///< empty when valid
  double length{0.0};  ///< joint-space L2 length
};
/** Checks the path starts at the start and ends at the goal (within tol), every waypoint
 *  is within the joint limits, and every segment is collision-free at the resolution
 *  (all segmentSteps points, both ends included). */
RobotPathCheck validateRobotPath(const CollisionChecker& checker, const RobotQuery& query,
                                 const std::vector<std::vector<double>>& path, double resolution,
                                 double tol = 1e-9);

/** Null-space refinement (refinePath, MotionPerformance.h) of a robot path under a
 *  problem's checker: a refined state must be collision-free and within the limits, and
 *  the motions to its neighbours collision-free at every segmentSteps point of the
 *  resolution, as validateRobotPath checks them. Start and goal are kept. */
PathRefinementResult refineRobotPath(const CollisionChecker& checker,
                                     const std::vector<std::vector<double>>& path,
                                     double resolution, const PathRefinementOptions& options = {});

}  // namespace jitstar
