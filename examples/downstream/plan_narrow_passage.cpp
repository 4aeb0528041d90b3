// Plans PDT's narrow passage in R^4 with JIT* through OMPL's SimpleSetup. Exits 0 with an
// exact, re-validated solution, 1 without one.
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>
#include <vector>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main() {
  ompl::RNG::setSeed(1);
  const jitstar::Problem problem = jitstar::makeNarrowPassage(4);
  // The space and its box validity checker from the problem; start, goal, objective and
  // planner through SimpleSetup.
  const jitstar::ProblemSetup setup = jitstar::makeSetup(problem);
  og::SimpleSetup ss(setup.si);
  ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
  for (std::size_t i = 0; i < problem.dimension(); ++i) {
    start[i] = problem.start[i];
    goal[i] = problem.goal[i];
  }
  ss.setStartAndGoalStates(start, goal);
  ss.setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation()));
  ss.setPlanner(std::make_shared<jitstar::JITstar>(ss.getSpaceInformation()));

  ob::IterationTerminationCondition iterations(3000);
  const ob::PlannerStatus status = ss.solve(
      ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(30.0), iterations));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath()) {
    std::cerr << "no exact solution (status: " << status.asString() << ")\n";
    return 1;
  }
  std::vector<std::vector<double>> path;
  for (const ob::State* s : ss.getSolutionPath().getStates()) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    path.emplace_back(v, v + problem.dimension());
  }
  const jitstar::PathCheck check = jitstar::validatePath(problem, path);
  if (!check.valid) {
    std::cerr << "the solution failed re-validation: " << check.reason << "\n";
    return 1;
  }
  std::cout << "narrow passage in R^4: exact solution of length " << check.length << " ("
            << path.size() << " waypoints; optimum " << *problem.optimalCost << ")\n";
  return 0;
}
