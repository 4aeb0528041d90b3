// Scene and request files whose content would be silently ignored are refused with a
// message naming the file and the key: a missing or empty world, objects in other frames,
// REMOVE operations, attached objects, path constraints, goals that are both joint-space
// and pose goals, moved fixed joints,
// and files that are no regular files of bounded size.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/SceneErrors.h"

namespace jitstar {
namespace {

using testing::expectSceneError;

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/scene_inputs_" + std::to_string(::getpid()) + "_" + name;
}

const std::string kBox =
    "    - id: box\n"
    "      primitives: [{type: box, dimensions: [0.1, 0.1, 0.1]}]\n"
    "      primitive_poses: [{position: [2, 0, 0], orientation: [0, 0, 0, 1]}]\n";

// Each of these planned with no obstacles at all and exit status 0.
TEST(SceneInputs, AWorldMustBeGivenExplicitly) {
  const std::string file = "scene 'typo.yaml'";
  const auto load = [&](const std::string& text) { return sceneFromYaml(text, file); };
  expectSceneError([&] { load(""); }, {file, "is empty", "collision_objects: []"});
  expectSceneError([&] { load("# nothing\n"); }, {file, "is empty"});
  expectSceneError([&] { load("wrold:\n  collision_objects:\n" + kBox); },
                   {file, "no 'world' key", "'wrold'"});
  expectSceneError([&] { load("world:\n  collison_objects:\n" + kBox); },
                   {file, "no 'collision_objects' key", "'collison_objects'"});
  expectSceneError([&] { load("world:\n"); }, {file, "'world' has no value"});
  expectSceneError([&] { load("world:\n  collision_objects:\n"); },
                   {file, "collision_objects has no value"});
  expectSceneError([&] { load("robot_state: {}\n"); }, {file, "no 'world' key"});
  EXPECT_TRUE(load("world: {collision_objects: []}\n").primitives.empty());
  EXPECT_EQ(load("world:\n  collision_objects:\n" + kBox).primitives.size(), 1u);
}

TEST(SceneInputs, OnlyRegularFilesOfBoundedSizeAreRead) {
  const std::string fifo = tempPath("fifo");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string big = tempPath("big.yaml");
  std::ofstream(big) << "#";
  ASSERT_EQ(::truncate(big.c_str(), static_cast<off_t>(kMaxInputFileBytes + 1)), 0);
  const std::string dir = ::testing::TempDir();
  expectSceneError([&] { loadScene(dir); }, {"scene '" + dir + "'", "is a directory"});
  expectSceneError([&] { loadRequest(dir); }, {"request '" + dir + "'", "is a directory"});
  for (const std::string& path : {std::string("/dev/zero"), fifo}) {
    expectSceneError([&] { loadScene(path); }, {"scene '" + path + "'", "not a regular file"});
    expectSceneError([&] { loadRequest(path); }, {"request '" + path + "'", "not a regular file"});
  }
  expectSceneError([&] { loadScene(big); }, {"scene '" + big + "'", "64 MiB"});
  ::unlink(fifo.c_str());
  ::unlink(big.c_str());
}

TEST(SceneInputs, ObjectsTheCheckerWouldNotSeeAreRefused) {
  const std::string head = "world:\n  collision_objects:\n";
  expectSceneError([&] { sceneFromYaml(head + kBox + "      operation: REMOVE\n"); },
                   {"'box'", "operation 'REMOVE'"});
  expectSceneError([&] { sceneFromYaml(head + kBox + "      operation: 1\n"); }, {"operation '1'"});
  EXPECT_EQ(sceneFromYaml(head + kBox + "      operation: ADD\n").primitives.size(), 1u);
  EXPECT_EQ(sceneFromYaml(head + kBox + "      operation: 0\n").primitives.size(), 1u);
  expectSceneError(
      [&] {
        sceneFromYaml(head + kBox +
                      "robot_state:\n  attached_collision_objects:\n    - link_name: panda_hand\n"
                      "      object: {id: cup}\n");
      },
      {"robot_state.attached_collision_objects", "not supported"});
  EXPECT_EQ(sceneFromYaml(head + kBox + "robot_state: {attached_collision_objects: []}\n")
                .primitives.size(),
            1u);
  expectSceneError(
      [&] {
        sceneFromYaml(
            "world:\n  collision_objects: []\n  octomap:\n    octomap:\n"
            "      data: [1, 2, 3]\n");
      },
      {"octomap", "not supported"});
}

TEST(SceneInputs, ObjectsOutsideTheWorldFrameAreRefused) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  RobotModel panda = RobotModel::panda();
  RobotQuery q;
  q.start = Eigen::VectorXd::Zero(7);
  q.start[3] = -1.5;
  q.start[5] = 1.5;
  q.goal = q.start;
  q.goal[0] = 0.5;
  const auto scene = [](const std::string& frame) {
    return sceneFromYaml(
        "world:\n  collision_objects:\n" + kBox + "      header: {frame_id: " + frame + "}\n",
        "scene 'frames.yaml'");
  };
  for (const char* frame : {"''", "world", "panda_link0"}) {
    SCOPED_TRACE(frame);
    EXPECT_NO_THROW(makeRobotProblem(panda, scene(frame), q));
  }
  expectSceneError([&] { makeRobotProblem(panda, scene("panda_hand"), q); },
                   {"scene 'frames.yaml'", "'box'", "frame 'panda_hand'", "'world'"});
  expectSceneError([&] { makeRobotProblem(panda, scene("camera_link"), q); },
                   {"frame 'camera_link'"});
}

const char* kRequest = R"(start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 0.5}
      - {joint_name: panda_joint2, position: 0.1}
      - {joint_name: panda_joint3, position: 0}
      - {joint_name: panda_joint4, position: -1.5}
      - {joint_name: panda_joint5, position: 0}
      - {joint_name: panda_joint6, position: 1.5}
      - {joint_name: panda_joint7, position: 0.7}
)";

std::string withLine(const std::string& after, const std::string& line) {
  std::string text = kRequest;
  text.insert(text.find(after) + after.size(), line);
  return text;
}

TEST(RequestInputs, ConstraintsThePlannerCannotHonourAreRefused) {
  const std::string source = "request 'r.yaml'";
  const auto load = [&](const std::string& text) { return requestFromYaml(text, source); };
  EXPECT_EQ(load(kRequest).goal.size(), 7u);
  // MoveIt writes empty constraint lists; they ask for nothing.
  EXPECT_NO_THROW(load(std::string(kRequest) +
                       "path_constraints: {name: '', joint_constraints: [], position_constraints: "
                       "[], orientation_constraints: [], visibility_constraints: []}\n"));
  expectSceneError(
      [&] {
        load(std::string(kRequest) +
             "path_constraints:\n  orientation_constraints:\n    - {link_name: panda_hand}\n");
      },
      {source, "path_constraints.orientation_constraints", "path constraints are not supported"});
  expectSceneError(
      [&] {
        load(std::string(kRequest) +
             "path_constraints:\n  joint_constraints:\n    - {joint_name: panda_joint1}\n");
      },
      {"path_constraints.joint_constraints"});
  const std::string goal = "goal_constraints:\n  - ";
  // A pose goal beside joint constraints is refused (one or the other), naming the field.
  const std::string pose =
      "position_constraints: [{link_name: panda_hand, constraint_region: {primitives: "
      "[{type: 2, dimensions: [0.01]}], primitive_poses: [{position: [0.3, 0, 0.5]}]}}]\n"
      "    orientation_constraints: [{link_name: panda_hand, orientation: [1, 0, 0, 0], "
      "absolute_x_axis_tolerance: 0.01, absolute_y_axis_tolerance: 0.01, "
      "absolute_z_axis_tolerance: 0.01}]\n    ";
  expectSceneError([&] { load(withLine(goal, pose)); },
                   {source, "goal_constraints[0].joint_constraints", "not both"});
  // Half a pose goal names the link and what is missing.
  expectSceneError(
      [&] { load(withLine(goal, pose.substr(0, pose.find("    orientation")) + "    ")); },
      {"goal_constraints[0]", "panda_hand", "needs both a position and an orientation"});
  // A pose goal without joint constraints is read as one.
  const std::string start = "start_state: {joint_state: {name: [a], position: [0]}}\n";
  const MotionRequest poseGoal = load(start + "goal_constraints:\n  - " + pose);
  ASSERT_EQ(poseGoal.poseGoal.size(), 1u);
  EXPECT_TRUE(poseGoal.goal.empty());
  EXPECT_EQ(poseGoal.poseGoal[0].link, "panda_hand");
  EXPECT_DOUBLE_EQ(poseGoal.poseGoal[0].positionTolerance, 0.01);
  // A goal with neither says so.
  expectSceneError([&] { load(start + "goal_constraints: [{name: g}]\n"); },
                   {"goal_constraints[0] needs joint_constraints", "position and orientation"});
  expectSceneError(
      [&] { load(std::string(kRequest) + "trajectory_constraints: {constraints: [{name: c}]}\n"); },
      {"trajectory_constraints"});
  expectSceneError(
      [&] {
        load(withLine("start_state:\n",
                      "  attached_collision_objects: [{link_name: panda_hand}]\n"));
      },
      {source, "start_state.attached_collision_objects", "not supported"});
  std::string moved = kRequest;
  moved.replace(moved.find("translation: [0, 0, 0]"), 22, "translation: [1, 0, 0]");
  expectSceneError([&] { load(moved); },
                   {"start_state.multi_dof_joint_state.transforms[0]", "'virtual_joint'"});
}

// A goal value for a joint that is not planned (a finger) was dropped: the plan ended with
// the finger where it started, yet reported the goal as reached.
TEST(RequestInputs, GoalValuesForUnplannedJointsMustMatchTheStart) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  RobotModel panda = RobotModel::panda();
  const std::string finger = "      - {joint_name: panda_finger_joint1, position: ";
  const std::string lastGoal = "{joint_name: panda_joint7, position: 0.7}\n";
  EXPECT_NO_THROW(resolveRequest(panda, requestFromYaml(withLine(lastGoal, finger + "0.04}\n"))));
  expectSceneError(
      [&] { resolveRequest(panda, requestFromYaml(withLine(lastGoal, finger + "0.01}\n"))); },
      {"goal sets joint 'panda_finger_joint1' to 0.01", "not a planning joint", "stays at 0.04"});
  // Not named by the start: it holds the model's value (0 for the second finger).
  const std::string finger2 = "      - {joint_name: panda_finger_joint2, position: ";
  EXPECT_NO_THROW(resolveRequest(panda, requestFromYaml(withLine(lastGoal, finger2 + "0}\n"))));
  expectSceneError(
      [&] { resolveRequest(panda, requestFromYaml(withLine(lastGoal, finger2 + "0.02}\n"))); },
      {"panda_finger_joint2", "stays at 0"});
}

/** Every scene and request of a MotionBenchMaker family or task folder loads and resolves. */
std::size_t loadAll(RobotModel robot, const std::string& dir, int count) {
  std::size_t primitives = 0;
  for (int n = 1; n <= count; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.yaml", n);
    const Scene scene = loadScene(dir + "/scene" + name);
    requireWorldFrame(robot, scene);
    resolveRequest(robot, loadRequest(dir + "/request" + name));
    primitives += scene.primitives.size();
  }
  return primitives;
}

// The shared data and the repository's tasks load as before (primitive totals counted
// independently from the YAML files).
TEST(SceneInputs, AllRealProblemsStillLoad) {
  JITSTAR_REQUIRE_SHARED("mbm/baxter/bookshelf_tall_both_arms_easy/scene0001.yaml");
  const RobotModel panda = RobotModel::panda();
  std::size_t total = 0;
  for (const char* family : {"bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage",
                             "table_pick", "table_under_pick"}) {
    total += loadAll(panda, testing::sharedData(std::string("mbm/panda/") + family), 20);
  }
  EXPECT_EQ(total, 1640u);
  const RobotModel baxter = RobotModel::baxter();
  total = 0;
  for (const char* level : {"easy", "medium", "hard"}) {
    total += loadAll(
        baxter, testing::sharedData(std::string("mbm/baxter/bookshelf_tall_both_arms_") + level),
        20);
  }
  EXPECT_EQ(total, 900u);
}

}  // namespace
}  // namespace jitstar
