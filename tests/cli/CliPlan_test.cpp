// `jitstar plan`, run as a subprocess.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "jitstar/Planners.h"
#include "jitstar/Problem.h"
#include "support/CliRunner.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

using jitstar::testing::CliResult;
using jitstar::testing::pathFromJson;
using jitstar::testing::pathIsValid;
using jitstar::testing::readFile;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;
using jitstar::testing::writeFile;
using nlohmann::json;

const std::set<std::string> kResultFields = {"planner",
                                             "problem",
                                             "seed",
                                             "stop",
                                             "solved",
                                             "outcome",
                                             "exit_status",
                                             "exact",
                                             "approximate",
                                             "goal_distance",
                                             "stopped_by",
                                             "simplified",
                                             "unsimplified_cost",
                                             "time_limit",
                                             "elapsed",
                                             "cpu_time",
                                             "initial_solution_time",
                                             "initial_solution_cost",
                                             "final_cost",
                                             "cost_history",
                                             "path",
                                             "state_collision_checks",
                                             "edge_collision_checks",
                                             "samples",
                                             "planner_source",
                                             "time_source"};

/** Bad input: exit status 2 and one line on stderr, starting with "error: ". */
void expectUsageError(const CliResult& r, std::initializer_list<std::string> needles) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const auto& needle : needles) {
    EXPECT_NE(r.err.find(needle), std::string::npos) << "'" << needle << "' not in: " << r.err;
  }
}

std::string problemFile(const TempDir& dir, const std::string& name, const json& j) {
  const std::string path = dir.file(name);
  writeFile(path, j.dump(2));
  return path;
}

json npJson() { return toJson(makeNarrowPassage(4)); }

std::set<std::string> keys(const json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

TEST(CliPlan, RejectsMissingOrMalformedProblemFile) {
  TempDir dir;
  const std::string missing = dir.file("missing.json");
  expectUsageError(runCli("plan --problem " + shellQuote(missing)), {missing, "cannot open"});

  const std::string broken = dir.file("broken.json");
  writeFile(broken, "{\"bounds\": [[-0.5, 0.5]");
  expectUsageError(runCli("plan --problem " + shellQuote(broken)), {broken, "not valid JSON"});

  json incomplete = npJson();
  incomplete.erase("goal");
  expectUsageError(runCli("plan --problem " + shellQuote(problemFile(dir, "inc.json", incomplete))),
                   {"missing field 'goal'"});
}

TEST(CliPlan, RejectsInconsistentProblems) {
  TempDir dir;
  json mismatch = npJson();
  mismatch["start"] = json::array({-0.2, 0.0, 0.0});
  expectUsageError(runCli("plan --problem " + shellQuote(problemFile(dir, "a.json", mismatch))),
                   {"start", "expected 4"});

  json nan = npJson();
  nan["goal"][2] = "NaN";
  expectUsageError(runCli("plan --problem " + shellQuote(problemFile(dir, "b.json", nan))),
                   {"goal[2]"});

  json outside = npJson();
  outside["start"][1] = 0.7;
  expectUsageError(runCli("plan --problem " + shellQuote(problemFile(dir, "c.json", outside))),
                   {"start[1]", "outside bounds"});

  json inWall = npJson();
  inWall["goal"] = json::array({0.0, 0.0, 0.0, 0.0});
  expectUsageError(runCli("plan --problem " + shellQuote(problemFile(dir, "d.json", inWall))),
                   {"goal", "obstacle"});

  const std::string huge = dir.file("huge.json");
  writeFile(huge, "{\"bounds\": [[-0.5, 1e999], [-0.5, 0.5]]}");
  expectUsageError(runCli("plan --problem " + shellQuote(huge)), {huge, "1e999"});

  json badWidth = npJson();
  badWidth["boxes"][1]["widths"][0] = -0.2;
  expectUsageError(runCli("plan --problem " + shellQuote(problemFile(dir, "e.json", badWidth))),
                   {"boxes[1].widths[0]"});
}

TEST(CliPlan, RejectsBadTimeLimits) {
  for (const char* t : {"0", "-1", "nan", "NaN", "inf", "soon"}) {
    expectUsageError(runCli(std::string("plan --planner RRTConnect --time ") + t), {"time"});
  }
  expectUsageError(runCli("plan --planner RRTConnect --max-iterations 0"), {"--max-iterations"});
}

TEST(CliPlan, RejectsUnknownPlannerListingValidNames) {
  const CliResult r = runCli("plan --planner RRTstarstar");
  expectUsageError(r, {"unknown planner 'RRTstarstar'", "JITstar", "RRTConnect", "AITstar"});
}

TEST(CliPlan, RejectsUnknownTypeAndBadDimension) {
  expectUsageError(runCli("plan --type maze"), {"unknown problem type 'maze'"});
  expectUsageError(runCli("plan --type np --dim 1"), {"--dim"});
  TempDir dir;
  expectUsageError(
      runCli("plan --type np --problem " + shellQuote(problemFile(dir, "np.json", npJson()))),
      {"--type"});
}

TEST(CliPlan, RrtConnectWritesCompleteResult) {
  TempDir dir;
  const std::string out = dir.file("result.json");
  const CliResult r = runCli(
      "plan --planner RRTConnect --type np --dim 4 --max-iterations 2000 --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  const json j = json::parse(readFile(out));
  EXPECT_EQ(keys(j), kResultFields);

  EXPECT_EQ(j["planner"], "RRTConnect");
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["time_limit"], 1e6);  // --max-iterations without --time
  const Problem problem = problemFromJson(j["problem"]);
  EXPECT_EQ(problem.type, "np");
  EXPECT_EQ(problem.dimension(), 4u);

  ASSERT_TRUE(j["solved"].get<bool>()) << r.out;
  ASSERT_TRUE(j["exact"].get<bool>()) << r.out;
  const auto path = pathFromJson(j["path"]);
  EXPECT_TRUE(pathIsValid(problem, path));
  const double length = validatePath(problem, path).length;
  EXPECT_NEAR(j["final_cost"].get<double>(), length, 1e-9);
  ASSERT_TRUE(j["cost_history"].is_array());
  ASSERT_FALSE(j["cost_history"].empty());
  EXPECT_EQ(j["cost_history"].back()[1].get<double>(), j["final_cost"].get<double>());
  EXPECT_EQ(j["initial_solution_cost"], j["cost_history"][0][1]);
  EXPECT_EQ(j["initial_solution_time"], j["cost_history"][0][0]);
  EXPECT_GT(j["state_collision_checks"].get<long long>(), 0);
  // OMPL's planners' motion checks are counted through the motion validator.
  EXPECT_GT(j["edge_collision_checks"].get<long long>(), 0);
  EXPECT_TRUE(j["samples"].is_null());
  EXPECT_NE(r.out.find("VALID"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("INVALID"), std::string::npos) << r.out;
}

TEST(CliPlan, IterationLimitedRunsAreRepeatable) {
  TempDir dir;
  const std::string a = dir.file("a.json"), b = dir.file("b.json");
  const std::string args =
      "plan --planner RRTConnect --type rr --dim 4 --seed 3 --max-iterations 500";
  ASSERT_EQ(runCli(args + " --out " + shellQuote(a)).status, 0);
  ASSERT_EQ(runCli(args + " --out " + shellQuote(b)).status, 0);
  const json ja = json::parse(readFile(a)), jb = json::parse(readFile(b));
  EXPECT_EQ(ja["path"], jb["path"]);
  EXPECT_EQ(ja["state_collision_checks"], jb["state_collision_checks"]);
  EXPECT_EQ(ja["problem"], jb["problem"]);
}

TEST(CliPlan, JitStarIterationLimitedRunsAreRepeatable) {
  TempDir dir;
  const std::string a = dir.file("a.json"), b = dir.file("b.json");
  const std::string args =
      "plan --planner JITstar --type rr --dim 4 --seed 5 --max-iterations 3000";
  ASSERT_EQ(runCli(args + " --out " + shellQuote(a)).status, 0);
  ASSERT_EQ(runCli(args + " --out " + shellQuote(b)).status, 0);
  const json ja = json::parse(readFile(a)), jb = json::parse(readFile(b));
  EXPECT_EQ(ja["path"], jb["path"]);
  EXPECT_EQ(ja["final_cost"], jb["final_cost"]);
  EXPECT_EQ(ja["state_collision_checks"], jb["state_collision_checks"]);
  EXPECT_EQ(ja["samples"], jb["samples"]);
}

TEST(CliPlan, LoadsProblemFile) {
  TempDir dir;
  const std::string problem = problemFile(dir, "rr.json", toJson(makeRandomRectangles(4, 5)));
  const std::string out = dir.file("result.json");
  const CliResult r = runCli("plan --planner RRTConnect --time 5 --problem " + shellQuote(problem) +
                             " --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(readFile(out));
  EXPECT_EQ(j["problem"]["seed"], 5);
  EXPECT_EQ(j["time_limit"], 5.0);
  if (j["solved"].get<bool>()) {
    EXPECT_TRUE(pathIsValid(problemFromJson(j["problem"]), pathFromJson(j["path"])));
  }
}

// JIT* itself: the default run solves NP in R^4 within 0.3 s.
TEST(CliPlan, DefaultRunSolvesNarrowPassageWithJitStar) {
  const CliResult r = runCli("plan");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("JITstar"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solution:         exact"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("VALID"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("INVALID"), std::string::npos) << r.out;
}

TEST(CliPlan, JitStarReportsItsCounters) {
  TempDir dir;
  const std::string out = dir.file("jit.json");
  const CliResult r = runCli("plan --planner JITstar --time 0.5 --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(readFile(out));
  EXPECT_EQ(keys(j), kResultFields);
  EXPECT_GT(j["state_collision_checks"].get<long long>(), 0);
  EXPECT_GE(j["edge_collision_checks"].get<long long>(), 0);
  EXPECT_GT(j["samples"].get<long long>(), 0);
  ASSERT_TRUE(j["exact"].get<bool>());
  EXPECT_TRUE(pathIsValid(problemFromJson(j["problem"]), pathFromJson(j["path"])));
  EXPECT_GE(j["final_cost"].get<double>(), 0.4236);
}

// Every registered planner runs through the CLI without crashing (including the cost
// poller), and any path it reports re-validates.
class CliEveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(CliEveryPlanner, RunsAndReportsValidPath) {
  TempDir dir;
  const std::string out = dir.file("r.json");
  const CliResult r = runCli("plan --type np --dim 4 --time 0.3 --planner " + GetParam() +
                             " --out " + shellQuote(out));
  const json j = json::parse(readFile(out));
  // Solved exits 0, not solved 3; the result says the same.
  EXPECT_EQ(r.status, j["exit_status"].get<int>()) << r.out << r.err;
  EXPECT_EQ(r.status, j["exact"].get<bool>() ? 0 : 3) << r.out << r.err;
  EXPECT_EQ(keys(j), kResultFields);
  EXPECT_EQ(j["planner"], GetParam());
  if (j["exact"].get<bool>()) {
    EXPECT_TRUE(pathIsValid(problemFromJson(j["problem"]), pathFromJson(j["path"])));
    EXPECT_FALSE(j["cost_history"].empty());
    EXPECT_FALSE(j["final_cost"].is_null());
  } else {
    EXPECT_TRUE(j["final_cost"].is_null());
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, CliEveryPlanner, ::testing::ValuesIn(plannerNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace jitstar
