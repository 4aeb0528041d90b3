// Goal regions sampled during the solve: JIT* starts with one sample of a sampleable
// region and takes goal_samples_per_batch more at each batch, so that a better goal drawn
// later shortens the solution; sets of goal states give all their states at the start.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>

#include <cmath>
#include <memory>
#include <vector>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

using RV = ompl::base::RealVectorStateSpace::StateType;

/** A goal region of a few points, sampled in a fixed order (cycling): the first is far
 *  from the start, the later ones near it. */
class PointsRegion : public ompl::base::GoalSampleableRegion {
 public:
  PointsRegion(const ompl::base::SpaceInformationPtr& si, std::vector<std::vector<double>> points)
      : GoalSampleableRegion(si), points_(std::move(points)) {
    setThreshold(1e-9);
  }
  double distanceGoal(const ompl::base::State* s) const override {
    const auto* v = s->as<RV>()->values;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : points_) best = std::min(best, std::hypot(v[0] - p[0], v[1] - p[1]));
    return best;
  }
  void sampleGoal(ompl::base::State* s) const override {
    const auto& p = points_[draws_++ % points_.size()];
    s->as<RV>()->values[0] = p[0];
    s->as<RV>()->values[1] = p[1];
  }
  unsigned int maxSampleCount() const override { return 1000; }
  unsigned int draws() const { return draws_; }

 private:
  std::vector<std::vector<double>> points_;
  mutable unsigned int draws_{0};
};

struct GoalRun {
  double cost{std::numeric_limits<double>::infinity()};
  std::uint64_t goalStates{0};
  bool exact{false};
};

GoalRun solveWith(
    const std::function<ompl::base::GoalPtr(const ompl::base::SpaceInformationPtr&)>& goal,
    unsigned int perBatch, unsigned int iterations = 3000) {
  Problem problem;
  problem.type = "custom";
  problem.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
  problem.start = {-0.9, 0.0};
  problem.goal = {0.9, 0.9};
  problem.resolution = 1e-3;
  auto setup = makeSetup(problem);
  setup.pdef->clearGoal();
  setup.pdef->setGoal(goal(setup.si));
  JITstar planner(setup.si);
  planner.setSeed(5);
  planner.setGoalSamplesPerBatch(perBatch);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto status = planner.solve(ompl::base::IterationTerminationCondition(iterations));
  GoalRun run;
  run.exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
  run.cost = planner.statistics().bestCost;
  run.goalStates = planner.statistics().goalStates;
  return run;
}

// Far goal first (distance 1.8 + 0.9 in y: about 2.01 from the start), a near one (0.4
// away) second.
const std::vector<std::vector<double>> kPoints{{0.9, 0.9}, {-0.5, 0.0}};

TEST(GoalSampling, LaterSamplesOfARegionShortenTheSolution) {
  const auto region = [](const ompl::base::SpaceInformationPtr& si) {
    return std::make_shared<PointsRegion>(si, kPoints);
  };
  const GoalRun once = solveWith(region, 0);
  const GoalRun later = solveWith(region, 1);
  ASSERT_TRUE(once.exact);
  ASSERT_TRUE(later.exact);
  EXPECT_EQ(once.goalStates, 1u);
  EXPECT_GT(later.goalStates, 1u);
  // Only the far goal: the solution cannot be shorter than the straight line to it.
  EXPECT_GE(once.cost, std::hypot(1.8, 0.9) - 1e-9);
  // With the near goal drawn at a batch: the straight line to it (free space).
  EXPECT_NEAR(later.cost, 0.4, 1e-6);
}

TEST(GoalSampling, SetsOfGoalStatesGiveEveryStateAtTheStart) {
  const auto states = [](const ompl::base::SpaceInformationPtr& si) {
    auto goal = std::make_shared<ompl::base::GoalStates>(si);
    for (const auto& p : kPoints) {
      ompl::base::ScopedState<> s(si);
      s[0] = p[0];
      s[1] = p[1];
      goal->addState(s);
    }
    return goal;
  };
  // No batch is needed: the near goal is there from the start (goal_samples_per_batch
  // does not apply to sets of states).
  const GoalRun run = solveWith(states, 0, 200);
  ASSERT_TRUE(run.exact);
  EXPECT_EQ(run.goalStates, 2u);
  EXPECT_NEAR(run.cost, 0.4, 1e-6);
}

TEST(GoalSampling, IsAPlannerParameter) {
  Problem problem;
  problem.type = "custom";
  problem.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
  problem.start = {-0.9, 0.0};
  problem.goal = {0.9, 0.9};
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  EXPECT_TRUE(planner.params().setParam("goal_samples_per_batch", "3"));
  EXPECT_EQ(planner.getGoalSamplesPerBatch(), 3u);
}

}  // namespace
}  // namespace jitstar
