// A state validity checker that checks several states at about the cost of one (SIMD
// lanes): JIT*'s edge checks hand it their points in groups. The planner core knows only
// this interface; the robot layer's RobotValidityChecker implements it.
#pragma once

#include <ompl/base/State.h>

#include <cstddef>

namespace jitstar {

class BatchValidityChecker {
 public:
  virtual ~BatchValidityChecker() = default;
  /** How many states a group should hold; 1 when groups buy nothing (then the planner
   *  checks one state at a time, exactly as without this interface). */
  virtual std::size_t batchWidth() const = 0;
  /** True when every one of the `count` states is valid (each verdict as isValid's); may
   *  stop at the first invalid one. */
  virtual bool allValid(const ompl::base::State* const* states, std::size_t count) const = 0;
};

}  // namespace jitstar
