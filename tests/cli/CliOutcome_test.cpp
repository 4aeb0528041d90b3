// What `jitstar plan` says happened: the outcome and exit status (0 solved, 1 the planner
// failed, 2 bad input, 3 not solved) and the stop rules (--stop, --cost-threshold).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "jitstar/Bench.h"
#include "jitstar/Problem.h"
#include "jitstar/Run.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using jitstar::testing::CliResult;
using jitstar::testing::readFile;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;
using nlohmann::json;

/** The narrow passage's wall without its passage: no exact solution exists. */
std::string walledOffFile(const TempDir& dir) {
  Problem p = makeNarrowPassage(2);
  p.type = "custom";
  p.optimalCost.reset();
  p.boxes = {{std::vector<double>(2, 0.0), {0.2, 1.0}}};
  const std::string path = dir.file("walled.json");
  saveProblem(p, path);
  return shellQuote(path);
}

struct Planned {
  CliResult cli;
  json result;
};

Planned plan(const TempDir& dir, const std::string& args) {
  const std::string out = dir.file("result.json");
  Planned p;
  p.cli = runCli("plan " + args + " --out " + shellQuote(out));
  if (p.cli.status != 2) p.result = json::parse(readFile(out));
  return p;
}

// RRT-Connect's approximate path used to be reported as solved: true with exit status 0.
TEST(CliOutcome, AnApproximatePathIsNotSolvedAndExitsThree) {
  TempDir dir;
  const Planned p =
      plan(dir, "--problem " + walledOffFile(dir) + " --planner RRTConnect --time 0.2");
  EXPECT_EQ(p.cli.status, 3) << p.cli.out << p.cli.err;
  const json& j = p.result;
  EXPECT_FALSE(j["solved"].get<bool>()) << j.dump();
  EXPECT_FALSE(j["exact"].get<bool>());
  EXPECT_TRUE(j["approximate"].get<bool>()) << j.dump();
  EXPECT_GT(j["goal_distance"].get<double>(), 0.0);
  EXPECT_EQ(j["outcome"], "not solved");
  EXPECT_EQ(j["exit_status"], 3);
  EXPECT_TRUE(j["final_cost"].is_null());
  EXPECT_NE(p.cli.out.find("approximate"), std::string::npos) << p.cli.out;
  EXPECT_EQ(p.cli.out.find("INVALID"), std::string::npos) << p.cli.out;
  EXPECT_NE(p.cli.err.find("not solved"), std::string::npos) << p.cli.err;
}

TEST(CliOutcome, NoPathWithinTheBudgetExitsThree) {
  TempDir dir;
  const Planned p = plan(dir, "--problem " + walledOffFile(dir) + " --time 0.1");
  EXPECT_EQ(p.cli.status, 3) << p.cli.err;
  EXPECT_EQ(p.result["outcome"], "not solved");
  EXPECT_EQ(p.result["stopped_by"], "budget");
}

TEST(CliOutcome, ASolvedPlanExitsZeroAndSaysWhyItStopped) {
  TempDir dir;
  const Planned p = plan(dir, "--type np --dim 4 --max-iterations 3000");
  EXPECT_EQ(p.cli.status, 0) << p.cli.err;
  EXPECT_TRUE(p.result["solved"].get<bool>());
  EXPECT_EQ(p.result["outcome"], "solved");
  EXPECT_EQ(p.result["exit_status"], 0);
  EXPECT_EQ(p.result["stopped_by"], "iterations");
  EXPECT_EQ(p.result["stop"]["rule"], "budget");
  EXPECT_TRUE(p.result["stop"]["cost_threshold"].is_null());
}

TEST(CliOutcome, StopFirstEndsAtTheFirstSolution) {
  TempDir dir;
  const Planned first = plan(dir, "--type np --dim 4 --time 20 --stop first");
  ASSERT_EQ(first.cli.status, 0) << first.cli.err;
  EXPECT_EQ(first.result["stopped_by"], "first solution");
  EXPECT_EQ(first.result["stop"]["rule"], "first");
  // Far below the 20 s budget (the first solution comes within milliseconds).
  EXPECT_LT(first.result["elapsed"].get<double>(), 10.0);
}

TEST(CliOutcome, CostThresholdEndsAtAShortEnoughSolution) {
  TempDir dir;
  const Planned p = plan(dir, "--type np --dim 4 --time 20 --cost-threshold 0.5");
  ASSERT_EQ(p.cli.status, 0) << p.cli.err;
  EXPECT_EQ(p.result["stopped_by"], "cost threshold");
  EXPECT_EQ(p.result["stop"]["cost_threshold"], 0.5);
  EXPECT_LE(p.result["final_cost"].get<double>(), 0.5);
  EXPECT_LT(p.result["elapsed"].get<double>(), 10.0);
}

TEST(CliOutcome, StopConvergedEndsWhenTheCostStopsImproving) {
  TempDir dir;
  const Planned p = plan(dir,
                         "--type np --dim 4 --time 20 --stop converged --converge-fraction 0.05 "
                         "--converge-window 0.01");
  ASSERT_EQ(p.cli.status, 0) << p.cli.err;
  EXPECT_EQ(p.result["stopped_by"], "converged");
  EXPECT_EQ(p.result["stop"]["converge_fraction"], 0.05);
  EXPECT_EQ(p.result["stop"]["converge_window"], 0.01);
  EXPECT_LT(p.result["elapsed"].get<double>(), 10.0);
}

TEST(CliOutcome, BadStopOptionsExitTwo) {
  for (const std::string bad :
       {"--stop fast", "--stop ''", "--cost-threshold -1", "--cost-threshold 0",
        "--cost-threshold inf", "--stop converged --converge-fraction 1.5",
        "--stop converged --converge-window 0", "--converge-fraction 0.1"}) {
    SCOPED_TRACE(bad);
    const CliResult r = runCli("plan --type np --dim 2 --time 0.05 " + bad);
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST(CliOutcome, BadBenchStopOptionsExitTwo) {
  TempDir dir;
  for (const std::string bad : {"--stop soon", "--cost-threshold -1", "--converge-window 0.5"}) {
    SCOPED_TRACE(bad);
    const CliResult r = runCli("bench --problems np2 --planners JITstar --runs 1 --time 0.05 " +
                               bad + " --out " + shellQuote(dir.file("out")));
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  }
}

TEST(RunOutcome, StatusesMapToOutcomesAndExitStatuses) {
  using bench::Outcome;
  const auto of = [](const std::string& status, bool exact, bool approximate) {
    bench::RunRecord r;
    r.status = status;
    r.exact = exact;
    r.approximate = approximate;
    return bench::outcome(r);
  };
  EXPECT_EQ(of("Exact solution", true, false), Outcome::Solved);
  EXPECT_EQ(of("Approximate solution", false, true), Outcome::NotSolved);
  EXPECT_EQ(of("Timeout", false, false), Outcome::NotSolved);
  EXPECT_EQ(of("invalid path: segment 3 collides", false, false), Outcome::NotSolved);
  EXPECT_EQ(of("Invalid start", false, false), Outcome::Failed);
  EXPECT_EQ(of("Invalid goal", false, false), Outcome::Failed);
  EXPECT_EQ(of("crashed: signal 11", false, false), Outcome::Failed);
  // AORRTC reports "Invalid goal" for problems it solved: the exact path decides.
  EXPECT_EQ(of("Invalid goal", true, false), Outcome::Solved);
  EXPECT_EQ(bench::exitStatus(Outcome::Solved), 0);
  EXPECT_EQ(bench::exitStatus(Outcome::Failed), 1);
  EXPECT_EQ(bench::exitStatus(Outcome::NotSolved), 3);
  EXPECT_EQ(bench::kExitBadInput, 2);
  bench::RunRecord approximate;
  approximate.status = "Approximate solution";
  approximate.approximate = true;
  approximate.path = {{0.0, 0.0}, {0.1, 0.0}};
  EXPECT_FALSE(bench::solved(approximate));
}

TEST(BenchConfigStop, StopFieldsAreReadCheckedAndWritten) {
  const bench::BenchConfig c = bench::configFromJson(json::parse(
      R"({"problems": ["np2"], "planners": ["JITstar"], "runs": 1, "stop": "converged",
          "cost_threshold": 0.5, "converge_fraction": 0.02, "converge_window": 0.2})"));
  EXPECT_EQ(c.stop.rule, bench::StopRule::Converged);
  EXPECT_EQ(c.stop.costThreshold, 0.5);
  EXPECT_EQ(c.stop.convergeFraction, 0.02);
  EXPECT_EQ(c.stop.convergeWindow, 0.2);
  const nlohmann::ordered_json written = bench::toJson(c);
  EXPECT_EQ(written["stop"], "converged");
  EXPECT_EQ(written["cost_threshold"], 0.5);
  const bench::BenchConfig back = bench::configFromJson(json::parse(written.dump()));
  EXPECT_EQ(back.stop.rule, c.stop.rule);
  EXPECT_EQ(back.stop.costThreshold, c.stop.costThreshold);
  for (const std::string bad : {R"("stop": "soon")", R"("cost_threshold": -2)",
                                R"("converge_fraction": 0)", R"("converge_window": 1.5)"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(bench::configFromJson(json::parse(R"({"problems": ["np2"], )" + bad + "}")),
                 bench::BenchError);
  }
}

}  // namespace
}  // namespace jitstar
