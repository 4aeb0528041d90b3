// `jitstar plan --trajectory`: a robot plan timed and written as a
// moveit_msgs/RobotTrajectory, its summary line, and the refused inputs.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::CliResult;
using testing::readFile;
using testing::runCli;
using testing::shellQuote;
using testing::TempDir;
using testing::writeFile;

std::string boxPlan(int iterations = 3000) {
  const std::string box = testing::sharedData("mbm/panda/box/");
  return "plan --robot panda --scene " + shellQuote(box + "scene0001.yaml") + " --request " +
         shellQuote(box + "request0001.yaml") + " --max-iterations " + std::to_string(iterations);
}

void expectRefused(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "'" << needle << "' not in: " << r.err;
  EXPECT_EQ(r.out, "") << "planned before refusing";
}

TEST(CliTrajectory, WritesARobotTrajectoryWithinTheLimits) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  const std::string out = dir.file("trajectory.yaml"), limits = dir.file("joint_limits.yaml");
  writeFile(limits,
            "joint_limits:\n"
            "  panda_joint2: {has_velocity_limits: true, max_velocity: 1.0,\n"
            "                 has_acceleration_limits: true, max_acceleration: 2.0}\n"
            "  panda_finger_joint1: {has_velocity_limits: true, max_velocity: 0.2}\n");
  const CliResult r = runCli(boxPlan() + " --trajectory " + shellQuote(out) + " --joint-limits " +
                             shellQuote(limits) + " --velocity-scaling 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("trajectory:       "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("x the lower bound"), std::string::npos) << r.out;
  const YAML::Node jt = YAML::Load(readFile(out))["joint_trajectory"];
  const RobotModel panda = RobotModel::panda();
  EXPECT_EQ(jt["joint_names"].as<std::vector<std::string>>(), panda.jointNames());
  std::vector<double> vmax(7), amax(7, 1.0);
  for (int i = 0; i < 7; ++i) vmax[i] = 0.5 * panda.velocityLimits()[i];
  vmax[1] = 0.5;
  amax[1] = 2.0;
  const YAML::Node points = jt["points"];
  ASSERT_GT(points.size(), 10u);
  double previous = -1.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto v = points[k]["velocities"].as<std::vector<double>>();
    const auto a = points[k]["accelerations"].as<std::vector<double>>();
    ASSERT_EQ(v.size(), 7u);
    ASSERT_EQ(a.size(), 7u);
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_LE(std::abs(v[i]), vmax[i] * (1 + 1e-6)) << "point " << k << " joint " << i;
      EXPECT_LE(std::abs(a[i]), amax[i] * (1 + 1e-6)) << "point " << k << " joint " << i;
    }
    const double t = points[k]["time_from_start"]["sec"].as<double>() +
                     1e-9 * points[k]["time_from_start"]["nanosec"].as<double>();
    EXPECT_GT(t, previous);
    previous = t;
  }
  const auto last = points[points.size() - 1];
  for (const double v : last["velocities"].as<std::vector<double>>()) EXPECT_EQ(v, 0.0);
  // The last point is the request's goal.
  const YAML::Node request = YAML::LoadFile(testing::sharedData("mbm/panda/box/request0001.yaml"));
  const auto goal = request["goal_constraints"][0]["joint_constraints"];
  const auto end = last["positions"].as<std::vector<double>>();
  for (std::size_t i = 0; i < goal.size(); ++i) {
    const std::string name = goal[i]["joint_name"].as<std::string>();
    const auto it = std::find(panda.jointNames().begin(), panda.jointNames().end(), name);
    ASSERT_NE(it, panda.jointNames().end());
    EXPECT_NEAR(end[static_cast<std::size_t>(it - panda.jointNames().begin())],
                goal[i]["position"].as<double>(), 1e-6);
  }
}

TEST(CliTrajectory, RefusedInputs) {
  TempDir dir;
  const std::string out = dir.file("t.yaml");
  // Abstract problems have no joints to time.
  const CliResult abstract = runCli("plan --dim 2 --trajectory " + shellQuote(out));
  EXPECT_EQ(abstract.status, 2) << abstract.err;
  EXPECT_NE(abstract.err.find("--trajectory"), std::string::npos) << abstract.err;
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  const std::string limits = dir.file("limits.yaml");
  writeFile(limits, "joint_limits:\n  elbow: {has_velocity_limits: true, max_velocity: 1}\n");
  expectRefused(runCli(boxPlan() + " --trajectory " + shellQuote(out) + " --joint-limits " +
                       shellQuote(limits)),
                "the robot has no joint 'elbow'");
  writeFile(limits,
            "joint_limits:\n  panda_joint1: {has_velocity_limits: true, max_velocity: 0}\n");
  expectRefused(runCli(boxPlan() + " --trajectory " + shellQuote(out) + " --joint-limits " +
                       shellQuote(limits)),
                "panda_joint1.max_velocity must be positive");
  expectRefused(runCli(boxPlan() + " --trajectory " + shellQuote(out) + " --velocity-scaling 0"),
                "velocity scaling must be in (0, 1]");
  expectRefused(
      runCli(boxPlan() + " --trajectory " + shellQuote(out) + " --acceleration-scaling 1.5"),
      "acceleration scaling must be in (0, 1]");
  expectRefused(runCli(boxPlan() + " --trajectory " + shellQuote(out) + " --joint-limits " +
                       shellQuote(dir.file("missing.yaml"))),
                "missing.yaml");
  // --joint-limits alone does nothing: refused.
  const CliResult alone = runCli(boxPlan() + " --joint-limits " + shellQuote(limits));
  EXPECT_EQ(alone.status, 2) << alone.err;
  // The same file as --out.
  expectRefused(
      runCli(boxPlan() + " --trajectory " + shellQuote(out) + " --out " + shellQuote(out)),
      "--out and --trajectory name the same file");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliTrajectory, NoExactPathWritesNoTrajectory) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  TempDir dir;
  const std::string out = dir.file("t.yaml");
  const CliResult r = runCli(boxPlan(1) + " --trajectory " + shellQuote(out));
  ASSERT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no exact path, so no trajectory written"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace jitstar
