// Campaigns on a cluster without a cluster: the Slurm job scripts, the shards run by hand
// from them, the detection of missing and incomplete shards, resubmission of only those
// (with stand-in sbatch and squeue commands), and a shard's runs stopped by its scheduler.
#include "jitstar/Cluster.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/Campaign.h"
#include "support/CliRunner.h"

namespace jitstar::testing {
namespace {

namespace fs = std::filesystem;

/** Runs a /bin/sh command line, capturing its output. */
CliResult runShell(const std::string& command) {
  TempDir dir;
  const std::string out = dir.file("stdout"), err = dir.file("stderr");
  const std::string cmd =
      command + " >" + shellQuote(out) + " 2>" + shellQuote(err) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

/** Runs shard K from the campaign's array script, as a Slurm array task would. */
CliResult runShard(const std::string& campaign, int shard) {
  return runShell("SLURM_ARRAY_TASK_ID=" + std::to_string(shard) + " bash " +
                  shellQuote(campaign + "/slurm/shards.sbatch"));
}

std::size_t runFiles(const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    n += e.is_regular_file() && e.path().extension() == ".json" &&
         e.path().parent_path().parent_path().parent_path().filename() == "runs";
  }
  return n;
}

bench::Campaign testCampaign(const std::string& dir) {
  bench::Campaign c;
  c.dir = dir;
  c.config.problems = {"np4"};
  c.config.planners = {"JITstar"};
  c.config.runs = 8;
  c.config.maxIterations = 200;
  c.config.warmupTime = 0.0;
  c.shards = 4;
  return c;
}

TEST(ClusterScripts, ArraySpecsAndOptionWords) {
  EXPECT_EQ(bench::arraySpec({1, 2, 3, 5}), "1-3,5");
  EXPECT_EQ(bench::arraySpec({4, 2, 2}), "2,4");
  EXPECT_EQ(bench::arraySpec({7}), "7");
  EXPECT_EQ(bench::splitWords("  --partition=cpu\t--time '2:00:00' -A \"my \\\"acct\\\"\" a\\ b",
                              "--slurm-args"),
            (std::vector<std::string>{"--partition=cpu", "--time", "2:00:00", "-A", "my \"acct\"",
                                      "a b"}));
  EXPECT_TRUE(bench::splitWords("   ", "x").empty());
  try {
    bench::splitWords("--comment 'open", "--slurm-args");
    FAIL() << "an unclosed quote was accepted";
  } catch (const bench::BenchError& e) {
    EXPECT_NE(std::string(e.what()).find("--slurm-args: unclosed ' quote"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(bench::quoteForShell("/a/b-c.json"), "/a/b-c.json");
  EXPECT_EQ(bench::quoteForShell("it's here"), "'it'\\''s here'");
}

TEST(ClusterScripts, ArrayAndMergeJobs) {
  const bench::Campaign c = testCampaign("/data/c1");
  bench::SlurmOptions o;
  o.jitstar = "/opt/jitstar/bin/jitstar";
  o.workDir = "/home/me";
  o.jobs = 2;
  o.figures = false;
  o.sbatchArgs = {"--partition=cpu", "--time=1:00:00"};
  const auto s = bench::slurmScripts(c, o);
  EXPECT_NE(s.shards.find("#SBATCH --array=1-4\n"), std::string::npos) << s.shards;
  EXPECT_NE(s.shards.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << s.shards;
  EXPECT_NE(s.shards.find("cd /home/me\n"), std::string::npos) << s.shards;
  EXPECT_NE(s.shards.find("exec /opt/jitstar/bin/jitstar bench --config /data/c1/config.json "
                          "--shard \"$shard/4\" --jobs 2 --no-figures --resume --out "
                          "/data/c1/shards/\"$shard\"\n"),
            std::string::npos)
      << s.shards;
  EXPECT_NE(s.merge.find("exec /opt/jitstar/bin/jitstar bench collect /data/c1 --no-figures\n"),
            std::string::npos)
      << s.merge;

  const auto shards = bench::shardSubmitCommand(c, o, {2, 4});
  EXPECT_EQ(shards.front(), "sbatch");
  EXPECT_EQ(shards.back(), "/data/c1/slurm/shards.sbatch");
  const auto has = [](const std::vector<std::string>& v, const std::string& w) {
    return std::find(v.begin(), v.end(), w) != v.end();
  };
  EXPECT_TRUE(has(shards, "--array=2,4"));
  EXPECT_TRUE(has(shards, "--cpus-per-task=2"));
  EXPECT_TRUE(has(shards, "--parsable"));
  EXPECT_TRUE(has(shards, "--partition=cpu"));
  EXPECT_TRUE(has(shards, "--time=1:00:00"));
  const auto merge = bench::mergeSubmitCommand(c, o, "77");
  EXPECT_TRUE(has(merge, "--dependency=afterok:77"));
  EXPECT_TRUE(has(merge, "--kill-on-invalid-dep=yes"));
  EXPECT_EQ(merge.back(), "/data/c1/slurm/merge.sbatch");
  EXPECT_FALSE(has(bench::mergeSubmitCommand(c, o, ""), "--kill-on-invalid-dep=yes"));

  const std::string submit = bench::submitScript(c, o, {2, 4});
  EXPECT_NE(submit.find("--dependency=afterok:\"$shards\""), std::string::npos) << submit;
  EXPECT_NE(submit.find("--array=2,4"), std::string::npos) << submit;
  EXPECT_EQ(bench::submitScript(c, o, {}).find("--dependency"), std::string::npos);
}

TEST(ClusterStatus, MissingAndIncompleteShardsAreNamed) {
  TempDir dir;
  bench::Campaign c = testCampaign(dir.file("c"));
  c = bench::openCampaign(c.dir.string(), c.config, c.shards);
  // Reopening with the same campaign is fine; another config or shard count is not.
  EXPECT_NO_THROW(bench::openCampaign(c.dir.string(), c.config, 4));
  EXPECT_THROW(bench::openCampaign(c.dir.string(), c.config, 3), bench::BenchError);
  bench::BenchConfig other = c.config;
  other.runs = 9;
  EXPECT_THROW(bench::openCampaign(c.dir.string(), other, 4), bench::BenchError);
  EXPECT_EQ(bench::readCampaign(c.dir.string()).shards, 4u);

  auto status = bench::campaignStatus(c);
  ASSERT_EQ(status.size(), 4u);
  EXPECT_EQ(bench::incompleteShards(status), (std::vector<std::size_t>{1, 2, 3, 4}));
  for (const auto& s : status) {
    EXPECT_EQ(s.expected, 2u);
    EXPECT_FALSE(s.started);
  }
  // Shard 2 runs its two runs (runs 1 and 5 of the run list), then loses one.
  bench::RunnerOptions r;
  r.outDir = c.shardDir(2).string();
  r.shard = 2;
  r.shards = 4;
  r.figures = false;
  ASSERT_EQ(bench::runCampaign(c.config, r), 0);
  status = bench::campaignStatus(c);
  EXPECT_TRUE(status[1].complete());
  const auto lost = c.shardDir(2) / "runs" / "np4" / "JITstar" / "5.json";
  ASSERT_TRUE(fs::exists(lost));
  fs::remove(lost);
  status = bench::campaignStatus(c);
  EXPECT_FALSE(status[1].complete());
  EXPECT_TRUE(status[1].started);
  EXPECT_EQ(status[1].done, 1u);
  ASSERT_EQ(status[1].missing.size(), 1u);
  EXPECT_EQ(status[1].missing[0].run, 5u);
  const std::string report = bench::statusReport(c, status);
  EXPECT_NE(report.find("shard 2/4: incomplete, 1 of 2 runs stored; missing: np4 / JITstar #5"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("shard 1/4: missing"), std::string::npos) << report;
  EXPECT_NE(report.find("0 of 4 shards complete, 1 of 8 runs stored"), std::string::npos) << report;
  EXPECT_THROW(bench::mergeCampaign(c, false), bench::BenchError);
  EXPECT_FALSE(fs::exists(c.mergedDir()));

  // A shard folder of another benchmark is an error, not a silently complete shard.
  r.outDir = c.shardDir(3).string();
  r.shard = 2;
  ASSERT_EQ(bench::runCampaign(c.config, r), 0);
  EXPECT_THROW(bench::campaignStatus(c), bench::BenchError);
}

TEST(ClusterCli, ShardsFromTheScriptsMergeToTheUnshardedTable) {
  TempDir dir;
  const auto whole = dir.file("whole"), campaign = dir.file("campaign");
  ASSERT_EQ(runCli("bench " + kCampaign + " --jobs 2 --out " + whole).status, 0);
  const auto dry = runCli("bench " + kCampaign + " --slurm 4 --dry-run --out " + campaign);
  ASSERT_EQ(dry.status, 0) << dry.err;
  EXPECT_NE(dry.out.find("submit with: sh "), std::string::npos) << dry.out;
  ASSERT_TRUE(fs::exists(campaign + "/slurm/shards.sbatch"));
  ASSERT_TRUE(fs::exists(campaign + "/slurm/submit.sh"));
  EXPECT_FALSE(fs::exists(campaign + "/shards/1"));  // nothing ran

  // Shards 1 and 4 run; shard 2 loses a run; shard 3 never ran.
  for (int k : {1, 2, 4}) ASSERT_EQ(runShard(campaign, k).status, 0) << k;
  EXPECT_EQ(runFiles(campaign + "/shards/1"), 3u);
  const fs::path shard2 = fs::path(campaign) / "shards" / "2";
  std::vector<fs::path> stored;
  for (const auto& e : fs::recursive_directory_iterator(shard2 / "runs")) {
    if (e.is_regular_file()) stored.push_back(e.path());
  }
  std::sort(stored.begin(), stored.end());
  ASSERT_EQ(stored.size(), 3u);
  const fs::path lost = stored[0], kept = stored[1];
  fs::remove(lost);
  const std::string lostName = lost.parent_path().parent_path().filename().string() + " / " +
                               lost.parent_path().filename().string() + " #" + lost.stem().string();
  const auto status = runCli("bench status " + campaign);
  EXPECT_EQ(status.status, 3) << status.out << status.err;
  EXPECT_NE(
      status.out.find("shard 2/4: incomplete, 2 of 3 runs stored; missing: " + lostName + "\n"),
      std::string::npos)
      << status.out;
  EXPECT_NE(status.out.find("shard 3/4: missing"), std::string::npos) << status.out;
  const auto early = runCli("bench collect --no-figures " + campaign);
  EXPECT_EQ(early.status, 3);
  EXPECT_NE(early.err.find("shard 3/4: missing"), std::string::npos) << early.err;
  EXPECT_FALSE(fs::exists(campaign + "/merged"));

  // Submitting again (stand-in sbatch) submits only shards 2 and 3, and the merge after them.
  const fs::path bin = dir.path() / "bin";
  fs::create_directories(bin);
  const std::string log = dir.file("sbatch.log");
  writeFile((bin / "sbatch").string(), "#!/bin/sh\necho \"$@\" >> " + shellQuote(log) +
                                           "\nn=$(wc -l < " + shellQuote(log) +
                                           ")\necho $((4100 + n))\n");
  writeFile((bin / "squeue").string(), "#!/bin/sh\ncat " + shellQuote(dir.file("queue")) + "\n");
  writeFile(dir.file("queue"), "");
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  fs::permissions(bin / "squeue", fs::perms::owner_all);
  const std::string resubmit = "PATH=" + shellQuote(bin.string()) + ":\"$PATH\" " +
                               shellQuote(JITSTAR_CLI_PATH) + " bench " + kCampaign +
                               " --slurm 4 --out " + campaign;
  const auto sub = runShell(resubmit);
  ASSERT_EQ(sub.status, 0) << sub.out << sub.err;
  EXPECT_NE(sub.out.find("shards: job 4101 (array 2-3)"), std::string::npos) << sub.out;
  EXPECT_NE(sub.out.find("merge: job 4102"), std::string::npos) << sub.out;
  const std::string calls = readFile(log);
  EXPECT_NE(calls.find("--array=2-3 "), std::string::npos) << calls;
  EXPECT_NE(calls.find("--dependency=afterok:4101 --kill-on-invalid-dep=yes"), std::string::npos)
      << calls;
  // While those jobs are queued, submitting again would run shards twice: refused.
  writeFile(dir.file("queue"), "4101_2\n4102\n");
  const auto twice = runShell(resubmit);
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("still queued or running (4101_2 4102)"), std::string::npos)
      << twice.err;

  // The rerun shards resume: shard 2 runs only its lost run.
  const auto keptTime = fs::last_write_time(kept);
  for (int k : {2, 3}) ASSERT_EQ(runShard(campaign, k).status, 0) << k;
  EXPECT_EQ(fs::last_write_time(kept), keptTime);
  EXPECT_TRUE(fs::exists(lost));
  ASSERT_EQ(runCli("bench status " + campaign).status, 0);
  const auto merged = runCli("bench collect --no-figures " + campaign);
  ASSERT_EQ(merged.status, 0) << merged.err;
  const std::string table = costColumns(readFile(whole + "/kpi.csv"));
  EXPECT_EQ(table.find("bad row"), std::string::npos) << table;
  EXPECT_EQ(costColumns(readFile(campaign + "/merged/kpi.csv")), table);
  // Complete and merged: nothing left to submit.
  writeFile(dir.file("queue"), "");
  const auto done = runShell(resubmit);
  EXPECT_EQ(done.status, 0) << done.err;
  EXPECT_NE(done.out.find("is complete and merged"), std::string::npos) << done.out;
  EXPECT_EQ(readFile(log), calls);
}

TEST(ClusterCli, BadInputIsRejected) {
  TempDir dir;
  const auto expectError = [](const CliResult& r, const std::string& text) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  };
  const std::string out = " --out " + dir.file("c");
  expectError(runCli("bench " + kCampaign + " --slurm 0 --dry-run" + out), "--slurm must be");
  expectError(runCli("bench " + kCampaign + " --slurm 13 --dry-run" + out),
              "number of runs (12), got 13");
  expectError(runCli("bench " + kCampaign + " --dry-run" + out), "--dry-run needs --slurm");
  expectError(runCli("bench " + kCampaign + " --slurm-args -p" + out), "--slurm-args needs");
  expectError(runCli("bench " + kCampaign + " --slurm 2 --shard 1/2 --dry-run" + out),
              "drop --shard");
  expectError(runCli("bench " + kCampaign + " --slurm 2 --dry-run --slurm-args \"-p 'x\"" + out),
              "--slurm-args: unclosed");
  expectError(runCli("bench --problems np4 --planners Nope --runs 2 --slurm 2 --dry-run" + out),
              "unknown planner 'Nope'");
  EXPECT_FALSE(fs::exists(dir.file("c")));
  ASSERT_EQ(runCli("bench " + kCampaign + " --slurm 2 --dry-run" + out).status, 0);
  expectError(runCli("bench " + kCampaign + " --slurm 3 --dry-run" + out),
              "holds another campaign");
  expectError(runCli("bench status " + dir.file("nothing")), "holds no campaign");
}

/** A child of pid (a timed run of the campaign), or 0. */
pid_t childOf(pid_t pid) {
  const fs::path children =
      "/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children";
  std::ifstream in(children);
  pid_t child = 0;
  in >> child;
  return child;
}

// Cancelling a Slurm job signals every process of it, the timed runs too: a run stopped
// by SIGTERM is an interruption to resume, not a crashed run to report.
TEST(ClusterCli, RunsStoppedBySigtermAreResumedNotReportedAsCrashes) {
  TempDir dir;
  const auto out = dir.file("out");
  const std::string args =
      "bench --problems np4 --planners JITstar --runs 4 --time 0.5 --warmup 0 --no-figures "
      "--out " +
      out;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);  // its own process group, as a job step is
    const std::string cmd =
        "exec " + shellQuote(JITSTAR_CLI_PATH) + " " + args + " >/dev/null 2>/dev/null </dev/null";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  pid_t child = 0;
  for (int i = 0; i < 400 && child == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    child = childOf(pid);
  }
  if (child == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    GTEST_SKIP() << "no timed run was seen (no /proc/PID/task/PID/children?)";
  }
  // As scancel does: every process of the job (the campaign and its timed run). Killing
  // only the run raced with the run writing its result on a loaded machine.
  kill(-pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto crashed = [&] {
    const auto results = nlohmann::json::parse(readFile(out + "/results.json"));
    std::size_t n = 0;
    for (const auto& run : results.at("runs")) {
      n += run.at("status").get<std::string>().rfind("crashed", 0) == 0;
    }
    return n;
  };
  EXPECT_EQ(crashed(), 0u);
  EXPECT_LT(runFiles(out), 4u);
  ASSERT_EQ(runCli(args + " --resume").status, 0);
  EXPECT_EQ(runFiles(out), 4u);
  EXPECT_EQ(crashed(), 0u);
}

}  // namespace
}  // namespace jitstar::testing
