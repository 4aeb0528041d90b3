// Inputs the fuzz targets (fuzz/) found to crash or hang, each kept as a regression test
// of the fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Bench.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Problem.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using nlohmann::json;

/** problemFromJson(text) throws ProblemError whose message contains the needle. */
void expectProblemError(const std::string& text, const std::string& needle) {
  try {
    problemFromJson(json::parse(text));
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ProblemError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

std::string withResolution(const std::string& resolution) {
  return R"({"bounds": [[-0.5, 0.5], [-0.5, 0.5]], "start": [-0.2, 0], "goal": [0.2, 0],
             "boxes": [], "resolution": )" +
         resolution + "}";
}

// fuzz_problem_json: a resolution of 5e-60 passed validate() and made OMPL's
// setStateValidityCheckingResolution throw ompl::Exception from makeSetup (the CLI
// exited 1 with OMPL's message instead of 2 naming the field). The crashing input:
TEST(FuzzRegressions, ProblemJsonTinyResolution) {
  const std::string crash = R"({
  "typounde": "rr",
  "seed": 7,
  "bounds": [[-0.5, 0.5], [-0.5, 0.5]],
  "start": [-0.1, -0.1],
  "goal": [0.4, 0.4],
  "boxes": [{"center": [0.1, 0.2], "widths": [0.15, 0.12]}],
  "resolution": 5e-060,
  "opt)mal_cost": 5.5
})";
  expectProblemError(crash, "resolution");
}

TEST(FuzzRegressions, ProblemJsonResolutionsOmplOrTheClockCannotTake) {
  // 1 (documented as valid before) and 1 - 1e-16: OMPL refuses fractions near 1. Between
  // epsilon and 1e-7, OMPL accepts but one edge check takes 10^7 to 10^15 state checks.
  for (const char* r : {"5e-060", "2.2e-16", "1e-15", "9.99e-8", "0.9999999999999999", "1"}) {
    SCOPED_TRACE(r);
    expectProblemError(withResolution(r), "resolution: must be in [1e-7, 0.5]");
  }
  for (const char* r : {"1e-7", "5e-6", "0.5"}) {
    SCOPED_TRACE(r);
    const Problem p = problemFromJson(json::parse(withResolution(r)));
    EXPECT_NO_THROW(makeSetup(p));
  }
}

TEST(FuzzRegressions, CliReportsTheResolutionAsBadInput) {
  testing::TempDir dir;
  const std::string path = dir.file("p.json");
  testing::writeFile(path, withResolution("1"));
  const testing::CliResult r = testing::runCli("plan --problem " + testing::shellQuote(path));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("resolution"), std::string::npos) << r.err;
}

// fuzz_robot_urdf: a joint whose parent and child are the same link. urdfdom rejects the
// file (and leaks the links it had tied into a cycle: tests/hardening/lsan.supp); the
// loader must report it as a RobotError naming the file, not crash or loop.
TEST(FuzzRegressions, UrdfJointLoopIsRejected) {
  testing::TempDir dir;
  const std::string path = dir.file("loop.urdf");
  testing::writeFile(path, R"(<?xml version="1.0"?>
<robot name="loop">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="arm"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)");
  try {
    RobotModel::fromUrdf(path);
    ADD_FAILURE() << "a joint from a link to itself was accepted";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// fuzz_bench_config: a seed of 7.4e22 reached nlohmann's float-to-unsigned conversion,
// undefined behaviour (UBSan: "outside the range of representable values"). Seeds must
// be integers in [1, 4e9].
TEST(FuzzRegressions, BenchConfigSeedOutOfRange) {
  for (const char* seed : {"74444444444444888888777", "4294967296", "-1", "1.5", "\"7\""}) {
    const std::string text = std::string(R"({"log_frequency": 100, "seed": )") + seed + "}";
    try {
      bench::configFromJson(json::parse(text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const bench::BenchError& e) {
      EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
    }
  }
  // The largest first seed is the CLI's (4e9), so that seed + run never wraps.
  EXPECT_EQ(bench::configFromJson(json::parse(R"({"seed": 4000000000})")).seed, 4000000000u);
  EXPECT_THROW(bench::configFromJson(json::parse(R"({"seed": 4294967295})")), bench::BenchError);
}

// fuzz_request_yaml: a scalar where a map is read ("start_state: joints_st") made
// yaml-cpp throw YAML::BadSubscript out of requestFromYaml (std::terminate in the CLI's
// caller instead of a SceneError). The same holds for a scene's nested maps.
TEST(FuzzRegressions, YamlScalarWhereAMapIsRead) {
  for (const char* text : {"start_state:\n  joints_st", "start_state: joints_st\n",
                           "start_state:\n  joint_state:\n    name: [a]\n    position: [0]\n"
                           "goal_constraints: [7]\n"}) {
    try {
      requestFromYaml(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("request"), std::string::npos) << e.what();
    }
  }
  for (const char* text : {"world: {collision_objects: [7]}\n",
                           "world:\n  collision_objects:\n    - primitives: 3\n"}) {
    EXPECT_THROW(sceneFromYaml(text), SceneError) << text;
  }
}

TEST(FuzzRegressions, EmptyJointNamesAreRejected) {
  // `!panda_finger_joint2` is a YAML tag without a value: an empty joint name.
  const char* start =
      "start_state:\n  joint_state:\n    name: [a, !b]\n    position: [0, 1]\n"
      "goal_constraints:\n  - joint_constraints:\n"
      "      - {joint_name: a, position: 0}\n";
  const char* goal =
      "start_state:\n  joint_state:\n    name: [a]\n    position: [0]\n"
      "goal_constraints:\n  - joint_constraints:\n"
      "      - {joint_name: '', position: 0}\n";
  for (const char* text : {start, goal}) {
    try {
      requestFromYaml(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("non-empty name"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace jitstar
