#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/SceneErrors.h"

namespace jitstar {
namespace {

using testing::expectSceneError;

const char* kScene = R"(
world:
  collision_objects:
    - id: shelf
      pose: {position: [1, 0, 0], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
      primitives:
        - {type: box, dimensions: [0.2, 0.4, 0.6]}
        - {type: cylinder, dimensions: [0.3, 0.05]}
      primitive_poses:
        - {position: [0.1, 0, 0], orientation: [0, 0, 0, 1]}
        - position: {x: 0, y: 0, z: 1}
          orientation: {x: 0, y: 0, z: 0, w: 1}
    - id: ball
      primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{position: [0, 0, 2], orientation: [0, 0, 0, 1]}]
)";

TEST(SceneLoading, ReadsPrimitivesWithObjectPoses) {
  const Scene s = sceneFromYaml(kScene);
  ASSERT_EQ(s.primitives.size(), 3u);
  EXPECT_EQ(s.primitives[0].type, ScenePrimitive::Type::Box);
  EXPECT_EQ(s.primitives[0].object, "shelf");
  EXPECT_EQ(s.primitives[0].dimensions, (std::vector<double>{0.2, 0.4, 0.6}));
  // Object pose (x = 1, yaw 90 degrees) applied to the primitive offset (0.1, 0, 0).
  EXPECT_TRUE(s.primitives[0].pose.translation().isApprox(Eigen::Vector3d(1.0, 0.1, 0.0), 1e-12));
  EXPECT_EQ(s.primitives[1].type, ScenePrimitive::Type::Cylinder);
  EXPECT_TRUE(s.primitives[1].pose.translation().isApprox(Eigen::Vector3d(1.0, 0.0, 1.0), 1e-12));
  EXPECT_EQ(s.primitives[2].type, ScenePrimitive::Type::Sphere);
  EXPECT_TRUE(sceneFromYaml("world: {collision_objects: []}\n").primitives.empty());
}

TEST(SceneLoading, BadScenesNameTheFault) {
  expectSceneError([] { sceneFromYaml("world: [unclosed"); }, "not valid YAML");
  expectSceneError([] { loadScene("/nonexistent/scene.yaml"); }, "cannot read scene");
  const std::string head = "world:\n  collision_objects:\n    - id: thing\n";
  expectSceneError(
      [&] {
        sceneFromYaml(
            head +
            "      primitives: [{type: cone, dimensions: [1, 1]}]\n"
            "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n");
      },
      "type 'cone' is not supported");
  expectSceneError(
      [&] {
        sceneFromYaml(
            head +
            "      primitives: [{type: box, dimensions: [1, 1]}]\n"
            "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n");
      },
      "[x, y, z]");
  expectSceneError(
      [&] {
        sceneFromYaml(
            head +
            "      primitives: [{type: cylinder, dimensions: [1, 1, 1]}]\n"
            "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n");
      },
      "[height, radius]");
  expectSceneError(
      [&] {
        sceneFromYaml(
            head +
            "      primitives: [{type: sphere, dimensions: [0.1]}]\n"
            "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0.1, 0.9]}]\n");
      },
      "not a unit quaternion");
  expectSceneError(
      [&] {
        sceneFromYaml(head +
                      "      primitives: [{type: sphere, dimensions: [0.1]}]\n"
                      "      primitive_poses: []\n");
      },
      "one primitive_poses entry per primitive");
  expectSceneError(
      [&] {
        sceneFromYaml(
            head +
            "      primitives: [{type: sphere, dimensions: [-0.1]}]\n"
            "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n");
      },
      "positive");
  expectSceneError(
      [&] {
        sceneFromYaml(
            head +
            "      primitives: [{type: sphere, dimensions: [0.1]}]\n"
            "      primitive_poses: [{position: [0, zero, 0], orientation: [0, 0, 0, 1]}]\n");
      },
      "must be a number");
}

const char* kRequest = R"(
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04]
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

TEST(RequestLoading, ResolvesAgainstThePanda) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  RobotModel panda = RobotModel::panda();
  const MotionRequest r = requestFromYaml(kRequest);
  ASSERT_EQ(r.start.size(), 8u);
  ASSERT_EQ(r.goal.size(), 7u);
  const RobotQuery q = resolveRequest(panda, r);
  EXPECT_DOUBLE_EQ(q.start[3], -2.356);
  EXPECT_DOUBLE_EQ(q.goal[0], 0.5);

  std::string text = kRequest;
  text.replace(text.find("panda_finger_joint1"), 19, "elbow_of_another_robot");
  expectSceneError([&] { resolveRequest(panda, requestFromYaml(text)); },
                   "names joint 'elbow_of_another_robot'");
  text = kRequest;
  text.replace(text.find("position: 0.5"), 13, "position: 3.5");
  expectSceneError([&] { resolveRequest(panda, requestFromYaml(text)); },
                   "joint 'panda_joint1' = 3.5 is outside its limits");
  // Just past the limit: printed in full, not rounded onto the limit.
  {
    std::ostringstream past;
    past.precision(17);
    past << panda.upperLimits()[0] + 1e-9;
    text = kRequest;
    text.replace(text.find("position: 0.5"), 13, "position: " + past.str());
    expectSceneError([&] { resolveRequest(panda, requestFromYaml(text)); },
                     "= " + past.str() + " is outside its limits");
  }
  text = kRequest;
  text.replace(text.find("      - {joint_name: panda_joint7, position: 0.7}\n"), 50, "");
  expectSceneError([&] { resolveRequest(panda, requestFromYaml(text)); },
                   "goal does not give joint 'panda_joint7'");
  expectSceneError(
      [] { requestFromYaml("start_state: {joint_state: {name: [a], position: [1, 2]}}\n"); },
      "1 names but 2 positions");
  expectSceneError(
      [] { requestFromYaml("start_state: {joint_state: {name: [a], position: [1]}}\n"); },
      "goal_constraints");
  expectSceneError([] { requestFromYaml("{{{"); }, "not valid YAML");
}

}  // namespace
}  // namespace jitstar
