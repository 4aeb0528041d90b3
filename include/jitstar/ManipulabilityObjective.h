// A manipulability-aware optimisation objective: path length plus a weight times the
// integral of a state penalty (D_tanh of a robot model) along the path.
#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>

#include "jitstar/LengthBoundedObjective.h"

namespace jitstar {

/** cost(path) = length + weight * integral of penalty(x) ds, penalty >= 0.
 *
 *  Discretisation: a motion of length L is split into n = ceil(L / resolution) equal
 *  pieces (at least one) and the integral is the trapezoidal rule over its n + 1 points
 *  (exact for a penalty linear along the motion). Costs add over consecutive motions.
 *  The heuristics use the length part only (motionCostHeuristic = distance, cost-to-go =
 *  distance to the goal region): admissible and consistent for any penalty >= 0, so
 *  informed sampling and pruning stay correct; cost >= length, so JIT* samples the
 *  prolate hyperspheroid (LengthBoundedObjective). */
class ManipulabilityObjective : public ompl::base::OptimizationObjective,
                                public LengthBoundedObjective {
 public:
  using PenaltyFn = std::function<double(const ompl::base::State*)>;

  /** Throws std::invalid_argument for an empty penalty, a weight < 0 or a resolution
   *  <= 0 (or non-finite values). */
  ManipulabilityObjective(const ompl::base::SpaceInformationPtr& si, PenaltyFn penalty,
                          double weight = 1.0, double resolution = 0.05);

  /** The cost density at s: 1 + weight * penalty(s) per unit of length. */
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  /** The length part only: si->distance(s1, s2). */
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;

  double weight() const { return weight_; }
  double resolution() const { return resolution_; }
  /** weight * the trapezoidal integral of the penalty along the motion. */
  double penaltyIntegral(const ompl::base::State* s1, const ompl::base::State* s2) const;

 private:
  PenaltyFn penalty_;
  double weight_;
  double resolution_;
};

}  // namespace jitstar
