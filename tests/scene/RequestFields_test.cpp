// MoveIt request fields that used to be ignored: group_name selects the SRDF group,
// planner_id names a planner, allowed_planning_time and num_planning_attempts are
// checked, start values of joints that are not planned are checked against their limits
// (and mimic joints against the joint they follow), and pose goals shape their samples.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/SceneErrors.h"

namespace jitstar {
namespace {

using testing::expectSceneError;

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/request_fields_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

/** base -j1-> arm -j2-> tool with fingers f1 and f2 (f2 mimics f1), groups arm and hand. */
RobotModel gripper() {
  const auto link = [](const std::string& name, const std::string& origin) {
    return "<link name=\"" + name + "\"><collision><origin xyz=\"" + origin +
           "\"/><geometry><sphere radius=\"0.02\"/></geometry></collision></link>\n";
  };
  const auto joint = [](const std::string& name, const std::string& type, const std::string& parent,
                        const std::string& child, const std::string& xyz, const std::string& axis,
                        const std::string& extra) {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\"/><axis xyz=\"" + axis +
           "\"/>" + extra + "</joint>\n";
  };
  const std::string arm = R"(<limit lower="-2" upper="2" effort="1" velocity="1"/>)";
  const std::string finger = R"(<limit lower="0" upper="0.04" effort="1" velocity="1"/>)";
  const std::string urdf =
      "<?xml version=\"1.0\"?>\n<robot name=\"gripper\">\n" + link("base", "0 0 0") +
      link("arm", "0.25 0 0") + "<link name=\"tool\"/>\n" + link("finger1", "0 0 0") +
      link("finger2", "0 0 0") + joint("j1", "revolute", "base", "arm", "0 0 0", "0 0 1", arm) +
      joint("j2", "revolute", "arm", "tool", "0.5 0 0", "0 0 1", arm) +
      joint("f1", "prismatic", "tool", "finger1", "0.1 0 0", "0 1 0", finger) +
      joint("f2", "prismatic", "tool", "finger2", "0.1 0 0", "0 -1 0",
            finger + R"(<mimic joint="f1"/>)") +
      "</robot>\n";
  const std::string srdf = R"(<robot name="gripper">
  <group name="arm"><chain base_link="base" tip_link="tool"/></group>
  <group name="wrist"><joint name="j2"/></group>
</robot>
)";
  return RobotModel::fromUrdf(writeTemp("gripper.urdf", urdf), writeTemp("gripper.srdf", srdf),
                              {{"base", "tool"}});
}

std::string request(const std::string& names, const std::string& positions,
                    const std::string& extra = "") {
  return "start_state:\n  joint_state:\n    name: [" + names + "]\n    position: [" + positions +
         "]\ngoal_constraints:\n  - joint_constraints:\n"
         "      - {joint_name: j1, position: 1}\n      - {joint_name: j2, position: 1}\n" +
         extra;
}

TEST(RequestFields, PlanningTimeAndAttemptsAreReadAndChecked) {
  const MotionRequest r = requestFromYaml(request("j1, j2", "0, 0",
                                                  "allowed_planning_time: 60\n"
                                                  "num_planning_attempts: 2\n"
                                                  "planner_id: RRTConnectkConfigDefault\n"
                                                  "group_name: arm\n"));
  ASSERT_TRUE(r.allowedPlanningTime);
  EXPECT_DOUBLE_EQ(*r.allowedPlanningTime, 60.0);
  ASSERT_TRUE(r.numPlanningAttempts);
  EXPECT_EQ(*r.numPlanningAttempts, 2u);
  EXPECT_EQ(r.plannerId, "RRTConnectkConfigDefault");
  EXPECT_EQ(r.groupName, "arm");
  const MotionRequest none = requestFromYaml(request("j1, j2", "0, 0"));
  EXPECT_FALSE(none.allowedPlanningTime);
  EXPECT_FALSE(none.numPlanningAttempts);
  EXPECT_TRUE(none.groupName.empty());
  for (const char* bad : {"0", "-1", "abc", ".inf", ".nan", "[1]"}) {
    SCOPED_TRACE(bad);
    expectSceneError(
        [&] {
          requestFromYaml(
              request("j1, j2", "0, 0", std::string("allowed_planning_time: ") + bad + "\n"),
              "request 'r.yaml'");
        },
        {"request 'r.yaml'", "allowed_planning_time"});
  }
  for (const char* bad : {"0", "-2", "1.5", "x", "1e12"}) {
    SCOPED_TRACE(bad);
    expectSceneError(
        [&] {
          requestFromYaml(
              request("j1, j2", "0, 0", std::string("num_planning_attempts: ") + bad + "\n"));
        },
        "num_planning_attempts");
  }
}

TEST(RequestFields, PlannerIdsNameOurPlanners) {
  const std::vector<std::string> planners = {"JITstar", "RRTConnect", "BITstar"};
  EXPECT_EQ(plannerForId("RRTConnectkConfigDefault", planners), "RRTConnect");
  EXPECT_EQ(plannerForId("RRTConnect", planners), "RRTConnect");
  EXPECT_EQ(plannerForId("jitstar", planners), "JITstar");
  EXPECT_EQ(plannerForId("BKPIECEGood", planners), "");
  EXPECT_EQ(plannerForId("kConfigDefault", planners), "");
}

TEST(RequestFields, GroupNameSelectsTheSrdfGroup) {
  RobotModel full = gripper();
  RobotModel robot = full;
  MotionRequest r = requestFromYaml(request("j1, j2", "0, 0.5", "group_name: wrist\n"));
  r.goal = {{"j2", 1.0}, {"j1", 0.0}};
  const RobotQuery q = resolveRequest(robot, r);
  EXPECT_EQ(robot.jointNames(), (std::vector<std::string>{"j2"}));
  EXPECT_EQ(q.start.size(), 1);
  EXPECT_DOUBLE_EQ(q.start[0], 0.5);
  // j1 is held at its start value.
  EXPECT_DOUBLE_EQ(robot.links()[robot.linkIndex("arm")].fixedValue, 0.0);
  RobotModel other = full;
  expectSceneError(
      [&] {
        resolveRequest(other, requestFromYaml(request("j1, j2", "0, 0", "group_name: legs\n")));
      },
      {"group_name", "no group 'legs'", "arm, wrist"});
  // The group of the planned joints leaves the model as it is.
  RobotModel same = full;
  resolveRequest(same, requestFromYaml(request("j1, j2", "0, 0", "group_name: arm\n")));
  EXPECT_EQ(same.jointNames(), full.jointNames());
}

// A finger at 5.0 (its limit is 0.04) was placed there in collision checking unchecked.
TEST(RequestFields, HeldJointStartValuesAreUsedWithinTheirLimits) {
  RobotModel robot = gripper();
  RobotModel used = robot;
  resolveRequest(used, requestFromYaml(request("j1, j2, f1", "0, 0, 0.03")));
  EXPECT_DOUBLE_EQ(used.links()[used.linkIndex("finger1")].fixedValue, 0.03);
  EXPECT_DOUBLE_EQ(used.links()[used.linkIndex("finger2")].fixedValue, 0.03);  // mimic
  RobotModel beyond = robot;
  expectSceneError(
      [&] { resolveRequest(beyond, requestFromYaml(request("j1, j2, f1", "0, 0, 5"))); },
      {"joint 'f1' = 5", "outside its limits [0, 0.04"});
  // The mimic joint named as well: it must agree with the value it follows.
  RobotModel agree = robot;
  EXPECT_NO_THROW(
      resolveRequest(agree, requestFromYaml(request("j1, j2, f1, f2", "0, 0, 0.03, 0.03"))));
  RobotModel disagree = robot;
  expectSceneError(
      [&] {
        resolveRequest(disagree, requestFromYaml(request("j1, j2, f2, f1", "0, 0, 0.01, 0.03")));
      },
      {"joint 'f2'", "mimics joint 'f1'", "0.03"});
}

// A two-link arm; the tool's pose goal region is a 100 m sphere that holds the start.
TEST(RequestFields, AStartWithinThePoseGoalIsTheGoal) {
  RobotModel robot = gripper();
  robot.setFixedJointValue("f1", 0.03);  // the fingers apart
  const Eigen::VectorXd start = Eigen::Vector2d(0.3, -0.2);
  PoseTarget t;
  t.link = "tool";
  t.position = robot.endEffectorPose(0, start).translation() + Eigen::Vector3d(1, 0, 0);
  t.positionTolerance = 100.0;
  t.orientationTolerance = Eigen::Vector3d::Constant(M_PI);
  RobotQuery q;
  q.start = start;
  q.poseGoal = {t};
  q.poseArms = resolvePoseTargets(robot, q.poseGoal);
  const RobotProblem p = makeRobotProblem(robot, Scene{}, q);
  EXPECT_EQ(p.poseGoal, nullptr);
  ompl::base::ScopedState<> s(p.si);
  s = p.pdef->getGoal()->as<ompl::base::GoalState>()->getState();
  EXPECT_DOUBLE_EQ(s[0], 0.3);
  EXPECT_DOUBLE_EQ(s[1], -0.2);
  // A target the start misses keeps the region.
  q.poseGoal[0].positionTolerance = 0.5;
  q.poseGoal[0].orientationTolerance = Eigen::Vector3d::Constant(0.1);
  q.poseGoal[0].position = robot.endEffectorPose(0, Eigen::Vector2d(1.0, 0.5)).translation();
  q.poseGoal[0].orientation =
      Eigen::Quaterniond(robot.endEffectorPose(0, Eigen::Vector2d(1.0, 0.5)).linear());
  EXPECT_NE(makeRobotProblem(robot, Scene{}, q).poseGoal, nullptr);
}

}  // namespace
}  // namespace jitstar
