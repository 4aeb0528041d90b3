// The planner's motion-performance hooks (penalty, sample filter, parameters), D_tanh
// and the manipulability-aware objective, on abstract problems without a robot.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "jitstar/JITstar.h"
#include "jitstar/ManipulabilityObjective.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/Problem.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using RV = ob::RealVectorStateSpace::StateType;

const double* coords(const ob::State* s) { return s->as<RV>()->values; }

Problem openSquare() {
  Problem p;
  p.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
  p.start = {-0.8, 0.0};
  p.goal = {0.8, 0.0};
  p.resolution = 1e-3;
  return p;
}

TEST(Manipulability, PenaltyByHand) {
  // sigma + eps = 0.1: tanh(0.1 / 0.1) / 0.1 = 10 tanh(1).
  EXPECT_NEAR(manipulabilityPenalty(0.09, 0.1, 0.01), 10.0 * std::tanh(1.0), 1e-12);
  // At a singularity it is bounded by 1 / eps (tanh saturates).
  EXPECT_NEAR(manipulabilityPenalty(0.0, 0.1, 0.01), 100.0 * std::tanh(10.0), 1e-9);
  EXPECT_LE(manipulabilityPenalty(0.0, 5.0, 0.01), 100.0);
  // Far from it: about eta / sigma^2.
  EXPECT_NEAR(manipulabilityPenalty(1.0, 0.1, 1e-9), 0.1, 1e-3);
  // Decreasing in sigma_min.
  double last = manipulabilityPenalty(0.0, 0.1, 0.01);
  for (double s = 0.01; s < 2.0; s += 0.01) {
    const double d = manipulabilityPenalty(s, 0.1, 0.01);
    EXPECT_LT(d, last);
    last = d;
  }
  ManipulabilityParams params;
  EXPECT_NO_THROW(params.validate());
  params.eps = 0.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

TEST(JITstarMotionHook, AlphaWithoutPenaltyChangesNothing) {
  const auto run = [](double alpha) {
    auto setup = makeSetup(makeNarrowPassage(4));
    JITstar planner(setup.si);
    planner.setSeed(3);
    planner.setAlpha(alpha);
    planner.setProblemDefinition(setup.pdef);
    planner.setup();
    planner.solve(ob::IterationTerminationCondition(3000));
    return planner.statistics();
  };
  const auto plain = run(1.0);
  const auto mixed = run(0.3);
  EXPECT_EQ(plain.bestCost, mixed.bestCost);
  EXPECT_EQ(plain.edgeCollisionChecks, mixed.edgeCollisionChecks);
}

/** Solves the narrow passage with a |y| penalty in two parts of `first` and `second`
 *  iterations; `between` runs on the planner between the two solves. */
JITstarStatistics solveInTwoParts(unsigned int first, unsigned int second,
                                  const std::function<void(JITstar&)>& between) {
  auto setup = makeSetup(makeNarrowPassage(4));
  JITstar planner(setup.si);
  planner.setSeed(7);
  planner.setMotionPerformanceAfterSolution(false);
  planner.setStatePenalty([](const ob::State* s) { return 10.0 * std::abs(coords(s)[1]); });
  planner.setAlpha(0.3);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  planner.solve(ob::IterationTerminationCondition(first));
  between(planner);
  planner.solve(ob::IterationTerminationCondition(second));
  return planner.statistics();
}

TEST(JITstarMotionHook, AlphaChangedBetweenSolvesWaitsForTheNextProblem) {
  // The queues hold keys mixed with the alpha the problem started with; a new alpha
  // applies from the next clear() on, never to half of the queued keys.
  const auto unchanged = solveInTwoParts(1500, 1500, [](JITstar&) {});
  const auto changed = solveInTwoParts(1500, 1500, [](JITstar& p) { p.setAlpha(0.9); });
  EXPECT_EQ(changed.iterations, unchanged.iterations);
  EXPECT_EQ(changed.bestCost, unchanged.bestCost);
  EXPECT_EQ(changed.edgeCollisionChecks, unchanged.edgeCollisionChecks);
  EXPECT_EQ(changed.stateCollisionChecks, unchanged.stateCollisionChecks);
  EXPECT_EQ(changed.samples, unchanged.samples);
  // After clear() the new alpha is the problem's alpha: the same as a fresh run with it.
  const auto restarted = solveInTwoParts(1500, 1500, [](JITstar& p) {
    p.setAlpha(0.9);
    p.clear();
  });
  auto setup = makeSetup(makeNarrowPassage(4));
  JITstar fresh(setup.si);
  fresh.setSeed(7);
  fresh.setMotionPerformanceAfterSolution(false);
  fresh.setStatePenalty([](const ob::State* s) { return 10.0 * std::abs(coords(s)[1]); });
  fresh.setAlpha(0.9);
  fresh.setProblemDefinition(setup.pdef);
  fresh.setup();
  fresh.solve(ob::IterationTerminationCondition(1500));
  EXPECT_EQ(restarted.edgeCollisionChecks, fresh.statistics().edgeCollisionChecks);
  EXPECT_EQ(restarted.samples, fresh.statistics().samples);
  EXPECT_EQ(restarted.bestCost, fresh.statistics().bestCost);
}

TEST(JITstarMotionHook, FilteredSamplesNeverEnterTheGraph) {
  const Problem problem = openSquare();
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(5);
  planner.setMotionPerformanceAfterSolution(false);
  // Reject the band |y| > 0.5: no vertex there but start and goal.
  planner.setSampleFilter([](const ob::State* s) { return std::abs(coords(s)[1]) <= 0.5; });
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ob::IterationTerminationCondition(2000)),
            ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(setup.si);
  planner.getPlannerData(data);
  ASSERT_GT(data.numVertices(), 10u);
  for (unsigned int i = 0; i < data.numVertices(); ++i)
    EXPECT_LE(std::abs(coords(data.getVertex(i).getState())[1]), 0.5);
  EXPECT_GT(planner.statistics().filteredSamples, 0u);
  // Roughly half of the square is rejected.
  const auto stats = planner.statistics();
  EXPECT_GT(stats.filteredSamples, stats.samples / 4);
}

TEST(JITstarMotionHook, AFilterThatRejectsEverythingDoesNotStopTheSearch) {
  auto setup = makeSetup(openSquare());
  JITstar planner(setup.si);
  planner.setSeed(5);
  planner.setMotionPerformanceAfterSolution(false);
  planner.setSampleFilter([](const ob::State*) { return false; });
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ob::IterationTerminationCondition(2000)),
            ob::PlannerStatus::EXACT_SOLUTION);
  const auto stats = planner.statistics();
  EXPECT_GT(stats.vertices, 50u);
  EXPECT_GT(stats.unfilteredBatches, 0u);
  EXPECT_EQ(stats.unfilteredBatches, stats.batches);
  // Each batch gave the filter its 1,000 draws before drawing without it.
  EXPECT_GE(stats.filteredSamples, 1000u * stats.batches);
  // A filter that rejects half of the square is never bypassed.
  auto other = makeSetup(openSquare());
  JITstar half(other.si);
  half.setSeed(5);
  half.setMotionPerformanceAfterSolution(false);
  half.setSampleFilter([](const ob::State* s) { return std::abs(coords(s)[1]) <= 0.5; });
  half.setProblemDefinition(other.pdef);
  half.setup();
  half.solve(ob::IterationTerminationCondition(2000));
  EXPECT_EQ(half.statistics().unfilteredBatches, 0u);
}

/** The narrow passage in R^4 solved with a |y| penalty (alpha 0.3) and a filter that
 *  rejects |y| > 0.05, or with neither (`hooks` false); `afterSolution` is
 *  setMotionPerformanceAfterSolution. With `toFirst` the solve stops at the first
 *  solution (a cost threshold of infinity), else after `iterations`. */
JITstarStatistics solveWithHooks(bool hooks, bool afterSolution, bool toFirst,
                                 unsigned int iterations = 4000) {
  auto setup = makeSetup(makeNarrowPassage(4));
  if (toFirst)
    setup.pdef->getOptimizationObjective()->setCostThreshold(
        ob::Cost(std::numeric_limits<double>::infinity()));
  JITstar planner(setup.si);
  planner.setSeed(11);
  planner.setMotionPerformanceAfterSolution(afterSolution);
  if (hooks) {
    planner.setStatePenalty([](const ob::State* s) { return 10.0 * std::abs(coords(s)[1]); });
    planner.setSampleFilter([](const ob::State* s) { return std::abs(coords(s)[1]) <= 0.05; });
    planner.setAlpha(0.3);
  }
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  EXPECT_EQ(planner.solve(ob::IterationTerminationCondition(iterations)),
            ob::PlannerStatus::EXACT_SOLUTION);
  return planner.statistics();
}

TEST(JITstarMotionHook, AfterSolutionTheFirstSearchIsThePlainOne) {
  // Up to the first solution the hooks are off: the same iterations, checks, samples and
  // path as without them.
  const auto plain = solveWithHooks(false, true, true);
  const auto deferred = solveWithHooks(true, true, true);
  EXPECT_EQ(deferred.iterations, plain.iterations);
  EXPECT_EQ(deferred.edgeCollisionChecks, plain.edgeCollisionChecks);
  EXPECT_EQ(deferred.stateCollisionChecks, plain.stateCollisionChecks);
  EXPECT_EQ(deferred.samples, plain.samples);
  EXPECT_EQ(deferred.bestCost, plain.bestCost);
  EXPECT_EQ(deferred.filteredSamples, 0u);
  // The paper's module filters from the first batch and searches differently.
  const auto fromStart = solveWithHooks(true, false, true);
  EXPECT_GT(fromStart.filteredSamples, 0u);
  EXPECT_NE(fromStart.edgeCollisionChecks, plain.edgeCollisionChecks);
}

TEST(JITstarMotionHook, AfterSolutionTheHooksShapeTheImprovements) {
  const auto plain = solveWithHooks(false, true, false);
  const auto deferred = solveWithHooks(true, true, false);
  ASSERT_GT(deferred.batches, 2u);
  // The batches after the first solution are filtered and keyed with the penalty.
  EXPECT_GT(deferred.filteredSamples, 0u);
  EXPECT_NE(deferred.edgeCollisionChecks, plain.edgeCollisionChecks);
}

double bump(const ob::State* s) {
  const double* x = coords(s);
  return 5.0 * std::exp(-(x[0] * x[0] + x[1] * x[1]) / 0.05);
}

TEST(ManipulabilityObjective, TrapezoidalIntegralAndAdmissibleHeuristic) {
  auto setup = makeSetup(openSquare());
  // A penalty linear in x: the trapezoidal rule is exact.
  ManipulabilityObjective linear(
      setup.si, [](const ob::State* s) { return 2.0 + coords(s)[0]; }, 0.5, 0.1);
  ob::State* a = setup.si->allocState();
  ob::State* b = setup.si->allocState();
  ob::State* m = setup.si->allocState();
  auto set = [](ob::State* s, double x, double y) {
    s->as<RV>()->values[0] = x;
    s->as<RV>()->values[1] = y;
  };
  set(a, -0.5, 0.0);
  set(b, 0.7, 0.0);
  set(m, 0.1, 0.0);
  // Length 1.2, mean penalty 2.1: 1.2 + 0.5 * 2.1 * 1.2.
  EXPECT_NEAR(linear.motionCost(a, b).value(), 1.2 + 0.5 * 2.1 * 1.2, 1e-12);
  EXPECT_NEAR(linear.motionCostHeuristic(a, b).value(), 1.2, 1e-15);
  // Additive along a straight motion.
  EXPECT_NEAR(linear.motionCost(a, m).value() + linear.motionCost(m, b).value(),
              linear.motionCost(a, b).value(), 1e-12);
  EXPECT_NEAR(linear.stateCost(m).value(), 1.0 + 0.5 * 2.1, 1e-12);
  // A curved penalty converges with the resolution; the heuristic never overestimates.
  ManipulabilityObjective coarse(setup.si, bump, 1.0, 0.2);
  ManipulabilityObjective fine(setup.si, bump, 1.0, 1e-4);
  set(a, -0.8, 0.0);
  set(b, 0.8, 0.0);
  const double exact = 1.6 + 5.0 * std::sqrt(0.05 * M_PI) * std::erf(0.8 / std::sqrt(0.05));
  EXPECT_NEAR(fine.motionCost(a, b).value(), exact, 1e-6);
  EXPECT_NEAR(coarse.motionCost(a, b).value(), exact, 0.05);
  EXPECT_LE(fine.motionCostHeuristic(a, b).value(), fine.motionCost(a, b).value());
  set(a, 0.3, 0.3);
  EXPECT_EQ(fine.motionCost(a, a).value(), 0.0);
  EXPECT_THROW(ManipulabilityObjective(setup.si, {}, 1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(ManipulabilityObjective(setup.si, bump, -1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(ManipulabilityObjective(setup.si, bump, 1.0, 0.0), std::invalid_argument);
  for (auto* s : {a, b, m}) setup.si->freeState(s);
}

TEST(ManipulabilityObjective, JITstarDetoursAroundThePenalty) {
  const Problem problem = openSquare();
  auto setup = makeSetup(problem);
  auto objective = std::make_shared<ManipulabilityObjective>(setup.si, bump, 1.0, 0.02);
  setup.pdef->setOptimizationObjective(objective);
  JITstar planner(setup.si);
  planner.setSeed(2);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ob::IterationTerminationCondition(3000)),
            ob::PlannerStatus::EXACT_SOLUTION);
  auto* path = setup.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  std::vector<std::vector<double>> points;
  double maxAbsY = 0.0;
  for (const auto* s : path->getStates()) {
    points.emplace_back(coords(s), coords(s) + 2);
    maxAbsY = std::max(maxAbsY, std::abs(coords(s)[1]));
  }
  EXPECT_TRUE(testing::pathIsValid(problem, points));
  // The reported cost is the objective's cost of the path.
  EXPECT_NEAR(planner.bestCost(), path->cost(objective).value(), 1e-9);
  // Straight through the bump costs about 3.58; around it is cheaper (3.18 here).
  ob::State* a = setup.si->allocState();
  ob::State* b = setup.si->allocState();
  setup.si->copyState(a, path->getState(0));
  setup.si->copyState(b, path->getState(path->getStateCount() - 1));
  EXPECT_LT(planner.bestCost(), objective->motionCost(a, b).value() - 0.3);
  EXPECT_GT(maxAbsY, 0.1);
  setup.si->freeState(a);
  setup.si->freeState(b);
}

}  // namespace
}  // namespace jitstar
