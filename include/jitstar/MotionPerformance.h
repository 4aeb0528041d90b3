// The motion-performance module of JIT* (paper section "Motion performance module"):
// manipulability (the smallest singular value sigma_min of each arm's Jacobian) as a
// key penalty D_tanh and as an optimisation objective, null-space optimisation of the
// goal configuration, and null-space refinement of the final path. The self-collision
// danger field that biases sampling is in DangerField.h.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "jitstar/DangerField.h"

namespace ompl::base {
class State;
class StateSpace;
}  // namespace ompl::base

namespace jitstar {

class RobotModel;
class CollisionChecker;
struct MotionCheck;
class JITstar;

/** How D_tanh of several arms combines into one penalty. */
enum class ArmAggregate { Sum, Max };

/** Parameters of D_tanh = tanh(eta / (sigma_min + eps)) / (sigma_min + eps). */
struct ManipulabilityParams {
  double eta{0.1};   ///< > 0: the sigma_min below which D_tanh saturates to 1 / (sigma + eps)
  double eps{0.01};  ///< > 0: bounds D_tanh by 1 / eps at a singularity
  ArmAggregate aggregate{ArmAggregate::Sum};
  /** Throws std::invalid_argument naming a non-positive or non-finite field. */
  void validate() const;
};

/** D_tanh of one sigma_min (paper Eq. 3). Finite for every sigma >= 0 with eps > 0. */
double manipulabilityPenalty(double sigmaMin, double eta, double eps);
/** D_tanh of a configuration: over the arms, summed or the largest. */
double manipulabilityPenalty(const RobotModel& model, const Eigen::VectorXd& q,
                             const ManipulabilityParams& params);
/** Smallest sigma_min over the arms at q. */
double minSigmaMin(const RobotModel& model, const Eigen::VectorXd& q);

/** A state penalty for JITstar::setStatePenalty (D_tanh of the state). The space must
 *  have model.dof() real coordinates (copyToReals order = q). */
std::function<double(const ompl::base::State*)> makeManipulabilityPenalty(
    std::shared_ptr<const RobotModel> model, std::shared_ptr<const ompl::base::StateSpace> space,
    const ManipulabilityParams& params = {});

/** Validity of a configuration (collision-free, within limits) and of a straight motion. */
using ConfigurationValidityFn = std::function<bool(const Eigen::VectorXd&)>;
using MotionValidityFn = std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)>;

/** Null-space goal optimisation (the paper's motion-performance module). */
struct GoalOptimisationOptions {
  bool enabled{true};
  /** Optimise an arm only when its sigma_min <= this (the paper's epsilon); always when
   *  alwaysOptimise is set. */
  double sigmaThreshold{0.05};
  bool alwaysOptimise{false};
  unsigned int perturbations{32};  ///< I: candidates per round
  unsigned int rounds{2};          ///< later rounds perturb around the best so far
  double perturbationScale{0.4};   ///< standard deviation (rad) of each null-space coefficient
  /** A null-space direction: singular value <= this (besides the rank deficiency). */
  double nullSingularValue{1e-3};
  unsigned int ikIterations{100};  ///< damped least-squares Newton steps per candidate
  double ikTolerance{1e-9};        ///< m and rad: a candidate must re-project this well
  std::uint32_t seed{1};
};

struct GoalOptimisationResult {
  Eigen::VectorXd q;                ///< the optimised goal (the input if nothing better was found)
  double sigmaBefore{0.0};          ///< min sigma_min over the arms, input goal
  double sigmaAfter{0.0};           ///< same, result (never below sigmaBefore)
  unsigned int candidates{0};       ///< perturbations tried
  unsigned int validCandidates{0};  ///< re-projected, within limits and valid
};

/** Keeps each arm's end-effector pose and raises min sigma_min over the arms where a
 *  null-space perturbation, re-projected onto the same poses, is valid. Arms must not
 *  share joints. Throws std::invalid_argument for a q of the wrong size or non-finite. */
GoalOptimisationResult optimiseGoal(const RobotModel& model, const Eigen::VectorXd& goal,
                                    const ConfigurationValidityFn& valid,
                                    const GoalOptimisationOptions& options = {});

/** Damped least-squares (Levenberg-Marquardt) IK onto the arms' target poses, changing
 *  only the arms' joints; returns false if it did not converge to the tolerance. With
 *  clampToLimits every step is clamped to the joint limits (a projected step: arms with
 *  tight limits such as Baxter's leave them from most starting points otherwise). */
bool projectToPoses(const RobotModel& model, const std::vector<std::size_t>& arms,
                    const std::vector<Eigen::Isometry3d>& targets, Eigen::VectorXd& q,
                    unsigned int iterations, double tolerance, bool clampToLimits = false);

/** Null-space path refinement (the paper's motion-performance module). */
struct PathRefinementOptions {
  bool enabled{true};
  double resolution{0.05};  ///< rad: the path is interpolated so that steps are at most this
  double baseStep{0.05};    ///< rad: step along the normalised null-space gradient ...
  double stepMean{0.5};     ///< ... times a draw from N(mean, stddev^2) (paper: 0.5, 0.4)
  double stepStddev{0.4};
  unsigned int passes{3};  ///< sweeps over the interior states
  /** Move only states whose min sigma_min over the arms is below the smaller of the
   *  start's and the goal's (beyond the paper, which moves every interior state): the
   *  path's minimum cannot rise above its fixed ends', and moving a state that is better
   *  conditioned than they are only lengthens the path. */
  bool belowEnds{true};
  double gradientStep{1e-6};  ///< central finite differences of sigma_min
  std::uint32_t seed{1};
  /** Checked before each state: refinement ends early (keeping what it did) once this
   *  returns true, e.g. at a time budget. Optional. */
  std::function<bool()> stop;
};

struct PathRefinementResult {
  std::vector<Eigen::VectorXd> path;  ///< interpolated and refined; same start and goal
  unsigned int moved{0};              ///< accepted state changes
  unsigned int rejected{0};           ///< changes undone (invalid or lower sigma_min)
  /** The interpolated path failed a motion check before any change (its new states lie
   *  on the given segments, but their checks fall between the points at which the
   *  segments were checked and can touch a thin obstacle): the path is returned as given. */
  bool keptOriginal{false};
};

/** Interpolates the path and moves interior states along (I - J^+ J) grad sigma_min;
 *  a change is kept only if the state and both adjacent motions are valid and the
 *  state's min sigma_min over the arms does not drop. With motionValid, every motion of
 *  the interpolated path is checked first (see keptOriginal), so the result passes
 *  motionValid on every segment. */
PathRefinementResult refinePath(const RobotModel& model, const std::vector<Eigen::VectorXd>& path,
                                const ConfigurationValidityFn& valid,
                                const MotionValidityFn& motionValid,
                                const PathRefinementOptions& options = {});

/** Null-space refinement (refinePath) of a robot path under a problem's checker: a
 *  refined state must be collision-free and within the limits, and the motions to its
 *  neighbours pass the motion check (robotMotionValid, OmplCheckers.h: certified, or free
 *  at every segmentSteps point of the resolution), as validateRobotPath checks them.
 *  Start and goal are kept. */
PathRefinementResult refineRobotPath(const CollisionChecker& checker,
                                     const std::vector<std::vector<double>>& path,
                                     const MotionCheck& motionCheck,
                                     const PathRefinementOptions& options = {});
/** The same in resolution mode at that resolution. */
PathRefinementResult refineRobotPath(const CollisionChecker& checker,
                                     const std::vector<std::vector<double>>& path,
                                     double resolution, const PathRefinementOptions& options = {});

/** The path with extra states so that no step is longer than resolution (L2, rad). */
std::vector<Eigen::VectorXd> interpolatePath(const std::vector<Eigen::VectorXd>& path,
                                             double resolution);
/** Per arm, the smallest sigma_min over the path interpolated at resolution. */
std::vector<double> minSigmaMinPerArm(const RobotModel& model,
                                      const std::vector<Eigen::VectorXd>& path,
                                      double resolution = 0.05);
/** min over the arms and over the path interpolated at resolution of sigma_min. */
double minSigmaMinAlongPath(const RobotModel& model, const std::vector<Eigen::VectorXd>& path,
                            double resolution = 0.05);
/** Euclidean joint-space length. */
double pathLength(const std::vector<Eigen::VectorXd>& path);

/** Everything a robot planning run switches on for motion performance. */
struct MotionPerformanceOptions {
  bool enabled{true};
  double alpha{0.9};  ///< JIT*'s key mixing with D_tanh when enabled
  ManipulabilityParams manipulability;
  bool useDangerField{true};
  DangerFieldParams dangerField;
  GoalOptimisationOptions goal;
  PathRefinementOptions refinement;
};

/** Configures JIT* for a robot: alpha, the D_tanh state penalty (built here with
 *  options.manipulability's eta, eps and aggregate) and, if useDangerField, the
 *  danger-field sample filter. With options.enabled false: alpha = 1, no penalty and no
 *  filter (plain JIT*). The planner's state space must have model->dof() real
 *  coordinates (std::invalid_argument otherwise). The planner uses them from its next
 *  problem on (the next solve after setup() or clear()). */
void applyMotionPerformance(JITstar& planner, std::shared_ptr<const RobotModel> model,
                            const MotionPerformanceOptions& options);

}  // namespace jitstar
