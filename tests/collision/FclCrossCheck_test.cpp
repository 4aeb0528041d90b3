// Our sphere checker against FCL on random Panda and Baxter states in MotionBenchMaker
// scenes.
// FCL sees the same spheres, placed by RobotModel::linkPoses (not the checker's own
// kinematics), and the scene primitives as fcl::Box/Cylinder/Sphere.
//
// Boundary cases: we count touching (distance exactly 0) as collision. A disagreement is
// excused only when the exact closest distance is within 1e-9 m of zero (a band where
// floating point decides); the test reports how many fell in the band and requires none
// outside it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <random>
#include <string>

#include "collision/FclWorld.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using testing::FclWorld;
using testing::kBoundaryBand;

/** n uniform states of `robot` in the scene at `scenePath`: scene
 *  and self verdicts must equal FCL's outside the boundary band. */
void expectFclAgreement(const RobotModel& robot, const std::string& scenePath, int n,
                        std::uint32_t seed) {
  const Scene scene = loadScene(scenePath);
  ASSERT_GE(scene.primitives.size(), 4u);
  const CollisionChecker checker(robot, scene);
  FclWorld fcl(robot, scene);
  const auto dof = static_cast<Eigen::Index>(robot.dof());

  std::mt19937 rng(seed);
  int sceneHits = 0, selfHits = 0, sceneBand = 0;
  int sceneMismatch = 0, selfMismatch = 0;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q(dof);
    for (Eigen::Index i = 0; i < dof; ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.lowerLimits()[i],
                                                    robot.upperLimits()[i])(rng);
    }
    fcl.place(robot, q);
    const bool oursScene = checker.sceneCollision(q);
    const bool theirsScene = fcl.sceneCollision();
    const bool oursSelf = checker.selfCollision(q);
    const bool theirsSelf = fcl.selfCollision(robot);
    sceneHits += oursScene;
    selfHits += oursSelf;
    if (oursScene != theirsScene) {
      const double d = fcl.closestScene();
      (d <= kBoundaryBand ? sceneBand : sceneMismatch) += 1;
      if (d > kBoundaryBand)
        ADD_FAILURE() << "scene disagreement at " << q.transpose() << " (ours " << oursScene
                      << ", distance " << d << ")";
    }
    if (oursSelf != theirsSelf) {
      ++selfMismatch;  // sphere-sphere: no tolerance needed
      ADD_FAILURE() << "self disagreement at " << q.transpose();
    }
    EXPECT_EQ(checker.inCollision(q), oursScene || oursSelf);
    EXPECT_EQ(checker.anyInCollision(q.data(), 1), oursScene || oursSelf);  // SIMD lanes
  }
  // Both outcomes must be well represented, or the comparison proves little.
  EXPECT_GT(sceneHits, n / 10);
  EXPECT_LT(sceneHits, n * 9 / 10);
  EXPECT_GT(selfHits, n / 50);
  EXPECT_EQ(sceneMismatch, 0);
  EXPECT_EQ(selfMismatch, 0);
  ::testing::Test::RecordProperty("scene_collisions", sceneHits);
  ::testing::Test::RecordProperty("self_collisions", selfHits);
  ::testing::Test::RecordProperty("boundary_band_cases", sceneBand);
  std::cout << "[ FCL      ] " << robot.name() << ", " << n << " states: scene collisions "
            << sceneHits << ", self collisions " << selfHits << ", disagreements in the 1e-9 band "
            << sceneBand << ", outside it " << sceneMismatch + selfMismatch << "\n";
}

TEST(FclCrossCheck, PandaAgreesOnTenThousandRandomStates) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/cage/scene0001.yaml");
  expectFclAgreement(RobotModel::panda(), testing::sharedData("mbm/panda/cage/scene0001.yaml"),
                     10000, 20261214);
}

TEST(FclCrossCheck, BaxterAgreesOnTenThousandRandomStates) {
  // 14 joints, 75 spheres, head and torso spheres fixed to the world, SRDF pairs.
  JITSTAR_REQUIRE_SHARED("mbm/baxter/bookshelf_tall_both_arms_medium/scene0001.yaml");
  expectFclAgreement(
      RobotModel::baxter(),
      testing::sharedData("mbm/baxter/bookshelf_tall_both_arms_medium/scene0001.yaml"), 10000,
      20261215);
}

TEST(FclCrossCheck, TwoPandasAgreeOnTenThousandRandomStates) {
  // 14 joints, two robots checked against each other, the PWT task scene.
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  expectFclAgreement(RobotModel::twoPandas(0.8), testing::repoData("tasks/pwt/scene.yaml"), 10000,
                     20261216);
}

TEST(FclCrossCheck, PandaAgreesNearContactBoundaries) {
  // States a few nanoradians from a contact: bisection between a free and a colliding state.
  JITSTAR_REQUIRE_SHARED("mbm/panda/cage/scene0001.yaml");
  const RobotModel robot = RobotModel::panda();
  const Scene scene = loadScene(testing::sharedData("mbm/panda/cage/scene0001.yaml"));
  const CollisionChecker checker(robot, scene);
  FclWorld fcl(robot, scene);
  std::mt19937 rng(7);
  const auto random = [&] {
    Eigen::VectorXd q(7);
    for (Eigen::Index i = 0; i < 7; ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.lowerLimits()[i],
                                                    robot.upperLimits()[i])(rng);
    }
    return q;
  };
  int pairs = 0, band = 0, mismatches = 0;
  while (pairs < 300) {
    Eigen::VectorXd free = random(), hit = random();
    if (checker.inCollision(free) || !checker.sceneCollision(hit)) continue;
    ++pairs;
    for (int step = 0; step < 30; ++step) {
      const Eigen::VectorXd mid = 0.5 * (free + hit);
      (checker.inCollision(mid) ? hit : free) = mid;
    }
    for (const Eigen::VectorXd* q : {&free, &hit}) {
      fcl.place(robot, *q);
      const bool ours = checker.inCollision(*q);
      const bool theirs = fcl.sceneCollision() || fcl.selfCollision(robot);
      if (ours == theirs) continue;
      if (fcl.closestScene() <= kBoundaryBand) {
        ++band;
      } else {
        ++mismatches;
        ADD_FAILURE() << "disagreement near a boundary at " << q->transpose();
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  std::cout << "[ FCL      ] " << 2 * pairs
            << " near-boundary states: disagreements in the 1e-9 band " << band << ", outside it "
            << mismatches << "\n";
}

}  // namespace
}  // namespace jitstar
