// The danger field of a robot model's configurations, and the planner's sample filter.
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "jitstar/CollisionChecker.h"
#include "jitstar/DangerField.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/ArmKinematics.h"

namespace jitstar {

namespace motion {
void requireMatchingSpace(const RobotModel& model, const ompl::base::StateSpace& space,
                          const char* what);
Eigen::VectorXd toConfiguration(const ompl::base::StateSpace& space, const ompl::base::State* s);
}  // namespace motion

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

DangerFieldFit fitDangerField(const RobotModel& model, const DangerFieldParams& params,
                              std::size_t samples, unsigned seed, double maxRejected) {
  params.validate();
  // The Panda calibration's rejection rates of collision-free configurations.
  constexpr double kTargetWithin = 0.035, kTargetBetween = 0.017;
  DangerFieldFit fit;
  fit.params = params;
  const CollisionChecker self(model, Scene{});
  std::mt19937 rng(seed);
  std::vector<double> within, between;  // risks per unit kappa
  Eigen::VectorXd q(static_cast<Eigen::Index>(model.dof()));
  for (std::size_t i = 0; i < samples; ++i) {
    for (Eigen::Index d = 0; d < q.size(); ++d) {
      q[d] = std::uniform_real_distribution<>(model.lowerLimits()[d], model.upperLimits()[d])(rng);
    }
    if (self.selfCollision(q)) continue;
    const auto arms = armLinks(model, q, params.minLinkLength);
    double w = 0.0, b = 0.0;
    for (std::size_t a = 0; a < arms.size(); ++a) {
      w = std::max(w, withinArmRisk(arms[a], 1.0));
      for (std::size_t c = a + 1; c < arms.size(); ++c) {
        b = std::max(b, betweenArmsRisk(arms[a], arms[c], 1.0));
      }
    }
    within.push_back(w);
    between.push_back(b);
  }
  fit.freeSamples = within.size();
  if (within.empty()) return fit;
  const auto rejected = [](const std::vector<double>& risks, double kappa, double lambda) {
    const auto n =
        std::count_if(risks.begin(), risks.end(), [&](double r) { return kappa * r >= lambda; });
    return static_cast<double>(n) / static_cast<double>(risks.size());
  };
  // The kappa that rejects `target`: lambda over the risk quantile at 1 - target.
  const auto kappaFor = [](std::vector<double> risks, double target, double lambda) {
    const auto k = static_cast<std::size_t>(
        std::floor((1.0 - target) * static_cast<double>(risks.size() - 1)));
    std::nth_element(risks.begin(), risks.begin() + static_cast<std::ptrdiff_t>(k), risks.end());
    const double quantile = risks[k];
    return quantile > 0.0 ? lambda / quantile : 0.0;
  };
  // One risk: its rejection rate with `kappa`, and a refit when it is above maxRejected.
  const auto fitOne = [&](const std::vector<double>& risks, double target, double& kappa,
                          double& rejectedFraction, bool& refitted) {
    rejectedFraction = rejected(risks, kappa, fit.params.lambda);
    if (!(rejectedFraction > maxRejected)) return;
    const double k = kappaFor(risks, target, fit.params.lambda);
    if (!(k > 0.0)) return;
    kappa = k;
    refitted = true;
    rejectedFraction = rejected(risks, k, fit.params.lambda);
  };
  fitOne(within, kTargetWithin, fit.params.kappaLinks, fit.rejectedWithin, fit.refittedWithin);
  if (model.numArms() > 1) {
    fitOne(between, kTargetBetween, fit.params.kappaArms, fit.rejectedBetween, fit.refittedBetween);
  }
  return fit;
}

std::function<bool(const ompl::base::State*)> makeDangerFieldFilter(
    std::shared_ptr<const RobotModel> model, std::shared_ptr<const ompl::base::StateSpace> space,
    const DangerFieldParams& params) {
  if (!model || !space) throw std::invalid_argument("danger field filter: no model or space");
  params.validate();
  motion::requireMatchingSpace(*model, *space, "danger field filter");
  // Called for every new collision-free sample: the arms compiled once (ArmKinematics),
  // the state's values read in place, the links in buffers of the calling thread.
  auto arms = std::make_shared<const std::vector<ArmKinematics>>(ArmKinematics::ofModel(*model));
  const bool realVector = space->getType() == ompl::base::STATE_SPACE_REAL_VECTOR;
  return [space, params, arms, realVector](const ompl::base::State* s) {
    thread_local std::vector<std::vector<Segment>> links;
    links.resize(arms->size());
    const auto assess = [&](const double* q) {
      Eigen::Vector3d origins[ArmKinematics::kMaxJoints + 2];
      for (std::size_t a = 0; a < arms->size(); ++a) {
        const ArmKinematics& arm = (*arms)[a];
        arm.jointOrigins(q, origins);
        linksFromOrigins(origins, arm.numJoints() + 2, params.minLinkLength, links[a]);
      }
      return assessDanger(links, params).acceptable;
    };
    if (realVector) return assess(s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
    return assess(motion::toConfiguration(*space, s).data());
  };
}

}  // namespace jitstar
