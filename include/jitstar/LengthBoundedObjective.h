// A marker for optimisation objectives whose informed set lies in the prolate
// hyperspheroid of the best cost.
#pragma once

namespace jitstar {

/** Marks an optimisation objective whose cost of every motion is at least its length
 *  (the state space's distance): path length plus a non-negative term, as the
 *  manipulability-aware objective. Its informed set then lies inside the prolate
 *  hyperspheroid of the best cost, which JIT* samples directly in R^n. OMPL's
 *  PathLengthOptimizationObjective itself counts as marked; for every other objective
 *  JIT* draws uniform samples and keeps those the objective's admissible heuristic
 *  admits to the informed set. */
class LengthBoundedObjective {
 public:
  virtual ~LengthBoundedObjective() = default;
};

}  // namespace jitstar
