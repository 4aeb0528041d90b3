// jitstar bench end to end: shards merge to the unsharded table, resume skips finished
// runs, an interrupt loses nothing that finished, and bad input changes nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/Campaign.h"
#include "support/CliRunner.h"

namespace jitstar::testing {
namespace {

namespace fs = std::filesystem;

std::size_t runFiles(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "runs")) {
    n += e.is_regular_file() && e.path().extension() == ".json";
  }
  return n;
}

TEST(BenchCli, ShardsMergeToTheUnshardedTable) {
  TempDir dir;
  const auto whole = dir.file("whole"), s1 = dir.file("s1"), s2 = dir.file("s2"),
             merged = dir.file("merged");
  ASSERT_EQ(runCli("bench " + kCampaign + " --jobs 2 --out " + whole).status, 0);
  const auto r1 = runCli("bench " + kCampaign + " --shard 1/2 --out " + s1);
  ASSERT_EQ(r1.status, 0) << r1.err;
  ASSERT_EQ(runCli("bench " + kCampaign + " --shard 2/2 --out " + s2).status, 0);
  EXPECT_EQ(runFiles(s1) + runFiles(s2), 12u);
  EXPECT_EQ(runFiles(s1), 6u);
  const auto m = runCli("bench merge " + s1 + " " + s2 + " --no-figures --out " + merged);
  ASSERT_EQ(m.status, 0) << m.err;

  const std::string table = costColumns(readFile(whole + "/kpi.csv"));
  EXPECT_EQ(table.find("bad row"), std::string::npos) << table;
  EXPECT_NE(table.find("np4,JITstar,2,1,"), std::string::npos) << table;
  EXPECT_EQ(costColumns(readFile(merged + "/kpi.csv")), table);

  // results.json holds every run; the OMPL logs exist per problem.
  const auto results = nlohmann::json::parse(readFile(merged + "/results.json"));
  EXPECT_EQ(results.at("runs").size(), 12u);
  for (const auto& run : results.at("runs")) {
    EXPECT_TRUE(run.contains("cost_history"));
    EXPECT_TRUE(run.contains("state_collision_checks"));
    if (run.at("exact").get<bool>()) {
      EXPECT_FALSE(run.at("final_cost").is_null());
    }
  }
  EXPECT_TRUE(fs::exists(merged + "/ompl/np4.log"));
  EXPECT_TRUE(fs::exists(merged + "/ompl/rr4@2.log"));
  EXPECT_TRUE(fs::exists(merged + "/kpi.md"));
  EXPECT_TRUE(fs::exists(merged + "/figures/np4.json"));

  // The same shard twice, or folders of different benchmarks, do not merge.
  EXPECT_EQ(runCli("bench merge " + s1 + " " + s1 + " --out " + dir.file("m2")).status, 2);
  EXPECT_EQ(
      runCli("bench merge " + s1 + " " + dir.file("nothing") + " --out " + dir.file("m3")).status,
      2);
}

TEST(BenchCli, ResumeRunsOnlyWhatIsMissing) {
  TempDir dir;
  const auto out = dir.file("out");
  ASSERT_EQ(runCli("bench " + kCampaign + " --out " + out).status, 0);
  const auto kpi = readFile(out + "/kpi.csv");
  // Without --resume a finished benchmark is not touched.
  const auto again = runCli("bench " + kCampaign + " --out " + out);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  // Lose one run; --resume redoes just that one, with the same result.
  const fs::path lost = fs::path(out) / "runs" / "np4" / "JITstar" / "1.json";
  const auto before = nlohmann::json::parse(readFile(lost.string()));
  fs::remove(lost);
  const fs::path kept = fs::path(out) / "runs" / "np4" / "RRTConnect" / "0.json";
  const auto keptTime = fs::last_write_time(kept);
  ASSERT_EQ(runCli("bench " + kCampaign + " --resume --out " + out).status, 0);
  ASSERT_TRUE(fs::exists(lost));
  EXPECT_EQ(fs::last_write_time(kept), keptTime);
  const auto after = nlohmann::json::parse(readFile(lost.string()));
  EXPECT_EQ(after.at("final_cost"), before.at("final_cost"));
  EXPECT_EQ(costColumns(readFile(out + "/kpi.csv")), costColumns(kpi));
}

TEST(BenchCli, InterruptKeepsFinishedRunsAndResumeCompletes) {
  TempDir dir;
  const auto out = dir.file("out");
  // Timed runs of 0.2 s each: long enough to interrupt in the middle.
  const std::string args =
      "bench --problems np4 --planners JITstar,JITstar-noJIT --runs 6 --time 0.2 --warmup 0 "
      "--no-figures --out " +
      out;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd =
        "exec " + shellQuote(JITSTAR_CLI_PATH) + " " + args + " >/dev/null 2>/dev/null </dev/null";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for at least two finished runs (bounded), then interrupt.
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (fs::exists(out + "/runs") && runFiles(out) >= 2) break;
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const std::size_t finished = runFiles(out);
  if (WEXITSTATUS(status) == 0) {
    GTEST_SKIP() << "the campaign finished before the interrupt arrived";
  }
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_GE(finished, 2u);
  EXPECT_LT(finished, 12u);
  // Every stored run and the partial report are readable.
  const auto results = nlohmann::json::parse(readFile(out + "/results.json"));
  EXPECT_EQ(results.at("runs").size(), finished);
  for (const auto& e : fs::recursive_directory_iterator(fs::path(out) / "runs")) {
    if (e.is_regular_file()) {
      EXPECT_EQ(e.path().extension(), ".json") << e.path();  // no temporary files left over
      EXPECT_NO_THROW({
        const auto parsed = nlohmann::json::parse(readFile(e.path().string()));
        EXPECT_FALSE(parsed.is_discarded());
      }) << e.path();
    }
  }
  const auto resumed = runCli(args + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(runFiles(out), 12u);
}

TEST(BenchCli, BadInputIsRejectedAndNothingIsOverwritten) {
  TempDir dir;
  const auto expectError = [](const CliResult& r, const std::string& text) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  };
  const std::string out = " --out " + dir.file("x");
  expectError(runCli("bench --problems np4 --planners Nope --runs 1" + out),
              "unknown planner 'Nope' (valid planners: JITstar,");
  expectError(runCli("bench --problems np5x --planners JITstar --runs 1" + out),
              "unknown problem 'np5x'");
  expectError(runCli("bench --problems np4 --planners JITstar --runs 0" + out),
              "--runs must be between 1 and 100000 (got 0)");
  expectError(runCli("bench --problems np5 --planners JITstar --runs 1" + out),
              "has no paper budget");
  expectError(runCli("bench --preset huge" + out), "unknown preset 'huge'");
  expectError(runCli("bench --problems np4 --planners JITstar --runs 1 --shard 3/2" + out),
              "--shard must be K/N");
  expectError(runCli("bench --problems np4 --planners JITstar --runs 1"), "--out");
  writeFile(dir.file("bad.json"), "{\"problems\": [\"np4\"], ");
  expectError(runCli("bench --config " + dir.file("bad.json") + out), "not valid JSON");
  writeFile(dir.file("typo.json"), R"({"problems": ["np4"], "planners": ["JITstar"], "rns": 3})");
  expectError(runCli("bench --config " + dir.file("typo.json") + out), "unknown field 'rns'");
  writeFile(dir.file("zero.json"), R"({"problems": ["np4"], "planners": ["JITstar"], "runs": 0})");
  expectError(runCli("bench --config " + dir.file("zero.json") + out), "'runs' must be");
  // An output folder that cannot be created (below a regular file) fails before any run.
  writeFile(dir.file("plain"), "a file");
  expectError(runCli("bench " + kCampaign + " --out " + dir.file("plain") + "/x"), "cannot create");
  EXPECT_FALSE(fs::exists(dir.file("x")));

  // A folder holding another benchmark, or other files, is left as it is.
  const auto other = dir.file("other");
  ASSERT_EQ(runCli("bench " + kCampaign + " --out " + other).status, 0);
  const auto identity = readFile(other + "/benchmark.json");
  const auto kpi = readFile(other + "/kpi.csv");
  expectError(runCli("bench " + kCampaign + " --seed 5 --out " + other), "holds another benchmark");
  expectError(runCli("bench " + kCampaign + " --seed 5 --resume --out " + other),
              "holds another benchmark");
  EXPECT_EQ(readFile(other + "/benchmark.json"), identity);
  EXPECT_EQ(readFile(other + "/kpi.csv"), kpi);
  fs::create_directories(dir.file("full"));
  writeFile(dir.file("full") + "/notes.txt", "mine");
  expectError(runCli("bench " + kCampaign + " --out " + dir.file("full")), "is not empty");
  EXPECT_EQ(readFile(dir.file("full") + "/notes.txt"), "mine");
}

TEST(BenchCli, LimitsHoldBeforeAnyWork) {
  TempDir dir;
  const auto expectError = [](const CliResult& r, const std::string& text) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  };
  const std::string out = " --out " + dir.file("x");
  // 10^9 runs grew the run list to 0.5 GB before the first run.
  expectError(runCli("bench --problems np4 --planners JITstar --runs 1000000000" + out),
              "--runs must be between 1 and 100000 (got 1000000000)");
  // Config files are regular files of bounded size (/dev/zero was read without end).
  expectError(runCli("bench --config /dev/zero" + out), "config file '/dev/zero' is a device");
  expectError(runCli("bench --config " + dir.path().string() + out), "is a folder");
  const auto config = [&](const std::string& name, const std::string& text) {
    writeFile(dir.file(name), text);
    return runCli("bench --config " + dir.file(name) + out);
  };
  expectError(config("string.json", R"({"problems": "np4", "planners": ["JITstar"], "runs": 1})"),
              "'problems' must be an array of problem names (got string \"np4\")");
  // Seed 0 gave runs 0 and 1 the same seed; 4294967295 + run wrapped.
  expectError(config("seed0.json", R"({"problems": ["np4"], "planners": ["JITstar"], "seed": 0})"),
              "'seed' must be an integer between 1 and 4000000000 (got 0)");
  expectError(
      config("wrap.json", R"({"problems": ["np4"], "planners": ["JITstar"], "seed": 4294967295})"),
      "'seed' must be an integer between 1 and 4000000000");
  expectError(config("iter.json",
                     R"({"problems": ["np4"], "planners": ["JITstar"], "runs": 1,
                         "max_iterations": 4294967296})"),
              "'max_iterations' must be an integer between 1 and 4294967295");
  expectError(runCli("bench " + kCampaign + " --out ''"), "--out: the folder name is empty");
  EXPECT_FALSE(fs::exists(dir.file("x")));
}

TEST(BenchCli, JobsAboveTheCoresSayPinningIsOff) {
  TempDir dir;
  const CliResult r = runCli(
      "bench --problems np4 --planners RRTConnect --runs 1 --max-iterations 200 --time 30 "
      "--warmup 0 --no-figures --jobs 1024 --out " +
      dir.file("b"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("runs are not pinned to cores"), std::string::npos) << r.err;
  const CliResult one = runCli(
      "bench --problems np4 --planners RRTConnect --runs 1 --max-iterations 200 --time 30 "
      "--warmup 0 --no-figures --jobs 1 --out " +
      dir.file("c"));
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.err.find("pinned"), std::string::npos) << one.err;
}

}  // namespace
}  // namespace jitstar::testing
