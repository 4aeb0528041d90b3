// Our sphere checker against FCL on random Panda and Baxter states in MotionBenchMaker
// scenes.
// FCL sees the same spheres, placed by RobotModel::linkPoses (not the checker's own
// kinematics), and the scene primitives as fcl::Box/Cylinder/Sphere.
//
// Boundary cases: we count touching (distance exactly 0) as collision. A disagreement is
// excused only when the exact closest distance is within 1e-9 m of zero (a band where
// floating point decides); the test reports how many fell in the band and requires none
// outside it.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <random>
#include <string>

#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

constexpr double kBoundaryBand = 1e-9;

struct FclWorld {
  std::vector<fcl::CollisionObjectd> scene;
  std::vector<std::size_t> sphereLink;
  std::vector<fcl::CollisionObjectd> spheres;

  FclWorld(const RobotModel& robot, const Scene& s) {
    for (const ScenePrimitive& p : s.primitives) {
      std::shared_ptr<fcl::CollisionGeometryd> g;
      const auto& d = p.dimensions;
      switch (p.type) {
        case ScenePrimitive::Type::Box:
          g = std::make_shared<fcl::Boxd>(d[0], d[1], d[2]);
          break;
        case ScenePrimitive::Type::Cylinder:
          g = std::make_shared<fcl::Cylinderd>(d[1], d[0]);
          break;
        case ScenePrimitive::Type::Sphere:
          g = std::make_shared<fcl::Sphered>(d[0]);
          break;
      }
      scene.emplace_back(g, fcl::Transform3d(p.pose.matrix()));
      scene.back().computeAABB();
    }
    for (std::size_t l = 0; l < robot.links().size(); ++l) {
      for (const LinkSphere& sp : robot.links()[l].spheres) {
        sphereLink.push_back(l);
        spheres.emplace_back(std::make_shared<fcl::Sphered>(sp.radius));
      }
    }
  }

  void place(const RobotModel& robot, const Eigen::VectorXd& q) {
    const auto poses = robot.linkPoses(q);
    std::size_t k = 0;
    for (std::size_t l = 0; l < robot.links().size(); ++l) {
      for (const LinkSphere& sp : robot.links()[l].spheres) {
        spheres[k].setTranslation(poses[l] * sp.center);
        spheres[k].computeAABB();
        ++k;
      }
    }
  }

  static bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
    if (!a.getAABB().overlap(b.getAABB())) return false;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&a, &b, request, result);
    return result.isCollision();
  }

  bool sceneCollision() const {
    for (const auto& s : spheres) {
      for (const auto& o : scene) {
        if (collide(s, o)) return true;
      }
    }
    return false;
  }

  bool selfCollision(const RobotModel& robot) const {
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      for (std::size_t j = i + 1; j < spheres.size(); ++j) {
        if (robot.collisionDisabled(sphereLink[i], sphereLink[j])) continue;
        if (collide(spheres[i], spheres[j])) return true;
      }
    }
    return false;
  }

  /** Smallest exact distance between a robot sphere and a primitive (or another sphere),
   *  computed with fcl::distance; negative values are clamped to 0 by FCL. */
  double closestScene() const {
    double best = INFINITY;
    for (const auto& s : spheres) {
      for (const auto& o : scene) {
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        best = std::min(best, fcl::distance(&s, &o, request, result));
      }
    }
    return best;
  }
};

/** n uniform states of `robot` in the scene at `scenePath` (a shared-data path): scene
 *  and self verdicts must equal FCL's outside the boundary band. */
void expectFclAgreement(const RobotModel& robot, const std::string& scenePath, int n,
                        std::uint32_t seed) {
  const Scene scene = loadScene(testing::sharedData(scenePath));
  ASSERT_GE(scene.primitives.size(), 5u);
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
  expectFclAgreement(RobotModel::panda(), "mbm/panda/cage/scene0001.yaml", 10000, 20261214);
}

TEST(FclCrossCheck, BaxterAgreesOnTenThousandRandomStates) {
  // 14 joints, 75 spheres, head and torso spheres fixed to the world, SRDF pairs.
  JITSTAR_REQUIRE_SHARED("mbm/baxter/bookshelf_tall_both_arms_medium/scene0001.yaml");
  expectFclAgreement(RobotModel::baxter(),
                     "mbm/baxter/bookshelf_tall_both_arms_medium/scene0001.yaml", 10000, 20261215);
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
