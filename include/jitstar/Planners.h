// The planners the CLI and benchmarks can run, by name.
#pragma once

#include <ompl/base/Planner.h>

#include <cstdint>
#include <string>
#include <vector>

#include "jitstar/ParamSpec.h"

namespace jitstar {

/** Planner names: JITstar, JITstar-paper, JITstar-noShortcut, JITstar-noJIT, JITstar-edge,
 * JITstar-sample, JITstar-noMP, JITstar-noGoalOpt, JITstar-mpFromStart, and OMPL's RRTConnect,
 * RRTsharp, InformedRRTstar, BITstar, ABITstar, AITstar (plus EITstar, BLITstar, AORRTC and the
 * ablation AORRTC-noSimplify when the OMPL in use has them). */
std::vector<std::string> plannerNames();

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
