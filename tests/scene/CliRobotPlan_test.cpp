// `jitstar plan --robot ...`, run as a subprocess.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"
#include "support/RobotPathAssertions.h"

namespace jitstar {
namespace {

using jitstar::testing::readFile;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;
using jitstar::testing::writeFile;

std::string mbm(const std::string& rel) { return testing::sharedData("mbm/panda/" + rel); }

/** `jitstar plan` of the Panda on MBM box problem 0001, 1,500 iterations, seed 11. */
testing::CliResult planBox(const std::string& extra) {
  return runCli("plan --robot panda --scene " + shellQuote(mbm("box/scene0001.yaml")) +
                " --request " + shellQuote(mbm("box/request0001.yaml")) +
                " --max-iterations 1500 --seed 11 " + extra);
}

TEST(CliRobotPlan, PlansAPandaProblemAndWritesJson) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  const std::string out = dir.file("result.json");
  const auto r = planBox("--out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("VALID"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(readFile(out));
  for (const char* field : {"planner", "problem", "seed", "solved", "exact", "time_limit",
                            "elapsed", "cpu_time", "initial_solution_time", "initial_solution_cost",
                            "final_cost", "cost_history", "path", "state_collision_checks",
                            "edge_collision_checks", "samples", "joint_names", "min_sigma_min"}) {
    EXPECT_TRUE(j.contains(field)) << field;
  }
  ASSERT_TRUE(j["exact"].get<bool>());
  EXPECT_EQ(j["joint_names"].size(), 7u);
  EXPECT_EQ(j["joint_names"][0], "panda_joint1");
  EXPECT_GT(j["min_sigma_min"].get<double>(), 0.0);
  // JIT* plans with the motion-performance module: its path is null-space refined.
  EXPECT_TRUE(j["motion_performance"].get<bool>());
  ASSERT_TRUE(j["refine_time"].is_number()) << j["refine_time"];
  EXPECT_TRUE(j["unrefined_cost"].is_number());
  // Re-validate the written path with the library.
  RobotModel panda = RobotModel::panda();
  const Scene scene = loadScene(mbm("box/scene0001.yaml"));
  const RobotQuery q = resolveRequest(panda, loadRequest(mbm("box/request0001.yaml")));
  const CollisionChecker checker(panda, scene);
  const auto path = j["path"].get<std::vector<std::vector<double>>>();
  double length = 0.0;
  EXPECT_TRUE(testing::robotPathIsFree(checker, scene, q, path, &length));
  EXPECT_NEAR(length, j["final_cost"].get<double>(), 1e-9);
  EXPECT_EQ(j["problem"]["motion_check"], "certified");
  // The smallest sigma_min along the path is at most the one at any waypoint.
  for (const auto& w : path) {
    EXPECT_LE(j["min_sigma_min"].get<double>(),
              panda.sigmaMin(0, Eigen::Map<const Eigen::VectorXd>(w.data(), 7)) + 1e-12);
  }
}

TEST(CliRobotPlan, NoMotionPerformancePlansPlainJitStar) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  const std::string out = dir.file("result.json");
  const auto r = planBox("--no-motion-performance --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(readFile(out));
  ASSERT_TRUE(j["exact"].get<bool>());
  EXPECT_FALSE(j["motion_performance"].get<bool>());
  EXPECT_TRUE(j["refine_time"].is_null());
  EXPECT_TRUE(j["unrefined_cost"].is_null());
  // Without --robot the flag is a usage error.
  const auto bad = runCli("plan --type np --dim 4 --no-motion-performance");
  EXPECT_EQ(bad.status, 2) << bad.err;
}

TEST(CliRobotPlan, GoalAsPoseReachesTheGoalsPoseAndReportsIt) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  const std::string out = dir.file("result.json");
  const auto r = planBox("--goal-as-pose --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("pose goal:        panda_hand off by"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(readFile(out));
  ASSERT_TRUE(j["exact"].get<bool>());
  EXPECT_TRUE(j["problem"]["goal_as_pose"].get<bool>());
  ASSERT_EQ(j["problem"]["goal_pose"].size(), 1u);
  EXPECT_EQ(j["problem"]["goal_pose"][0]["link"], "panda_hand");
  ASSERT_EQ(j["goal_pose_error"].size(), 1u);
  EXPECT_LE(j["goal_pose_error"][0]["position"].get<double>(), 1e-4);
  EXPECT_LE(j["goal_pose_error"][0]["orientation"].get<double>(), 1e-3);
  EXPECT_TRUE(j["goal_optimisation"].get<bool>());
  // The given joint goal stays in the problem; the goal reached is no worse conditioned.
  RobotModel panda = RobotModel::panda();
  const auto goal = j["problem"]["goal"].get<std::vector<double>>();
  ASSERT_EQ(goal.size(), 7u);
  const double given = panda.sigmaMin(0, Eigen::Map<const Eigen::VectorXd>(goal.data(), 7));
  ASSERT_EQ(j["goal_sigma_min"].size(), 1u);
  EXPECT_GE(j["goal_sigma_min"][0].get<double>(), given - 1e-12);
  const auto path = j["path"].get<std::vector<std::vector<double>>>();
  EXPECT_DOUBLE_EQ(j["goal_sigma_min"][0].get<double>(),
                   panda.sigmaMin(0, Eigen::Map<const Eigen::VectorXd>(path.back().data(), 7)));
}

TEST(CliRobotPlan, PlansATaskStageWithAPoseGoal) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const std::string out = dir.file("result.json");
  const std::string scene = shellQuote(testing::repoData("tasks/dopot/scene.yaml"));
  const std::string request = shellQuote(testing::repoData("tasks/dopot/request1.yaml"));
  const auto r = runCli("plan --robot two-pandas --scene " + scene + " --request " + request +
                        " --max-iterations 400 --seed 1 --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(readFile(out));
  ASSERT_TRUE(j["exact"].get<bool>());
  EXPECT_TRUE(j["problem"]["goal"].is_null());
  EXPECT_FALSE(j["problem"]["goal_as_pose"].get<bool>());
  ASSERT_EQ(j["goal_pose_error"].size(), 2u);
  for (const auto& e : j["goal_pose_error"]) EXPECT_LE(e["position"].get<double>(), 1e-3);
  EXPECT_EQ(j["goal_sigma_min"].size(), 2u);
  // A pose out of reach: exit 2 naming the link, before planning.
  std::string text = readFile(testing::repoData("tasks/dopot/request1.yaml"));
  const std::string position = "- position: [";
  const std::size_t x = text.find(position) + position.size();
  text.replace(x, text.find(',', x) - x, "3.0");  // the left hand's target at x = 3 m
  const std::string far = dir.file("far.yaml");
  writeFile(far, text);
  const auto unreachable = runCli("plan --robot two-pandas --scene " + scene + " --request " +
                                  shellQuote(far) + " --max-iterations 10");
  EXPECT_EQ(unreachable.status, 2) << unreachable.out << unreachable.err;
  EXPECT_NE(unreachable.err.find("unreachable"), std::string::npos) << unreachable.err;
  EXPECT_NE(unreachable.err.find("left_panda_hand"), std::string::npos) << unreachable.err;
  // --goal-as-pose needs a joint goal.
  const auto twice = runCli("plan --robot two-pandas --scene " + scene + " --request " + request +
                            " --goal-as-pose --max-iterations 10");
  EXPECT_EQ(twice.status, 2) << twice.out << twice.err;
  EXPECT_NE(twice.err.find("--goal-as-pose"), std::string::npos) << twice.err;
}

TEST(CliRobotPlan, BadInputExitsWithStatusTwo) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  const std::string scene = shellQuote(mbm("box/scene0001.yaml"));
  const std::string request = shellQuote(mbm("box/request0001.yaml"));
  const auto expect2 = [](const testing::CliResult& r, const std::string& part) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  };
  expect2(runCli("plan --robot panda --request " + request), "--scene");
  expect2(runCli("plan --robot panda --scene /nonexistent.yaml --request " + request),
          "cannot read scene");
  expect2(runCli("plan --robot /nonexistent.urdf --scene " + scene + " --request " + request),
          "cannot read URDF");
  expect2(runCli("plan --robot panda --srdf x.srdf --scene " + scene + " --request " + request),
          "--srdf");
  expect2(runCli("plan --robot baxter --scene " + scene + " --request " + request),
          "does not have");
  expect2(
      runCli("plan --robot panda --scene " + scene + " --request " + request + " --resolution -1"),
      "--resolution");
  expect2(runCli("plan --robot panda --scene " + scene + " --request " + request +
                 " --motion-check exact"),
          "--motion-check must be 'certified' or 'resolution'");
  expect2(runCli("plan --type rr --dim 2 --motion-check resolution"), "--motion-check");
  // A start state inside an obstacle.
  const std::string blocked = dir.file("blocked.yaml");
  writeFile(blocked,
            "world:\n  collision_objects:\n    - id: block\n      primitives: [{type: box, "
            "dimensions: [3, 3, 3]}]\n      primitive_poses: [{position: [0, 0, 0], "
            "orientation: [0, 0, 0, 1]}]\n");
  expect2(runCli("plan --robot panda --scene " + shellQuote(blocked) + " --request " + request),
          "start state is in collision");
  expect2(runCli("plan --robot panda --problem x.json --scene " + scene + " --request " + request),
          "excludes");
}

// Inputs that planned in an empty or partial world with exit status 0, or never ended.
TEST(CliRobotPlan, IgnoredInputsAreRefused) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  const std::string scene = shellQuote(mbm("box/scene0001.yaml"));
  const std::string request = shellQuote(mbm("box/request0001.yaml"));
  const auto expect2 = [](const testing::CliResult& r, const std::string& part) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  };
  const std::string folder = shellQuote(dir.path().string());
  expect2(runCli("plan --robot panda --scene " + folder + " --request " + request),
          "is a directory");
  expect2(runCli("plan --robot panda --scene /dev/zero --request " + request),
          "scene '/dev/zero' is not a regular file");
  expect2(runCli("plan --robot panda --scene " + scene + " --request /dev/zero"),
          "request '/dev/zero' is not a regular file");
  expect2(runCli("plan --robot /dev/zero --scene " + scene + " --request " + request),
          "URDF '/dev/zero' is not a regular file");
  const std::string typo = dir.file("typo.yaml");
  writeFile(typo, "wrold:\n  collision_objects: []\n");
  expect2(runCli("plan --robot panda --scene " + shellQuote(typo) + " --request " + request),
          "no 'world' key");
}

// The mesh Panda has no spheres: spherised automatically (cached), or planned without
// collision geometry on request.
TEST(CliRobotPlan, UnspherizedRobotIsSpherizedOrAllowedWithout) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir cache;
  ::setenv("JITSTAR_CACHE_DIR", cache.path().c_str(), 1);
  // With its SRDF: the request's group_name (panda_arm) is one of its groups.
  const std::string args = "plan --robot " +
                           shellQuote(testing::sharedData("robots/panda/panda.urdf")) + " --srdf " +
                           shellQuote(testing::sharedData("robots/panda/panda.srdf")) +
                           " --scene " + shellQuote(mbm("box/scene0001.yaml")) + " --request " +
                           shellQuote(mbm("box/request0001.yaml")) + " --max-iterations 200";
  const auto spherized = runCli(args + " --no-motion-performance");
  EXPECT_EQ(spherized.status, 0) << spherized.out << spherized.err;
  EXPECT_NE(spherized.err.find("spherized 11 links"), std::string::npos) << spherized.err;
  EXPECT_NE(spherized.err.find("computed and cached"), std::string::npos) << spherized.err;
  const auto again = runCli(args + " --no-motion-performance");
  EXPECT_EQ(again.status, 0) << again.out << again.err;
  EXPECT_NE(again.err.find("from the cache"), std::string::npos) << again.err;
  const auto allowed = runCli(args + " --allow-unspherized --no-motion-performance");
  EXPECT_EQ(allowed.status, 0) << allowed.out << allowed.err;
  EXPECT_NE(allowed.err.find("warning: "), std::string::npos) << allowed.err;
  EXPECT_NE(allowed.err.find("panda_link0"), std::string::npos) << allowed.err;
  EXPECT_NE(allowed.err.find("not checked for collisions"), std::string::npos) << allowed.err;
  ::unsetenv("JITSTAR_CACHE_DIR");
}

// The mesh Panda plans from its plain URDF (and its SRDF, whose group the request names):
// no spherized URDF needed.
TEST(CliRobotPlan, PlainPandaUrdfPlansWithoutASpherizedUrdf) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir cache;
  ::setenv("JITSTAR_CACHE_DIR", cache.path().c_str(), 1);
  const auto panda =
      runCli("plan --robot " + shellQuote(testing::sharedData("robots/panda/panda.urdf")) +
             " --srdf " + shellQuote(testing::sharedData("robots/panda/panda.srdf")) + " --scene " +
             shellQuote(mbm("box/scene0001.yaml")) + " --request " +
             shellQuote(mbm("box/request0001.yaml")) + " --time 1");
  EXPECT_EQ(panda.status, 0) << panda.out << panda.err;
  EXPECT_NE(panda.out.find("VALID"), std::string::npos) << panda.out;
  EXPECT_NE(panda.err.find("spherized 11 links"), std::string::npos) << panda.err;
  ::unsetenv("JITSTAR_CACHE_DIR");
}

}  // namespace
}  // namespace jitstar
