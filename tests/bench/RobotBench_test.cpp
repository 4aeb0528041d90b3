// Benchmark campaigns on robot problems: MotionBenchMaker families load as families of
// instances, runs carry path metrics, and bad robot specs are clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "hardening/Sanitizers.h"
#include "jitstar/Bench.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Run.h"
#include "support/CliRunner.h"

namespace jitstar::testing {
namespace {

bool haveMbm() {
  return std::filesystem::exists(RobotModel::dataDirectory() + "/mbm/panda/box/scene0001.yaml");
}

/** The campaign problems of one problem name (one run of JIT*). */
std::vector<bench::NamedProblem> resolveOne(const std::string& name) {
  bench::BenchConfig c;
  c.problems = {name};
  c.planners = {"JITstar"};
  c.runs = 1;
  return bench::resolveProblems(c);
}

TEST(RobotBench, MbmFamilyIsAFamilyOfInstances) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  const auto problems = resolveOne("mbm:panda/box");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].name, "mbm-panda-box");
  EXPECT_EQ(problems[0].instances, 20u);
  EXPECT_DOUBLE_EQ(problems[0].timeLimit, 2.0);
  const bench::Instance instance = problems[0].make(3);
  EXPECT_EQ(instance.si->getStateDimension(), 7u);
  ASSERT_TRUE(instance.validate);
  ASSERT_TRUE(instance.metrics);
}

/** A campaign on mbm:panda/box through the CLI into out: iteration budgets, no warm-up,
 *  no figures, and the extra options given. */
testing::CliResult boxCampaign(const std::string& out, const std::string& planners, int runs,
                               int iterations, const std::string& extra = "") {
  return runCli("bench --problems mbm:panda/box --planners " + planners + " --runs " +
                std::to_string(runs) + " --max-iterations " + std::to_string(iterations) +
                " --time 20 --warmup 0 --no-figures " + extra + " --out " + out);
}

TEST(RobotBench, RunsCarrySigmaMinAndRiskAndRevalidatedPaths) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  TempDir dir;
  const auto out = dir.file("out");
  // Under the sanitizers (about 10x slower) one run per planner.
  const int runs = testing::kUnderSanitizer ? 1 : 2;
  const auto r = boxCampaign(out, "JITstar,JITstar-noMP,RRTConnect", runs, 3000);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto results = nlohmann::json::parse(readFile(out + "/results.json"));
  ASSERT_EQ(results.at("runs").size(), 3u * runs);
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
    // Every planner's motions are certified: checked independently every 0.001 rad, no
    // path of any planner holds a colliding state.
    EXPECT_EQ(m.at("fine_check_step").get<double>(), 1e-3);
    EXPECT_EQ(m.at("fine_colliding_states").get<std::size_t>(), 0u) << run.at("planner");
    EXPECT_GT(m.at("fine_min_clearance").get<double>(), 0.0) << run.at("planner");
    // Only JIT* with the motion-performance module refines its path (within the budget).
    const bool mp = run.at("planner") == "JITstar";
    EXPECT_EQ(run.contains("refine_time"), mp) << run.at("planner");
    EXPECT_EQ(run.contains("unrefined_cost"), mp) << run.at("planner");
  }
  EXPECT_GE(solved, 2u * runs);
  EXPECT_NE(readFile(out + "/kpi.md").find("min sigma_min"), std::string::npos);
  EXPECT_NE(readFile(out + "/kpi.md").find("paths colliding at 0.001 rad"), std::string::npos);
  const auto record = nlohmann::json::parse(readFile(out + "/benchmark.json"));
  EXPECT_EQ(record.at("config").at("motion_check"), "certified");
}

TEST(RobotBench, CampaignsRecordTheirMotionCheckAndRefuseAnUnknownOne) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  TempDir dir;
  const auto out = dir.file("out");
  const auto r = boxCampaign(out, "RRTConnect", 1, 2000, "--motion-check resolution");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto record = nlohmann::json::parse(readFile(out + "/benchmark.json"));
  EXPECT_EQ(record.at("config").at("motion_check"), "resolution");
  const auto bad = runCli(
      "bench --problems mbm:panda/box --planners RRTConnect --runs 1 "
      "--motion-check exact --out " +
      dir.file("bad"));
  EXPECT_EQ(bad.status, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("--motion-check must be 'certified' or 'resolution'"), std::string::npos)
      << bad.err;
  EXPECT_THROW(bench::configFromJson(nlohmann::json::parse(R"({"motion_check": "fine"})")),
               bench::BenchError);
  EXPECT_EQ(
      bench::configFromJson(nlohmann::json::parse(R"({"motion_check": "resolution"})")).motionCheck,
      "resolution");
}

TEST(RobotBench, JitStarOnRobotsStartsWithSmallBatchesUnlessTheVariantOrTheRequestSaysOtherwise) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  const auto problems = resolveOne("mbm:panda/box");
  ASSERT_EQ(problems.size(), 1u);
  const auto firstBatch = [&](const std::string& planner, const bench::PlannerParams& params) {
    const bench::Instance instance = problems[0].make(0);
    bench::RunRequest request;
    request.planner = planner;
    request.timeLimit = 20.0;
    request.maxIterations = 50;
    request.params = params;
    instance.prepare(request);
    const bench::RunRecord r = bench::runPlanner(instance, request);
    return r.params.at("first_batch_size");
  };
  const auto expected = std::to_string(bench::kRobotFirstBatchSize);
  EXPECT_EQ(firstBatch("JITstar", {}), expected);
  EXPECT_EQ(firstBatch("JITstar-noMP", {}), expected);
  // The paper's planner and the ablation of the batch schedule keep batch_size.
  EXPECT_EQ(firstBatch("JITstar-paper", {}), "0");
  EXPECT_EQ(firstBatch("JITstar-fixedBatch", {}), "0");
  // A parameter of the request is set after the robot's defaults.
  EXPECT_EQ(firstBatch("JITstar", {{"first_batch_size", "0"}}), "0");
  EXPECT_EQ(firstBatch("JITstar", {{"first_batch_size", "40"}}), "40");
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

// Instances whose start or goal is invalid under our sphere model are left out of a
// family (with a note); a family with none left is an error.
TEST(RobotBench, InstancesWithInvalidStartOrGoalAreLeftOut) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  TempDir dir;
  const std::string box = RobotModel::dataDirectory() + "/mbm/panda/box/";
  const std::string request = readFile(box + "request0001.yaml");
  // A box around the robot's base: every configuration collides.
  const std::string blocked = R"(world:
  collision_objects:
    - id: block
      primitives: [{type: box, dimensions: [3, 3, 3]}]
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
)";
  const std::string mixed = dir.file("mixed");
  std::filesystem::create_directories(mixed);
  writeFile(mixed + "/scene0001.yaml", readFile(box + "scene0001.yaml"));
  writeFile(mixed + "/request0001.yaml", request);
  writeFile(mixed + "/scene0002.yaml", blocked);
  writeFile(mixed + "/request0002.yaml", request);
  bench::BenchConfig c;
  c.problems = {"panda:" + mixed};
  c.planners = {"JITstar"};
  c.runs = 1;
  const auto problems = bench::resolveProblems(c);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].instances, 1u);

  const std::string none = dir.file("none");
  std::filesystem::create_directories(none);
  writeFile(none + "/scene0001.yaml", blocked);
  writeFile(none + "/request0001.yaml", request);
  c.problems = {"panda:" + none};
  try {
    bench::resolveProblems(c);
    ADD_FAILURE() << "a family without a valid instance was accepted";
  } catch (const bench::BenchError& e) {
    EXPECT_NE(std::string(e.what()).find("none of its 1 instances"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jitstar::testing
