#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "jitstar/Problem.h"
#include "problems/BoxValidityChecker.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using jitstar::testing::pathIsValid;

TEST(MakeSetup, BuildsTheSpaceStartGoalAndObjective) {
  const Problem p = makeRandomRectangles(8, 4);
  const ProblemSetup s = makeSetup(p);
  ASSERT_TRUE(s.si && s.pdef);
  EXPECT_TRUE(s.si->isSetup());
  EXPECT_EQ(s.si->getStateDimension(), 8u);
  const auto* space = s.si->getStateSpace()->as<ob::RealVectorStateSpace>();
  for (unsigned int d = 0; d < 8; ++d) {
    EXPECT_EQ(space->getBounds().low[d], -0.5);
    EXPECT_EQ(space->getBounds().high[d], 0.5);
  }
  EXPECT_DOUBLE_EQ(s.si->getStateValidityCheckingResolution(), 5e-6);
  EXPECT_NEAR(s.si->getStateSpace()->getLongestValidSegmentLength(), 5e-6 * std::sqrt(8.0), 1e-15);

  ASSERT_EQ(s.pdef->getStartStateCount(), 1u);
  const double* start = s.pdef->getStartState(0)->as<ob::RealVectorStateSpace::StateType>()->values;
  EXPECT_EQ(std::vector<double>(start, start + 8), p.start);
  auto goal = std::dynamic_pointer_cast<ob::GoalState>(s.pdef->getGoal());
  ASSERT_TRUE(goal);
  const double* g = goal->getState()->as<ob::RealVectorStateSpace::StateType>()->values;
  EXPECT_EQ(std::vector<double>(g, g + 8), p.goal);
  EXPECT_TRUE(std::dynamic_pointer_cast<ob::PathLengthOptimizationObjective>(
      s.pdef->getOptimizationObjective()));
}

TEST(MakeSetup, CheckerAgreesWithProblemIsValid) {
  for (const Problem& p :
       {makeNarrowPassage(4), makeRandomRectangles(4, 1), makeRandomRectangles(16, 2)}) {
    const ProblemSetup s = makeSetup(p);
    const std::size_t n = p.dimension();
    std::mt19937_64 rng(123);
    std::uniform_real_distribution<double> u(-0.55, 0.55);
    ob::ScopedState<ob::RealVectorStateSpace> state(s.si->getStateSpace());
    int invalid = 0;
    auto check = [&](const std::vector<double>& x) {
      for (std::size_t d = 0; d < n; ++d) state[d] = x[d];
      const bool expected = p.isValid(x.data());
      invalid += expected ? 0 : 1;
      ASSERT_EQ(s.si->isValid(state.get()), expected);
    };
    for (int i = 0; i < 20000; ++i) {
      std::vector<double> x(n);
      for (double& v : x) v = u(rng);
      check(x);
    }
    // Box corners and faces exactly: the boundary belongs to the box in both tests.
    for (const Box& b : p.boxes) {
      std::vector<double> corner(n), face = b.center;
      for (std::size_t d = 0; d < n; ++d) corner[d] = b.center[d] + 0.5 * b.widths[d];
      face[0] = b.center[0] - 0.5 * b.widths[0];
      check(corner);
      check(face);
    }
    EXPECT_GT(invalid, 0);
  }
}

TEST(MakeSetup, MotionValidatorSeesTheWall) {
  const Problem p = makeNarrowPassage(4);
  const ProblemSetup s = makeSetup(p);
  ob::ScopedState<ob::RealVectorStateSpace> a(s.si->getStateSpace()), b(s.si->getStateSpace()),
      c(s.si->getStateSpace());
  for (unsigned int d = 0; d < 4; ++d) {
    a[d] = p.start[d];
    b[d] = p.goal[d];
    c[d] = 0.0;
  }
  EXPECT_FALSE(s.si->checkMotion(a.get(), b.get()));
  c[0] = -0.1;
  c[1] = 0.1;
  EXPECT_TRUE(s.si->checkMotion(a.get(), c.get()));
}

TEST(MakeSetup, OmplPlannerFindsPathThatRevalidates) {
  const Problem p = makeNarrowPassage(4);
  const ProblemSetup s = makeSetup(p);
  auto planner = std::make_shared<og::RRTConnect>(s.si);
  planner->setRange(0.5);
  planner->setProblemDefinition(s.pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(20.0));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  auto path = std::dynamic_pointer_cast<og::PathGeometric>(s.pdef->getSolutionPath());
  ASSERT_TRUE(path);
  std::vector<std::vector<double>> waypoints;
  for (const ob::State* st : path->getStates()) {
    const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    waypoints.emplace_back(v, v + 4);
  }
  EXPECT_TRUE(pathIsValid(p, waypoints));
  EXPECT_NEAR(validatePath(p, waypoints).length, path->length(), 1e-9);
}

TEST(BoxValidityChecker, MatchesRawCoordinates) {
  const Problem p = makeNarrowPassage(3);
  const ProblemSetup s = makeSetup(p);
  const BoxValidityChecker checker(s.si, p);
  EXPECT_EQ(checker.dimension(), 3u);
  const double inPassage[] = {0.0, 0.1, 0.4}, inWall[] = {0.0, 0.0, 0.4},
               outside[] = {0.0, 0.1, 0.6};
  EXPECT_TRUE(checker.isValid(inPassage));
  EXPECT_FALSE(checker.isValid(inWall));
  EXPECT_FALSE(checker.isValid(outside));
}

}  // namespace
}  // namespace jitstar
