// Null-space optimisation of the goal configuration (the paper's motion-performance
// module): perturb each arm along the null space of its Jacobian, re-project onto the
// same end-effector pose by damped least squares, keep the valid candidate with the
// largest sigma_min.
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"

namespace jitstar {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/** Position error then rotation error (angle-axis of target * current^-1), world frame. */
Vector6d poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& current) {
  Vector6d e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd rot(target.linear() * current.linear().transpose());
  e.tail<3>() = rot.angle() * rot.axis();
  return e;
}

bool withinTolerance(const Vector6d& e, double tolerance) {
  return e.head<3>().norm() <= tolerance && e.tail<3>().norm() <= tolerance;
}

/** Levenberg-Marquardt on one arm's joints; q is changed in place. */
bool projectArm(const RobotModel& model, std::size_t arm, const Eigen::Isometry3d& target,
                Eigen::VectorXd& q, unsigned int iterations, double tolerance,
                bool clampToLimits = false) {
  const std::vector<std::size_t> joints = model.armJoints(arm);
  const auto n = static_cast<Eigen::Index>(joints.size());
  Vector6d error = poseError(target, model.endEffectorPose(arm, q));
  double damping = 1e-6;  // lambda^2 of (J J^T + lambda^2 I)
  for (unsigned int it = 0; it < iterations && !withinTolerance(error, tolerance); ++it) {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = model.jacobian(arm, q);
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::VectorXd dq = J.transpose() * JJt.ldlt().solve(error);
    Eigen::VectorXd trial = q;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto j = static_cast<Eigen::Index>(joints[i]);
      trial[j] += dq[i];
      if (clampToLimits)
        trial[j] = std::clamp(trial[j], model.lowerLimits()[j], model.upperLimits()[j]);
    }
    const Vector6d trialError = poseError(target, model.endEffectorPose(arm, trial));
    if (trialError.norm() < error.norm()) {
      q = trial;
      error = trialError;
      damping = std::max(1e-12, damping * 0.1);
    } else {
      damping *= 10.0;
      if (damping > 1e6) break;
    }
  }
  return withinTolerance(error, tolerance);
}

void requireConfiguration(const RobotModel& model, const Eigen::VectorXd& q, const char* what) {
  if (q.size() != static_cast<Eigen::Index>(model.dof()))
    throw std::invalid_argument(std::string(what) + ": configuration has " +
                                std::to_string(q.size()) + " values, the robot " +
                                std::to_string(model.dof()) + " joints");
  if (!q.allFinite()) throw std::invalid_argument(std::string(what) + ": configuration not finite");
}

void requireDisjointArms(const RobotModel& model) {
  std::vector<int> owner(model.dof(), -1);
  for (std::size_t arm = 0; arm < model.numArms(); ++arm)
    for (std::size_t j : model.armJoints(arm)) {
      if (owner[j] >= 0)
        throw std::invalid_argument("goal optimisation: arms " + std::to_string(owner[j]) +
                                    " and " + std::to_string(arm) + " share joint " +
                                    model.jointNames()[j]);
      owner[j] = static_cast<int>(arm);
    }
}

/** Right singular vectors of J for zero (rank deficiency) and near-zero singular values. */
Eigen::MatrixXd nullSpaceBasis(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J,
                               double nullSingularValue) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(J), Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::Index n = J.cols();
  Eigen::Index first = s.size();  // singular values are sorted, largest first
  while (first > 0 && s[first - 1] <= nullSingularValue) --first;
  return svd.matrixV().rightCols(n - first);
}

}  // namespace

bool projectToPoses(const RobotModel& model, const std::vector<std::size_t>& arms,
                    const std::vector<Eigen::Isometry3d>& targets, Eigen::VectorXd& q,
                    unsigned int iterations, double tolerance, bool clampToLimits) {
  if (arms.size() != targets.size())
    throw std::invalid_argument("projectToPoses: one target pose per arm");
  requireConfiguration(model, q, "projectToPoses");
  bool converged = true;
  for (std::size_t i = 0; i < arms.size(); ++i)
    converged = projectArm(model, arms[i], targets[i], q, iterations, tolerance, clampToLimits) &&
                converged;
  return converged;
}

GoalOptimisationResult optimiseGoal(const RobotModel& model, const Eigen::VectorXd& goal,
                                    const ConfigurationValidityFn& valid,
                                    const GoalOptimisationOptions& options) {
  requireConfiguration(model, goal, "goal optimisation");
  requireDisjointArms(model);
  GoalOptimisationResult result;
  result.q = goal;
  result.sigmaBefore = minSigmaMin(model, goal);
  result.sigmaAfter = result.sigmaBefore;
  if (!options.enabled) return result;
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> coefficient(0.0, options.perturbationScale);
  for (std::size_t arm = 0; arm < model.numArms(); ++arm) {
    double best = model.sigmaMin(arm, result.q);
    if (!options.alwaysOptimise && best > options.sigmaThreshold) continue;
    const Eigen::Isometry3d target = model.endEffectorPose(arm, goal);
    const std::vector<std::size_t> joints = model.armJoints(arm);
    for (unsigned int round = 0; round < options.rounds; ++round) {
      const Eigen::VectorXd centre = result.q;
      const Eigen::MatrixXd N =
          nullSpaceBasis(model.jacobian(arm, centre), options.nullSingularValue);
      if (N.cols() == 0) break;
      for (unsigned int i = 0; i < options.perturbations; ++i) {
        Eigen::VectorXd lambda(N.cols());
        for (Eigen::Index k = 0; k < lambda.size(); ++k) lambda[k] = coefficient(rng);
        const Eigen::VectorXd dx = N * lambda;
        Eigen::VectorXd candidate = centre;
        for (std::size_t k = 0; k < joints.size(); ++k)
          candidate[static_cast<Eigen::Index>(joints[k])] += dx[static_cast<Eigen::Index>(k)];
        ++result.candidates;
        if (!projectArm(model, arm, target, candidate, options.ikIterations, options.ikTolerance))
          continue;
        if (!model.withinLimits(candidate) || (valid && !valid(candidate))) continue;
        ++result.validCandidates;
        const double sigma = model.sigmaMin(arm, candidate);
        if (sigma > best) {
          best = sigma;
          result.q = candidate;
        }
      }
    }
  }
  result.sigmaAfter = minSigmaMin(model, result.q);
  return result;
}

}  // namespace jitstar
