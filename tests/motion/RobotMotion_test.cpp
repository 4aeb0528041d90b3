// The motion-performance module on the Panda: danger field, D_tanh penalty, null-space
// goal optimisation and path refinement.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "jitstar/DangerField.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using Eigen::VectorXd;

const RobotModel& panda() {
  static const RobotModel model = RobotModel::panda();
  return model;
}

VectorXd randomConfiguration(const RobotModel& m, std::mt19937& rng) {
  VectorXd q(static_cast<Eigen::Index>(m.dof()));
  for (Eigen::Index i = 0; i < q.size(); ++i)
    q[i] = std::uniform_real_distribution<double>(m.lowerLimits()[i], m.upperLimits()[i])(rng);
  return q;
}

/** Within limits and below the danger field's threshold (a stand-in for collisions). */
bool valid(const VectorXd& q) {
  return panda().withinLimits(q) && assessDanger(panda(), q, DangerFieldParams{}).acceptable;
}

/** Straight motion checked every 0.01 rad. */
bool motionValid(const VectorXd& a, const VectorXd& b) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
  for (int i = 0; i <= steps; ++i)
    if (!valid(a + (static_cast<double>(i) / steps) * (b - a))) return false;
  return true;
}

TEST(PandaDangerField, ZeroConfigurationByHand) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  // At q = 0 the joint origins are (0,0,0), (0,0,0.333) twice, (0,0,0.649),
  // (0.0825,0,0.649), (0,0,1.033) twice, (0.088,0,1.033) and the hand (0.088,0,0.926).
  // Merging links shorter than 0.1 leaves 4 links: z 0-0.333, 0.333-0.649, 0.649-1.033
  // and (0,0,1.033)-(0.088,0,0.926). d(0, 2) = 0.316; d(1, 3) is from (0,0,0.649) to
  // the hand point: sqrt(0.088^2 + 0.277^2).
  const VectorXd q = VectorXd::Zero(7);
  const auto links = armLinks(panda(), q, 0.1);
  ASSERT_EQ(links.size(), 1u);
  ASSERT_EQ(links[0].size(), 4u);
  const double kappa = 1.8e-3;
  const double expected = kappa / 0.316 + kappa / std::hypot(0.088, 0.277);
  EXPECT_NEAR(withinArmRisk(links[0], kappa), expected, 1e-9);
  const auto assessment = assessDanger(panda(), q, DangerFieldParams{});
  EXPECT_TRUE(assessment.acceptable);
  EXPECT_NEAR(assessment.maxWithinArm, expected, 1e-9);
  // Elbow folded back fully and the wrist bent toward the base: the hand comes down
  // next to the upper arm, above lambda.
  VectorXd folded = q;
  folded[3] = -3.0;
  folded[5] = 3.0;
  EXPECT_FALSE(assessDanger(panda(), folded, DangerFieldParams{}).acceptable);
}

TEST(PandaDangerField, FilterAndPenaltyOnStates) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  auto model = std::make_shared<const RobotModel>(panda());
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(7);
  const auto filter = makeDangerFieldFilter(model, space);
  ManipulabilityParams params;
  const auto penalty = makeManipulabilityPenalty(model, space, params);
  std::mt19937 rng(4);
  ompl::base::State* s = space->allocState();
  for (int i = 0; i < 50; ++i) {
    const VectorXd q = randomConfiguration(*model, rng);
    for (unsigned int j = 0; j < 7; ++j)
      s->as<ompl::base::RealVectorStateSpace::StateType>()->values[j] = q[j];
    EXPECT_EQ(filter(s), assessDanger(*model, q, DangerFieldParams{}).acceptable);
    // The hook's compiled kinematics (ArmKinematics) agree with the model's to rounding.
    const double reference = manipulabilityPenalty(model->sigmaMin(0, q), 0.1, 0.01);
    EXPECT_NEAR(penalty(s), reference, 1e-9 * reference);
  }
  space->freeState(s);
  EXPECT_THROW(makeDangerFieldFilter(model, std::make_shared<ompl::base::RealVectorStateSpace>(6)),
               std::invalid_argument);
  EXPECT_THROW(makeManipulabilityPenalty(nullptr, space, params), std::invalid_argument);
}

TEST(NullSpaceGoal, KeepsThePoseAndNeverLowersSigmaMin) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  std::mt19937 rng(3);
  int tried = 0, improved = 0;
  while (tried < 12) {
    const VectorXd goal = randomConfiguration(panda(), rng);
    if (panda().sigmaMin(0, goal) > 0.05 || !valid(goal)) continue;
    ++tried;
    GoalOptimisationOptions options;
    options.seed = static_cast<std::uint32_t>(tried);
    const auto result = optimiseGoal(panda(), goal, valid, options);
    const Eigen::Isometry3d before = panda().endEffectorPose(0, goal);
    const Eigen::Isometry3d after = panda().endEffectorPose(0, result.q);
    EXPECT_LE((before.translation() - after.translation()).norm(), 1e-6);
    EXPECT_LE(Eigen::AngleAxisd(before.linear() * after.linear().transpose()).angle(), 1e-6);
    EXPECT_NEAR(result.sigmaBefore, panda().sigmaMin(0, goal), 1e-15);
    EXPECT_NEAR(result.sigmaAfter, panda().sigmaMin(0, result.q), 1e-15);
    EXPECT_GE(result.sigmaAfter, result.sigmaBefore);
    EXPECT_TRUE(valid(result.q));
    improved += result.sigmaAfter > result.sigmaBefore + 1e-4;
  }
  // The self-motion of a 7-DOF arm has room to improve most near-singular goals.
  EXPECT_GE(improved, 8);
}

TEST(NullSpaceGoal, ThresholdValidityAndBadInput) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  std::mt19937 rng(5);
  VectorXd goal;
  do goal = randomConfiguration(panda(), rng);
  while (panda().sigmaMin(0, goal) < 0.1 || !valid(goal));
  // Above the threshold: untouched unless always on.
  GoalOptimisationOptions options;
  EXPECT_EQ(optimiseGoal(panda(), goal, valid, options).q, goal);
  options.alwaysOptimise = true;
  const auto always = optimiseGoal(panda(), goal, valid, options);
  EXPECT_GE(always.sigmaAfter, always.sigmaBefore);
  EXPECT_GT(always.candidates, 0u);
  // Nothing valid: the input comes back.
  const auto none = optimiseGoal(
      panda(), goal, [](const VectorXd&) { return false; }, options);
  EXPECT_EQ(none.q, goal);
  EXPECT_EQ(none.validCandidates, 0u);
  EXPECT_THROW(optimiseGoal(panda(), VectorXd::Zero(6), valid), std::invalid_argument);
  VectorXd bad = goal;
  bad[2] = std::nan("");
  EXPECT_THROW(optimiseGoal(panda(), bad, valid), std::invalid_argument);
}

TEST(NullSpacePath, BelowEndsMovesOnlyStatesWorseConditionedThanTheEnds) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  std::mt19937 rng(5);
  int checked = 0;
  std::size_t untouched = 0;
  for (int attempt = 0; attempt < 400 && checked < 3; ++attempt) {
    const VectorXd a = randomConfiguration(panda(), rng);
    const VectorXd b = a + 0.8 * (randomConfiguration(panda(), rng) - a);
    if (!valid(a) || !valid(b) || !motionValid(a, b)) continue;
    const std::vector<VectorXd> path{a, b};
    const double ceiling = std::min(minSigmaMin(panda(), a), minSigmaMin(panda(), b));
    PathRefinementOptions options;  // belowEnds by default
    options.seed = static_cast<std::uint32_t>(attempt + 1);
    const auto result = refinePath(panda(), path, valid, motionValid, options);
    const auto dense = interpolatePath(path, options.resolution);
    ASSERT_EQ(dense.size(), result.path.size());
    std::size_t below = 0;
    for (std::size_t i = 1; i + 1 < dense.size(); ++i) {
      if (minSigmaMin(panda(), dense[i]) < ceiling) {
        ++below;
      } else {
        // Never moved: a state changes only by a move, and it moves only below the ends.
        EXPECT_EQ(result.path[i], dense[i]) << "state " << i << ", attempt " << attempt;
        ++untouched;
      }
    }
    // Paths whose interior dips below both ends and that the refinement changed.
    if (below == 0 || result.moved == 0) continue;
    ++checked;
    // The paper's refinement moves states that this one leaves.
    options.belowEnds = false;
    EXPECT_GT(refinePath(panda(), path, valid, motionValid, options).moved, result.moved);
  }
  EXPECT_EQ(checked, 3);
  EXPECT_GT(untouched, 0u);
}

TEST(NullSpacePath, RefinedPathsStayValidAndNeverLowerMinSigma) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  std::mt19937 rng(8);
  for (int trial = 0; trial < 3; ++trial) {
    VectorXd a, b;
    do {
      a = randomConfiguration(panda(), rng);
      b = a + 0.8 * (randomConfiguration(panda(), rng) - a);
    } while (!valid(a) || !valid(b) || !motionValid(a, b));
    const std::vector<VectorXd> path{a, b};
    PathRefinementOptions options;
    options.seed = static_cast<std::uint32_t>(trial + 1);
    options.belowEnds = false;  // the paper's refinement: every interior state
    const auto result = refinePath(panda(), path, valid, motionValid, options);
    ASSERT_GE(result.path.size(), 3u);
    EXPECT_EQ(result.path.front(), a);
    EXPECT_EQ(result.path.back(), b);
    EXPECT_GT(result.moved, 0u);
    // Re-validate every state and motion.
    for (std::size_t i = 0; i < result.path.size(); ++i) {
      EXPECT_TRUE(valid(result.path[i])) << i;
      if (i > 0) {
        EXPECT_TRUE(motionValid(result.path[i - 1], result.path[i])) << i;
      }
    }
    // Each state's sigma_min did not drop, so neither did the minimum over the states.
    const auto dense = interpolatePath(path, options.resolution);
    ASSERT_EQ(dense.size(), result.path.size());
    double before = 1e9, after = 1e9;
    for (std::size_t i = 0; i < dense.size(); ++i) {
      EXPECT_GE(minSigmaMin(panda(), result.path[i]), minSigmaMin(panda(), dense[i]));
      before = std::min(before, minSigmaMin(panda(), dense[i]));
      after = std::min(after, minSigmaMin(panda(), result.path[i]));
    }
    EXPECT_GE(after, before);
    EXPECT_GE(minSigmaMinAlongPath(panda(), result.path, 0.01),
              minSigmaMinAlongPath(panda(), path, 0.01) - 1e-3);
    // Null-space steps leave the hand where it was to first order.
    for (std::size_t i = 0; i < dense.size(); ++i)
      EXPECT_LE((panda().endEffectorPose(0, dense[i]).translation() -
                 panda().endEffectorPose(0, result.path[i]).translation())
                    .norm(),
                0.05);
  }
}

TEST(NullSpacePath, AnInterpolatedPathThatFailsAMotionCheckIsReturnedAsGiven) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  // One segment along joint 1 from 0.1 to 0.4 (refinement interpolates at 0.05 rad). A
  // thin obstacle around q1 of the fourth interpolated state lies between the segment's
  // own check points (motionValid below checks only the ends of a motion, as a coarse
  // checker would) but on that state.
  VectorXd a = VectorXd::Zero(7), b = VectorXd::Zero(7);
  a << 0.1, -0.5, 0.0, -2.0, 0.0, 1.5, 0.7;
  b = a;
  b[0] = 0.4;
  const double wall = interpolatePath({a, b}, PathRefinementOptions{}.resolution).at(3)[0];
  const auto thin = [wall](const VectorXd& x) { return std::abs(x[0] - wall) > 1e-6; };
  const auto ends = [&](const VectorXd& p, const VectorXd& q) { return thin(p) && thin(q); };
  ASSERT_TRUE(ends(a, b));
  const std::vector<VectorXd> path{a, b};
  const auto result = refinePath(panda(), path, thin, ends);
  EXPECT_TRUE(result.keptOriginal);
  ASSERT_EQ(result.path.size(), 2u);
  EXPECT_EQ(result.path[0], a);
  EXPECT_EQ(result.path[1], b);
  EXPECT_EQ(result.moved, 0u);
  // Without the obstacle the path is interpolated and refined.
  const auto free = refinePath(panda(), path, nullptr, nullptr);
  EXPECT_FALSE(free.keptOriginal);
  EXPECT_GT(free.path.size(), 2u);
  // Stopped before the motions were checked: the path as given, not an unchecked one.
  PathRefinementOptions stopNow;
  stopNow.stop = [] { return true; };
  const auto stopped = refinePath(panda(), path, thin, ends, stopNow);
  EXPECT_FALSE(stopped.keptOriginal);
  EXPECT_EQ(stopped.path.size(), 2u);
}

TEST(NullSpacePath, InterpolationAndBadInput) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const std::vector<VectorXd> path{VectorXd::Zero(7), VectorXd::Constant(7, 0.1)};
  const auto dense = interpolatePath(path, 0.05);
  // Length 0.1 sqrt(7) = 0.2646: 6 pieces.
  ASSERT_EQ(dense.size(), 7u);
  EXPECT_NEAR(pathLength(dense), pathLength(path), 1e-12);
  EXPECT_THROW(interpolatePath(path, 0.0), std::invalid_argument);
  EXPECT_THROW(refinePath(panda(), {VectorXd::Zero(3)}, valid, motionValid), std::invalid_argument);
}

}  // namespace
}  // namespace jitstar
