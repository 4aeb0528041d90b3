// JIT* on the Panda with and without the motion-performance module: goal optimisation,
// D_tanh in the keys (alpha < 1), danger-field sampling and path refinement.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>

#include "jitstar/JITstar.h"
#include "jitstar/ManipulabilityObjective.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using Eigen::VectorXd;

std::shared_ptr<const RobotModel> panda() {
  static const auto model = std::make_shared<const RobotModel>(RobotModel::panda());
  return model;
}

/** Joint limits, the danger field (as a self-collision stand-in) and a box in (q1, q2)
 *  that blocks the straight line from start to goal. The shortest way around it passes
 *  close to the shoulder singularity q2 = 0 (joint axes 1 and 3 aligned). */
constexpr double kBoxLow[2] = {0.2, -1.3};
constexpr double kBoxHigh[2] = {0.6, -0.08};
constexpr double kMargin = 0.02;  // the planner sees the box this much larger

bool valid(const VectorXd& q) {
  if (!panda()->withinLimits(q)) return false;
  for (int i = 0; i < 2; ++i)
    if (q[i] <= kBoxLow[i] - kMargin || q[i] >= kBoxHigh[i] + kMargin) return true;
  return false;
}

/** Discrete check every 0.005 rad (< kMargin): no sample-free gap reaches the box. */
bool motionValid(const VectorXd& a, const VectorXd& b) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.005)));
  for (int i = 0; i <= steps; ++i)
    if (!valid(a + (static_cast<double>(i) / steps) * (b - a))) return false;
  return true;
}

/** Exact re-validation: the segment's (q1, q2) projection misses the open box (slab
 *  test) and both ends are within the limits (they are convex). */
bool exactMotionValid(const VectorXd& a, const VectorXd& b) {
  if (!panda()->withinLimits(a) || !panda()->withinLimits(b)) return false;
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 2; ++i) {
    const double d = b[i] - a[i];
    if (d == 0.0) {
      if (a[i] <= kBoxLow[i] || a[i] >= kBoxHigh[i]) return true;
      continue;
    }
    double lo = (kBoxLow[i] - a[i]) / d, hi = (kBoxHigh[i] - a[i]) / d;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return !(t0 < t1);
}

VectorXd startConfiguration() {
  VectorXd q(7);
  q << 0.0, -0.3, 0.0, -2.356, 0.0, 1.571, 0.785;
  return q;
}

VectorXd goalConfiguration() {
  VectorXd q(7);
  q << 1.0, -0.3, 0.4, -0.6, 0.3, 0.9, 0.785;  // sigma_min 0.018: nearly stretched
  return q;
}

struct Outcome {
  bool solved{false};
  double minSigma{0.0};
  std::vector<VectorXd> path;
};

Outcome plan(std::uint32_t seed, bool motionPerformance, bool goalAndRefinement,
             unsigned int iterations = 1000, double weight = 0.0) {
  const auto model = panda();
  auto space = std::make_shared<ob::RealVectorStateSpace>(7);
  ob::RealVectorBounds bounds(7);
  for (unsigned int i = 0; i < 7; ++i) {
    bounds.setLow(i, model->lowerLimits()[i]);
    bounds.setHigh(i, model->upperLimits()[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const auto toQ = [](const ob::State* s) {
    return VectorXd(
        Eigen::Map<const VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, 7));
  };
  si->setStateValidityChecker([toQ](const ob::State* s) { return valid(toQ(s)); });
  si->setStateValidityCheckingResolution(0.0004);  // about 0.005 rad
  si->setup();

  MotionPerformanceOptions options;
  options.enabled = motionPerformance;
  VectorXd goal = goalConfiguration();
  if (goalAndRefinement) goal = optimiseGoal(*model, goal, valid, options.goal).q;
  ob::ScopedState<> start(space), target(space);
  for (unsigned int i = 0; i < 7; ++i) {
    start[i] = startConfiguration()[i];
    target[i] = goal[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, target);
  if (weight > 0.0) {
    pdef->setOptimizationObjective(std::make_shared<ManipulabilityObjective>(
        si, makeManipulabilityPenalty(model, space, options.manipulability), weight, 0.05));
  } else {
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  }
  JITstar planner(si);
  planner.setSeed(seed);
  applyMotionPerformance(planner, model, options);
  planner.setProblemDefinition(pdef);
  planner.setup();
  Outcome out;
  out.solved = planner.solve(ob::IterationTerminationCondition(iterations)) ==
               ob::PlannerStatus::EXACT_SOLUTION;
  if (!out.solved) return out;
  for (const auto* s : pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates())
    out.path.push_back(toQ(s));
  if (goalAndRefinement) {
    PathRefinementOptions refinement = options.refinement;
    refinement.seed = seed;
    out.path = refinePath(*model, out.path, valid, motionValid, refinement).path;
  }
  out.minSigma = minSigmaMinAlongPath(*model, out.path, 0.05);
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(MotionPerformancePlan, RaisesTheMedianMinSigmaOnThePanda) {
  ASSERT_LT(panda()->sigmaMin(0, goalConfiguration()), 0.05);
  ASSERT_TRUE(valid(startConfiguration()));
  ASSERT_TRUE(valid(goalConfiguration()));
  std::vector<double> off, on;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    for (bool module : {false, true}) {
      const Outcome run = plan(seed, module, module);
      ASSERT_TRUE(run.solved);
      // Re-validate the path, motion by motion.
      for (std::size_t i = 1; i < run.path.size(); ++i)
        ASSERT_TRUE(exactMotionValid(run.path[i - 1], run.path[i])) << "motion " << i;
      EXPECT_EQ(run.path.front(), startConfiguration());
      (module ? on : off).push_back(run.minSigma);
    }
  }
  // Measured (seeds 1-5, 1000 iterations): 0.0178 off, 0.0193 on. The minimum lies at
  // the goal here, so the gain is the goal optimisation's.
  EXPECT_GT(median(on), median(off));
  RecordProperty("median_min_sigma_off", std::to_string(median(off)));
  RecordProperty("median_min_sigma_on", std::to_string(median(on)));
}

}  // namespace
}  // namespace jitstar
