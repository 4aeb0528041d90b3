// D_tanh and sigma_min of a robot model's configurations, and the planner penalty.
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"
#include "robot/ArmKinematics.h"

namespace jitstar {

double manipulabilityPenalty(const RobotModel& model, const Eigen::VectorXd& q,
                             const ManipulabilityParams& params) {
  double total = 0.0;
  for (std::size_t arm = 0; arm < model.numArms(); ++arm) {
    const double d = manipulabilityPenalty(model.sigmaMin(arm, q), params.eta, params.eps);
    total = params.aggregate == ArmAggregate::Sum ? total + d : std::max(total, d);
  }
  return total;
}

double minSigmaMin(const RobotModel& model, const Eigen::VectorXd& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t arm = 0; arm < model.numArms(); ++arm)
    best = std::min(best, model.sigmaMin(arm, q));
  return best;
}

namespace motion {
void requireMatchingSpace(const RobotModel& model, const ompl::base::StateSpace& space,
                          const char* what) {
  if (space.getDimension() != model.dof())
    throw std::invalid_argument(
        std::string(what) + ": the state space has " + std::to_string(space.getDimension()) +
        " dimensions but the robot has " + std::to_string(model.dof()) + " joints");
}

Eigen::VectorXd toConfiguration(const ompl::base::StateSpace& space, const ompl::base::State* s) {
  if (space.getType() == ompl::base::STATE_SPACE_REAL_VECTOR) {
    const double* values = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    return Eigen::Map<const Eigen::VectorXd>(values, space.getDimension());
  }
  std::vector<double> reals;  // per call: the function may be shared between threads
  space.copyToReals(reals, s);
  return Eigen::Map<const Eigen::VectorXd>(reals.data(), static_cast<Eigen::Index>(reals.size()));
}
}  // namespace motion

std::function<double(const ompl::base::State*)> makeManipulabilityPenalty(
    std::shared_ptr<const RobotModel> model, std::shared_ptr<const ompl::base::StateSpace> space,
    const ManipulabilityParams& params) {
  if (!model || !space) throw std::invalid_argument("manipulability penalty: no model or space");
  params.validate();
  motion::requireMatchingSpace(*model, *space, "manipulability penalty");
  // The planner calls this for vertices its keys need: the arms compiled once
  // (ArmKinematics: no allocation per call), the state's values read in place.
  auto arms = std::make_shared<const std::vector<ArmKinematics>>(ArmKinematics::ofModel(*model));
  const bool realVector = space->getType() == ompl::base::STATE_SPACE_REAL_VECTOR;
  return [space, params, arms, realVector](const ompl::base::State* s) {
    const auto penalty = [&](const double* q) {
      double total = 0.0;
      for (const ArmKinematics& arm : *arms) {
        const double d = manipulabilityPenalty(arm.sigmaMin(q), params.eta, params.eps);
        total = params.aggregate == ArmAggregate::Sum ? total + d : std::max(total, d);
      }
      return total;
    };
    if (realVector) return penalty(s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
    return penalty(motion::toConfiguration(*space, s).data());
  };
}

}  // namespace jitstar
