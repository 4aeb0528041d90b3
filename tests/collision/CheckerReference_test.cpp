// The collision checker against a reference written from the model alone
// (referenceClearance, ReferenceCheck.h: every sphere placed by RobotModel::linkPoses,
// every primitive by its pose, every link pair that the model does not disable). Covers what the
// checker precomputes (fixed joints folded into their parents, revolute frames turned onto z,
// joints held at a fixed value, bounding spheres and reach culling) on robots with oblique axes,
// prismatic joints and rpy origins, and on the Panda and Baxter in MotionBenchMaker scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "collision/SinCos.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/ReferenceCheck.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

/** Compares checker and reference on n uniform states; states within 1e-9 of contact are
 *  skipped (rounding may fall either way there). Returns the collision fraction. */
double expectAgreement(const RobotModel& robot, const Scene& scene, int n, unsigned seed) {
  const CollisionChecker checker(robot, scene);
  std::mt19937 rng(seed);
  int collisions = 0, compared = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(robot.dof()));
    for (Eigen::Index d = 0; d < q.size(); ++d) {
      q[d] = std::uniform_real_distribution<>(robot.lowerLimits()[d], robot.upperLimits()[d])(rng);
    }
    const double clearance = referenceClearance(robot, scene, q);
    if (std::abs(clearance) < 1e-9) continue;
    ++compared;
    const bool expected = clearance <= 0.0;
    collisions += expected ? 1 : 0;
    EXPECT_EQ(checker.inCollision(q), expected)
        << "state " << i << " clearance " << clearance << ": " << checker.describeCollision(q);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(compared, n * 9 / 10);
  return static_cast<double>(collisions) / compared;
}

/** Oblique revolute axes, rpy origins, a prismatic joint, a side branch whose revolute
 *  joint is held at a fixed value, fixed links with spheres. */
std::string skewedUrdf() {
  const std::string path = ::testing::TempDir() + "/skewed_spheres.urdf";
  std::ofstream(path) << R"(<?xml version="1.0"?>
<robot name="skewed">
  <link name="base"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.12"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0.2 0.05 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0.4 0 0.02"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0 0.3 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="l3"><collision><origin xyz="0.1 0 0"/><geometry><sphere radius="0.04"/></geometry></collision></link>
  <link name="mount"/>
  <link name="tool"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0.02 0 0.15"/><geometry><sphere radius="0.02"/></geometry></collision></link>
  <link name="finger"><collision><origin xyz="0.08 0 0"/><geometry><sphere radius="0.025"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0.05 0 0.3" rpy="0.3 -0.2 0.7"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.45 0 0" rpy="0 0.4 0"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.35 0" rpy="-0.5 0 1.1"/><axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.2" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="mount"/>
    <origin xyz="0.15 0 0" rpy="0 0 0.2"/><axis xyz="0 -1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="jt" type="fixed"><parent link="mount"/><child link="tool"/><origin xyz="0 0.02 0.03" rpy="0.1 0.2 0.3"/></joint>
  <joint name="jf" type="revolute"><parent link="l2"/><child link="finger"/>
    <origin xyz="0 0.1 0.05" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  return path;
}

ScenePrimitive primitive(ScenePrimitive::Type type, std::vector<double> dims,
                         const Eigen::Isometry3d& pose) {
  ScenePrimitive p;
  p.type = type;
  p.dimensions = std::move(dims);
  p.pose = pose;
  p.object = "o";
  return p;
}

TEST(CheckerReference, SkewedRobotAgainstAllPrimitiveTypes) {
  RobotModel robot = RobotModel::fromUrdf(skewedUrdf(), "", {ArmSpec{"base", "tool"}});
  ASSERT_EQ(robot.dof(), 4u);
  ASSERT_TRUE(robot.setFixedJointValue("jf", 0.7));
  Scene scene;
  std::mt19937 rng(7);
  std::uniform_real_distribution<> u(-0.8, 0.8), s(0.05, 0.3);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Isometry3d pose =
        Eigen::Translation3d(u(rng), u(rng), 0.3 + u(rng)) *
        Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1.0).normalized());
    const auto type = static_cast<ScenePrimitive::Type>(i % 3);
    scene.primitives.push_back(primitive(
        type,
        type == ScenePrimitive::Type::Box        ? std::vector<double>{s(rng), s(rng), s(rng)}
        : type == ScenePrimitive::Type::Cylinder ? std::vector<double>{s(rng), 0.5 * s(rng)}
                                                 : std::vector<double>{0.5 * s(rng)},
        pose));
  }
  const double fraction = expectAgreement(robot, scene, 20000, 3);
  EXPECT_GT(fraction, 0.05);  // both outcomes are exercised
  EXPECT_LT(fraction, 0.95);
  // Self collision alone (no scene).
  const double selfFraction = expectAgreement(robot, Scene{}, 20000, 4);
  EXPECT_GT(selfFraction, 0.01);
}

TEST(CheckerReference, PandaAndBaxterInMotionBenchMakerScenes) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/bookshelf_tall/scene0001.yaml");
  JITSTAR_REQUIRE_SHARED("mbm/baxter/bookshelf_tall_both_arms_easy/scene0001.yaml");
  const std::string data = RobotModel::dataDirectory() + "/mbm/";
  for (const char* family : {"bookshelf_tall", "cage", "table_under_pick"}) {
    const double fraction = expectAgreement(
        RobotModel::panda(), loadScene(data + "panda/" + family + "/scene0001.yaml"), 3000, 5);
    EXPECT_GT(fraction, 0.05) << family;
  }
  const double fraction = expectAgreement(
      RobotModel::baxter(), loadScene(data + "baxter/bookshelf_tall_both_arms_easy/scene0001.yaml"),
      3000, 6);
  EXPECT_GT(fraction, 0.3);
}

TEST(SinCos, MatchesLibmOnJointRangesAndBeyond) {
  std::mt19937 rng(1);
  double worst = 0.0;
  for (const double range : {0.1, 3.5, 7.0, 100.0, 1e4}) {
    std::uniform_real_distribution<> u(-range, range);
    for (int i = 0; i < 100000; ++i) {
      const double x = u(rng);
      double s = 0.0, c = 0.0;
      collision::sinCos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
  }
  EXPECT_LT(worst, 1e-15);
  for (const double x : {0.0, M_PI / 4, M_PI / 2, -M_PI, 3 * M_PI / 4, 1e6, -2e7}) {
    double s = 0.0, c = 0.0;
    collision::sinCos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 1e-15) << x;
    EXPECT_NEAR(c, std::cos(x), 1e-15) << x;
  }
  double s = 0.0, c = 0.0;
  collision::sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
}  // namespace jitstar
