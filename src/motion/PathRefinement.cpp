// Null-space refinement of a path (the paper's motion-performance module): each interior state of
// the interpolated path moves along (I - J^+ J) grad sigma_min of every arm, by a random step; a
// move is kept only if it stays valid and does not lower the state's sigma_min.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/Robot.h"

namespace jitstar {

namespace {

/** grad of sigma_min of one arm over its joints (central differences). */
Eigen::VectorXd sigmaGradient(const RobotModel& model, std::size_t arm, const Eigen::VectorXd& q,
                              const std::vector<std::size_t>& joints, double h) {
  Eigen::VectorXd grad(static_cast<Eigen::Index>(joints.size()));
  Eigen::VectorXd x = q;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const auto j = static_cast<Eigen::Index>(joints[k]);
    x[j] = q[j] + h;
    const double up = model.sigmaMin(arm, x);
    x[j] = q[j] - h;
    const double down = model.sigmaMin(arm, x);
    x[j] = q[j];
    grad[static_cast<Eigen::Index>(k)] = (up - down) / (2.0 * h);
  }
  return grad;
}

/** (I - J^+ J) v for one arm's Jacobian. */
Eigen::VectorXd nullSpaceProjection(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J,
                                    const Eigen::VectorXd& v) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(J),
                                              Eigen::ComputeThinU | Eigen::ComputeThinV);
  // J^+ J v = V_r V_r^T v over the singular vectors of non-negligible singular values.
  const Eigen::VectorXd& s = svd.singularValues();
  const double cutoff = 1e-10 * std::max(1.0, s.size() > 0 ? s[0] : 0.0);
  Eigen::Index rank = 0;
  while (rank < s.size() && s[rank] > cutoff) ++rank;
  const Eigen::MatrixXd Vr = svd.matrixV().leftCols(rank);
  return v - Vr * (Vr.transpose() * v);
}

void requirePath(const RobotModel& model, const std::vector<Eigen::VectorXd>& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != static_cast<Eigen::Index>(model.dof()) || !path[i].allFinite())
      throw std::invalid_argument("path refinement: waypoint " + std::to_string(i) +
                                  " is not a finite configuration of " +
                                  std::to_string(model.dof()) + " joints");
  }
}

}  // namespace

double pathLength(const std::vector<Eigen::VectorXd>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

std::vector<Eigen::VectorXd> interpolatePath(const std::vector<Eigen::VectorXd>& path,
                                             double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("path interpolation: resolution must be positive");
  std::vector<Eigen::VectorXd> dense;
  if (path.empty()) return dense;
  dense.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double length = (path[i] - path[i - 1]).norm();
    const double pieces = std::max(1.0, std::ceil(length / resolution));
    const auto n = static_cast<unsigned long>(pieces);
    for (unsigned long k = 1; k < n; ++k)
      dense.push_back(path[i - 1] + (static_cast<double>(k) / pieces) * (path[i] - path[i - 1]));
    dense.push_back(path[i]);
  }
  return dense;
}

std::vector<double> minSigmaMinPerArm(const RobotModel& model,
                                      const std::vector<Eigen::VectorXd>& path, double resolution) {
  requirePath(model, path);
  std::vector<double> best(model.numArms(), std::numeric_limits<double>::infinity());
  for (const auto& q : interpolatePath(path, resolution)) {
    for (std::size_t a = 0; a < model.numArms(); ++a)
      best[a] = std::min(best[a], model.sigmaMin(a, q));
  }
  return best;
}

double minSigmaMinAlongPath(const RobotModel& model, const std::vector<Eigen::VectorXd>& path,
                            double resolution) {
  const auto perArm = minSigmaMinPerArm(model, path, resolution);
  return perArm.empty() ? std::numeric_limits<double>::infinity()
                        : *std::min_element(perArm.begin(), perArm.end());
}

PathRefinementResult refinePath(const RobotModel& model, const std::vector<Eigen::VectorXd>& path,
                                const ConfigurationValidityFn& valid,
                                const MotionValidityFn& motionValid,
                                const PathRefinementOptions& options) {
  requirePath(model, path);
  if (!(options.baseStep > 0.0) || !(options.gradientStep > 0.0) || !(options.stepStddev >= 0.0))
    throw std::invalid_argument("path refinement: steps must be positive");
  PathRefinementResult result;
  result.path = interpolatePath(path, options.resolution);
  if (!options.enabled) return result;
  auto& states = result.path;
  if (motionValid) {
    for (std::size_t k = 1; k < states.size(); ++k) {
      const bool stopped = options.stop && options.stop();
      if (stopped || !motionValid(states[k - 1], states[k])) {
        // Unchecked or invalid: the given path, which the caller has checked.
        result.path = path;
        result.keptOriginal = !stopped;
        return result;
      }
    }
  }
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> stepScale(options.stepMean, options.stepStddev);
  std::vector<std::vector<std::size_t>> joints;
  for (std::size_t arm = 0; arm < model.numArms(); ++arm) joints.push_back(model.armJoints(arm));
  const double ceiling = options.belowEnds ? std::min(minSigmaMin(model, states.front()),
                                                      minSigmaMin(model, states.back()))
                                           : std::numeric_limits<double>::infinity();
  for (unsigned int pass = 0; pass < options.passes; ++pass) {
    // One step scale per pass: neighbouring states move coherently (their null-space
    // directions are close), so the path shifts instead of turning into a zigzag.
    const double scale = stepScale(rng);
    if (!(scale > 0.0)) continue;
    for (std::size_t k = 1; k + 1 < states.size(); ++k) {
      if (options.stop && options.stop()) return result;
      const Eigen::VectorXd& x = states[k];
      const double here = minSigmaMin(model, x);
      if (!(here < ceiling)) continue;
      Eigen::VectorXd direction = Eigen::VectorXd::Zero(x.size());
      for (std::size_t arm = 0; arm < model.numArms(); ++arm) {
        const Eigen::VectorXd g = sigmaGradient(model, arm, x, joints[arm], options.gradientStep);
        const Eigen::VectorXd d = nullSpaceProjection(model.jacobian(arm, x), g);
        for (std::size_t i = 0; i < joints[arm].size(); ++i)
          direction[static_cast<Eigen::Index>(joints[arm][i])] += d[static_cast<Eigen::Index>(i)];
      }
      const double norm = direction.norm();
      if (!(norm > 1e-12)) continue;
      const Eigen::VectorXd candidate = x + (scale * options.baseStep / norm) * direction;
      const bool keep = model.withinLimits(candidate) && minSigmaMin(model, candidate) >= here &&
                        (!valid || valid(candidate)) &&
                        (!motionValid || (motionValid(states[k - 1], candidate) &&
                                          motionValid(candidate, states[k + 1])));
      if (keep) {
        states[k] = candidate;
        ++result.moved;
      } else {
        ++result.rejected;
      }
    }
  }
  return result;
}

PathRefinementResult refineRobotPath(const CollisionChecker& checker,
                                     const std::vector<std::vector<double>>& path,
                                     double resolution, const PathRefinementOptions& options) {
  MotionCheck check;
  check.mode = MotionCheckMode::Resolution;
  check.resolution = resolution;
  return refineRobotPath(checker, path, check, options);
}

PathRefinementResult refineRobotPath(const CollisionChecker& checker,
                                     const std::vector<std::vector<double>>& path,
                                     const MotionCheck& motionCheck,
                                     const PathRefinementOptions& options) {
  if (!(motionCheck.resolution > 0.0)) {
    throw std::invalid_argument("refineRobotPath: resolution must be > 0");
  }
  const RobotModel& robot = checker.robot();
  std::vector<Eigen::VectorXd> q;
  q.reserve(path.size());
  for (const auto& p : path) {
    if (p.size() != robot.dof()) throw std::invalid_argument("refineRobotPath: wrong dimension");
    q.emplace_back(
        Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size())));
  }
  const auto valid = [&checker](const Eigen::VectorXd& x) { return checker.isValid(x); };
  const auto motionValid = [&checker, &motionCheck](const Eigen::VectorXd& a,
                                                    const Eigen::VectorXd& b) {
    return checker.isValid(a) && robotMotionValid(checker, motionCheck, a.data(), b.data());
  };
  return refinePath(robot, q, valid, motionValid, options);
}

}  // namespace jitstar
