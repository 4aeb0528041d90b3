// Expansion sampling: a goal at the closed end of a narrow corridor has no valid edge to
// uniform samples; the reverse search stalls at the goal until expansion samples lead it
// out along the corridor.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <cmath>
#include <stdexcept>

#include "PlannerHarness.h"
#include "PlannerInternals.h"
#include "jitstar/Problem.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

/** R^n, bounds [-1, 1]^n, the goal at the closed end of a straight corridor along x0
 *  (interior x0 in [-half, length], |x_i| < half for the other axes, walls `wall` thick,
 *  open at x0 = length); the start outside, near a corner. */
Problem corridorProblem(std::size_t n, double half = 0.05, double length = 0.4,
                        double wall = 0.05) {
  Problem p;
  p.bounds.assign(n, {-1.0, 1.0});
  p.start.assign(n, -0.8);
  p.goal.assign(n, 0.0);
  p.resolution = 1e-3;
  const double outer = half + wall;
  Box cap;  // behind the goal
  cap.center.assign(n, 0.0);
  cap.widths.assign(n, 2.0 * outer);
  cap.center[0] = -half - 0.5 * wall;
  cap.widths[0] = wall;
  p.boxes.push_back(cap);
  for (std::size_t axis = 1; axis < n; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      Box side;
      side.center.assign(n, 0.0);
      side.widths.assign(n, 2.0 * outer);
      side.center[0] = 0.5 * (length - outer);
      side.widths[0] = length + outer;
      side.center[axis] = sign * (half + 0.5 * wall);
      side.widths[axis] = wall;
      p.boxes.push_back(side);
    }
  }
  p.validate();
  return p;
}

TEST(ExpansionSampling, TheCorridorIsClosedButAtItsMouth) {
  const Problem p = corridorProblem(6);
  std::vector<double> x(6, 0.0);
  x[0] = 0.3;  // inside
  EXPECT_TRUE(p.isValid(x.data()));
  x[1] = 0.07;  // in a side wall
  EXPECT_FALSE(p.isValid(x.data()));
  x[1] = 0.0;
  x[0] = -0.07;  // in the cap
  EXPECT_FALSE(p.isValid(x.data()));
  x[0] = 0.45;  // beyond the mouth
  x[2] = 0.5;
  EXPECT_TRUE(p.isValid(x.data()));
}

TEST(ExpansionSampling, LeadsTheReverseSearchOutOfAGoalPocket) {
  const Problem problem = corridorProblem(6);
  constexpr unsigned int kIterations = 150000;
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto with = testing::solve(problem, kIterations, seed);
    ASSERT_EQ(with.status, ompl::base::PlannerStatus::EXACT_SOLUTION)
        << with.stats.batches << " batches " << with.stats.stalledBatches << " stalled "
        << with.stats.expansionSamples << " expansion samples " << with.stats.vertices
        << " vertices " << with.stats.edgeCollisionChecks << " edges";
    // The path leaves the corridor at its mouth, next to the walls' end faces: it may
    // clip a corner between two check points, which the exact re-validation rejects.
    EXPECT_TRUE(testing::validAtResolution(problem, with.path));
    double length = 0.0;
    for (std::size_t i = 1; i < with.path.size(); ++i) {
      double d2 = 0.0;
      for (std::size_t k = 0; k < with.path[i].size(); ++k)
        d2 += (with.path[i][k] - with.path[i - 1][k]) * (with.path[i][k] - with.path[i - 1][k]);
      length += std::sqrt(d2);
    }
    EXPECT_NEAR(length, with.cost, 1e-9);
    EXPECT_GT(with.stats.stalledBatches, 0u);
    EXPECT_GT(with.stats.expansionSamples, 0u);

    // Without it, as many samples end at the goal: uniform samples never see into the
    // corridor.
    auto setup = makeSetup(problem);
    JITstar without(setup.si);
    without.setSeed(seed);
    without.setExpansionFraction(0.0);
    without.setProblemDefinition(setup.pdef);
    without.setup();
    const auto status = without.solve(ompl::base::PlannerTerminationCondition(
        [&] { return without.statistics().samples >= with.stats.samples; }));
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GE(without.statistics().samples, with.stats.samples);
    EXPECT_EQ(without.statistics().stalledBatches, 0u);
    EXPECT_EQ(without.statistics().expansionSamples, 0u);
  }
}

/** R^n that counts the states it has handed out and not yet taken back. */
class CountingSpace : public ompl::base::RealVectorStateSpace {
 public:
  using RealVectorStateSpace::RealVectorStateSpace;
  ompl::base::State* allocState() const override {
    ++live;
    return RealVectorStateSpace::allocState();
  }
  void freeState(ompl::base::State* s) const override {
    --live;
    RealVectorStateSpace::freeState(s);
  }
  mutable long live{0};
};

TEST(ExpansionSampling, AThrowingValidityCheckerLeaksNoState) {
  const Problem problem = corridorProblem(3);
  auto space = std::make_shared<CountingSpace>(3);
  ompl::base::RealVectorBounds bounds(3);
  bounds.setLow(-1.0);
  bounds.setHigh(1.0);
  space->setBounds(bounds);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  bool armed = false;
  si->setStateValidityChecker([&](const ompl::base::State* s) {
    if (armed) throw std::runtime_error("validity checker failed");
    return problem.isValid(s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
  });
  si->setStateValidityCheckingResolution(problem.resolution);
  si->setup();
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  {
    ompl::base::ScopedState<> start(si), goal(si);
    for (unsigned int d = 0; d < 3; ++d) {
      start[d] = problem.start[d];
      goal[d] = problem.goal[d];
    }
    pdef->setStartAndGoalStates(start, goal);
  }
  pdef->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si));
  const long before = space->live;
  {
    JITstar planner(si);
    planner.setSeed(1);
    planner.setProblemDefinition(pdef);
    planner.setup();
    JITstar::Impl::TestAccess impl(planner);
    ASSERT_TRUE(impl.started());
    impl.graph().startBatch(impl.informedMeasure());
    impl.restartReverseSearch();
    // The first expansion sample's collision check throws.
    armed = true;
    EXPECT_THROW(impl.sampleExpansion(10), std::runtime_error);
    armed = false;
  }
  EXPECT_EQ(space->live, before);
}

TEST(ExpansionSampling, AnOpenProblemNeverStalls) {
  // Straight line from start to goal: the first batch's reverse search reaches the start.
  Problem p;
  p.bounds.assign(4, {0.0, 1.0});
  p.start.assign(4, 0.1);
  p.goal.assign(4, 0.9);
  const auto run = testing::solve(p, 2000, 5);
  ASSERT_EQ(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(run.stats.expansionSamples, 0u);
}

TEST(ExpansionSampling, TheFractionIsAParameterInZeroToOne) {
  const Problem problem = corridorProblem(3);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  EXPECT_DOUBLE_EQ(planner.getExpansionFraction(), 0.5);
  EXPECT_TRUE(planner.params().setParam("expansion_fraction", "0.25"));
  EXPECT_DOUBLE_EQ(planner.getExpansionFraction(), 0.25);
  EXPECT_THROW(planner.setExpansionFraction(-0.1), ompl::Exception);
  EXPECT_THROW(planner.setExpansionFraction(1.5), ompl::Exception);
  EXPECT_DOUBLE_EQ(planner.getExpansionFraction(), 0.25);
}

}  // namespace
}  // namespace jitstar
