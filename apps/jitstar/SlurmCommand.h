// `jitstar bench ... --slurm N`: a campaign of N shards submitted to Slurm, and
// `jitstar bench status|collect DIR`: its progress, and its merge.
#pragma once

#include <memory>
#include <string>

#include "Commands.h"
#include "jitstar/Bench.h"

namespace jitstar::cli {

/** The bench command's Slurm options. */
struct SlurmCli {
  std::int64_t shards{0};
  std::string sbatchArgs;
  bool dryRun{false};
};

/** Adds --slurm, --slurm-args and --dry-run to the bench command. */
std::shared_ptr<SlurmCli> addSlurmOptions(CLI::App& bench);

/** Whether --slurm was given; throws UsageError for --slurm-args or --dry-run without it. */
bool slurmRequested(const CLI::App& bench);

/** Writes the campaign folder and job scripts in `out`, and submits the shards that are not
 *  complete and the merge job (or, with --dry-run, writes the scripts only). */
int runSlurmCampaign(const bench::BenchConfig& config, const SlurmCli& slurm, const CLI::App& bench,
                     const std::string& out, std::int64_t jobs, bool figures);

/** `bench status DIR` and `bench collect DIR`. */
struct CampaignCommands {
  CLI::App* status{nullptr};
  CLI::App* collect{nullptr};
  std::function<int()> run;
  bool parsed() const { return status->parsed() || collect->parsed(); }
};
CampaignCommands addCampaignCommands(CLI::App& bench);

}  // namespace jitstar::cli
