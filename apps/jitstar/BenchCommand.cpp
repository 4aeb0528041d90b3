// jitstar bench: benchmark campaigns (problems x planners x runs) with PDT's protocol,
// and `jitstar bench merge` to join shard folders.
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "Commands.h"
#include "SlurmCommand.h"
#include "jitstar/Bench.h"
#include "jitstar/Files.h"

namespace jitstar::cli {
namespace {

struct BenchOptions {
  std::string config;
  std::string presetName;
  std::string problems;
  std::string planners;
  std::int64_t runs{0};
  double time{0.0};
  std::int64_t maxIterations{0};
  double logFrequency{1000.0};
  std::int64_t seed{1};
  double warmup{0.25};
  std::string out;
  std::int64_t jobs{1};
  std::string shard{"1/1"};
  bool resume{false};
  bool noFigures{false};
  std::vector<std::string> mergeInputs;
  std::string mergeOut;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) throw UsageError("empty name in list '" + s + "'");
    out.push_back(item.substr(b, e - b + 1));
  }
  if (out.empty()) throw UsageError("empty list");
  return out;
}

std::pair<std::size_t, std::size_t> parseShard(const std::string& s) {
  const auto slash = s.find('/');
  const auto bad = [&] {
    return UsageError("--shard must be K/N with 1 <= K <= N (got '" + s + "')");
  };
  if (slash == std::string::npos) throw bad();
  try {
    const std::string k = s.substr(0, slash), n = s.substr(slash + 1);
    const auto digits = [](const std::string& t) {
      return !t.empty() && t.size() < 7 && t.find_first_not_of("0123456789") == std::string::npos;
    };
    if (!digits(k) || !digits(n)) throw bad();
    const std::size_t kk = std::stoul(k), nn = std::stoul(n);
    if (kk < 1 || nn < 1 || kk > nn) throw bad();
    return {kk, nn};
  } catch (const std::logic_error&) {
    throw bad();
  }
}

bench::BenchConfig buildConfig(const BenchOptions& o, const CLI::App& app) {
  bench::BenchConfig c;
  bool any = false;
  if (!o.config.empty()) {
    c = bench::loadConfig(o.config);
    any = true;
  }
  if (app.count("--preset")) {
    c = bench::preset(o.presetName);
    any = true;
  }
  if (app.count("--problems")) c.problems = splitList(o.problems), any = true;
  if (app.count("--planners")) c.planners = splitList(o.planners), any = true;
  if (!any) {
    throw UsageError("give --preset quick|paper, --config FILE, or --problems and --planners");
  }
  if (app.count("--runs")) {
    if (o.runs < 1 || o.runs > static_cast<std::int64_t>(bench::kMaxRuns)) {
      throw UsageError("--runs must be between 1 and " + std::to_string(bench::kMaxRuns) +
                       " (got " + std::to_string(o.runs) + ")");
    }
    c.runs = static_cast<std::size_t>(o.runs);
  }
  if (c.runs == 0) throw UsageError("give the number of runs (--runs N, at least 1)");
  if (app.count("--time")) {
    if (!(std::isfinite(o.time) && o.time > 0.0)) {
      throw UsageError("--time must be a positive number of seconds (got " + formatNumber(o.time) +
                       ")");
    }
    c.time = o.time;
  }
  if (app.count("--max-iterations")) {
    if (o.maxIterations < 1 ||
        static_cast<std::uint64_t>(o.maxIterations) > bench::kMaxIterations) {
      throw UsageError("--max-iterations must be between 1 and " +
                       std::to_string(bench::kMaxIterations) + " (got " +
                       std::to_string(o.maxIterations) + ")");
    }
    c.maxIterations = static_cast<std::uint64_t>(o.maxIterations);
  }
  if (app.count("--log-frequency")) c.logFrequency = o.logFrequency;
  if (app.count("--seed")) {
    if (o.seed < 1 || o.seed > static_cast<std::int64_t>(bench::kMaxSeed)) {
      throw UsageError("--seed must be between 1 and " + std::to_string(bench::kMaxSeed) +
                       " (got " + std::to_string(o.seed) + ")");
    }
    c.seed = static_cast<std::uint32_t>(o.seed);
  }
  if (app.count("--warmup")) c.warmupTime = o.warmup;
  return c;
}

int runBench(const BenchOptions& o, const CLI::App& app, const SlurmCli& slurm) {
  const bench::BenchConfig config = buildConfig(o, app);
  if (app.count("--out") && o.out.empty()) throw UsageError("--out: the folder name is empty");
  if (slurmRequested(app)) return runSlurmCampaign(config, slurm, app, o.out, o.jobs, !o.noFigures);
  if (o.out.empty()) throw UsageError("give an output folder (--out DIR)");
  if (o.jobs < 1 || o.jobs > 1024) {
    throw UsageError("--jobs must be between 1 and 1024 (got " + std::to_string(o.jobs) + ")");
  }
  const auto [shard, shards] = parseShard(o.shard);
  bench::RunnerOptions r;
  r.outDir = o.out;
  r.jobs = static_cast<std::size_t>(o.jobs);
  r.shard = shard;
  r.shards = shards;
  r.resume = o.resume;
  r.progress = true;
  r.figures = !o.noFigures;
  const int status = bench::runCampaign(config, r);
  if (status == 0) {
    std::cout << "results in " << printable(o.out)
              << ": results.json, kpi.md, kpi.csv, figures/, ompl/\n";
  }
  return status;
}

}  // namespace

Command addBenchCommand(CLI::App& parent) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* app = parent.add_subcommand(
      "bench", "Benchmark planners on problems (PDT protocol); writes tables, figures, OMPL logs");
  app->add_option("--config", opts->config, "JSON config: problems, planners, runs, time, ...");
  app->add_option("--preset", opts->presetName,
                  "quick (6 problems, 5 runs, ~6 min on 2 cores with --jobs 2) or paper (the "
                  "paper's 6 problems and budgets, 100 runs)");
  app->add_option("--problems", opts->problems,
                  "Comma list: np4, rr8, rr16@SEED, rr-pdt8, or problem JSON files");
  app->add_option("--planners", opts->planners, "Comma list of planner names");
  app->add_option("--runs", opts->runs, "Runs per problem and planner");
  app->add_option("--time", opts->time,
                  "Budget per run in seconds, setup included (default: the paper's budget)");
  app->add_option("--max-iterations", opts->maxIterations,
                  "Also stop each run after this many iterations (repeatable runs)");
  app->add_option("--log-frequency", opts->logFrequency, "Best-cost logging rate in Hz (1000)");
  app->add_option("--seed", opts->seed, "First seed of the series: run r uses SEED + r (1)");
  app->add_option("--warmup", opts->warmup,
                  "Seconds of the warm-up solve of each planner before timing (0.25; 0: none)");
  app->add_option("--out", opts->out, "Output folder (new, or this benchmark's with --resume)");
  app->add_option("--jobs", opts->jobs, "Timed runs at once, one per core (1)");
  app->add_option("--shard", opts->shard, "Run the K-th of N disjoint slices: K/N (1/1)");
  app->add_flag("--resume", opts->resume, "Continue an interrupted benchmark in --out");
  app->add_flag("--no-figures", opts->noFigures, "Do not render figures (data is still written)");
  const auto slurm = addSlurmOptions(*app);

  CLI::App* merge = app->add_subcommand("merge", "Join shard folders into one report");
  merge->add_option("folders", opts->mergeInputs, "Shard folders")->required();
  merge->add_option("--out", opts->mergeOut, "Output folder (new)")->required();
  merge->add_flag("--no-figures", opts->noFigures, "Do not render figures");
  const CampaignCommands campaign = addCampaignCommands(*app);

  Command cmd;
  cmd.app = app;
  cmd.run = [opts, app, merge, slurm, campaign]() {
    if (campaign.parsed()) return campaign.run();
    if (merge->parsed()) {
      bench::mergeCampaigns(opts->mergeInputs, opts->mergeOut, !opts->noFigures);
      std::cout << "merged " << opts->mergeInputs.size() << " folders into " << opts->mergeOut
                << "\n";
      return 0;
    }
    return runBench(*opts, *app, *slurm);
  };
  return cmd;
}

}  // namespace jitstar::cli
