// Benchmark campaigns on robot problems: MotionBenchMaker families load as families of
// instances, runs carry path metrics, and bad robot specs are clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "jitstar/Bench.h"
#include "jitstar/Robot.h"
#include "support/CliRunner.h"

namespace jitstar::testing {
namespace {

bool haveMbm() {
  return std::filesystem::exists(RobotModel::dataDirectory() + "/mbm/panda/box/scene0001.yaml");
}

TEST(RobotBench, MbmFamilyIsAFamilyOfInstances) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  bench::BenchConfig c;
  c.problems = {"mbm:panda/box"};
  c.planners = {"JITstar"};
  c.runs = 1;
  const auto problems = bench::resolveProblems(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].name, "mbm-panda-box");
  EXPECT_EQ(problems[0].instances, 20u);
  EXPECT_DOUBLE_EQ(problems[0].timeLimit, 2.0);
  const bench::Instance instance = problems[0].make(3);
  EXPECT_EQ(instance.si->getStateDimension(), 7u);
  ASSERT_TRUE(instance.validate);
  ASSERT_TRUE(instance.metrics);
}

TEST(RobotBench, RunsCarrySigmaMinAndRiskAndRevalidatedPaths) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  TempDir dir;
  const auto out = dir.file("out");
  const auto r = runCli(
      "bench --problems mbm:panda/box --planners JITstar,JITstar-noMP,RRTConnect --runs 2 "
      "--max-iterations 3000 --time 20 --warmup 0 --no-figures --out " +
      out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto results = nlohmann::json::parse(readFile(out + "/results.json"));
  ASSERT_EQ(results.at("runs").size(), 6u);
  std::size_t solved = 0;
  for (const auto& run : results.at("runs")) {
    EXPECT_EQ(run.at("instance"), run.at("run"));  // run r plans on instance r
    if (!run.at("exact").get<bool>()) continue;
    ++solved;
    const auto& m = run.at("metrics");
    ASSERT_EQ(m.at("min_sigma_min").size(), 1u);
    EXPECT_GT(m.at("min_sigma_min").at(0).get<double>(), 0.0);
    EXPECT_GE(m.at("max_self_collision_risk").get<double>(), 0.0);
    // sigma_min along the path: 51 fractions of its length, from the start to the goal;
    // none below the path's minimum.
    const auto& profile = m.at("sigma_profile");
    ASSERT_EQ(profile.size(), 1u);
    ASSERT_EQ(profile.at(0).size(), 51u);
    for (const auto& s : profile.at(0)) {
      EXPECT_GE(s.get<double>(), m.at("min_sigma_min").at(0).get<double>() - 1e-9);
    }
    EXPECT_NEAR(m.at("path_length").get<double>(), run.at("final_cost").get<double>(), 1e-6);
    // Only JIT* with the motion-performance module refines its path (within the budget).
    const bool mp = run.at("planner") == "JITstar";
    EXPECT_EQ(run.contains("refine_time"), mp) << run.at("planner");
    EXPECT_EQ(run.contains("unrefined_cost"), mp) << run.at("planner");
  }
  EXPECT_GE(solved, 4u);
  EXPECT_NE(readFile(out + "/kpi.md").find("min sigma_min"), std::string::npos);
}

TEST(RobotBench, BadRobotSpecsAreClearErrors) {
  TempDir dir;
  const auto expectError = [](const CliResult& r, const std::string& text) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  };
  const std::string tail = " --planners JITstar --runs 1 --out " + dir.file("x");
  expectError(runCli("bench --problems mbm:panda/nope" + tail), "no folder");
  expectError(runCli("bench --problems mbm:panda" + tail), "expected mbm:panda/FAMILY");
  expectError(runCli("bench --problems panda:" + dir.path().string() + tail),
              "holds no sceneNNNN.yaml");
  EXPECT_FALSE(std::filesystem::exists(dir.file("x")));
}

}  // namespace
}  // namespace jitstar::testing
