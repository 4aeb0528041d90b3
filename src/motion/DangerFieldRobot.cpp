// The danger field of a robot model's configurations, and the planner's sample filter.
#include <ompl/base/StateSpace.h>

#include <stdexcept>
#include <string>

#include "jitstar/DangerField.h"
#include "jitstar/Robot.h"

namespace jitstar {

namespace detail {
void requireMatchingSpace(const RobotModel& model, const ompl::base::StateSpace& space,
                          const char* what);
Eigen::VectorXd toConfiguration(const ompl::base::StateSpace& space, const ompl::base::State* s);
}  // namespace detail

std::vector<std::vector<Segment>> armLinks(const RobotModel& model, const Eigen::VectorXd& q,
                                           double minLinkLength) {
  std::vector<std::vector<Segment>> arms;
  arms.reserve(model.numArms());
  for (std::size_t arm = 0; arm < model.numArms(); ++arm)
    arms.push_back(linksFromOrigins(model.armJointOrigins(arm, q), minLinkLength));
  return arms;
}

DangerAssessment assessDanger(const RobotModel& model, const Eigen::VectorXd& q,
                              const DangerFieldParams& params) {
  return assessDanger(armLinks(model, q, params.minLinkLength), params);
}

std::function<bool(const ompl::base::State*)> makeDangerFieldFilter(
    std::shared_ptr<const RobotModel> model, std::shared_ptr<const ompl::base::StateSpace> space,
    const DangerFieldParams& params) {
  if (!model || !space) throw std::invalid_argument("danger field filter: no model or space");
  params.validate();
  detail::requireMatchingSpace(*model, *space, "danger field filter");
  return [model, space, params](const ompl::base::State* s) {
    return assessDanger(*model, detail::toConfiguration(*space, s), params).acceptable;
  };
}

}  // namespace jitstar
