// URDF and SRDF contents that used to load into a different robot without a word: mimic
// joints, absurd joint limits, continuous joints, an SRDF disabling every self check, and
// SRDF groups.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

#include "jitstar/CollisionChecker.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/robot_descriptions_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

std::string sphereLink(const std::string& name, const std::string& origin = "0 0 0") {
  return "<link name=\"" + name + "\"><collision><origin xyz=\"" + origin +
         "\"/><geometry><sphere radius=\"0.02\"/></geometry></collision></link>\n";
}

std::string joint(
    const std::string& name, const std::string& type, const std::string& parent,
    const std::string& child, const std::string& xyz, const std::string& axis,
    const std::string& extra = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\"/><axis xyz=\"" + axis +
         "\"/>" + extra + "</joint>\n";
}

/** base -j1-> arm -j2-> tool; tool -f1-> finger1, tool -f2 (mimic of f1, -1, 0.01)-> finger2. */
std::string gripperUrdf(
    const std::string& mimic = R"(<mimic joint="f1" multiplier="-1" offset="0.01"/>)") {
  const std::string finger = R"(<limit lower="-0.05" upper="0.05" effort="1" velocity="1"/>)";
  return "<?xml version=\"1.0\"?>\n<robot name=\"gripper\">\n" + sphereLink("base") +
         sphereLink("arm", "0.25 0 0") + "<link name=\"tool\"/>\n" + sphereLink("finger1") +
         sphereLink("finger2") + joint("j1", "revolute", "base", "arm", "0 0 0", "0 0 1") +
         joint("j2", "revolute", "arm", "tool", "0.5 0 0", "0 0 1") +
         joint("f1", "prismatic", "tool", "finger1", "0.1 0 0", "0 1 0", finger) +
         joint("f2", "prismatic", "tool", "finger2", "0.1 0 0", "0 1 0", finger + mimic) +
         "</robot>\n";
}

template <typename F>
std::string robotError(F&& f) {
  try {
    f();
  } catch (const RobotError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected RobotError";
  return {};
}

// A mimic joint stayed at 0 while its master moved: the collision checker placed the
// finger where it was not.
TEST(RobotDescriptions, MimicJointsFollowTheirHeldMaster) {
  const std::string path = writeTemp("mimic.urdf", gripperUrdf());
  RobotModel r = RobotModel::fromUrdf(path, "", {{"base", "tool"}});
  ASSERT_EQ(r.dof(), 2u);  // neither finger is planned
  EXPECT_TRUE(r.setFixedJointValue("f1", 0.045));
  const auto& f2 = r.links()[r.linkIndex("finger2")];
  EXPECT_DOUBLE_EQ(f2.fixedValue, -0.045 + 0.01);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  const auto poses = r.linkPoses(q);
  EXPECT_NEAR(poses[r.linkIndex("finger2")].translation().y(), -0.035, 1e-12);
  EXPECT_NEAR(poses[r.linkIndex("finger1")].translation().y(), 0.045, 1e-12);
  // The collision checker sees the followed finger: an obstacle where finger2 is now.
  Scene scene;
  ScenePrimitive ball;
  ball.type = ScenePrimitive::Type::Sphere;
  ball.dimensions = {0.002};
  ball.pose.translation() = Eigen::Vector3d(0.6, -0.035, 0.0);
  ball.object = "pin";
  scene.primitives.push_back(ball);
  EXPECT_TRUE(CollisionChecker(r, scene).inCollision(q));
  // As before: the finger stays at 0 and misses the pin.
  RobotModel still =
      RobotModel::fromUrdf(writeTemp("no_mimic.urdf", gripperUrdf("")), "", {{"base", "tool"}});
  EXPECT_TRUE(still.setFixedJointValue("f1", 0.045));
  EXPECT_FALSE(CollisionChecker(still, scene).inCollision(q));
  // Its own value is not set: it follows f1.
  EXPECT_NE(robotError([&] { r.setFixedJointValue("f2", 0.0); }).find("mimics 'f1'"),
            std::string::npos);
}

TEST(RobotDescriptions, MimicJointsAreNoStateCoordinates) {
  // Detected arms: the f1 chain plans j1, j2 and f1; f2 mimics the planned f1: refused.
  const std::string path = writeTemp("mimic_planned.urdf", gripperUrdf());
  const std::string e = robotError([&] { RobotModel::fromUrdf(path); });
  EXPECT_NE(e.find("'f2' mimics 'f1', a planned joint"), std::string::npos) << e;
  EXPECT_NE(e.find(path), std::string::npos) << e;
  // A mimic of an unknown joint is named.
  const std::string unknown =
      writeTemp("mimic_unknown.urdf", gripperUrdf(R"(<mimic joint="f9"/>)"));
  const std::string u = robotError([&] { RobotModel::fromUrdf(unknown, "", {{"base", "tool"}}); });
  EXPECT_NE(u.find("'f2' mimics 'f9', which is not a joint"), std::string::npos) << u;
}

// URDF limits of 1e300 reached OMPL, which failed with its own message (exit 1).
TEST(RobotDescriptions, AbsurdJointLimitsAreRefusedNamingTheJoint) {
  for (const std::string& limit :
       {std::string(R"(lower="-1e300" upper="1e300")"), std::string(R"(lower="-1" upper="2e4")"),
        std::string(R"(lower="1" upper="-1")")}) {
    SCOPED_TRACE(limit);
    const std::string text = "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n" +
                             sphereLink("base") + sphereLink("arm", "0.25 0 0") +
                             joint("shoulder", "revolute", "base", "arm", "0 0 0", "0 0 1",
                                   "<limit " + limit + " effort=\"1\" velocity=\"1\"/>") +
                             "</robot>\n";
    const std::string path = writeTemp("limits.urdf", text);
    const std::string e = robotError([&] { RobotModel::fromUrdf(path); });
    EXPECT_NE(e.find("joint 'shoulder'"), std::string::npos) << e;
  }
}

TEST(RobotDescriptions, ContinuousJointsAreBoundedWithAWarning) {
  const std::string text = "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n" + sphereLink("base") +
                           sphereLink("arm", "0.25 0 0") +
                           joint("spin", "continuous", "base", "arm", "0 0 0", "0 0 1", "") +
                           "</robot>\n";
  const RobotModel r = RobotModel::fromUrdf(writeTemp("continuous.urdf", text));
  ASSERT_EQ(r.dof(), 1u);
  EXPECT_DOUBLE_EQ(r.lowerLimits()[0], -M_PI);
  EXPECT_DOUBLE_EQ(r.upperLimits()[0], M_PI);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("'spin'"), std::string::npos) << r.warnings()[0];
  EXPECT_NE(r.warnings()[0].find("without wrap-around"), std::string::npos) << r.warnings()[0];
}

// Three links with spheres; the SRDF disables the only pair the joints leave checked.
TEST(RobotDescriptions, SrdfDisablingEverySelfCheckIsWarnedAbout) {
  const std::string text = "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n" + sphereLink("base") +
                           sphereLink("arm", "0.25 0 0") + sphereLink("tool") +
                           joint("j1", "revolute", "base", "arm", "0 0 0", "0 0 1") +
                           joint("j2", "revolute", "arm", "tool", "0.5 0 0", "0 0 1") +
                           "</robot>\n";
  const std::string urdf = writeTemp("three.urdf", text);
  const std::string all = writeTemp("all.srdf", R"(<robot name="arm">
  <disable_collisions link1="base" link2="tool" reason="Never"/>
</robot>
)");
  const RobotModel r = RobotModel::fromUrdf(urdf, all);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("no self-collisions are checked"), std::string::npos)
      << r.warnings()[0];
  EXPECT_NE(r.warnings()[0].find(all), std::string::npos) << r.warnings()[0];
  // An SRDF that leaves a pair checked says nothing.
  const std::string some = writeTemp("some.srdf", R"(<robot name="arm">
  <disable_collisions link1="base" link2="arm" reason="Adjacent"/>
</robot>
)");
  EXPECT_TRUE(RobotModel::fromUrdf(urdf, some).warnings().empty());
}

TEST(RobotDescriptions, SrdfGroupsSelectThePlannedJoints) {
  const std::string urdf = writeTemp("groups.urdf", gripperUrdf(""));  // f2 no mimic
  const std::string srdf = writeTemp("groups.srdf", R"(<robot name="gripper">
  <group name="arm"><chain base_link="base" tip_link="tool"/></group>
  <group name="wrist"><joint name="j2"/></group>
  <group name="hand"><joint name="f1"/><joint name="f2"/></group>
  <group name="all"><group name="arm"/><group name="hand"/></group>
  <group name="broken"><joint name="nope"/></group>
</robot>
)");
  RobotModel r = RobotModel::fromUrdf(urdf, srdf);
  EXPECT_EQ(r.dof(), 4u);  // detected: j1 j2 f1 and f2
  EXPECT_EQ(r.groupNames().size(), 5u);
  RobotModel arm = r;
  arm.selectGroup("arm");
  EXPECT_EQ(arm.jointNames(), (std::vector<std::string>{"j1", "j2"}));
  RobotModel wrist = r;
  wrist.selectGroup("wrist");
  EXPECT_EQ(wrist.jointNames(), (std::vector<std::string>{"j2"}));
  EXPECT_EQ(wrist.arm(0).baseLink, "arm");
  RobotModel hand = r;
  hand.selectGroup("hand");
  EXPECT_EQ(hand.dof(), 2u);
  RobotModel all = r;
  all.selectGroup("all");
  EXPECT_EQ(all.dof(), 4u);
  const std::string unknown = robotError([&] { r.selectGroup("legs"); });
  EXPECT_NE(unknown.find("no group 'legs'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("arm, wrist, hand, all, broken"), std::string::npos) << unknown;
  const std::string broken = robotError([&] { r.selectGroup("broken"); });
  EXPECT_NE(broken.find("'nope'"), std::string::npos) << broken;
}

}  // namespace
}  // namespace jitstar
