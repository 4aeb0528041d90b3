#include "jitstar/ManipulabilityObjective.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jitstar {

ManipulabilityObjective::ManipulabilityObjective(const ompl::base::SpaceInformationPtr& si,
                                                 PenaltyFn penalty, double weight,
                                                 double resolution)
    : ompl::base::OptimizationObjective(si),
      penalty_(std::move(penalty)),
      weight_(weight),
      resolution_(resolution) {
  if (!penalty_) throw std::invalid_argument("manipulability objective: no penalty function");
  if (!(weight >= 0.0) || !std::isfinite(weight))
    throw std::invalid_argument("manipulability objective: weight must be >= 0 and finite");
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("manipulability objective: resolution must be positive");
  description_ = "Path length + weight * integral of D_tanh";
  setCostToGoHeuristic(&ompl::base::goalRegionCostToGo);
}

ompl::base::Cost ManipulabilityObjective::stateCost(const ompl::base::State* s) const {
  return ompl::base::Cost(1.0 + weight_ * penalty_(s));
}

double ManipulabilityObjective::penaltyIntegral(const ompl::base::State* s1,
                                                const ompl::base::State* s2) const {
  const double length = si_->distance(s1, s2);
  if (!(length > 0.0) || weight_ == 0.0) return 0.0;
  const double pieces = std::max(1.0, std::ceil(length / resolution_));
  const auto n = static_cast<unsigned long>(pieces);
  double sum = 0.5 * (penalty_(s1) + penalty_(s2));
  if (n > 1) {
    ompl::base::State* x = si_->allocState();
    for (unsigned long i = 1; i < n; ++i) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / pieces, x);
      sum += penalty_(x);
    }
    si_->freeState(x);
  }
  return weight_ * sum * length / pieces;
}

ompl::base::Cost ManipulabilityObjective::motionCost(const ompl::base::State* s1,
                                                     const ompl::base::State* s2) const {
  return ompl::base::Cost(si_->distance(s1, s2) + penaltyIntegral(s1, s2));
}

ompl::base::Cost ManipulabilityObjective::motionCostHeuristic(const ompl::base::State* s1,
                                                              const ompl::base::State* s2) const {
  return ompl::base::Cost(si_->distance(s1, s2));
}

}  // namespace jitstar
