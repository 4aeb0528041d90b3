// Robustness of the JIT* planner: extreme dimensions and batch sizes, degenerate scenes,
// malformed queries, degenerate time budgets, and concurrent use (progress properties read
// while solving, two planners on one space). Reuse over many solve/clear cycles is in
// tests/hardening/Reuse_test.cpp.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "planner/PlannerHarness.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using testing::pathIsValid;
using testing::PlanRun;
using testing::solve;
using Points = std::vector<std::vector<double>>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/** The waypoints of the solution path stored in the problem definition. */
Points solutionPoints(const ob::ProblemDefinitionPtr& pdef, std::size_t dim) {
  return testing::toPoints(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), dim);
}

/** An exact solution: a valid path from start to goal whose cost is its own length. */
void expectSolvedAndValid(const Problem& problem, const PlanRun& run) {
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_GE(run.path.size(), 2u);
  EXPECT_TRUE(pathIsValid(problem, run.path));
  const PathCheck check = validatePath(problem, run.path);
  EXPECT_NEAR(run.cost, check.length, 1e-9 * (1.0 + check.length));
  // No path is shorter than the straight line from start to goal.
  EXPECT_GE(run.cost, validatePath(problem, {problem.start, problem.goal}).length - 1e-9);
}

/** Whatever solve returned, a path left in the problem definition must be sound: an exact
 *  one valid with its cost equal to its length, an approximate one valid from the start
 *  to its own end (checked as a problem whose goal is that end). */
void expectReturnedPathSound(const Problem& problem, const ob::ProblemDefinitionPtr& pdef,
                             ob::PlannerStatus status, const JITstar& planner) {
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    PlanRun run;
    run.status = status;
    run.path = solutionPoints(pdef, problem.dimension());
    run.cost = planner.bestCost();
    expectSolvedAndValid(problem, run);
    return;
  }
  EXPECT_TRUE(std::isinf(planner.bestCost()));
  if (status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    EXPECT_FALSE(pdef->hasSolution());
    return;
  }
  ASSERT_TRUE(pdef->hasApproximateSolution());
  const Points path = solutionPoints(pdef, problem.dimension());
  ASSERT_GE(path.size(), 2u);
  Problem toEnd = problem;
  toEnd.goal = path.back();
  toEnd.optimalCost.reset();  // the optimum is the full problem's, not the partial path's
  EXPECT_TRUE(pathIsValid(toEnd, path));
  const double length = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->length();
  EXPECT_NEAR(validatePath(toEnd, path).length, length, 1e-9 * (1.0 + length));
}

ob::RealVectorStateSpace::StateType* startState(const ProblemSetup& setup) {
  return setup.pdef->getStartState(0)->as<ob::RealVectorStateSpace::StateType>();
}

ob::RealVectorStateSpace::StateType* goalState(const ProblemSetup& setup) {
  return setup.pdef->getGoal()
      ->as<ob::GoalState>()
      ->getState()
      ->as<ob::RealVectorStateSpace::StateType>();
}

/** Solves an already prepared setup once with an iteration budget. */
ob::PlannerStatus solveSetup(const ProblemSetup& setup, JITstar& planner, unsigned int iterations) {
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  return planner.solve(ob::IterationTerminationCondition(iterations));
}

// ---- 2. Dimensions -----------------------------------------------------------------

TEST(JITstarRobustness, SolvesNarrowPassageIn2D) {
  const Problem problem = makeNarrowPassage(2);
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectSolvedAndValid(problem, solve(problem, 1000, seed));
  }
}

TEST(JITstarRobustness, SolvesNarrowPassageIn32D) {
  const Problem problem = makeNarrowPassage(32);
  for (std::uint32_t seed : {1u, 5u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectSolvedAndValid(problem, solve(problem, 2000, seed));
  }
}

// ---- 3. Batch sizes ----------------------------------------------------------------

TEST(JITstarRobustness, BatchSizeOneSolves) {
  const Problem problem = makeNarrowPassage(4);
  for (std::uint32_t seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // A batch of one sample still gets the per-batch shortcut attempts: 100, not the
    // default's 1000, keep the 2000 iterations cheap.
    const PlanRun run = solve(problem, 2000, seed, [](JITstar& p) {
      p.setBatchSize(1);
      p.setShortcutAttempts(100);
    });
    expectSolvedAndValid(problem, run);
    EXPECT_GT(run.stats.batches, 1u);
  }
}

TEST(JITstarRobustness, BatchSizeOneHundredThousandSolves) {
  const Problem problem = makeNarrowPassage(4);
  const PlanRun run = solve(problem, 2000, 1, [](JITstar& p) {
    ASSERT_TRUE(p.params().setParam("batch_size", "100000"));  // the declared maximum
  });
  expectSolvedAndValid(problem, run);
  EXPECT_GE(run.stats.batches, 1u);
  EXPECT_GE(run.stats.samples, 100000u);
}

// ---- 4. Empty scene ----------------------------------------------------------------

TEST(JITstarRobustness, EmptySceneGivesTheStraightLine) {
  for (std::size_t dim : {2u, 4u, 8u, 16u}) {
    SCOPED_TRACE("dimension " + std::to_string(dim));
    Problem problem = makeNarrowPassage(dim);
    problem.boxes.clear();
    problem.optimalCost.reset();  // the passage's optimum no longer holds
    const double line = validatePath(problem, {problem.start, problem.goal}).length;
    const PlanRun run = solve(problem, 50, 1);
    expectSolvedAndValid(problem, run);
    EXPECT_NEAR(run.cost, line, 1e-6 * line);
  }
}

// The straight line is provably optimal: solve returns at once instead of spending the
// rest of its budget (here a million iterations) on a solution that cannot improve.
TEST(JITstarRobustness, ProvablyOptimalSolutionEndsTheSolveEarly) {
  Problem problem = makeNarrowPassage(4);
  problem.boxes.clear();
  problem.optimalCost.reset();  // the passage's optimum no longer holds
  const PlanRun run = solve(problem, 1000000, 1);
  expectSolvedAndValid(problem, run);
  EXPECT_LT(run.stats.iterations, 1000u);
}

// An objective's cost threshold ends the solve once met, as for OMPL's planners.
TEST(JITstarRobustness, CostThresholdEndsTheSolveEarly) {
  const Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  setup.pdef->getOptimizationObjective()->setCostThreshold(ompl::base::Cost(10.0));
  JITstar planner(setup.si);
  planner.setSeed(1);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto status = planner.solve(ompl::base::IterationTerminationCondition(1000000));
  ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto stats = planner.statistics();
  EXPECT_LT(stats.bestCost, 10.0);
  EXPECT_LT(stats.iterations, 1000000u);
  const PlanRun longer = solve(problem, 20000, 1);
  EXPECT_LT(stats.iterations, longer.stats.iterations);
}

// ---- 5. Unreachable goal -----------------------------------------------------------

Problem walledOff() {
  // A wall across the whole space between start and goal: no passage at all.
  Problem problem = makeNarrowPassage(4);
  problem.boxes.clear();
  problem.optimalCost.reset();  // the passage's optimum no longer holds
  problem.boxes.push_back({{0.0, 0.0, 0.0, 0.0}, {0.2, 1.0, 1.0, 1.0}});
  return problem;
}

TEST(JITstarRobustness, UnreachableGoalEndsWithoutExactSolutionAfterIterations) {
  const Problem problem = walledOff();
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(3);
  const auto status = solveSetup(setup, planner, 50000);
  EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(status, ob::PlannerStatus::INVALID_START);
  EXPECT_NE(status, ob::PlannerStatus::INVALID_GOAL);
  EXPECT_GT(planner.statistics().iterations, 0u);
  EXPECT_GT(planner.statistics().batches, 0u);
  expectReturnedPathSound(problem, setup.pdef, status, planner);
}

TEST(JITstarRobustness, UnreachableGoalEndsWithoutExactSolutionAfterTime) {
  const Problem problem = walledOff();
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(3);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto status = planner.solve(0.05);
  EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(status, ob::PlannerStatus::INVALID_START);
  EXPECT_NE(status, ob::PlannerStatus::INVALID_GOAL);
  expectReturnedPathSound(problem, setup.pdef, status, planner);
  // Once more after clear(): still returns, still no exact path.
  planner.clear();
  setup.pdef->clearSolutionPaths();
  const auto again = planner.solve(0.05);
  EXPECT_NE(again, ob::PlannerStatus::EXACT_SOLUTION);
  expectReturnedPathSound(problem, setup.pdef, again, planner);
}

// ---- 6. NaN start or goal ----------------------------------------------------------
// OMPL waits (in 10 ms sleeps, until the termination condition) for more goal samples
// when the only goal state is invalid, so these runs use small iteration budgets.

TEST(JITstarRobustness, NaNStartIsRejected) {
  const Problem problem = makeNarrowPassage(4);
  for (std::size_t coordinate : {0u, 1u, 3u}) {
    SCOPED_TRACE("coordinate " + std::to_string(coordinate));
    auto setup = makeSetup(problem);
    startState(setup)->values[coordinate] = kNaN;
    JITstar planner(setup.si);
    planner.setSeed(1);
    EXPECT_EQ(solveSetup(setup, planner, 100), ob::PlannerStatus::INVALID_START);
    EXPECT_FALSE(setup.pdef->hasSolution());
    EXPECT_TRUE(std::isinf(planner.bestCost()));
  }
}

TEST(JITstarRobustness, NaNGoalIsRejected) {
  const Problem problem = makeNarrowPassage(4);
  for (std::size_t coordinate : {0u, 1u, 3u}) {
    SCOPED_TRACE("coordinate " + std::to_string(coordinate));
    auto setup = makeSetup(problem);
    goalState(setup)->values[coordinate] = kNaN;
    JITstar planner(setup.si);
    planner.setSeed(1);
    EXPECT_EQ(solveSetup(setup, planner, 10), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_FALSE(setup.pdef->hasSolution());
    EXPECT_TRUE(std::isinf(planner.bestCost()));
  }
}

// ---- 7. Start or goal out of bounds ------------------------------------------------

TEST(JITstarRobustness, StartOutOfBoundsIsRejected) {
  const Problem problem = makeNarrowPassage(4);
  for (double x : {-0.5 - 1e-3, -0.7, 3.0, -kInfinity, kInfinity}) {
    SCOPED_TRACE("start x0 = " + std::to_string(x));
    auto setup = makeSetup(problem);
    startState(setup)->values[0] = x;
    JITstar planner(setup.si);
    planner.setSeed(1);
    EXPECT_EQ(solveSetup(setup, planner, 100), ob::PlannerStatus::INVALID_START);
    EXPECT_FALSE(setup.pdef->hasSolution());
  }
}

TEST(JITstarRobustness, GoalOutOfBoundsIsRejected) {
  const Problem problem = makeNarrowPassage(4);
  for (double x : {0.5 + 1e-3, 0.7, -3.0, kInfinity, -kInfinity}) {
    SCOPED_TRACE("goal x2 = " + std::to_string(x));
    auto setup = makeSetup(problem);
    goalState(setup)->values[2] = x;
    JITstar planner(setup.si);
    planner.setSeed(1);
    EXPECT_EQ(solveSetup(setup, planner, 10), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_FALSE(setup.pdef->hasSolution());
  }
}

// ---- 8. Zero and negative time -----------------------------------------------------

TEST(JITstarRobustness, ZeroAndNegativeSolveTimesReturn) {
  const Problem problem = makeNarrowPassage(4);
  for (double seconds : {0.0, -1.0}) {
    SCOPED_TRACE("solve(" + std::to_string(seconds) + ")");
    auto setup = makeSetup(problem);
    JITstar planner(setup.si);
    planner.setSeed(2);
    planner.setProblemDefinition(setup.pdef);
    planner.setup();
    const auto status = planner.solve(seconds);
    EXPECT_NE(status, ob::PlannerStatus::CRASH);
    expectReturnedPathSound(problem, setup.pdef, status, planner);
    // A second degenerate call, then a real budget: the planner is still usable.
    const auto again = planner.solve(seconds);
    EXPECT_NE(again, ob::PlannerStatus::CRASH);
    expectReturnedPathSound(problem, setup.pdef, again, planner);
    setup.pdef->clearSolutionPaths();
    const auto real = planner.solve(ob::IterationTerminationCondition(2000));
    ASSERT_EQ(real, ob::PlannerStatus::EXACT_SOLUTION);
    expectReturnedPathSound(problem, setup.pdef, real, planner);
  }
}

TEST(JITstarRobustness, TinyBudgetsLeaveSoundPaths) {
  // Budgets from a single iteration up to about the first solution: whatever status each
  // ends with (timeout, approximate, exact), the path it leaves behind is sound.
  const Problem problem = makeNarrowPassage(4);
  int approximate = 0, exact = 0;
  for (unsigned int iterations = 1; iterations <= 301; iterations += 20) {
    SCOPED_TRACE(std::to_string(iterations) + " iterations");
    auto setup = makeSetup(problem);
    JITstar planner(setup.si);
    planner.setSeed(1);
    const auto status = solveSetup(setup, planner, iterations);
    EXPECT_NE(status, ob::PlannerStatus::CRASH);
    EXPECT_NE(status, ob::PlannerStatus::INVALID_START);
    EXPECT_NE(status, ob::PlannerStatus::INVALID_GOAL);
    expectReturnedPathSound(problem, setup.pdef, status, planner);
    approximate += status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    exact += status == ob::PlannerStatus::EXACT_SOLUTION;
  }
  std::cout << "[ STATUS   ] " << approximate << " approximate, " << exact << " exact of 16\n";
}

// ---- 9. Progress properties read concurrently --------------------------------------

TEST(JITstarRobustness, ProgressPropertiesReadWhileSolving) {
  const Problem problem = makeNarrowPassage(8);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(6);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto& properties = planner.getPlannerProgressProperties();
  ASSERT_EQ(properties.count("iterations INTEGER"), 1u);
  ASSERT_EQ(properties.count("best cost DOUBLE"), 1u);

  std::atomic<bool> done{false};
  std::uint64_t reads = 0;
  bool iterationsMonotone = true, parsed = true;
  std::uint64_t lastIterations = 0;
  std::thread reader([&] {
    do {
      for (const auto& [name, read] : properties) {
        const std::string value = read();
        ++reads;
        if (name == "best cost DOUBLE") {
          if (value != "inf" && !(std::stod(value) > 0.0)) parsed = false;
          continue;
        }
        const std::uint64_t n = std::stoull(value);
        if (name == "iterations INTEGER") {
          if (n < lastIterations) iterationsMonotone = false;
          lastIterations = n;
        }
      }
    } while (!done.load());
  });
  const auto status = planner.solve(ob::IterationTerminationCondition(3000));
  done.store(true);
  reader.join();

  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  expectReturnedPathSound(problem, setup.pdef, status, planner);
  EXPECT_GT(reads, 0u);
  EXPECT_TRUE(parsed);
  EXPECT_TRUE(iterationsMonotone);
  const JITstarStatistics stats = planner.statistics();
  EXPECT_LE(lastIterations, stats.iterations);
  EXPECT_EQ(properties.at("iterations INTEGER")(), std::to_string(stats.iterations));
  EXPECT_EQ(properties.at("state collision checks INTEGER")(),
            std::to_string(stats.stateCollisionChecks));
  EXPECT_EQ(properties.at("edge collision checks INTEGER")(),
            std::to_string(stats.edgeCollisionChecks));
  EXPECT_EQ(properties.at("samples INTEGER")(), std::to_string(stats.samples));
  EXPECT_EQ(properties.at("vertices INTEGER")(), std::to_string(stats.vertices));
  // OMPL's toString prints about 6 significant digits.
  EXPECT_NEAR(std::stod(properties.at("best cost DOUBLE")()), stats.bestCost,
              1e-5 * stats.bestCost);
}

// ---- 10. Two planners on one SpaceInformation --------------------------------------

TEST(JITstarRobustness, TwoPlannersOnOneSpaceSolveConcurrently) {
  constexpr unsigned int kIterations = 3000;
  const Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  // A second query on the same SpaceInformation, with its own problem definition.
  auto pdef = std::make_shared<ob::ProblemDefinition>(setup.si);
  ob::ScopedState<> start(setup.si), goal(setup.si);
  for (std::size_t d = 0; d < 4; ++d) {
    start[d] = problem.start[d];
    goal[d] = problem.goal[d];
  }
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(setup.si));

  JITstar a(setup.si), b(setup.si, "JITstarB");
  a.setSeed(7);
  b.setSeed(8);
  a.setProblemDefinition(setup.pdef);
  b.setProblemDefinition(pdef);
  a.setup();
  b.setup();

  ob::PlannerStatus statusB;
  std::thread other([&] { statusB = b.solve(ob::IterationTerminationCondition(kIterations)); });
  const auto statusA = a.solve(ob::IterationTerminationCondition(kIterations));
  other.join();

  ASSERT_EQ(statusA, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(statusB, ob::PlannerStatus::EXACT_SOLUTION);
  expectReturnedPathSound(problem, setup.pdef, statusA, a);
  expectReturnedPathSound(problem, pdef, statusB, b);

  // Running side by side changed nothing: each equals the same seed run alone.
  const PlanRun aloneA = solve(problem, kIterations, 7);
  const PlanRun aloneB = solve(problem, kIterations, 8);
  EXPECT_EQ(solutionPoints(setup.pdef, 4), aloneA.path);
  EXPECT_EQ(solutionPoints(pdef, 4), aloneB.path);
  EXPECT_EQ(a.statistics().stateCollisionChecks, aloneA.stats.stateCollisionChecks);
  EXPECT_EQ(b.statistics().stateCollisionChecks, aloneB.stats.stateCollisionChecks);
}

}  // namespace
}  // namespace jitstar
