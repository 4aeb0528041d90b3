// Runs JIT* on a problem with an iteration budget and hands back what a test checks.
#pragma once

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <vector>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar::testing {

struct PlanRun {
  ompl::base::PlannerStatus status;
  std::vector<std::vector<double>> path;
  double cost{std::numeric_limits<double>::infinity()};
  JITstarStatistics stats;
};

inline std::vector<std::vector<double>> toPoints(ompl::geometric::PathGeometric& path,
                                                 std::size_t dim) {
  std::vector<std::vector<double>> pts;
  for (const auto* s : path.getStates()) {
    const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    pts.emplace_back(v, v + dim);
  }
  return pts;
}

inline PlanRun collect(JITstar& planner, const ProblemSetup& setup,
                       ompl::base::PlannerStatus status, std::size_t dim) {
  PlanRun run;
  run.status = status;
  run.stats = planner.statistics();
  if (status == ompl::base::PlannerStatus::EXACT_SOLUTION) {
    auto* path = setup.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    run.path = toPoints(*path, dim);
    run.cost = run.stats.bestCost;
  }
  return run;
}

/** Solves the problem for a fixed number of iterations with a seeded JIT*. */
inline PlanRun solve(const Problem& problem, unsigned int iterations, std::uint32_t seed,
                     const std::function<void(JITstar&)>& configure = {}) {
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(seed);
  if (configure) configure(planner);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto status = planner.solve(ompl::base::IterationTerminationCondition(iterations));
  return collect(planner, setup, status, problem.dimension());
}

}  // namespace jitstar::testing
