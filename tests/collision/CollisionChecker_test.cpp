#include "jitstar/CollisionChecker.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <fstream>
#include <random>

#include "collision/Primitives.h"
#include "collision/SphereRobot.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using collision::boxDistanceSq;
using collision::cylinderDistanceSq;

/** A two-link planar arm (links 0.5 and 0.3 along x) with a sphere at each link's end, a
 *  tool sphere on the second, and a sphere on the base at (0.2, 0, 0). */
std::string planarUrdf() {
  const std::string path = ::testing::TempDir() + "/planar_spheres.urdf";
  std::ofstream(path) << R"(<?xml version="1.0"?>
<robot name="planar">
  <link name="base"><collision><origin xyz="0.2 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.3 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="tool"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0.3 0 0"/></joint>
</robot>)";
  return path;
}

ScenePrimitive box(Eigen::Vector3d c, Eigen::Vector3d sides, double yaw = 0.0) {
  ScenePrimitive p;
  p.type = ScenePrimitive::Type::Box;
  p.dimensions = {sides.x(), sides.y(), sides.z()};
  p.pose = Eigen::Translation3d(c) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  p.object = "box";
  return p;
}

TEST(CollisionPrimitives, DistancesMatchBruteForce) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    // Box with half sides (0.3, 0.2, 0.1): brute force over a fine grid of its surface.
    double best = INFINITY;
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        for (int l = 0; l <= 40; ++l) {
          const Eigen::Vector3d s(-0.3 + 0.6 * i / 40, -0.2 + 0.4 * j / 40, -0.1 + 0.2 * l / 40);
          best = std::min(best, (p - s).norm());
        }
      }
    }
    EXPECT_NEAR(std::sqrt(boxDistanceSq(p.x(), p.y(), p.z(), 0.3, 0.2, 0.1)), best, 0.02);
    // Cylinder of half height 0.25, radius 0.15 about z.
    double bestCyl = INFINITY;
    for (int i = 0; i <= 60; ++i) {
      for (int j = 0; j <= 20; ++j) {
        for (int l = 0; l <= 20; ++l) {
          const double a = 2 * M_PI * i / 60, rho = 0.15 * j / 20, z = -0.25 + 0.5 * l / 20;
          bestCyl = std::min(bestCyl,
                             (p - Eigen::Vector3d(rho * std::cos(a), rho * std::sin(a), z)).norm());
        }
      }
    }
    EXPECT_NEAR(std::sqrt(cylinderDistanceSq(p.x(), p.y(), p.z(), 0.25, 0.15)), bestCyl, 0.02);
  }
}

TEST(CollisionChecker, PlanarArmAgainstBoxesCylindersSpheres) {
  const RobotModel robot = RobotModel::fromUrdf(planarUrdf());
  ASSERT_EQ(robot.dof(), 2u);
  Scene scene;
  // A wall from x = 0.86 (the link-2 sphere reaches x = 0.8 + 0.05 when stretched).
  scene.primitives.push_back(box({0.91, 0.0, 0.0}, {0.1, 1.0, 1.0}));
  const CollisionChecker checker(robot, scene);
  Eigen::VectorXd q(2);
  q << 0.0, 0.0;
  EXPECT_FALSE(checker.inCollision(q));
  scene.primitives[0] = box({0.899, 0.0, 0.0}, {0.1, 1.0, 1.0});  // from x = 0.849
  const CollisionChecker closer(robot, scene);
  EXPECT_TRUE(closer.inCollision(q));
  EXPECT_NE(closer.describeCollision(q).find("object 'box'"), std::string::npos);
  q << 1.2, 0.0;  // swung away
  EXPECT_FALSE(closer.inCollision(q));

  ScenePrimitive cyl;
  cyl.type = ScenePrimitive::Type::Cylinder;
  cyl.dimensions = {0.2, 0.1};  // height 0.2 along x after the rotation, radius 0.1
  cyl.pose =
      Eigen::Translation3d(0.0, 0.5, 0.0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  cyl.object = "can";
  const CollisionChecker withCan(robot, Scene{{cyl}, "test"});
  q << M_PI / 2, 0.0;  // elbow sphere at (0, 0.5): inside the can
  EXPECT_TRUE(withCan.inCollision(q));
  q << M_PI / 2 - 0.5, 0.0;
  EXPECT_FALSE(withCan.inCollision(q));

  ScenePrimitive ball;
  ball.type = ScenePrimitive::Type::Sphere;
  ball.dimensions = {0.1};
  ball.pose = Eigen::Isometry3d(Eigen::Translation3d(0.0, -0.8, 0.0));
  const CollisionChecker withBall(robot, Scene{{ball}, "test"});
  q << -M_PI / 2, 0.0;
  EXPECT_TRUE(withBall.inCollision(q));
  q << -M_PI / 2 + 0.3, 0.0;
  EXPECT_FALSE(withBall.inCollision(q));
}

TEST(CollisionChecker, SelfCollisionSkipsAdjacentLinks) {
  const RobotModel robot = RobotModel::fromUrdf(planarUrdf());
  const CollisionChecker checker(robot, Scene{});
  // Pairs: base-l2, base-tool, l1-tool (base-l1 and l1-l2 adjacent, l2-tool rigid).
  EXPECT_EQ(checker.selfPairCount(), 3u);
  Eigen::VectorXd q(2);
  q << 0.0, 0.0;
  EXPECT_FALSE(checker.selfCollision(q));
  q << 0.0, 2.0;  // link-2 sphere at (0.375, 0.273): clear of the base sphere
  EXPECT_FALSE(checker.selfCollision(q));
  q << 0.0, 3.0;  // folded back: link-2 sphere at (0.203, 0.042), 0.042 from the base sphere
  EXPECT_TRUE(checker.selfCollision(q));
  EXPECT_NE(checker.describeCollision(q).find("self collision of base and l2"), std::string::npos)
      << checker.describeCollision(q);
  EXPECT_FALSE(checker.sceneCollision(q));
}

TEST(CollisionChecker, LinksFixedInTheWorldTouchingTheSceneMakeEveryStateCollide) {
  // Baxter's pedestal, torso and head are fixed in the world: their contact with the
  // scene is found once, and then holds for every state, in the scalar check, in the
  // lanes and in the description; without it they are left out of the checks.
  const RobotModel baxter = RobotModel::baxter();
  const collision::SphereRobot spheres(baxter);
  std::size_t pedestal = spheres.slotLink.size();
  for (std::size_t k = 0; k < spheres.slotLink.size(); ++k)
    if (baxter.links()[static_cast<std::size_t>(spheres.slotLink[k])].name == "pedestal")
      pedestal = k;
  ASSERT_LT(pedestal, spheres.slotLink.size());
  ASSERT_EQ(spheres.slotFrame[pedestal], 0);
  const std::uint32_t i = spheres.slotBegin[pedestal];
  const Eigen::Vector3d at(spheres.cx[i], spheres.cy[i], spheres.cz[i]);
  Scene touching;
  touching.primitives.push_back(box(at, Eigen::Vector3d::Constant(0.02)));
  touching.primitives.back().object = "post";
  const CollisionChecker checker(baxter, touching);
  const CollisionChecker free(baxter, Scene{});
  std::mt19937 rng(4);
  std::vector<double> states;
  for (int s = 0; s < 64; ++s) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(baxter.dof()));
    for (Eigen::Index j = 0; j < q.size(); ++j)
      q[j] = std::uniform_real_distribution<double>(baxter.lowerLimits()[j],
                                                    baxter.upperLimits()[j])(rng);
    EXPECT_TRUE(checker.inCollision(q));
    EXPECT_EQ(checker.describeCollision(q), "pedestal touches object 'post'");
    if (!free.inCollision(q)) {
      EXPECT_TRUE(checker.anyInCollision(q.data(), 1));
      EXPECT_FALSE(free.anyInCollision(q.data(), 1));
    }
    states.insert(states.end(), q.data(), q.data() + q.size());
  }
  EXPECT_TRUE(checker.anyInCollision(states.data(), 64));
}

TEST(CollisionChecker, PandaSelfCollisionWhenFolded) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::panda();
  const CollisionChecker checker(robot, Scene{});
  Eigen::VectorXd ready(7), folded(7);
  ready << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  folded << 0.0, 0.0, 0.0, -3.0, 0.0, 0.0, 0.0;  // hand folded onto the upper arm
  EXPECT_FALSE(checker.inCollision(ready));
  EXPECT_TRUE(checker.selfCollision(folded)) << "expected the folded arm to collide";
  EXPECT_NE(checker.describeCollision(folded).find("self collision"), std::string::npos);
  Eigen::VectorXd outside = ready;
  outside[0] = 3.0;
  EXPECT_FALSE(checker.isValid(outside));
  EXPECT_FALSE(checker.inCollision(outside));
  EXPECT_THROW(checker.inCollision(Eigen::VectorXd::Zero(6)), RobotError);
}

TEST(MotionValidator, StepsFollowOmplsDiscretisation) {
  EXPECT_EQ(segmentSteps(0.0, 0.1), 1u);
  EXPECT_EQ(segmentSteps(0.1, 0.1), 1u);
  EXPECT_EQ(segmentSteps(0.10001, 0.1), 2u);
  EXPECT_EQ(segmentSteps(1.0, 0.03), 34u);
}

TEST(MotionValidator, FindsAThinWallBetweenValidEnds) {
  const RobotModel robot = RobotModel::fromUrdf(planarUrdf());
  Scene scene;
  scene.primitives.push_back(box({0.0, 0.85, 0.0}, {0.02, 0.3, 0.3}));  // thin wall on +y side
  RobotQuery query;
  query.start = Eigen::Vector2d(0.3, 0.0);
  query.goal = Eigen::Vector2d(2.8, 0.0);
  // The straight motion sweeps the tool through +y, where the wall stands.
  for (const double res : {0.01, 0.1}) {
    const RobotProblem p = makeRobotProblem(robot, scene, query, res);
    ompl::base::ScopedState<> a(p.si->getStateSpace()), b(p.si->getStateSpace());
    a[0] = 0.3, a[1] = 0.0, b[0] = 2.8, b[1] = 0.0;
    EXPECT_TRUE(p.si->isValid(a.get()));
    EXPECT_TRUE(p.si->isValid(b.get()));
    EXPECT_FALSE(p.si->checkMotion(a.get(), b.get())) << "resolution " << res;
    std::pair<ompl::base::State*, double> last(p.si->allocState(), 0.0);
    EXPECT_FALSE(p.si->getMotionValidator()->checkMotion(a.get(), b.get(), last));
    const double angle = last.first->as<ompl::base::RealVectorStateSpace::StateType>()->values[0];
    EXPECT_GT(last.second, 0.0);
    EXPECT_LT(angle, M_PI / 2);  // stopped before the wall at +y
    EXPECT_TRUE(p.si->isValid(last.first));
    p.si->freeState(last.first);
    const RobotPathCheck direct =
        validateRobotPath(*p.checker, query, {{0.3, 0.0}, {2.8, 0.0}}, res);
    EXPECT_FALSE(direct.valid);
    EXPECT_NE(direct.reason.find("segment 0"), std::string::npos) << direct.reason;
    // With the elbow bent (reach 0.55 < 0.7) the arm passes under the wall.
    const RobotPathCheck detour =
        validateRobotPath(*p.checker, query, {{0.3, 0.0}, {0.3, 2.0}, {2.8, 2.0}, {2.8, 0.0}}, res);
    EXPECT_TRUE(detour.valid) << detour.reason;
    EXPECT_NEAR(detour.length, 2.0 + 2.5 + 2.0, 1e-12);
    const RobotPathCheck wrongEnd =
        validateRobotPath(*p.checker, query, {{0.3, 0.0}, {0.3, 2.0}}, res);
    EXPECT_FALSE(wrongEnd.valid);
    EXPECT_NE(wrongEnd.reason.find("goal"), std::string::npos);
  }
  // A wall 1 mm thick is still found at a fine resolution.
  scene.primitives[0] = box({0.0, 0.85, 0.0}, {0.001, 0.3, 0.3});
  const RobotProblem fine = makeRobotProblem(robot, scene, query, 0.005);
  EXPECT_FALSE(validateRobotPath(*fine.checker, query, {{0.3, 0.0}, {2.8, 0.0}}, 0.005).valid);
}

TEST(RobotProblem, RejectsStartOrGoalInCollisionOrOutsideLimits) {
  const RobotModel robot = RobotModel::fromUrdf(planarUrdf());
  Scene scene;
  scene.primitives.push_back(box({0.86, 0.0, 0.0}, {0.1, 1.0, 1.0}));
  RobotQuery q{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0)};
  try {
    makeRobotProblem(robot, scene, q);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("start state is in collision"), std::string::npos)
        << e.what();
  }
  q.start = Eigen::Vector2d(1.0, 0.0);
  q.goal = Eigen::Vector2d(1.0, 3.5);
  try {
    makeRobotProblem(robot, scene, q);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'j2'"), std::string::npos) << e.what();
  }
  q.goal = Eigen::Vector2d(1.0, 0.0);
  EXPECT_THROW(makeRobotProblem(robot, scene, q, 0.0), SceneError);
}

}  // namespace
}  // namespace jitstar
