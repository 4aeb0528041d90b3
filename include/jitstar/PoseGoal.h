// Pose goals: end-effector targets in MoveIt's form (a SPHERE position region and an
// orientation with per-axis tolerances, in the robot's base frame), and the OMPL goal
// region of the configurations that reach them. The region's samples are IK solutions
// improved by the null-space goal optimisation (x*_goal) before a planner sees them.
#pragma once

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"

namespace jitstar {

/** How an orientation error is split into the three axis errors that the tolerances
 *  bound (moveit_msgs/OrientationConstraint.parameterization). */
enum class OrientationParameterization {
  XyzEulerAngles =
      0,  ///< MoveIt's default: XYZ Euler angles of R_target^T R, each folded to [0, pi/2]
  RotationVector = 1  ///< the rotation vector of R_target^T R
};

/** One arm's end-effector target. */
struct PoseTarget {
  std::string link;  ///< the arm's tip link (or a link rigidly fixed to it)
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< m, base frame
  double positionTolerance{1e-3};                     ///< m: radius of the sphere region
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};         ///< unit, base frame
  Eigen::Vector3d orientationTolerance{Eigen::Vector3d::Constant(1e-3)};  ///< rad, x y z
  OrientationParameterization parameterization{OrientationParameterization::XyzEulerAngles};
  std::string frame;  ///< header.frame_id as given (empty: the robot's base frame)
};

/** How far a configuration's end effector is from a target. */
struct PoseError {
  double position{0.0};                           ///< m, distance to the target position
  double orientation{0.0};                        ///< rad, angle of the rotation between the two
  Eigen::Vector3d axes{Eigen::Vector3d::Zero()};  ///< rad, per axis (the parameterization's)
  bool within{false};                             ///< inside every tolerance
};

/** Resolves each target's link to an arm of the model: the arm whose tip is the link, or
 *  whose tip the link is rigidly fixed to (a chain of fixed joints either way). Returns
 *  the arm of each target, in the targets' order. Throws std::invalid_argument naming the
 *  link for an unknown link, a link on no arm's tip, two targets on one arm, a tolerance
 *  that is not positive and finite, or a non-finite position or quaternion (or one
 *  whose norm is not 1 within 1e-3; it is normalised). */
std::vector<std::size_t> resolvePoseTargets(const RobotModel& model,
                                            std::vector<PoseTarget>& targets);

/** The error of configuration q against the target on `arm` (targets resolved). */
PoseError poseError(const RobotModel& model, std::size_t arm, const PoseTarget& target,
                    const Eigen::VectorXd& q);

struct PoseGoalOptions {
  static GoalOptimisationOptions makeOptimisation() {
    GoalOptimisationOptions o;
    o.alwaysOptimise = true;
    return o;
  }
  unsigned int ikAttempts{50};     ///< random starting configurations per sample
  unsigned int ikIterations{200};  ///< damped least-squares steps per attempt
  double ikTolerance{1e-7};        ///< m and rad: how well a sample reaches the target pose
  /** x*_goal on every sample (enabled, alwaysOptimise by default: a sampled goal has no
   *  user's choice to keep). */
  GoalOptimisationOptions optimisation{makeOptimisation()};
  /** Samples whose smallest sigma_min over the arms is below this are not used. */
  double minSigma{0.0};
  /** Per arm (the model's arm order; empty: none): samples whose sigma_min on an arm is
   *  below that arm's value are not used. */
  std::vector<double> minArmSigma;
  unsigned int maxSamples{100};  ///< maxSampleCount() of the region
  std::uint32_t seed{1};
};

/** The configurations whose end effectors are within every target's tolerances.
 *  sampleGoal solves IK from seeds (the given ones first, then random configurations
 *  within the limits) towards the targets' centres (the first attempt for the first
 *  sample) or towards poses drawn within the tolerances (position uniform in the
 *  sphere, per-axis angles uniform within 0.9 of each tolerance); a seed already within
 *  the tolerances needs no IK. It keeps valid solutions (within limits, `valid`) with
 *  sigma_min at least options.minSigma, and improves each by x*_goal. The first sample
 *  is found in the constructor, which throws std::runtime_error ("unreachable", with
 *  how many IK solutions collided) when no attempt succeeds; later failures repeat an
 *  earlier sample. distanceGoal is the sum over the arms of how far the position and the
 *  axis errors exceed their tolerances (0 inside). Samples are deterministic for a
 *  seed. */
class PoseGoalRegion : public ompl::base::GoalSampleableRegion {
 public:
  PoseGoalRegion(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const RobotModel> model,
                 std::vector<PoseTarget> targets, ConfigurationValidityFn valid,
                 PoseGoalOptions options = {}, std::vector<Eigen::VectorXd> seeds = {});

  double distanceGoal(const ompl::base::State* st) const override;
  /** Within every tolerance (distanceGoal 0: OMPL's GoalRegion tests d < threshold). */
  bool isSatisfied(const ompl::base::State* st) const override;
  bool isSatisfied(const ompl::base::State* st, double* distance) const override;
  void sampleGoal(ompl::base::State* st) const override;
  unsigned int maxSampleCount() const override { return options_.maxSamples; }

  /** Starts over: forgets the samples, reseeds, switches x*_goal on or off and finds the
   *  first sample again from the seeds given to the constructor (throws like the
   *  constructor). For a new run on the same region; a region with the same settings
   *  that has handed out no sample is left as it is (the result would be the same). */
  void restart(bool optimise, std::uint32_t seed);
  bool optimises() const;
  const std::vector<PoseTarget>& targets() const { return targets_; }
  const std::vector<std::size_t>& arms() const { return arms_; }
  /** The error of q against each target (arms() order). */
  std::vector<PoseError> errors(const Eigen::VectorXd& q) const;
  /** Samples produced so far (the first one included) and IK attempts that failed. */
  std::size_t samplesFound() const;
  std::size_t failedAttempts() const;

 private:
  bool solve(Eigen::VectorXd& q) const;  ///< one sample, false when every attempt failed
  void findFirst();                      ///< the first sample, or throws "unreachable"
  Eigen::VectorXd configuration(const ompl::base::State* st) const;

  std::shared_ptr<const RobotModel> model_;
  std::vector<PoseTarget> targets_;
  std::vector<std::size_t> arms_;
  std::vector<Eigen::Isometry3d> tipTargets_;  ///< each target as a pose of its arm's tip
  std::vector<Eigen::Isometry3d> tipOffsets_;  ///< each target link's pose in its tip's frame
  ConfigurationValidityFn valid_;
  PoseGoalOptions options_;
  std::vector<Eigen::VectorXd> initialSeeds_;
  mutable std::vector<Eigen::VectorXd> seeds_;
  mutable std::vector<Eigen::VectorXd> found_;
  mutable std::mt19937 rng_;
  mutable std::mt19937 aimRng_;  ///< the poses within the tolerances (apart from the IK starts)
  mutable std::size_t failed_{0};
  mutable std::size_t colliding_{0};  ///< failed attempts whose IK solution collided
  mutable bool sampledFirst_{false};  ///< the constructor's sample was handed out
  mutable std::mutex mutex_;
};

}  // namespace jitstar
