// jitstar bench --slurm N: writes a campaign folder and its Slurm job scripts, and submits
// the array job of the shards that are not complete plus a merge job depending on it.
// Submitting again after a shard failed or was killed reruns only that shard's missing
// runs. jitstar bench status|collect DIR: the campaign's progress, and its merge.
#include "SlurmCommand.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "jitstar/Cluster.h"
#include "jitstar/Files.h"

namespace fs = std::filesystem;

namespace jitstar::cli {
namespace {

/** Exit status of status/collect when shards are missing or incomplete. */
constexpr int kIncomplete = 3;

std::string selfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the jitstar executable: " + ec.message());
  return p.string();
}

/** Runs a shell command; returns its exit status (-1 if it did not exit) and stdout. */
int capture(const std::string& command, std::string& out) {
  std::fflush(nullptr);
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run '" + command + "'");
  std::array<char, 512> buf{};
  while (const std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
    out.append(buf.data(), n);
  const int raw = pclose(pipe);
  return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/** The value after `prefix` on the line that starts with it, or "". */
std::string lineValue(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return "";
}

std::string firstWord(const std::string& s) { return s.substr(0, s.find(' ')); }

/** Job ids of the campaign's last submission that Slurm still has queued or running:
 *  submitting a shard twice would run it twice into one folder. */
std::string queuedJobs(const bench::Campaign& campaign) {
  std::ifstream in(campaign.slurmDir() / "jobs");
  std::string ids;
  for (std::string id; in >> id;) ids += (ids.empty() ? "" : ",") + id;
  if (ids.empty()) return "";
  std::string out;
  // An id Slurm forgot makes squeue fail: then nothing of it is queued.
  if (capture("squeue -h -o %i -j " + bench::quoteForShell(ids) + " 2>/dev/null", out) != 0) {
    return "";
  }
  std::istringstream lines(out);
  std::string queued;
  for (std::string id; lines >> id;) queued += (queued.empty() ? "" : " ") + id;
  return queued;
}

void writeScript(const fs::path& path, const std::string& text) {
  writeFileAtomically(path.string(), text);
  ::chmod(path.c_str(), 0755);
}

}  // namespace

std::shared_ptr<SlurmCli> addSlurmOptions(CLI::App& bench) {
  auto o = std::make_shared<SlurmCli>();
  bench.add_option("--slurm", o->shards,
                   "Submit the campaign to Slurm as an array job of N shards in --out, plus a "
                   "merge job; submitting again reruns only missing runs");
  bench.add_option("--slurm-args", o->sbatchArgs,
                   "Options for every sbatch (e.g. \"--partition=cpu --time=2:00:00\")");
  bench.add_flag("--dry-run", o->dryRun, "With --slurm: write the job scripts, submit nothing");
  return o;
}

bool slurmRequested(const CLI::App& bench) {
  if (bench.count("--slurm")) return true;
  if (bench.count("--slurm-args")) throw UsageError("--slurm-args needs --slurm N");
  if (bench.count("--dry-run")) throw UsageError("--dry-run needs --slurm N");
  return false;
}

int runSlurmCampaign(const bench::BenchConfig& config, const SlurmCli& slurm, const CLI::App& bench,
                     const std::string& out, const std::int64_t jobs, const bool figures) {
  if (bench.count("--shard") || bench.count("--resume")) {
    throw UsageError(
        "--slurm runs every shard itself: drop --shard and --resume (submitting the same "
        "command again resumes the campaign)");
  }
  if (out.empty()) throw UsageError("give the campaign folder (--out DIR)");
  if (jobs < 1 || jobs > 1024) throw UsageError("--jobs must be between 1 and 1024");
  const std::size_t runs = bench::runList(config).size();
  if (slurm.shards < 1 || static_cast<std::uint64_t>(slurm.shards) > runs) {
    throw UsageError("--slurm must be between 1 and the campaign's number of runs (" +
                     std::to_string(runs) + "), got " + std::to_string(slurm.shards));
  }
  bench::resolveProblems(config);  // names are checked here, not in the queued jobs
  bench::SlurmOptions options;
  options.sbatchArgs = bench::splitWords(slurm.sbatchArgs, "--slurm-args");
  options.jitstar = selfPath();
  options.workDir = fs::current_path().string();
  options.jobs = static_cast<std::size_t>(jobs);
  options.figures = figures;

  const bench::Campaign campaign =
      bench::openCampaign(out, config, static_cast<std::size_t>(slurm.shards));
  const auto status = bench::campaignStatus(campaign);
  const auto todo = bench::incompleteShards(status);
  std::error_code ec;
  if (todo.empty() && fs::exists(campaign.mergedDir(), ec)) {
    std::cout << "campaign " << campaign.dir.string()
              << " is complete and merged: " << campaign.mergedDir().string() << "\n";
    return 0;
  }
  if (!slurm.dryRun) {
    const std::string queued = queuedJobs(campaign);
    if (!queued.empty()) {
      throw UsageError("jobs of this campaign are still queued or running (" + queued +
                       "): wait for them, or cancel them with scancel, before submitting again");
    }
  }
  const bool resumed = std::any_of(status.begin(), status.end(),
                                   [](const bench::ShardStatus& s) { return s.started; });
  if (resumed) std::cout << bench::statusReport(campaign, status);

  fs::create_directories(campaign.slurmDir() / "logs", ec);
  if (ec) throw UsageError("cannot create '" + campaign.slurmDir().string() + "': " + ec.message());
  const bench::SlurmScripts scripts = bench::slurmScripts(campaign, options);
  writeScript(campaign.slurmDir() / "shards.sbatch", scripts.shards);
  writeScript(campaign.slurmDir() / "merge.sbatch", scripts.merge);
  const fs::path submit = campaign.slurmDir() / "submit.sh";
  writeScript(submit, bench::submitScript(campaign, options, todo));

  std::cout << "campaign " << campaign.dir.string() << ": " << campaign.shards << " shards of "
            << runs << " runs, " << options.jobs << " core" << (options.jobs > 1 ? "s" : "")
            << " per shard"
            << (todo.size() < campaign.shards
                    ? ", to run: shards " + (todo.empty() ? "none" : bench::arraySpec(todo))
                    : "")
            << "\n";
  if (slurm.dryRun) {
    std::cout << "wrote " << (campaign.slurmDir() / "shards.sbatch").string()
              << " and merge.sbatch; submit with: sh " << submit.string() << "\n"
              << "without Slurm: SLURM_ARRAY_TASK_ID=K bash "
              << (campaign.slurmDir() / "shards.sbatch").string() << " for K = 1.."
              << campaign.shards << ", then jitstar bench collect " << campaign.dir.string()
              << "\n";
    return 0;
  }
  std::string output;
  const int code = capture("sh " + bench::quoteForShell(submit.string()), output);
  std::cout << output;
  if (code == 127) {
    throw std::runtime_error("sbatch not found: submitting needs Slurm's client commands (" +
                             submit.string() + " holds the commands; --dry-run only writes)");
  }
  if (code != 0) {
    throw std::runtime_error("submitting failed (" + submit.string() + " exited with " +
                             std::to_string(code) + "; see sbatch's message above)");
  }
  const std::string shardJob = firstWord(lineValue(output, "shards: job "));
  const std::string mergeJob = firstWord(lineValue(output, "merge: job "));
  writeFileAtomically((campaign.slurmDir() / "jobs").string(), shardJob + "\n" + mergeJob + "\n");
  std::cout << "report when every shard succeeded: " << campaign.mergedDir().string()
            << " (progress: jitstar bench status " << campaign.dir.string() << ")\n";
  return 0;
}

CampaignCommands addCampaignCommands(CLI::App& bench) {
  auto dir = std::make_shared<std::string>();
  auto noFigures = std::make_shared<bool>(false);
  CampaignCommands c;
  c.status = bench.add_subcommand(
      "status", "A campaign's progress: which shards are missing or incomplete (exit 3 if any)");
  c.status->add_option("campaign", *dir, "Campaign folder (of bench --slurm)")->required();
  c.collect = bench.add_subcommand(
      "collect", "Merge a campaign's shards into DIR/merged, or list what is missing (exit 3)");
  c.collect->add_option("campaign", *dir, "Campaign folder (of bench --slurm)")->required();
  c.collect->add_flag("--no-figures", *noFigures, "Do not render figures");
  CLI::App* collect = c.collect;
  c.run = [dir, noFigures, collect]() {
    const bench::Campaign campaign = bench::readCampaign(*dir);
    const auto status = bench::campaignStatus(campaign);
    const bool complete = bench::incompleteShards(status).empty();
    if (!collect->parsed()) {
      std::cout << bench::statusReport(campaign, status);
      return complete ? 0 : kIncomplete;
    }
    if (!complete) {
      std::cerr << "error: cannot merge, shards are missing or incomplete\n"
                << bench::statusReport(campaign, status)
                << "submit the campaign again with the same command: each shard resumes and "
                   "runs only its missing runs\n";
      return kIncomplete;
    }
    bench::mergeCampaign(campaign, !*noFigures);
    std::cout << "merged " << campaign.shards << " shards into " << campaign.mergedDir().string()
              << "\n";
    return 0;
  };
  return c;
}

}  // namespace jitstar::cli
