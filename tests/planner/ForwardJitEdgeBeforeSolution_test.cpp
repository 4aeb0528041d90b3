// JIT Edge's forward walk before the first solution (jit_edge_forward_before_solution):
// off by default, so that the greedy forward search spends no full edge checks on
// ancestor shortcuts until a solution is known. Deterministic by seed; the work to the
// first solution is counted in collision checks, not timed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "planner/PlannerHarness.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

struct FirstSolution {
  double cost{0.0};
  std::uint64_t stateChecks{0};
};

FirstSolution untilFirstSolution(const Problem& problem, std::uint32_t seed, bool paperEdge) {
  const ProblemSetup setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(seed);
  planner.setJitEdgeForwardBeforeSolution(paperEdge);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const ompl::base::PlannerTerminationCondition solved(
      [&planner] { return std::isfinite(planner.bestCost()); });
  const ompl::base::PlannerTerminationCondition cap = ompl::base::plannerOrTerminationCondition(
      solved, ompl::base::IterationTerminationCondition(200000));
  const auto run = testing::collect(planner, setup, planner.solve(cap), problem.dimension());
  EXPECT_EQ(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(testing::pathIsValid(problem, run.path));
  return {run.cost, run.stats.stateCollisionChecks};
}

TEST(ForwardJitEdge, DefaultsOffBeforeTheFirstSolutionAndIsAParameter) {
  const auto setup = makeSetup(makeNarrowPassage(4));
  JITstar planner(setup.si);
  EXPECT_FALSE(planner.getJitEdgeForwardBeforeSolution());
  EXPECT_TRUE(planner.params().setParam("jit_edge_forward_before_solution", "1"));
  EXPECT_TRUE(planner.getJitEdgeForwardBeforeSolution());
}

TEST(ForwardJitEdge, FirstSolutionsCostFewerChecksWithoutTheEarlyWalk) {
  // RR R^8, instance 1, three planner seeds: the checks to the first solution, summed.
  const Problem problem = makeRandomRectangles(8, 1);
  std::uint64_t early = 0, late = 0;
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    early += untilFirstSolution(problem, seed, true).stateChecks;
    late += untilFirstSolution(problem, seed, false).stateChecks;
  }
  EXPECT_LT(late, early) << "without the early walk " << late << ", with it " << early;
}

}  // namespace
}  // namespace jitstar
