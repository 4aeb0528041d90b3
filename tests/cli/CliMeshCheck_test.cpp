// `jitstar plan --robot ... --mesh-check`, a bench config's mesh_check, and the mesh
// metrics of the robot pipeline.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bench/report/Report.h"
#include "jitstar/Bench.h"
#include "jitstar/MeshCheck.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotGeometry.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::readFile;
using testing::runCli;
using testing::sharedData;
using testing::shellQuote;
using testing::TempDir;

std::string boxArgs() {
  return " --scene " + shellQuote(sharedData("mbm/panda/box/scene0001.yaml")) + " --request " +
         shellQuote(sharedData("mbm/panda/box/request0001.yaml"));
}

TEST(CliMeshCheck, PlanPrintsTheCheckAndWritesItToTheJson) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  TempDir dir;
  const std::string out = dir.file("result.json");
  const auto r = runCli("plan --robot panda" + boxArgs() +
                        " --max-iterations 1500 --seed 11 --mesh-check --mesh-step 0.01 --out " +
                        shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("mesh check:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("panda.urdf"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(readFile(out));
  ASSERT_TRUE(j.contains("mesh_check")) << j.dump(1);
  const auto& m = j.at("mesh_check");
  EXPECT_EQ(m.at("step").get<double>(), 0.01);
  EXPECT_GT(m.at("states").get<std::size_t>(), j.at("path").size());
  EXPECT_TRUE(m.at("colliding_states").is_number_unsigned());
  EXPECT_TRUE(m.at("self_colliding_states").is_number_unsigned());
  EXPECT_TRUE(m.at("min_distance").is_number());
  EXPECT_TRUE(m.contains("first_contact"));
  EXPECT_EQ(m.at("valid").get<bool>(), m.at("colliding_states").get<std::size_t>() == 0 &&
                                           m.at("self_colliding_states").get<std::size_t>() == 0);
  // Without the flag there is no mesh_check.
  const auto plain =
      runCli("plan --robot panda" + boxArgs() + " --max-iterations 200 --out " + shellQuote(out));
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(readFile(out)).contains("mesh_check"));
}

TEST(CliMeshCheck, BadMeshOptionsExitTwo) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  const auto expect2 = [](const testing::CliResult& r, const std::string& text) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  };
  const std::string plan = "plan --robot panda" + boxArgs() + " --max-iterations 10";
  expect2(runCli(plan + " --mesh-check --mesh-step 0"), "--mesh-step");
  expect2(runCli(plan + " --mesh-check --mesh-step 2"), "--mesh-step");
  expect2(runCli(plan + " --mesh-step 0.01"), "--mesh-check");
  expect2(runCli(plan + " --mesh-check --mesh-urdf /nonexistent.urdf"), "/nonexistent.urdf");
}

TEST(CliMeshCheck, BenchConfigMeshCheckIsForRobotProblems) {
  nlohmann::json config = {
      {"problems", {"np4"}}, {"planners", {"JITstar"}}, {"runs", 1}, {"mesh_check", true}};
  EXPECT_THROW(bench::resolveProblems(bench::configFromJson(config)), bench::BenchError);
  config["mesh_check"] = "yes";
  EXPECT_THROW(bench::configFromJson(config), bench::BenchError);
  config["mesh_check"] = true;
  EXPECT_TRUE(bench::configFromJson(config).meshCheck);
  EXPECT_EQ(bench::toJson(bench::configFromJson(config)).at("mesh_check"), true);
}

TEST(CliMeshCheck, RobotRunsRecordMeshMetricsWhenAsked) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const RobotModel robot = RobotModel::panda();
  const Scene scene = loadScene(sharedData("mbm/panda/box/scene0001.yaml"));
  const MotionRequest request = loadRequest(sharedData("mbm/panda/box/request0001.yaml"));
  bench::RobotPlanOptions options;
  options.meshCheckStep = 0.01;
  options.meshGeometry = std::make_shared<const std::vector<LinkGeometry>>(
      loadCollisionGeometry(sharedData("robots/panda/panda.urdf")));
  const bench::RobotInstance instance = bench::makeRobotInstance(robot, scene, request, options);
  const Eigen::VectorXd& a = instance.problem.query.start;
  const Eigen::VectorXd& b = instance.problem.query.goal;
  const std::vector<std::vector<double>> path = {{a.data(), a.data() + a.size()},
                                                 {b.data(), b.data() + b.size()}};
  const nlohmann::json m = instance.instance.metrics(path);
  ASSERT_TRUE(m.contains("mesh_valid")) << m.dump(1);
  EXPECT_EQ(m.at("mesh_check_step").get<double>(), 0.01);
  EXPECT_TRUE(m.at("mesh_colliding_states").is_number_unsigned());
  EXPECT_TRUE(m.at("mesh_self_colliding_states").is_number_unsigned());
  // Off by default.
  const bench::RobotInstance plain = bench::makeRobotInstance(robot, scene, request);
  EXPECT_FALSE(plain.instance.metrics(path).contains("mesh_valid"));
}

TEST(CliMeshCheck, TheReportGivesTheFractionOfMeshValidPaths) {
  const auto record = [](bool exact, bool valid, std::size_t scene, std::size_t self) {
    bench::RunRecord r;
    r.problem = "panda-box";
    r.planner = "JITstar";
    r.exact = exact;
    if (exact) {
      r.metrics = {{"mesh_valid", valid},
                   {"mesh_colliding_states", scene},
                   {"mesh_self_colliding_states", self}};
    }
    return r;
  };
  // No run checked: no section.
  EXPECT_EQ(bench::meshCheckMarkdown({record(false, false, 0, 0)}, {"panda-box"}, {"JITstar"}), "");
  const std::string md = bench::meshCheckMarkdown(
      {record(true, true, 0, 0), record(true, false, 3, 0), record(true, false, 0, 2),
       record(true, true, 0, 0), record(false, false, 0, 0)},
      {"panda-box"}, {"JITstar"});
  EXPECT_NE(md.find("| panda-box | JITstar | 2/4 | 0.5 | 1 | 1 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace jitstar
