// Pose goals: IK samples of random reachable Panda and Baxter poses stay within the
// tolerances, are valid, and x*_goal never lowers their sigma_min; bad targets are refused
// with the field named.
#include "jitstar/PoseGoal.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <stdexcept>

#include "jitstar/CollisionChecker.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using Eigen::VectorXd;
using RV = ompl::base::RealVectorStateSpace::StateType;

struct Arm {
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const CollisionChecker> checker;
  ompl::base::SpaceInformationPtr si;
  ConfigurationValidityFn valid;
};

Arm makeArm(RobotModel m) {
  Arm a;
  a.model = std::make_shared<const RobotModel>(std::move(m));
  a.checker = std::make_shared<const CollisionChecker>(*a.model, Scene{});
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(a.model->dof());
  ompl::base::RealVectorBounds bounds(a.model->dof());
  for (std::size_t j = 0; j < a.model->dof(); ++j) {
    bounds.setLow(j, a.model->lowerLimits()[static_cast<Eigen::Index>(j)]);
    bounds.setHigh(j, a.model->upperLimits()[static_cast<Eigen::Index>(j)]);
  }
  space->setBounds(bounds);
  a.si = std::make_shared<ompl::base::SpaceInformation>(space);
  const auto model = a.model;
  const auto checker = a.checker;
  a.valid = [model, checker](const VectorXd& q) {
    return model->withinLimits(q) && !checker->inCollision(q);
  };
  return a;
}

VectorXd randomValid(const Arm& a, std::mt19937& rng) {
  for (;;) {
    VectorXd q(static_cast<Eigen::Index>(a.model->dof()));
    for (Eigen::Index i = 0; i < q.size(); ++i)
      q[i] = std::uniform_real_distribution<double>(a.model->lowerLimits()[i],
                                                    a.model->upperLimits()[i])(rng);
    if (a.valid(q)) return q;
  }
}

/** The end-effector pose of every arm at q as targets with tight tolerances. */
std::vector<PoseTarget> targetsAt(const RobotModel& m, const VectorXd& q) {
  std::vector<PoseTarget> targets;
  for (std::size_t arm = 0; arm < m.numArms(); ++arm) {
    const Eigen::Isometry3d pose = m.endEffectorPose(arm, q);
    PoseTarget t;
    t.link = m.arm(arm).tipLink;
    t.position = pose.translation();
    t.positionTolerance = 1e-4;
    t.orientation = Eigen::Quaterniond(pose.linear());
    t.orientationTolerance = Eigen::Vector3d::Constant(1e-3);
    targets.push_back(t);
  }
  return targets;
}

VectorXd stateOf(const Arm& a, const ompl::base::State* s) {
  const auto* v = s->as<RV>()->values;
  return Eigen::Map<const VectorXd>(v, static_cast<Eigen::Index>(a.model->dof()));
}

/** Samples of random reachable poses: within tolerance, valid, distanceGoal 0; with x*_goal
 *  never below the same IK solution without it. */
void checkRandomPoses(const Arm& a, unsigned int poses, unsigned int samplesPerPose) {
  std::mt19937 rng(3);
  ompl::base::State* s = a.si->allocState();
  ompl::base::State* t = a.si->allocState();
  unsigned int raised = 0;
  for (unsigned int p = 0; p < poses; ++p) {
    const auto targets = targetsAt(*a.model, randomValid(a, rng));
    PoseGoalOptions with;
    with.seed = p + 1;
    PoseGoalOptions without = with;
    without.optimisation.enabled = false;
    PoseGoalRegion region(a.si, a.model, targets, a.valid, with);
    PoseGoalRegion plain(a.si, a.model, targets, a.valid, without);
    for (unsigned int k = 0; k < samplesPerPose; ++k) {
      region.sampleGoal(s);
      plain.sampleGoal(t);
      const VectorXd q = stateOf(a, s);
      SCOPED_TRACE("pose " + std::to_string(p) + " sample " + std::to_string(k));
      ASSERT_TRUE(a.valid(q));
      for (const PoseError& e : region.errors(q)) {
        EXPECT_TRUE(e.within);
        EXPECT_LE(e.position, 1e-4);
        EXPECT_LE(e.orientation, 1e-3 * std::sqrt(3.0));
      }
      EXPECT_EQ(region.distanceGoal(s), 0.0);
      EXPECT_TRUE(region.isSatisfied(s));
      const double sigma = minSigmaMin(*a.model, q);
      const double plainSigma = minSigmaMin(*a.model, stateOf(a, t));
      EXPECT_GE(sigma, plainSigma - 1e-12);
      if (sigma > plainSigma + 1e-9) ++raised;
    }
  }
  // x*_goal does something: most samples end better conditioned.
  EXPECT_GT(raised, poses * samplesPerPose / 2);
  a.si->freeState(s);
  a.si->freeState(t);
}

TEST(PoseGoal, PandaRandomReachablePoses) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  checkRandomPoses(makeArm(RobotModel::panda()), 10, 3);
}

TEST(PoseGoal, BaxterBothArms) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  const Arm a = makeArm(RobotModel::baxter());
  ASSERT_EQ(a.model->numArms(), 2u);
  checkRandomPoses(a, 4, 2);
}

TEST(PoseGoal, MinSigmaDropsWorseSamples) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const Arm a = makeArm(RobotModel::panda());
  std::mt19937 rng(9);
  const VectorXd q0 = randomValid(a, rng);
  PoseGoalOptions options;
  options.optimisation.enabled = false;
  options.minSigma = minSigmaMin(*a.model, q0);
  // The pose's own configuration first: it meets the bound; later IK solutions either meet
  // it or are not used.
  PoseGoalRegion region(a.si, a.model, targetsAt(*a.model, q0), a.valid, options, {q0});
  ompl::base::State* s = a.si->allocState();
  for (int k = 0; k < 5; ++k) {
    region.sampleGoal(s);
    EXPECT_GE(minSigmaMin(*a.model, stateOf(a, s)), options.minSigma - 1e-12);
  }
  a.si->freeState(s);
}

TEST(PoseGoal, ALinkFixedToTheTipIsAnEndEffector) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const Arm a = makeArm(RobotModel::panda());
  std::mt19937 rng(4);
  const VectorXd q0 = randomValid(a, rng);
  // panda_link8 carries panda_hand through a fixed joint: its pose differs from the tip's.
  const auto poses = a.model->linkPoses(q0);
  const Eigen::Isometry3d link8 = poses[a.model->linkIndex("panda_link8")];
  PoseTarget t;
  t.link = "panda_link8";
  t.position = link8.translation();
  t.positionTolerance = 1e-4;
  t.orientation = Eigen::Quaterniond(link8.linear());
  PoseGoalRegion region(a.si, a.model, {t}, a.valid);
  ompl::base::State* s = a.si->allocState();
  region.sampleGoal(s);
  const Eigen::Isometry3d reached =
      a.model->linkPoses(stateOf(a, s))[a.model->linkIndex("panda_link8")];
  EXPECT_LE((reached.translation() - link8.translation()).norm(), 1e-4);
  a.si->freeState(s);
}

TEST(PoseGoal, BadTargetsAreRefusedNamingTheField) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const Arm a = makeArm(RobotModel::panda());
  std::mt19937 rng(5);
  const auto good = targetsAt(*a.model, randomValid(a, rng));
  const auto refused = [&](PoseTarget t, const std::string& needle) {
    try {
      PoseGoalRegion region(a.si, a.model, {t}, a.valid);
      ADD_FAILURE() << "accepted; expected: " << needle;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  PoseTarget t = good[0];
  t.link = "panda_lnk8";
  refused(t, "no such link");
  t = good[0];
  t.link = "panda_link3";
  refused(t, "not an arm's end effector");
  t = good[0];
  t.positionTolerance = 0.0;
  refused(t, "position tolerance");
  t = good[0];
  t.orientationTolerance.y() = -1.0;
  refused(t, "absolute_y_axis_tolerance");
  t = good[0];
  t.orientation.coeffs() *= 2.0;
  refused(t, "norm");
  t = good[0];
  t.position = Eigen::Vector3d(3.0, 0.0, 0.5);  // beyond the Panda's reach
  refused(t, "unreachable");
  EXPECT_THROW(PoseGoalRegion(a.si, a.model, {good[0], good[0]}, a.valid), std::invalid_argument);
}

TEST(PoseGoal, OrientationToleranceSemantics) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const Arm a = makeArm(RobotModel::panda());
  std::mt19937 rng(6);
  const VectorXd q0 = randomValid(a, rng);
  auto targets = targetsAt(*a.model, q0);
  // Rotate the target by 0.2 rad about its own z axis: the error is 0.2 rad about z only,
  // in both parameterisations.
  targets[0].orientation =
      targets[0].orientation * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ());
  for (auto p :
       {OrientationParameterization::XyzEulerAngles, OrientationParameterization::RotationVector}) {
    targets[0].parameterization = p;
    const PoseError e = poseError(*a.model, 0, targets[0], q0);
    EXPECT_NEAR(e.orientation, 0.2, 1e-9);
    EXPECT_NEAR(e.axes.z(), 0.2, 1e-9);
    EXPECT_NEAR(e.axes.x(), 0.0, 1e-9);
    EXPECT_NEAR(e.axes.y(), 0.0, 1e-9);
    EXPECT_FALSE(e.within);
    targets[0].orientationTolerance.z() = 0.25;
    EXPECT_TRUE(poseError(*a.model, 0, targets[0], q0).within);
    targets[0].orientationTolerance.z() = 1e-3;
  }
}

// Every sample aimed at the region's centre: a 10 cm sphere and 0.3 rad tolerances gave
// samples all within 1e-7 of one pose, so the planner never saw the rest of the region.
TEST(PoseGoal, SamplesSpreadOverTheTolerances) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const Arm a = makeArm(RobotModel::panda());
  std::mt19937 rng(5);
  auto targets = targetsAt(*a.model, randomValid(a, rng));
  targets[0].positionTolerance = 0.1;
  targets[0].orientationTolerance = Eigen::Vector3d::Constant(0.3);
  PoseGoalOptions options;
  options.seed = 7;
  PoseGoalRegion region(a.si, a.model, targets, a.valid, options);
  ompl::base::State* s = a.si->allocState();
  double farthest = 0.0, turned = 0.0;
  for (int k = 0; k < 12; ++k) {
    region.sampleGoal(s);
    const VectorXd q = stateOf(a, s);
    ASSERT_TRUE(a.valid(q));
    const PoseError e = region.errors(q)[0];
    EXPECT_TRUE(e.within) << e.position << " " << e.axes.transpose();
    farthest = std::max(farthest, e.position);
    turned = std::max(turned, e.orientation);
  }
  a.si->freeState(s);
  EXPECT_GT(farthest, 0.02);
  EXPECT_GT(turned, 0.05);
}

}  // namespace
}  // namespace jitstar
