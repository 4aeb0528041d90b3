// Campaigns on a cluster: a benchmark split into N shards (`--shard K/N`) that live in one
// campaign folder, run by a Slurm array job or by any loop over K, checked for missing runs
// (a shard that failed or was killed) and merged into one report.
//
// A campaign folder holds
//   campaign.json     what the campaign is (format, shard count, config)
//   config.json       the benchmark config every shard reads (`bench --config`)
//   shards/K/         shard K's benchmark folder
//   merged/           the merged report, once every shard is complete
//   slurm/            the job scripts, submit.sh and the jobs' logs
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "jitstar/Bench.h"

namespace jitstar::bench {

/** A campaign split into shards: its folder (absolute), config and shard count. */
struct Campaign {
  std::filesystem::path dir;
  BenchConfig config;
  std::size_t shards{1};

  std::filesystem::path configFile() const { return dir / "config.json"; }
  std::filesystem::path shardDir(std::size_t shard) const {
    return dir / "shards" / std::to_string(shard);
  }
  std::filesystem::path mergedDir() const { return dir / "merged"; }
  std::filesystem::path slurmDir() const { return dir / "slurm"; }
};

/** Creates the campaign folder (config.json, campaign.json), or checks that an existing
 *  one holds this very campaign (same config and shard count). Throws BenchError, touching
 *  nothing, if the folder holds something else. */
Campaign openCampaign(const std::string& dir, BenchConfig config, std::size_t shards);

/** Reads a campaign folder written by openCampaign; throws BenchError naming the file. */
Campaign readCampaign(const std::string& dir);

/** How far one shard got. */
struct ShardStatus {
  std::size_t shard{0};
  std::size_t expected{0};  ///< runs of this shard
  std::size_t done{0};      ///< of those, stored in its folder
  bool started{false};      ///< its folder exists
  std::vector<RunKey> missing;
  bool complete() const { return done == expected; }
};

/** Every shard's progress; throws BenchError if a shard folder holds another benchmark. */
std::vector<ShardStatus> campaignStatus(const Campaign& campaign);

/** The shards that are not complete (1-based). */
std::vector<std::size_t> incompleteShards(const std::vector<ShardStatus>& status);

/** A report of the campaign's progress, one line per shard that is not complete (which
 *  runs are missing) and a closing summary line. */
std::string statusReport(const Campaign& campaign, const std::vector<ShardStatus>& status);

/** Merges the shards into mergedDir() (new). Throws BenchError with statusReport() when a
 *  shard is missing or incomplete: a partial campaign is never reported as a whole one. */
void mergeCampaign(const Campaign& campaign, bool figures);

/** How the campaign's shards run on Slurm. */
struct SlurmOptions {
  std::string jitstar;                  ///< absolute path of the jitstar executable
  std::string workDir;                  ///< where relative problem paths are resolved
  std::size_t jobs{1};                  ///< timed runs at once per shard: one core each
  bool figures{true};                   ///< the merge job renders figures
  std::vector<std::string> sbatchArgs;  ///< passed to every sbatch (partition, account, time)
};

/** The batch scripts: the shard array job (SLURM_ARRAY_TASK_ID = K) and the merge job. */
struct SlurmScripts {
  std::string shards;
  std::string merge;
};
SlurmScripts slurmScripts(const Campaign& campaign, const SlurmOptions& options);

/** Slurm's array syntax for shard numbers: {1,2,3,5} gives "1-3,5". */
std::string arraySpec(std::vector<std::size_t> shards);

/** The sbatch command (argv) submitting the given shards of the array script. */
std::vector<std::string> shardSubmitCommand(const Campaign& campaign, const SlurmOptions& options,
                                            const std::vector<std::size_t>& shards);
/** The sbatch command (argv) submitting the merge job, to start after job `afterJob`
 *  succeeded (and be dropped if it does not); no dependency if afterJob is empty. */
std::vector<std::string> mergeSubmitCommand(const Campaign& campaign, const SlurmOptions& options,
                                            const std::string& afterJob);

/** A /bin/sh script running the two sbatch commands (merge only if shards is empty) and
 *  printing "shards: job ID (array SPEC)" and "merge: job ID". */
std::string submitScript(const Campaign& campaign, const SlurmOptions& options,
                         const std::vector<std::size_t>& shards);

/** Splits an option string into words like /bin/sh does for plain words and '...' or
 *  "..." quotes (no expansions); throws BenchError naming `what` on an unclosed quote. */
std::vector<std::string> splitWords(const std::string& text, const std::string& what);

/** Quotes one word for /bin/sh. */
std::string quoteForShell(const std::string& word);

}  // namespace jitstar::bench
