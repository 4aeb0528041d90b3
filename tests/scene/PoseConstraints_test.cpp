// Pose goals in MoveIt's MotionPlanRequest form: position constraints with a SPHERE region
// and orientation constraints with per-axis tolerances, parsed into PoseTargets; every bad
// field is refused with its name.
#include "scene/PoseConstraints.h"

#include <gtest/gtest.h>

#include <string>

#include "jitstar/Scene.h"
#include "scene/Yaml.h"

namespace jitstar {
namespace {

const char* kGoal = R"(
position_constraints:
  - header: {frame_id: world}
    link_name: panda_hand
    target_point_offset: {x: 0, y: 0, z: 0}
    constraint_region:
      primitives: [{type: 2, dimensions: [0.001]}]
      primitive_poses: [{position: {x: 0.4, y: -0.1, z: 0.5}, orientation: {x: 0, y: 0, z: 0, w: 1}}]
    weight: 1.0
orientation_constraints:
  - header: {frame_id: world}
    link_name: panda_hand
    orientation: {x: 1, y: 0, z: 0, w: 0}
    absolute_x_axis_tolerance: 0.01
    absolute_y_axis_tolerance: 0.02
    absolute_z_axis_tolerance: 0.03
    parameterization: 1
    weight: 1.0
)";

std::vector<PoseTarget> parse(const std::string& text) {
  return scene::withYamlErrors(
      "goal", [&] { return scene::parsePoseConstraints(scene::parseYaml(text, "goal"), "goal"); });
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expectRefused(const std::string& text, const std::string& needle) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted; expected an error naming " << needle;
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(PoseConstraints, ParsesMoveItsForm) {
  const auto targets = parse(kGoal);
  ASSERT_EQ(targets.size(), 1u);
  const PoseTarget& t = targets[0];
  EXPECT_EQ(t.link, "panda_hand");
  EXPECT_EQ(t.frame, "world");
  EXPECT_DOUBLE_EQ(t.position.x(), 0.4);
  EXPECT_DOUBLE_EQ(t.position.y(), -0.1);
  EXPECT_DOUBLE_EQ(t.position.z(), 0.5);
  EXPECT_DOUBLE_EQ(t.positionTolerance, 0.001);
  EXPECT_DOUBLE_EQ(t.orientation.x(), 1.0);
  EXPECT_DOUBLE_EQ(t.orientation.w(), 0.0);
  EXPECT_DOUBLE_EQ(t.orientationTolerance.x(), 0.01);
  EXPECT_DOUBLE_EQ(t.orientationTolerance.y(), 0.02);
  EXPECT_DOUBLE_EQ(t.orientationTolerance.z(), 0.03);
  EXPECT_EQ(t.parameterization, OrientationParameterization::RotationVector);
}

TEST(PoseConstraints, NoneGivesNoTarget) { EXPECT_TRUE(parse("joint_constraints: []").empty()); }

TEST(PoseConstraints, RefusesBadFieldsNamingThem) {
  expectRefused(replaced(kGoal, "type: 2", "type: 1"), "primitives[0].type");
  expectRefused(replaced(kGoal, "dimensions: [0.001]", "dimensions: [0]"), "dimensions[0]");
  expectRefused(replaced(kGoal, "dimensions: [0.001]", "dimensions: [-1]"), "dimensions[0]");
  expectRefused(replaced(kGoal, "dimensions: [0.001]", "dimensions: [0.1, 0.2]"), "dimensions");
  expectRefused(replaced(kGoal, "orientation: {x: 1, y: 0, z: 0, w: 0}",
                         "orientation: {x: 1, y: 1, z: 0, w: 0}"),
                "orientation_constraints[0].orientation");
  expectRefused(replaced(kGoal, "absolute_y_axis_tolerance: 0.02", "absolute_y_axis_tolerance: 0"),
                "absolute_y_axis_tolerance");
  expectRefused(
      replaced(kGoal, "absolute_z_axis_tolerance: 0.03", "absolute_z_axis_tolerance: .nan"),
      "absolute_z_axis_tolerance");
  expectRefused(replaced(kGoal, "parameterization: 1", "parameterization: 2"), "parameterization");
  expectRefused(replaced(kGoal, "target_point_offset: {x: 0, y: 0, z: 0}",
                         "target_point_offset: {x: 0.1, y: 0, z: 0}"),
                "target_point_offset");
  expectRefused(replaced(kGoal, "    link_name: panda_hand\n    orientation",
                         "    link_name: panda_link8\n    orientation"),
                "needs both a position and an orientation");
  expectRefused(
      replaced(kGoal, "  - header: {frame_id: world}\n    link_name: panda_hand\n    orientation",
               "  - header: {frame_id: camera}\n    link_name: panda_hand\n    orientation"),
      "frame_id");
  expectRefused(replaced(kGoal,
                         "primitive_poses: [{position: {x: 0.4, y: -0.1, z: 0.5}, orientation: {x: "
                         "0, y: 0, z: 0, w: 1}}]",
                         "primitive_poses: []"),
                "exactly one primitive");
}

}  // namespace
}  // namespace jitstar
