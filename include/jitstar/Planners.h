// The planners the CLI and benchmarks can run, by name.
#pragma once

#include <ompl/base/Planner.h>

#include <cstdint>
#include <string>
#include <vector>

#include "jitstar/ParamSpec.h"

namespace jitstar {

/** Planner names: JITstar, JITstar-paper, JITstar-noShortcut, JITstar-noJIT, JITstar-edge,
 * JITstar-sample, JITstar-noMP, JITstar-noGoalOpt, JITstar-mpFromStart, and OMPL's RRTConnect
 * (and RRTConnect-raw, its paths unsimplified), RRTsharp, InformedRRTstar, BITstar, ABITstar,
 * AITstar (plus EITstar, BLITstar, AORRTC and the ablation AORRTC-noSimplify when the OMPL in
 * use has them). */
std::vector<std::string> plannerNames();

/** What the registry declares of a planner, for benchmarks and their reports. */
struct PlannerTraits {
  /** The planner this one is a variant of (an ablation, or the same planner with another
   *  option); a planner's own name when it is none. Reports compare a planner only with
   *  planners of another base. JITstar-noJIT, our EIT*, is its own base (a baseline). */
  std::string base;
  /** Improves its solution until the budget is spent; false for planners that stop at
   *  their first path (RRT-Connect). */
  bool optimizing{true};
  /** Its exact, re-validated path is simplified by OMPL's PathSimplifier within the rest
   *  of the run's budget and re-validated again (runPlanner): the non-optimising
   *  planners, as MoveIt and VAMP use them; not their -raw variants. */
  bool simplified{false};
};

/** The traits of a registry planner; for a name the registry does not have (a record of
 *  another OMPL's planner) the traits of an optimising planner of its own base. */
PlannerTraits plannerTraits(const std::string& name);

/** Allocates a planner by name, with PDT's benchmark parameters (maxEdgeLength: the
 *  RRTs' range for this dimension; Planners.cpp lists them).
 *  Throws std::invalid_argument listing the valid names for an unknown one. */
ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si,
                                   std::uint32_t seed = 0);

/** The kind and valid values of each parameter of a planner's ParamSet, by name order.
 *  JIT*'s are its declared specs (JITstar::parameterSpecs). OMPL's planners': the kind and
 *  limits of the parameter's C++ type (SpecificParam<T>), within the range OMPL suggests
 *  ("lo:hi" or "lo:step:hi"), except where our own range in PlannerParamSpecs.cpp
 *  replaces a suggestion narrower than values in use (range, rewire_factor, the batch
 *  sizes and sampling attempts, initial_inflation_factor) or states it (goal_bias and
 *  the other probabilities). A parameter of another type (a string, an enum) has none. */
std::vector<ParamSpec> plannerParamSpecs(const ompl::base::Planner& planner);

}  // namespace jitstar
