// Certified motions (collision/MotionCertificate.h): a motion between two free states that
// clips a thin plate or another link between them is refused when certified and accepted
// at the resolution; the travel bounds hold; and no motion certified free has a colliding
// state when sampled finely (10,000 random Panda motions, Baxter's self pairs).
#include "collision/MotionCertificate.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>

#include "LaneCases.h"
#include "collision/Primitives.h"
#include "collision/SphereRobot.h"
#include "hardening/Sanitizers.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/ReferenceCheck.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

/** A one-link arm (1 m along x about z) with a 5 mm sphere at its tip. */
std::string pointerUrdf() {
  const std::string path = ::testing::TempDir() + "/pointer.urdf";
  std::ofstream(path) << R"(<?xml version="1.0"?>
<robot name="pointer">
  <link name="base"/>
  <link name="arm"><collision><origin xyz="1 0 0"/><geometry><sphere radius="0.005"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)";
  return path;
}

/** Two links (0.5 m, then a 2 mm sphere 0.4 m along the second) and a 2 mm sphere on the
 *  base at `p`, where the second link's sphere passes at j2 = 1.015 (with j1 = 0). */
std::string foldingUrdf() {
  const std::string path = ::testing::TempDir() + "/folding.urdf";
  const double x = 0.5 + 0.4 * std::cos(1.015), y = 0.4 * std::sin(1.015);
  std::ofstream(path) << R"(<?xml version="1.0"?>
<robot name="folding">
  <link name="base"><collision><origin xyz=")"
                      << x << " " << y
                      << R"( 0"/><geometry><sphere radius="0.002"/></geometry></collision></link>
  <link name="l1"/>
  <link name="l2"><collision><origin xyz="0.4 0 0"/><geometry><sphere radius="0.002"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)";
  return path;
}

/** A plate 1 mm thick across the tip's circle at angle `at`. */
ScenePrimitive plateAt(double at) {
  ScenePrimitive p;
  p.type = ScenePrimitive::Type::Box;
  p.dimensions = {0.1, 0.001, 0.1};
  p.pose = Eigen::Translation3d(std::cos(at), std::sin(at), 0.0) *
           Eigen::AngleAxisd(at, Eigen::Vector3d::UnitZ());
  p.object = "plate";
  return p;
}

MotionCheck resolutionCheck(double resolution) {
  MotionCheck c;
  c.mode = MotionCheckMode::Resolution;
  c.resolution = resolution;
  return c;
}

TEST(MotionCertificate, RefusesAMotionThatClipsAThinPlateBetweenItsStates) {
  const RobotModel robot = RobotModel::fromUrdf(pointerUrdf());
  Scene scene;
  scene.primitives.push_back(plateAt(0.015));
  const CollisionChecker checker(robot, scene);
  const double a[] = {0.0}, b[] = {0.03}, mid[] = {0.015};
  ASSERT_FALSE(checker.inCollision(a));
  ASSERT_FALSE(checker.inCollision(b));
  ASSERT_TRUE(checker.inCollision(mid));  // the tip passes through the plate
  EXPECT_FALSE(checker.motionCertified(a, b));
  EXPECT_FALSE(checker.motionCertified(b, a));
  // One step at 0.03 rad checks b only: the plate is not seen.
  EXPECT_TRUE(robotMotionValid(checker, resolutionCheck(0.03), a, b));
  EXPECT_FALSE(robotMotionValid(checker, MotionCheck{}, a, b));

  RobotQuery query;
  query.start = Eigen::VectorXd::Constant(1, 0.0);
  query.goal = Eigen::VectorXd::Constant(1, 0.03);
  EXPECT_TRUE(validateRobotPath(checker, query, {{0.0}, {0.03}}, 0.03).valid);
  const RobotPathCheck certified =
      validateRobotPath(checker, query, {{0.0}, {0.03}}, MotionCheck{});
  EXPECT_FALSE(certified.valid);
  EXPECT_NE(certified.reason.find("segment 0 collides"), std::string::npos) << certified.reason;

  // Through OMPL: the certified validator refuses it, the resolution validator does not.
  const RobotProblem p = makeRobotProblem(robot, scene, query, MotionCheck{});
  const RobotProblem r = makeRobotProblem(robot, scene, query, resolutionCheck(0.03));
  ompl::base::ScopedState<> sa(p.si->getStateSpace()), sb(p.si->getStateSpace());
  sa[0] = 0.0;
  sb[0] = 0.03;
  EXPECT_FALSE(p.si->checkMotion(sa.get(), sb.get()));
  EXPECT_TRUE(r.si->checkMotion(sa.get(), sb.get()));
  std::pair<ompl::base::State*, double> last(p.si->allocState(), -1.0);
  EXPECT_FALSE(p.si->getMotionValidator()->checkMotion(sa.get(), sb.get(), last));
  EXPECT_EQ(last.second, 0.0);  // one step of 0.03 rad: not even part of it is certified
  p.si->freeState(last.first);
  const auto* certifying =
      dynamic_cast<const CertifyingMotionValidator*>(p.si->getMotionValidator().get());
  ASSERT_NE(certifying, nullptr);
  EXPECT_TRUE(certifying->certifiesMotions());
  EXPECT_FALSE(dynamic_cast<const CertifyingMotionValidator*>(r.si->getMotionValidator().get())
                   ->certifiesMotions());

  // The same motion with the plate elsewhere is certified, and so is a long one around it.
  Scene away;
  away.primitives.push_back(plateAt(1.0));
  const CollisionChecker free(robot, away);
  EXPECT_TRUE(free.motionCertified(a, b));
  const double far[] = {0.98};
  MotionCertificateStats stats;
  EXPECT_TRUE(free.motionCertified(a, far, {}, &stats));
  EXPECT_GT(stats.intervals, 1u);  // 0.98 m of travel, 0.86 m of clearance: halved
  // A long motion through the plate is refused, with a last valid state before it.
  const double through[] = {1.5};
  EXPECT_FALSE(free.motionCertified(a, through));
  const RobotProblem pa = makeRobotProblem(robot, away, query, MotionCheck{});
  sb[0] = 1.5;
  std::pair<ompl::base::State*, double> before(pa.si->allocState(), -1.0);
  EXPECT_FALSE(pa.si->getMotionValidator()->checkMotion(sa.get(), sb.get(), before));
  EXPECT_GT(before.second, 0.5);
  EXPECT_LT(before.second * 1.5, 1.0);
  EXPECT_TRUE(pa.si->isValid(before.first));
  pa.si->freeState(before.first);
}

TEST(MotionCertificate, RefusesAMotionThatPassesThroughAnotherLinkBetweenItsStates) {
  const RobotModel robot = RobotModel::fromUrdf(foldingUrdf());
  const CollisionChecker checker(robot, Scene{});
  ASSERT_EQ(checker.selfPairCount(), 1u);  // base and l2 (not adjacent)
  const double a[] = {0.0, 1.0}, b[] = {0.0, 1.03}, mid[] = {0.0, 1.015};
  ASSERT_FALSE(checker.inCollision(a));
  ASSERT_FALSE(checker.inCollision(b));
  ASSERT_TRUE(checker.inCollision(mid));
  EXPECT_FALSE(checker.motionCertified(a, b));
  EXPECT_TRUE(robotMotionValid(checker, resolutionCheck(0.05), a, b));
  // A motion of j2 away from the base's sphere is certified.
  const double c[] = {0.0, 1.2}, d[] = {0.0, 2.5};
  EXPECT_TRUE(checker.motionCertified(c, d));
}

TEST(MotionCertificate, RefusesEndsOutsideTheLimitsOrInCollision) {
  const RobotModel robot = RobotModel::fromUrdf(pointerUrdf());
  Scene scene;
  scene.primitives.push_back(plateAt(0.5));
  const CollisionChecker checker(robot, scene);
  const double ok[] = {0.0}, hit[] = {0.5}, outside[] = {3.5}, nan[] = {std::nan("")};
  EXPECT_FALSE(checker.motionCertified(ok, hit));
  EXPECT_FALSE(checker.motionCertified(hit, ok));
  EXPECT_FALSE(checker.motionCertified(ok, outside));
  EXPECT_FALSE(checker.motionCertified(nan, ok));
  EXPECT_TRUE(checker.motionCertified(ok, ok));
  // A step or an evaluation budget the proof cannot use is an error.
  MotionCheck bad;
  bad.certificate.minStep = 0.0;
  RobotQuery query{Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 0.1)};
  EXPECT_THROW(makeRobotProblem(robot, scene, query, bad), SceneError);
  EXPECT_THROW(parseMotionCheck("exact"), std::invalid_argument);
  EXPECT_EQ(parseMotionCheck("resolution"), MotionCheckMode::Resolution);
  EXPECT_STREQ(motionCheckName(MotionCheckMode::Certified), "certified");
}

/** The travel bounds: at random configurations, each sphere centre's speed along each
 *  coordinate (central differences of RobotModel::linkPoses, independent of the
 *  certifier's kinematics) stays below its lever. */
TEST(MotionCertificate, LeversBoundEverySpheresSpeedAboutEveryJoint) {
  REQUIRE_LANE_DATA();
  for (const auto& lane : testing::laneCases()) {
    const RobotModel robot = lane.robot();
    const Scene scene = loadScene(lane.scene);
    const collision::SphereRobot spheres(robot);
    const collision::Primitives prims(scene);
    const std::vector<collision::Candidate> none;
    const std::vector<std::uint32_t> begin(spheres.slotLink.size() + 1, 0);
    const collision::MotionCertifier certifier(robot, spheres, prims, none, begin, false);
    std::mt19937 rng(7);
    const double h = 1e-6;
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd q = testing::uniformState(robot, rng);
      for (std::size_t i = 0; i < robot.dof(); ++i) {
        Eigen::VectorXd lo = q, hi = q;
        lo[static_cast<Eigen::Index>(i)] -= h;
        hi[static_cast<Eigen::Index>(i)] += h;
        const auto pl = robot.linkPoses(lo), ph = robot.linkPoses(hi);
        for (std::size_t k = 0; k < spheres.slotLink.size(); ++k) {
          const auto link = static_cast<std::size_t>(spheres.slotLink[k]);
          const auto& ls = robot.links()[link].spheres;
          for (std::uint32_t s = spheres.slotBegin[k]; s < spheres.slotEnd[k]; ++s) {
            const Eigen::Vector3d& c = ls[s - spheres.slotBegin[k]].center;
            const double speed = (ph[link] * c - pl[link] * c).norm() / (2 * h);
            EXPECT_LE(speed, certifier.sphereLever(s, i) * (1 + 1e-6) + 1e-6)
                << lane.name << " link " << robot.links()[link].name << " coordinate " << i;
          }
        }
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
}

/** Random motions from valid states: none certified free has a colliding state at
 *  0.001 rad; enough are certified, and enough of the refused ones collide, for the test
 *  to mean something. */
void expectCertifiedMotionsFree(const RobotModel& robot, const Scene& scene, int motions,
                                unsigned seed) {
  const CollisionChecker checker(robot, scene);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> length(0.01, 0.25);
  std::normal_distribution<double> normal;
  const auto n = static_cast<Eigen::Index>(robot.dof());
  int certified = 0, refusedColliding = 0;
  for (int m = 0; m < motions; ++m) {
    Eigen::VectorXd a = testing::uniformState(robot, rng);
    while (!checker.isValid(a)) a = testing::uniformState(robot, rng);
    Eigen::VectorXd dir(n);
    for (Eigen::Index i = 0; i < n; ++i) dir[i] = normal(rng);
    Eigen::VectorXd b = a + length(rng) * dir.normalized();
    b = b.cwiseMax(robot.lowerLimits()).cwiseMin(robot.upperLimits());
    const bool free = checker.motionCertified(a.data(), b.data());
    const auto steps = static_cast<int>(std::ceil((b - a).norm() / 1e-3));
    int colliding = 0;
    for (int s = 0; s <= steps; ++s) {
      const Eigen::VectorXd q = a + (static_cast<double>(s) / steps) * (b - a);
      colliding += checker.inCollision(q) ? 1 : 0;
    }
    if (free) {
      ++certified;
      EXPECT_EQ(colliding, 0) << "motion " << m << " certified free collides";
      // An independent check of the ends and the midpoint as well.
      EXPECT_GT(referenceClearance(robot, scene, 0.5 * (a + b)), 0.0) << "motion " << m;
    } else if (colliding > 0) {
      ++refusedColliding;
    }
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(certified, motions / 5);
  EXPECT_GT(refusedColliding, motions / 50);
}

TEST(MotionCertificate, RandomPandaMotionsCertifiedFreeHaveNoCollidingFineSample) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/cage/scene0001.yaml");
  const RobotModel robot = RobotModel::panda();
  // 10,000 motions in all (a fifth under the sanitizers, where each costs 30x).
  const int scale = testing::kUnderSanitizer ? 5 : 1;
  expectCertifiedMotionsFree(robot, loadScene(testing::sharedData("mbm/panda/cage/scene0001.yaml")),
                             6000 / scale, 11);
  expectCertifiedMotionsFree(
      robot, loadScene(testing::sharedData("mbm/panda/bookshelf_thin/scene0001.yaml")),
      4000 / scale, 12);
}

TEST(MotionCertificate, RandomBaxterMotionsCertifiedFreeHaveNoCollidingFineSample) {
  REQUIRE_LANE_DATA();
  // Baxter's two arms and its fixed torso: self pairs within an arm, across the arms and
  // with the links fixed in the world.
  expectCertifiedMotionsFree(
      RobotModel::baxter(),
      loadScene(testing::sharedData("mbm/baxter/bookshelf_tall_both_arms_medium/scene0001.yaml")),
      testing::kUnderSanitizer ? 300 : 1500, 13);
}

TEST(MotionCertificate, CertifiesMotionsThatLeaveSomeLinksStill) {
  REQUIRE_LANE_DATA();
  // Links that do not move have no travel: their clearance at either end proves them.
  const RobotModel robot = RobotModel::baxter();
  const CollisionChecker checker(robot, Scene{});
  std::mt19937 rng(3);
  Eigen::VectorXd a = testing::uniformState(robot, rng);
  while (!checker.isValid(a)) a = testing::uniformState(robot, rng);
  EXPECT_TRUE(checker.motionCertified(a.data(), a.data()));
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    Eigen::VectorXd b = a;
    b[i] = std::clamp(a[i] + 0.02, robot.lowerLimits()[i], robot.upperLimits()[i]);
    if (!checker.isValid(b)) continue;
    EXPECT_TRUE(checker.motionCertified(a.data(), b.data())) << "coordinate " << i;
  }
}

TEST(FinePathCheck, FindsThePlateBetweenCheckedStatesAndNothingOnAFreePath) {
  const RobotModel robot = RobotModel::fromUrdf(pointerUrdf());
  Scene scene;
  scene.primitives.push_back(plateAt(0.015));
  const FinePathCheck through = finePathCheck(robot, scene, {{0.0}, {0.03}}, 1e-3);
  EXPECT_EQ(through.samples, 31u);
  EXPECT_GT(through.colliding, 0u);
  EXPECT_LT(through.minClearance, -0.004);  // the 5 mm sphere's centre passes the plate
  EXPECT_EQ(through.firstSegment, 0u);
  EXPECT_GT(through.firstT, 0.2);
  const FinePathCheck clear = finePathCheck(robot, scene, {{0.1}, {0.5}, {1.0}}, 1e-3);
  EXPECT_EQ(clear.colliding, 0u);
  EXPECT_NEAR(clear.minClearance, std::sin(0.085) - 0.0005 - 0.005, 2e-3);
  EXPECT_THROW(finePathCheck(robot, scene, {{0.0}, {0.1}}, 0.0), std::invalid_argument);
  EXPECT_THROW(finePathCheck(robot, scene, {{0.0, 1.0}}, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace jitstar
