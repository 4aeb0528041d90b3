// jitstar bench: benchmark campaigns (problems x planners x runs) with PDT's protocol,
// and `jitstar bench merge` to join shard folders.
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "Commands.h"
#include "SlurmCommand.h"
#include "StopOptions.h"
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
  bool goalAsPose{false};
  std::string motionCheck;
  StopOptions stop;
  std::vector<std::string> mergeInputs;
  std::string mergeOut;
};

bench::BenchConfig buildConfig(const BenchOptions& o, const CLI::App& app) {
  bench::CampaignOptions c;
  c.configFile = o.config;
  if (app.count("--preset")) c.preset = o.presetName;
  if (app.count("--problems")) c.problems = o.problems;
  if (app.count("--planners")) c.planners = o.planners;
  if (app.count("--runs")) c.runs = o.runs;
  if (app.count("--time")) c.time = o.time;
  if (app.count("--max-iterations")) c.maxIterations = o.maxIterations;
  if (app.count("--log-frequency")) c.logFrequency = o.logFrequency;
  if (app.count("--seed")) c.seed = o.seed;
  if (app.count("--warmup")) c.warmup = o.warmup;
  if (o.goalAsPose) c.goalAsPose = true;
  if (app.count("--motion-check")) c.motionCheck = o.motionCheck;
  c.stop = o.stop.stopGiven();
  c.costThreshold = o.stop.thresholdGiven();
  c.convergeFraction = o.stop.fractionGiven();
  c.convergeWindow = o.stop.windowGiven();
  return bench::buildConfig(c);
}

int runBench(const BenchOptions& o, const CLI::App& app, const SlurmCli& slurm) {
  const bench::BenchConfig config = buildConfig(o, app);
  if (app.count("--out") && o.out.empty()) throw UsageError("--out: the folder name is empty");
  if (slurmRequested(app)) return runSlurmCampaign(config, slurm, app, o.out, o.jobs, !o.noFigures);
  if (o.out.empty()) throw UsageError("give an output folder (--out DIR)");
  const std::size_t jobs = bench::checkJobs(o.jobs);
  const auto [shard, shards] = bench::parseShard(o.shard);
  bench::RunnerOptions r;
  r.outDir = o.out;
  r.jobs = jobs;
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
  app->add_flag("--goal-as-pose", opts->goalAsPose,
                "Robot problems: plan each joint-space request to the end-effector pose of its "
                "goal (as plan --goal-as-pose; requests with pose goals as given)");
  app->add_option("--motion-check", opts->motionCheck,
                  "Robot problems: 'certified' (every planner's motions proven free, the "
                  "default) or 'resolution' (states checked 0.03 rad apart, as OMPL, MoveIt "
                  "and VAMP check them)");
  addStopOptions(*app, opts->stop);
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
