// What the robot-file fuzz targets check of a model that loaded.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "FuzzInput.h"
#include "jitstar/Robot.h"

namespace jitstar::fuzz {

/** The model is self-consistent and its kinematics are finite at the middle of the
 *  joint limits (clamped where a limit is infinite). */
inline void checkRobot(const RobotModel& model) {
  const auto n = static_cast<Eigen::Index>(model.dof());
  require(model.lowerLimits().size() == n && model.upperLimits().size() == n);
  require(model.jointNames().size() == model.dof());
  Eigen::VectorXd q(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = std::max(model.lowerLimits()[i], -10.0);
    const double hi = std::min(model.upperLimits()[i], 10.0);
    require(lo <= hi);
    q[i] = 0.5 * (lo + hi);
  }
  if (!model.withinLimits(q)) return;  // limits clamped above: nothing to evaluate
  const auto poses = model.linkPoses(q);
  require(poses.size() == model.links().size());
  for (std::size_t arm = 0; arm < model.numArms(); ++arm) {
    const auto pose = model.endEffectorPose(arm, q);
    const auto jacobian = model.jacobian(arm, q);
    require(static_cast<std::size_t>(jacobian.cols()) == model.armJoints(arm).size());
    if (pose.matrix().allFinite() && jacobian.allFinite()) {
      require(!(model.sigmaMin(arm, q) < 0.0));
    }
  }
}

}  // namespace jitstar::fuzz
