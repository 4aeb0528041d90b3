// The path view: a self-contained HTML file with three projections, the requested number
// of poses, one outline per primitive and panel, and no external references.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "jitstar/View.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const char* kScene = R"(world:
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.6, 0.8, 0.04]}]
      primitive_poses: [{position: [0.5, 0, -0.02], orientation: [0, 0, 0, 1]}]
    - id: can
      primitives: [{type: cylinder, dimensions: [0.2, 0.05]}]
      primitive_poses: [{position: [0.5, 0.2, 0.1], orientation: [0, 0, 0, 1]}]
    - id: ball
      primitives: [{type: sphere, dimensions: [0.08]}]
      primitive_poses: [{position: [0.4, -0.3, 0.3], orientation: [0, 0, 0, 1]}]
)";

std::vector<Eigen::VectorXd> pandaPath() {
  Eigen::VectorXd a(7), b(7), c(7);
  a << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  b << 0.6, -0.3, 0, -2.0, 0, 1.9, 0.785;
  c << 1.2, 0.2, 0.1, -1.6, 0, 2.0, 0.5;
  return {a, b, c};
}

TEST(PathView, HtmlHasThreePanelsPosesOutlinesAndNoExternalReferences) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::panda();
  const Scene scene = sceneFromYaml(kScene);
  PathViewOptions options;
  options.poses = 5;
  const std::string html = pathViewHtml(robot, scene, pandaPath(), options);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(html, "<svg"), 1u);
  EXPECT_EQ(count(html, "</svg>"), 1u);
  EXPECT_EQ(count(html, "class=\"panel\""), 3u);
  EXPECT_EQ(count(html, "class=\"pose\""), 3u * 5u);
  EXPECT_EQ(count(html, "class=\"primitive\""), 3u * 3u);
  EXPECT_EQ(count(html, "<circle class=\"primitive\""), 3u);  // the sphere in each panel
  EXPECT_EQ(count(html, "class=\"trace\""), 3u);
  EXPECT_EQ(count(html, "http:"), 0u);
  EXPECT_EQ(count(html, "https:"), 0u);
  EXPECT_EQ(count(html, "src="), 0u);
  EXPECT_EQ(count(html, "<link"), 0u);
  EXPECT_EQ(count(html, "id=\"frame\""), 1u);
  for (const auto& name : robot.jointNames()) EXPECT_NE(html.find(name), std::string::npos);
  const auto path = pandaPath();
  const double length = (path[1] - path[0]).norm() + (path[2] - path[1]).norm();
  char expected[64];
  std::snprintf(expected, sizeof expected, "id=\"path-length\">%.4f<", length);
  EXPECT_NE(html.find(expected), std::string::npos) << expected;
}

TEST(PathView, PoseCountFollowsTheOptionsAndTwoArmsHaveTwoTraces) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::twoPandas(0.8);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(14), b = a;
  b.setConstant(0.3);
  PathViewOptions options;
  options.poses = 2;
  options.slider = false;
  const std::string html = pathViewHtml(robot, Scene{}, {a, b}, options);
  EXPECT_EQ(count(html, "class=\"pose\""), 3u * 2u);
  EXPECT_EQ(count(html, "class=\"trace\""), 3u * 2u);
  // Two arms: one polyline per arm in each pose group.
  EXPECT_EQ(count(html, "stroke-linejoin=\"round\""), 3u * 2u * 2u);
  EXPECT_EQ(count(html, "<script"), 0u);
  EXPECT_EQ(count(html, "id=\"frame\""), 0u);
  EXPECT_NE(html.find("left_panda_joint1"), std::string::npos);
}

TEST(PathView, SliderFramesCoverTheWaypoints) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::panda();
  PathViewOptions options;
  options.maxFrames = 10;
  const std::string html = pathViewHtml(robot, Scene{}, pandaPath(), options);
  // 10 evenly spaced frames plus the middle waypoint.
  const auto begin = html.find("\"lengths\":[");
  ASSERT_NE(begin, std::string::npos);
  const auto end = html.find(']', begin);
  EXPECT_EQ(count(html.substr(begin, end - begin), ","), 10u);
}

TEST(PathView, WritesTheFileAtomically) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::panda();
  const auto dir = std::filesystem::temp_directory_path() / "jitstar_view_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "path.html").string();
  writePathView(robot, sceneFromYaml(kScene), pandaPath(), file);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), pathViewHtml(robot, sceneFromYaml(kScene), pandaPath()));
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));
  std::filesystem::remove_all(dir);
  EXPECT_THROW(writePathView(robot, Scene{}, pandaPath(), (dir / "missing" / "x.html").string()),
               ViewError);
}

TEST(PathView, BadInputIsRejectedWithAMessage) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::panda();
  EXPECT_THROW(pathViewHtml(robot, Scene{}, {}), ViewError);
  EXPECT_THROW(pathViewHtml(robot, Scene{}, {Eigen::VectorXd::Zero(6)}), ViewError);
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(7);
  nan[3] = std::nan("");
  EXPECT_THROW(pathViewHtml(robot, Scene{}, {nan}), ViewError);
  PathViewOptions one;
  one.poses = 1;
  EXPECT_THROW(pathViewHtml(robot, Scene{}, pandaPath(), one), ViewError);
  PathViewOptions step;
  step.traceStep = 0.0;
  EXPECT_THROW(pathViewHtml(robot, Scene{}, pandaPath(), step), ViewError);
  try {
    pathViewHtml(robot, Scene{}, {Eigen::VectorXd::Zero(6)});
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find("6 values"), std::string::npos) << e.what();
  }
  // A single state (start = goal) is a valid path.
  EXPECT_NO_THROW(pathViewHtml(robot, Scene{}, {pandaPath()[0]}));
}

}  // namespace
}  // namespace jitstar
