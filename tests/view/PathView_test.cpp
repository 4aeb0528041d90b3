// The robot path view: one self-contained page with three.js inlined as a module, the
// scene's primitives, the collision spheres per link in every frame (at the robot's
// forward kinematics), the waypoint frames and the end-effector traces.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "jitstar/View.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"
#include "view/Page.h"
#include "view/ViewTesting.h"

namespace jitstar {
namespace {

using testing::countOf;
using testing::viewData;

const char* kScene = R"(world:
  collision_objects:
    - id: table
      primitives: [{type: box, dimensions: [0.6, 0.8, 0.04]}]
      primitive_poses: [{position: [0.5, 0, -0.02], orientation: [0, 0, 0, 1]}]
    - id: can
      primitives: [{type: cylinder, dimensions: [0.2, 0.05]}]
      primitive_poses: [{position: [0.5, 0.2, 0.1], orientation: [0, 0, 0.3826834, 0.9238795]}]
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

std::size_t sphereCount(const RobotModel& robot) {
  std::size_t n = 0;
  for (const auto& l : robot.links()) n += l.spheres.size();
  return n;
}

TEST(PathView, PageInlinesThreeAndTheSceneWithoutExternalReferences) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  JITSTAR_REQUIRE_THREE();
  const RobotModel robot = RobotModel::panda();
  const std::string html = pathViewHtml(robot, sceneFromYaml(kScene), pandaPath());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(countOf(html, "<script type=\"module\">"), 1u);
  EXPECT_NE(html.find("const THREE=Object.freeze({"), std::string::npos);
  EXPECT_NE(html.find("WebGLRenderer:"), std::string::npos);  // three's export, inlined
  // Nothing is loaded from elsewhere: no script or style sources, no links, no imports.
  const std::string own = testing::withoutThree(html);
  ASSERT_FALSE(own.empty()) << "three.js is not inlined once";
  EXPECT_EQ(countOf(own, "src="), 0u);
  EXPECT_EQ(countOf(html, "<link"), 0u);
  EXPECT_EQ(countOf(html, "https:"), 0u);
  EXPECT_EQ(countOf(html, "import{"), 0u);
  EXPECT_EQ(countOf(html, "export{"), 0u);
  for (const char* id : {"id=\"play\"", "id=\"frame\"", "id=\"view\"", "id=\"errors\""}) {
    EXPECT_EQ(countOf(html, id), 1u) << id;
  }
  for (const auto& name : robot.jointNames()) EXPECT_NE(html.find(name), std::string::npos);
  const auto data = viewData(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["kind"], "robot");
  ASSERT_EQ(data["primitives"].size(), 3u);
  EXPECT_EQ(data["primitives"][0]["type"], "box");
  EXPECT_EQ(data["primitives"][1]["type"], "cylinder");
  EXPECT_EQ(data["primitives"][2]["type"], "sphere");
  EXPECT_NEAR(data["primitives"][1]["quaternion"][2].get<double>(), 0.3826834, 1e-5);
  EXPECT_NEAR(data["primitives"][1]["quaternion"][3].get<double>(), 0.9238795, 1e-5);
  EXPECT_EQ(data["primitives"][1]["dimensions"], nlohmann::json({0.2, 0.05}));
}

TEST(PathView, FramesHoldTheCollisionSpheresAtTheRobotsKinematics) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  JITSTAR_REQUIRE_THREE();
  const RobotModel robot = RobotModel::panda();
  const auto path = pandaPath();
  PathViewOptions options;
  options.maxFrames = 10;
  const auto data = viewData(pathViewHtml(robot, Scene{}, path, options));
  const std::size_t n = sphereCount(robot);
  ASSERT_GT(n, 10u);
  ASSERT_EQ(data["spheres"].size(), n);
  // 10 evenly spaced frames plus the middle waypoint.
  ASSERT_EQ(data["frames"].size(), 11u);
  ASSERT_EQ(data["lengths"].size(), 11u);
  ASSERT_EQ(data["waypoints"].size(), 3u);
  EXPECT_EQ(data["waypoints"][0], 0);
  EXPECT_EQ(data["waypoints"][2], 10);
  // Every link with spheres has its own colour; spheres name their link.
  std::set<std::string> colours;
  for (const auto& l : data["links"]) colours.insert(l["colour"].get<std::string>());
  EXPECT_EQ(colours.size(), data["links"].size());
  // The spheres of each waypoint frame are where forward kinematics puts them.
  for (std::size_t w = 0; w < path.size(); ++w) {
    const auto& frame = data["frames"][data["waypoints"][w].get<std::size_t>()];
    ASSERT_EQ(frame.size(), 3 * n);
    const auto poses = robot.linkPoses(path[w]);
    std::size_t i = 0;
    for (std::size_t l = 0; l < robot.links().size(); ++l) {
      for (const auto& s : robot.links()[l].spheres) {
        const Eigen::Vector3d c = poses[l] * s.center;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(frame[3 * i + k].get<double>(), c[k], 1e-5);
        EXPECT_NEAR(data["spheres"][i][1].get<double>(), s.radius, 1e-5);
        ++i;
      }
    }
    const Eigen::Vector3d tip = robot.endEffectorPose(0, path[w]).translation();
    const auto& trace = data["traces"][0];
    const std::size_t f = data["waypoints"][w].get<std::size_t>();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(trace[3 * f + k].get<double>(), tip[k], 1e-5);
  }
  const double length = (path[1] - path[0]).norm() + (path[2] - path[1]).norm();
  EXPECT_NEAR(data["lengths"].back().get<double>(), length, 1e-5);
}

TEST(PathView, TwoArmsHaveTwoTraces) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  JITSTAR_REQUIRE_THREE();
  const RobotModel robot = RobotModel::twoPandas(0.8);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(14), b = a;
  b.setConstant(0.3);
  const std::string html = pathViewHtml(robot, Scene{}, {a, b});
  const auto data = viewData(html);
  EXPECT_EQ(data["traces"].size(), 2u);
  EXPECT_EQ(data["arms"].size(), 2u);
  EXPECT_EQ(data["traces"][0].size(), data["frames"].size() * 3);
  EXPECT_NE(html.find("left_panda_joint1"), std::string::npos);
}

TEST(PathView, WritesTheFileAtomically) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  JITSTAR_REQUIRE_THREE();
  const RobotModel robot = RobotModel::panda();
  testing::TempDir dir;
  const std::string file = dir.file("path.html");
  writePathView(robot, sceneFromYaml(kScene), pandaPath(), file);
  EXPECT_EQ(testing::readFile(file), pathViewHtml(robot, sceneFromYaml(kScene), pandaPath()));
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));
  EXPECT_THROW(writePathView(robot, Scene{}, pandaPath(), dir.file("missing/x.html")), ViewError);
}

TEST(PathView, BadInputIsRejectedWithAMessage) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  JITSTAR_REQUIRE_THREE();
  const RobotModel robot = RobotModel::panda();
  EXPECT_THROW(pathViewHtml(robot, Scene{}, {}), ViewError);
  EXPECT_THROW(pathViewHtml(robot, Scene{}, {Eigen::VectorXd::Zero(6)}), ViewError);
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(7);
  nan[3] = std::nan("");
  EXPECT_THROW(pathViewHtml(robot, Scene{}, {nan}), ViewError);
  PathViewOptions step;
  step.traceStep = 0.0;
  EXPECT_THROW(pathViewHtml(robot, Scene{}, pandaPath(), step), ViewError);
  try {
    pathViewHtml(robot, Scene{}, {Eigen::VectorXd::Zero(6)});
    ADD_FAILURE() << "no error";
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find("6 values"), std::string::npos) << e.what();
  }
  // A single state (start = goal) is a valid path.
  EXPECT_NO_THROW(pathViewHtml(robot, Scene{}, {pandaPath()[0]}));
}

/** Sets an environment variable for the scope. */
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(PathView, MissingThreeIsAnErrorNamingTheFileAndTheFix) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  testing::TempDir dir;
  const ScopedEnv env("JITSTAR_WEB_DIR", dir.path().string());
  EXPECT_EQ(threeModulePath(),
            dir.path().string() + "/node_modules/three/build/three.module.min.js");
  try {
    pathViewHtml(RobotModel::panda(), Scene{}, pandaPath());
    ADD_FAILURE() << "no error";
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find(threeModulePath()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("npm ci"), std::string::npos) << e.what();
  }
  EXPECT_THROW(writePathView(RobotModel::panda(), Scene{}, pandaPath(), dir.file("v.html")),
               ViewError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("v.html")));
}

TEST(ViewPage, ThreesExportListBecomesANamespaceObject) {
  EXPECT_EQ(view::inlineThreeModule("const a=1,b=2;export{a as A,b as B, b};\n"),
            "const a=1,b=2;\nconst THREE=Object.freeze({A:a,B:b,b:b});\n");
  // A build that imports its core (three >= 0.171) or has no export list cannot be inlined.
  EXPECT_THROW(view::inlineThreeModule("import{a}from\"./three.core.min.js\";export{a};"),
               ViewError);
  EXPECT_THROW(view::inlineThreeModule("const a=1;"), ViewError);
  EXPECT_THROW(view::inlineThreeModule("const a='</script>';export{a};"), ViewError);
  EXPECT_THROW(view::inlineThreeModule("export{a};const b=2;"), ViewError);
  EXPECT_THROW(view::inlineThreeModule("export{a-b};"), ViewError);
}

TEST(ViewPage, DataCannotCloseItsScriptElement) {
  JITSTAR_REQUIRE_THREE();
  const std::string html = view::pageHtml("t", {{"kind", "x"}, {"text", "</script><b>"}}, "");
  EXPECT_EQ(testing::countOf(html, "</script><b>"), 0u);
  EXPECT_EQ(testing::viewData(html)["text"], "</script><b>");
}

TEST(ViewPage, DataCannotOpenAScriptCommentEither) {
  // "<!--" then "<script" in the data (a scene object's id) put the element into the
  // script data's double-escaped state, where "</script>" no longer ends it: the page
  // lost its view script. No '<' of the data reaches the page.
  JITSTAR_REQUIRE_THREE();
  const std::string id = "<!--<script>";
  const std::string html = view::pageHtml("t", {{"kind", "x"}, {"id", id}}, "");
  const std::string open = "<script type=\"application/json\" id=\"view-data\">";
  const auto begin = html.find(open);
  ASSERT_NE(begin, std::string::npos);
  const auto end = html.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  const std::string data = html.substr(begin + open.size(), end - begin - open.size());
  EXPECT_EQ(data.find('<'), std::string::npos) << data;
  EXPECT_NE(data.find("\\u003c!--\\u003cscript>"), std::string::npos) << data;
  EXPECT_EQ(testing::viewData(html)["id"], id);
  EXPECT_EQ(view::escapeScriptJson(R"({"a":"<\/x<"})"), R"({"a":"\u003c\/x\u003c"})");
}

}  // namespace
}  // namespace jitstar
