// Planning in memory: a robot loaded once, a scene built in code (Scene's named objects),
// plans from a start to a joint or pose goal, validity of one or many configurations, the
// planner's motion check, forward kinematics, collision spheres and sigma_min. Plans take
// the path of `jitstar plan` (Plan.h, RobotRun.h) and return the same result; the Python
// module's Robot, Scene and plan(start=, goal=) call these functions.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "jitstar/CollisionChecker.h"
#include "jitstar/DangerField.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/Plan.h"
#include "jitstar/PoseGoal.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar::bench {

/** A robot for plans and checks in memory, loaded once. It keeps the collision checkers
 *  of the scenes it was last used with (by Scene::version: an edited scene gets a new
 *  checker, an unedited one reuses its checker) and its danger-field fit. Copies share
 *  the cache. Thread-safe. */
class PlanningRobot {
 public:
  /** A preset name or a URDF file (with its SRDF), as `jitstar plan --robot` loads them;
   *  group: the SRDF group to plan (RobotModel::selectGroup; empty: the default arms);
   *  fixedJoints: values of joints that are no state coordinates (fingers), as a
   *  request's start sets them. Throws PlanError. */
  static PlanningRobot load(const std::string& robot, const std::string& srdf = "",
                            const std::string& group = "",
                            const std::vector<std::pair<std::string, double>>& fixedJoints = {},
                            bool allowUnspherized = false);
  /** description: what plan results name as the robot ("panda", a URDF file). */
  PlanningRobot(RobotModel model, std::string description);

  const RobotModel& model() const { return *model_; }
  const std::shared_ptr<const RobotModel>& sharedModel() const { return model_; }
  const std::string& description() const { return description_; }
  std::size_t dof() const { return model_->dof(); }

  /** The collision checker of this robot in the scene (built on the first use of this
   *  scene version, then reused). */
  std::shared_ptr<const CollisionChecker> checker(const Scene& scene) const;
  /** The cached checker of a scene version, or null (nothing is built). */
  std::shared_ptr<const CollisionChecker> cachedChecker(std::uint64_t sceneVersion) const;
  /** The checker of `resolved` (this robot as a request resolved it) in the scene: the
   *  cached one when resolved has this robot's joint values, else a new one. */
  std::shared_ptr<const CollisionChecker> checkerFor(const RobotModel& resolved,
                                                     const Scene& scene) const;
  /** fitDangerField of the robot (computed once). */
  DangerFieldFit dangerField() const;
  /** How many checkers this robot (and its copies) built: cache misses. */
  std::size_t checkersBuilt() const;

 private:
  struct Cache;
  std::shared_ptr<const RobotModel> model_;
  std::string description_;
  std::shared_ptr<Cache> cache_;
};

/** Throws PlanError unless q has the robot's dof values, all finite: "what has 6 values,
 *  robot 'panda' has 7 joints (panda_joint1, ...)". */
void checkConfiguration(const RobotModel& robot, const double* q, std::size_t size,
                        const std::string& what);

/** Start and goal of an in-memory plan: a joint goal, or pose targets (one per arm, each
 *  on an arm's tip link or a link fixed to it). */
struct PlanQuery {
  Eigen::VectorXd start;
  Eigen::VectorXd goal;              ///< a joint goal; empty for a pose goal
  std::vector<PoseTarget> poseGoal;  ///< pose targets; empty for a joint goal
};

/** Plans query on the robot in the scene with the options of `jitstar plan` (planner,
 *  time, maxIterations, seed, params, stop rules, resolution, motionCheck,
 *  motionPerformance, goalAsPose, attempts; robot, srdf, scene and request must be
 *  empty): the same checks, pipeline and result JSON as plan() (its "robot" the robot's
 *  description, "scene" and "request" null). The collision checker and the danger-field
 *  fit come from the robot's cache. Bad input (wrong sizes, values that are not finite, a
 *  start or goal in collision, a pose target on a link that is no arm tip) throws
 *  PlanError before anything is planned. Sets OMPL's global seed (unless the seed is 0). */
PlanResult planInMemory(const PlanningRobot& robot, const Scene& scene, const PlanQuery& query,
                        const PlanOptions& options, const PlanHooks& hooks = {});

/** The motion rule of `jitstar plan --motion-check M --resolution R`; throws PlanError
 *  naming the option. */
MotionCheck motionCheckOf(const std::string& mode, double resolution);

/** The planner's own check of the straight motion a -> b: checkMotion of the
 *  RobotMotionValidator that makeRobotProblem gives the planner (a is not checked in
 *  resolution mode, as there). */
bool motionValid(const std::shared_ptr<const CollisionChecker>& checker, const MotionCheck& check,
                 const double* a, const double* b);

/** The world pose of every link at q (links() order). */
std::vector<std::pair<std::string, Eigen::Isometry3d>> forwardKinematics(const RobotModel& robot,
                                                                         const Eigen::VectorXd& q);

/** The collision spheres at q in the world frame: rows (x, y, z, radius), and the index
 *  (links()) of each sphere's link. */
struct WorldSpheres {
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> spheres;
  std::vector<std::size_t> links;
};
WorldSpheres worldSpheres(const RobotModel& robot, const Eigen::VectorXd& q);

/** sigma_min of each arm at q. */
std::vector<double> sigmaMinPerArm(const RobotModel& robot, const Eigen::VectorXd& q);

}  // namespace jitstar::bench
