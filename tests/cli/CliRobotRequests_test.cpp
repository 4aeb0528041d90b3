// Robot plans whose input was honoured only in part, run through `jitstar plan` and the
// library's plan(): absurd joint limits, unknown groups, planner_id, and --goal-as-pose
// with a goal in collision.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Plan.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using jitstar::testing::readFile;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;
using jitstar::testing::writeFile;

std::string mbm(const std::string& rel) { return testing::sharedData("mbm/panda/" + rel); }

std::string boxArgs(const std::string& request) {
  return " --scene " + shellQuote(mbm("box/scene0001.yaml")) + " --request " + shellQuote(request);
}

// Limits of +-1e300 reached OMPL, which failed with exit 1 and its own message.
TEST(CliRobotRequests, AbsurdJointLimitsExitTwoNamingTheJoint) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  std::string urdf = readFile(testing::sharedData("robots/panda/panda_spherized.urdf"));
  const std::string limits = "lower=\"-2.9671\" upper=\"2.9671\"";
  const std::size_t at = urdf.find(limits, urdf.find("<joint name=\"panda_joint1\""));
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, limits.size(), "lower=\"-1e300\" upper=\"1e300\"");
  const std::string path = dir.file("huge.urdf");
  writeFile(path, urdf);
  const auto r = runCli("plan --robot " + shellQuote(path) + boxArgs(mbm("box/request0001.yaml")) +
                        " --max-iterations 10");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("joint 'panda_joint1'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at most 10000"), std::string::npos) << r.err;
}

TEST(CliRobotRequests, UnknownGroupNameExitsTwo) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  std::string text = readFile(mbm("box/request0001.yaml"));
  const std::string key = "group_name: panda_arm";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "group_name: panda_leg");
  const std::string path = dir.file("leg.yaml");
  writeFile(path, text);
  const auto r = runCli("plan --robot panda" + boxArgs(path) + " --max-iterations 10");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("no group 'panda_leg'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("panda_arm"), std::string::npos) << r.err;
}

// --planner wins over the request's planner_id; without it a planner_id that names one of
// ours chooses (a MoveIt id maps to ours), and one naming none falls back to JITstar with a
// warning, as MoveIt falls back to its default planner.
TEST(CliRobotRequests, PlannerIdChoosesThePlannerUnlessOneIsGiven) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  std::string text = readFile(mbm("box/request0001.yaml"));
  const std::string key = "planner_id: BKPIECEGood";
  ASSERT_NE(text.find(key), std::string::npos);
  const auto withId = [&](const std::string& id) {
    std::string t = text;
    t.replace(t.find(key), key.size(), "planner_id: " + id);
    const std::string path = dir.file(id + ".yaml");
    writeFile(path, t);
    return path;
  };
  const std::string out = dir.file("r.json");
  const auto planned = [&](const std::string& request, const std::string& extra) {
    const auto r = runCli("plan --robot panda --scene " + shellQuote(mbm("box/scene0001.yaml")) +
                          " --request " + shellQuote(request) + " --max-iterations 300 " + extra +
                          " --out " + shellQuote(out));
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    return std::make_pair(r, nlohmann::json::parse(readFile(out)));
  };
  {
    const auto [r, j] = planned(withId("RRTConnectkConfigDefault"), "");
    EXPECT_EQ(j["planner"], "RRTConnect");
    EXPECT_EQ(j["planner_source"], "planner_id");
    EXPECT_NE(r.out.find("RRTConnect (the request's planner_id)"), std::string::npos) << r.out;
  }
  {
    const auto [r, j] = planned(withId("RRTConnectkConfigDefault"), "--planner JITstar");
    EXPECT_EQ(j["planner"], "JITstar");
    EXPECT_EQ(j["planner_source"], "option");
  }
  {
    const auto [r, j] = planned(withId("Nope"), "");
    EXPECT_EQ(j["planner"], "JITstar");
    EXPECT_EQ(j["planner_source"], "default");
    EXPECT_NE(r.err.find("planner_id 'Nope' names no planner here"), std::string::npos) << r.err;
  }
}

// allowed_planning_time is the budget unless --time is given; num_planning_attempts runs
// that many seeded attempts within it and keeps the best (both were ignored).
TEST(CliRobotRequests, PlanningTimeAndAttemptsShapeThePlan) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  std::string text = readFile(mbm("box/request0001.yaml"));
  const std::string key = "planner_id: BKPIECEGood";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(),
               "planner_id: JITstar\nallowed_planning_time: 0.8\nnum_planning_attempts: 2");
  const std::string request = dir.file("timed.yaml");
  writeFile(request, text);
  const std::string out = dir.file("r.json");
  const std::string args = "plan --robot panda --scene " + shellQuote(mbm("box/scene0001.yaml")) +
                           " --request " + shellQuote(request) + " --out " + shellQuote(out);
  {
    const auto r = runCli(args);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const nlohmann::json j = nlohmann::json::parse(readFile(out));
    EXPECT_EQ(j["time_source"], "allowed_planning_time");
    EXPECT_EQ(j["planning_time"], 0.8);
    EXPECT_EQ(j["time_limit"], 0.4);  // each attempt's share
    ASSERT_EQ(j["attempts"].size(), 2u) << j["attempts"].dump();
    EXPECT_EQ(j["attempts"][0]["seed"], 1);
    EXPECT_EQ(j["attempts"][1]["seed"], 2);
    double best = 1e300;
    for (const auto& a : j["attempts"]) {
      if (a["outcome"] == "solved") best = std::min(best, a["final_cost"].get<double>());
    }
    EXPECT_EQ(j["final_cost"].get<double>(), best);
    EXPECT_NE(r.out.find("shared by 2 attempts"), std::string::npos) << r.out;
  }
  {
    const auto r = runCli(args + " --time 0.5");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const nlohmann::json j = nlohmann::json::parse(readFile(out));
    EXPECT_EQ(j["time_source"], "option");
    EXPECT_EQ(j["planning_time"], 0.5);
    EXPECT_EQ(j["time_limit"], 0.25);
  }
}

// The goal inside an obstacle said only "unreachable (no valid IK solution in 50 attempts)".
TEST(CliRobotRequests, GoalAsPoseInCollisionNamesTheContact) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  RobotModel panda = RobotModel::panda();
  const RobotQuery q = resolveRequest(panda, loadRequest(mbm("box/request0001.yaml")));
  const Eigen::Vector3d hand = panda.endEffectorPose(0, q.goal).translation();
  const std::string scene = dir.file("pin.yaml");
  writeFile(scene,
            "world:\n  collision_objects:\n    - id: pin\n      primitives: [{type: sphere, "
            "dimensions: [0.03]}]\n      primitive_poses: [{position: [" +
                std::to_string(hand.x()) + ", " + std::to_string(hand.y()) + ", " +
                std::to_string(hand.z()) + "], orientation: [0, 0, 0, 1]}]\n");
  ASSERT_FALSE(CollisionChecker(panda, loadScene(scene)).inCollision(q.start));
  ASSERT_TRUE(CollisionChecker(panda, loadScene(scene)).inCollision(q.goal));
  const auto r =
      runCli("plan --robot panda --scene " + shellQuote(scene) + " --request " +
             shellQuote(mbm("box/request0001.yaml")) + " --goal-as-pose --max-iterations 10");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("goal configuration is in collision"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'pin'"), std::string::npos) << r.err;
}

// A 100 m goal region holding the start still got a path of length 2.25.
TEST(CliRobotRequests, AStartWithinAWidePoseGoalGivesAPathOfLengthZero) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  std::string text = readFile(testing::repoData("tasks/dopot/request1.yaml"));
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"dimensions: [0.001]", "dimensions: [100]"},
        {"tolerance: 0.01", "tolerance: 3.2"}}) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
      text.replace(at, from.size(), to);
    }
  }
  const std::string request = dir.file("wide.yaml");
  writeFile(request, text);
  const std::string out = dir.file("wide.json");
  const auto r =
      runCli("plan --robot two-pandas --scene " +
             shellQuote(testing::repoData("tasks/dopot/scene.yaml")) + " --request " +
             shellQuote(request) + " --max-iterations 200 --seed 3 --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(readFile(out));
  ASSERT_TRUE(j["exact"].get<bool>());
  EXPECT_DOUBLE_EQ(j["final_cost"].get<double>(), 0.0);
  const auto path = j["path"].get<std::vector<std::vector<double>>>();
  ASSERT_FALSE(path.empty());
  for (const auto& q : path) EXPECT_EQ(q, j["problem"]["start"].get<std::vector<double>>());
}

}  // namespace
}  // namespace jitstar
