// The planners the CLI and benchmarks can run, by name.
#pragma once

#include <ompl/base/Planner.h>

#include <cstdint>
#include <string>
#include <vector>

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

}  // namespace jitstar
