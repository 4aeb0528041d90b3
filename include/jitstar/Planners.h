// The planners the CLI and benchmarks can run, by name.
#pragma once

#include <ompl/base/Planner.h>

#include <cstdint>
#include <string>
#include <vector>

#include "jitstar/ParamSpec.h"

namespace jitstar {

/** The name of the planner the CLI, the Python module and robot requests without a
 *  planner of ours use. */
inline constexpr const char* kDefaultPlanner = "JITstar";

/** The names of the planners the OMPL in use has, in the order of plannerVariants()
 *  (the README's planner table lists them, and a test keeps the two in step). */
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

/** Which states of a robot path the null-space path refinement of the motion-performance
 *  module moves (MotionPerformance.h, refineRobotPath). */
enum class PathRefinementPolicy {
  None,           ///< no refinement (the module is off)
  WorseThanEnds,  ///< the states worse conditioned than the path's ends (the default)
  AllInterior     ///< every interior state, as in the paper
};

/** One planner of the registry: what it is built from, what it changes, and what the
 *  robot pipeline, the benchmark presets and the reports do with it. Every question about
 *  a planner by name is answered by its row (plannerVariant), never by comparing names. */
struct PlannerVariant {
  std::string name;  ///< the registry's name (makePlanner, --planner)
  /** The planner it is built from: "JITstar" for JIT*'s variants, else OMPL's planner
   *  (its class, as OMPL names it: "RRTConnect", "BITstar", ...). */
  std::string builtOn;
  /** Parameters of builtOn set on top of its defaults, as NAME=VALUE texts of its
   *  ParamSet (JIT*'s variants; OMPL's planners get PDT's parameters in Planners.cpp). */
  std::vector<std::string> params;
  PlannerTraits traits;  ///< the family the reports compare within, optimising, simplified
  /** Runs with JIT*'s motion-performance module on robots (usesMotionPerformance). */
  bool motionPerformance{false};
  /** Its pose-goal samples are improved by x*_goal (usesGoalOptimisation). */
  bool goalOptimisation{false};
  /** Which states the module's path refinement moves (None without the module). */
  PathRefinementPolicy refinement{PathRefinementPolicy::None};
  /** Only the paper's rules: none of the additions beyond the paper. */
  bool paperFaithful{false};
  /** The planner it is an ablation of (empty: none) and the rule it turns off. */
  std::string ablationOf;
  std::string ablatedRule;
  /** The planner it is identical to on abstract problems (empty: none); such a variant
   *  differs only on robots, and the abstract presets leave it out. */
  std::string sameOnAbstractAs;
  /** Runs in a campaign only when named: no preset runs it. */
  bool onlyWhenNamed{false};
  /** Its position among the robot presets' planners (mbm-panda, mbm-baxter, arm-tasks);
   *  0: not in them. poseGoalPresetsOnly: only in the presets with pose goals (arm-tasks). */
  unsigned int robotPresetOrder{0};
  bool poseGoalPresetsOnly{false};
  /** The OMPL release it needs ("OMPL >= 1.7"; empty: any) and whether the OMPL in use
   *  has it (plannerNames lists only those). */
  std::string needs;
  bool available{true};
  std::string description;  ///< one line
};

/** Every planner the registry knows, including those the OMPL in use lacks
 *  (available false), in the registry's order. */
const std::vector<PlannerVariant>& plannerVariants();

/** The row of a planner by name; nullptr for a name the registry does not have. */
const PlannerVariant* findPlannerVariant(const std::string& name);

/** The row of a planner by name; throws std::invalid_argument for an unknown name. */
const PlannerVariant& plannerVariant(const std::string& name);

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
