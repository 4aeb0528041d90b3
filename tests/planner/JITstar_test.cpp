// End-to-end properties of the JIT* planner on the abstract problems.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>

#include <cmath>

#include "planner/PlannerHarness.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

using testing::pathIsValid;
using testing::PlanRun;
using testing::solve;

void expectSolvedAndValid(const Problem& problem, const PlanRun& run) {
  ASSERT_EQ(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_GE(run.path.size(), 2u);
  EXPECT_TRUE(pathIsValid(problem, run.path));
  // The reported cost is the path's length, recomputed independently.
  const PathCheck check = validatePath(problem, run.path);
  EXPECT_NEAR(run.cost, check.length, 1e-9 * (1.0 + check.length));
}

struct Case {
  const char* type;
  std::size_t dim;
  unsigned int iterations;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.type << c.dim << " (" << c.iterations << " iterations)";
}

class SolvesAbstractProblems : public ::testing::TestWithParam<Case> {};

TEST_P(SolvesAbstractProblems, WithinIterationBudget) {
  const Case c = GetParam();
  const Problem problem = makeProblem(c.type, c.dim, 1);
  for (std::uint32_t seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PlanRun run = solve(problem, c.iterations, seed);
    expectSolvedAndValid(problem, run);
    // No path is shorter than the straight line from start to goal.
    const std::vector<std::vector<double>> line{problem.start, problem.goal};
    EXPECT_GE(run.cost, validatePath(problem, line).length - 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Problems, SolvesAbstractProblems,
                         ::testing::Values(Case{"np", 4, 5000}, Case{"np", 8, 5000},
                                           Case{"np", 16, 5000}, Case{"rr", 4, 5000},
                                           Case{"rr", 8, 5000}, Case{"rr", 16, 5000}),
                         [](const auto& info) {
                           return std::string(info.param.type) + std::to_string(info.param.dim);
                         });

TEST(JITstar, ConvergesTowardTheOptimumOnNarrowPassage4D) {
  const Problem problem = makeNarrowPassage(4);
  ASSERT_TRUE(problem.optimalCost.has_value());
  const PlanRun run = solve(problem, 150000, 3);
  expectSolvedAndValid(problem, run);
  EXPECT_GE(run.cost, *problem.optimalCost - 1e-9);
  EXPECT_LE(run.cost, 1.05 * *problem.optimalCost);
}

TEST(JITstar, SameSeedGivesTheSamePath) {
  const Problem problem = makeRandomRectangles(4, 5);
  const PlanRun a = solve(problem, 20000, 11);
  const PlanRun b = solve(problem, 20000, 11);
  expectSolvedAndValid(problem, a);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.stats.stateCollisionChecks, b.stats.stateCollisionChecks);
  EXPECT_EQ(a.stats.edgeCollisionChecks, b.stats.edgeCollisionChecks);
}

TEST(JITstar, ClearKeepsParametersResetsCountersAndRepeats) {
  const Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(9);
  planner.params().setParam("batch_size", "57");
  planner.params().setParam("ancestor_threshold", "2");
  planner.params().setParam("use_jit_sample", "0");
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ompl::base::IterationTerminationCondition(8000)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto first =
      testing::toPoints(*setup.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), 4);
  const auto firstStats = planner.statistics();

  planner.clear();
  setup.pdef->clearSolutionPaths();
  EXPECT_EQ(planner.getBatchSize(), 57u);
  EXPECT_EQ(planner.getAncestorThreshold(), 2u);
  EXPECT_FALSE(planner.getUseJitSample());
  EXPECT_EQ(planner.params().getParams().at("batch_size")->getValue(), "57");
  EXPECT_EQ(planner.statistics().iterations, 0u);
  EXPECT_EQ(planner.statistics().stateCollisionChecks, 0u);
  EXPECT_TRUE(std::isinf(planner.bestCost()));

  ASSERT_EQ(planner.solve(ompl::base::IterationTerminationCondition(8000)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto second =
      testing::toPoints(*setup.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), 4);
  EXPECT_EQ(first, second);
  EXPECT_EQ(planner.statistics().stateCollisionChecks, firstStats.stateCollisionChecks);
}

TEST(JITstar, SolveAgainWithoutClearContinuesImproving) {
  const Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(4);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ompl::base::IterationTerminationCondition(3000)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  const double before = planner.bestCost();
  const auto itersBefore = planner.statistics().iterations;
  ASSERT_EQ(planner.solve(ompl::base::IterationTerminationCondition(60000)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_LE(planner.bestCost(), before);
  EXPECT_GT(planner.statistics().iterations, itersBefore);
  const auto path =
      testing::toPoints(*setup.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), 4);
  EXPECT_TRUE(pathIsValid(problem, path));
}

TEST(JITstar, NewProblemDefinitionOnTheSamePlanner) {
  const Problem np = makeNarrowPassage(4);
  auto a = makeSetup(np);
  JITstar planner(a.si);
  planner.setSeed(5);
  planner.setProblemDefinition(a.pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ompl::base::IterationTerminationCondition(5000)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  // Same space, a different query: the planner forgets the old graph.
  Problem other = np;
  other.start = {-0.3, 0.2, 0.1, 0.0};
  other.goal = {0.3, -0.2, 0.0, 0.1};
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(a.si);
  ompl::base::ScopedState<> start(a.si), goal(a.si);
  for (std::size_t i = 0; i < 4; ++i) {
    start[i] = other.start[i];
    goal[i] = other.goal[i];
  }
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(a.pdef->getOptimizationObjective());
  planner.setProblemDefinition(pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ompl::base::IterationTerminationCondition(5000)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto path =
      testing::toPoints(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), 4);
  EXPECT_TRUE(pathIsValid(other, path));
}

TEST(JITstar, ModulesCanBeSwitchedOff) {
  const Problem problem = makeNarrowPassage(4);
  const PlanRun run = solve(problem, 20000, 1, [](JITstar& p) {
    p.setUseJitEdge(false);
    p.setUseJitSample(false);
  });
  expectSolvedAndValid(problem, run);
  EXPECT_EQ(run.stats.jitEdgeShortcuts, 0u);
  EXPECT_EQ(run.stats.jitEdgeSurrogates, 0u);
  EXPECT_EQ(run.stats.jitSamples, 0u);
  const PlanRun on = solve(problem, 20000, 1);
  EXPECT_GT(on.stats.jitEdgeShortcuts, 0u);
}

TEST(JITstar, StartEqualToGoalIsAZeroLengthSolution) {
  Problem problem = makeNarrowPassage(2);
  problem.goal = problem.start;
  const PlanRun run = solve(problem, 100, 1);
  ASSERT_EQ(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_DOUBLE_EQ(run.cost, 0.0);
}

TEST(JITstar, InvalidStartIsReported) {
  Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  // Move the start into the wall after the setup (validate() would refuse the file).
  auto* start = setup.pdef->getStartState(0)->as<ompl::base::RealVectorStateSpace::StateType>();
  start->values[0] = 0.0;
  JITstar planner(setup.si);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  EXPECT_EQ(planner.solve(ompl::base::IterationTerminationCondition(100)),
            ompl::base::PlannerStatus::INVALID_START);
}

TEST(JITstar, InvalidGoalIsReported) {
  Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  auto* goal = setup.pdef->getGoal()
                   ->as<ompl::base::GoalState>()
                   ->getState()
                   ->as<ompl::base::RealVectorStateSpace::StateType>();
  goal->values[0] = 0.0;
  JITstar planner(setup.si);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  EXPECT_EQ(planner.solve(ompl::base::IterationTerminationCondition(100)),
            ompl::base::PlannerStatus::INVALID_GOAL);
}

TEST(JITstar, UnreachableGoalEndsWithoutExactSolution) {
  // A wall with no passage: the budget ends the search, no exact path is claimed.
  Problem problem = makeNarrowPassage(4);
  problem.boxes.clear();
  problem.boxes.push_back({{0.0, 0.0, 0.0, 0.0}, {0.2, 1.0, 1.0, 1.0}});
  const PlanRun run = solve(problem, 20000, 1);
  EXPECT_NE(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(std::isinf(run.stats.bestCost));
}

TEST(JITstar, RejectsInvalidParameters) {
  auto setup = makeSetup(makeNarrowPassage(2));
  JITstar planner(setup.si);
  EXPECT_THROW(planner.setBatchSize(0), ompl::Exception);
  EXPECT_THROW(planner.setRewireFactor(-1.0), ompl::Exception);
  EXPECT_THROW(planner.setRewireFactor(std::nan("")), ompl::Exception);
  EXPECT_THROW(planner.setJitSampleDensity(0.5), ompl::Exception);
  EXPECT_THROW(planner.setAlpha(1.5), ompl::Exception);
  EXPECT_THROW(planner.setInitialSparseChecks(0), ompl::Exception);
}

TEST(JITstar, RDiscGraphAlsoSolves) {
  const Problem problem = makeNarrowPassage(4);
  const PlanRun run = solve(problem, 20000, 2, [](JITstar& p) { p.setUseKNearest(false); });
  expectSolvedAndValid(problem, run);
}

}  // namespace
}  // namespace jitstar

namespace jitstar {
namespace {

TEST(JITstarMotionHook, PenaltyIsANoOpAtAlphaOneAndKeepsPathsValidBelowIt) {
  const Problem problem = makeNarrowPassage(4);
  // A penalty that grows with |y|: with alpha < 1 it biases the keys, at alpha = 1 it is
  // ignored.
  const auto penalty = [](const ompl::base::State* s) {
    return 10.0 * std::abs(s->as<ompl::base::RealVectorStateSpace::StateType>()->values[1]);
  };
  const PlanRun plain = solve(problem, 20000, 8);
  const PlanRun ignored = solve(problem, 20000, 8, [&](JITstar& p) { p.setStatePenalty(penalty); });
  EXPECT_EQ(plain.path, ignored.path);
  const PlanRun mixed = solve(problem, 20000, 8, [&](JITstar& p) {
    p.setStatePenalty(penalty);
    p.setAlpha(0.5);
  });
  expectSolvedAndValid(problem, mixed);
}

}  // namespace
}  // namespace jitstar
