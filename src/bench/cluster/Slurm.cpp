// Slurm job scripts for a campaign: an array job of shards (task K runs `--shard K/N` into
// shards/K with --resume, so a resubmitted shard runs only its missing runs) and a merge
// job that runs after every shard succeeded. The scripts are plain bash: without Slurm,
// SLURM_ARRAY_TASK_ID=K bash shards.sbatch runs shard K.
#include <algorithm>
#include <sstream>

#include "jitstar/Cluster.h"

namespace jitstar::bench {
namespace {

std::string jobName(const Campaign& c) {
  const std::string leaf = c.dir.filename().string();
  return "jitstar-" + (leaf.empty() ? std::string("campaign") : leaf);
}

std::string logDir(const Campaign& c) { return (c.slurmDir() / "logs").string(); }

bool hasSpace(const std::string& s) { return s.find_first_of(" \t\n\"'") != std::string::npos; }

std::string quoteAll(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + quoteForShell(w);
  return out;
}

}  // namespace

std::string quoteForShell(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyz"
                                          "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+=/.,:@%") == std::string::npos;
  if (plain) return word;
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> splitWords(const std::string& text, const std::string& what) {
  std::vector<std::string> words;
  std::string word;
  bool inWord = false;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote == '\'') {
      if (c == '\'') {
        quote = 0;
      } else {
        word += c;
      }
    } else if (quote == '"') {
      if (c == '"') {
        quote = 0;
      } else if (c == '\\' && i + 1 < text.size() &&
                 std::string("\"\\$`").find(text[i + 1]) != std::string::npos) {
        word += text[++i];
      } else {
        word += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      inWord = true;
    } else if (c == '\\' && i + 1 < text.size()) {
      word += text[++i];
      inWord = true;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (inWord) words.push_back(word);
      word.clear();
      inWord = false;
    } else {
      word += c;
      inWord = true;
    }
  }
  if (quote) {
    throw BenchError(what + ": unclosed " + std::string(1, quote) + " quote in '" + text + "'");
  }
  if (inWord) words.push_back(word);
  return words;
}

std::string arraySpec(std::vector<std::size_t> shards) {
  std::sort(shards.begin(), shards.end());
  shards.erase(std::unique(shards.begin(), shards.end()), shards.end());
  std::ostringstream os;
  for (std::size_t i = 0; i < shards.size();) {
    std::size_t j = i;
    while (j + 1 < shards.size() && shards[j + 1] == shards[j] + 1) ++j;
    os << (i ? "," : "") << shards[i];
    if (j > i) os << "-" << shards[j];
    i = j + 1;
  }
  return os.str();
}

SlurmScripts slurmScripts(const Campaign& c, const SlurmOptions& o) {
  const std::string n = std::to_string(c.shards);
  const std::string jobs = std::to_string(o.jobs);
  const std::string shardLog = logDir(c) + "/shard-%a.%A.log";
  const std::string mergeLog = logDir(c) + "/merge.%j.log";
  SlurmScripts s;
  std::ostringstream sh;
  sh << "#!/bin/bash\n"
     << "# Shard K of the JIT* benchmark campaign in " << c.dir.string() << " (" << n
     << " shards),\n"
     << "# K = $SLURM_ARRAY_TASK_ID. Written by jitstar bench --slurm; without Slurm run\n"
     << "#   SLURM_ARRAY_TASK_ID=K bash " << (c.slurmDir() / "shards.sbatch").string() << "\n"
     << "# for K = 1.." << n << ", in any order and on any machines that share the folder.\n"
     << "# --resume: a rerun shard keeps its finished runs and runs only the missing ones.\n"
     << "#SBATCH --job-name=" << jobName(c) << "\n"
     << "#SBATCH --array=1-" << n << "\n"
     << "#SBATCH --cpus-per-task=" << jobs << "\n";
  if (!hasSpace(shardLog)) sh << "#SBATCH --output=" << shardLog << "\n";
  sh << "set -eu\n"
     << "shard=${SLURM_ARRAY_TASK_ID:?set SLURM_ARRAY_TASK_ID to the shard, 1.." << n << "}\n"
     << "cd " << quoteForShell(o.workDir) << "\n"
     << "exec " << quoteForShell(o.jitstar) << " bench --config "
     << quoteForShell(c.configFile().string()) << " --shard \"$shard/" << n << "\" --jobs " << jobs
     << " --no-figures --resume --out " << quoteForShell((c.dir / "shards").string())
     << "/\"$shard\"\n";
  s.shards = sh.str();

  std::ostringstream mg;
  mg << "#!/bin/bash\n"
     << "# Merges the shards of the JIT* benchmark campaign in " << c.dir.string() << "\n"
     << "# into merged/, or lists the missing runs and fails. Written by jitstar bench --slurm.\n"
     << "#SBATCH --job-name=" << jobName(c) << "-merge\n";
  if (!hasSpace(mergeLog)) mg << "#SBATCH --output=" << mergeLog << "\n";
  mg << "set -eu\n"
     << "cd " << quoteForShell(o.workDir) << "\n"
     << "exec " << quoteForShell(o.jitstar) << " bench collect " << quoteForShell(c.dir.string())
     << (o.figures ? "" : " --no-figures") << "\n";
  s.merge = mg.str();
  return s;
}

std::vector<std::string> shardSubmitCommand(const Campaign& c, const SlurmOptions& o,
                                            const std::vector<std::size_t>& shards) {
  std::vector<std::string> cmd = {"sbatch",
                                  "--parsable",
                                  "--array=" + arraySpec(shards),
                                  "--cpus-per-task=" + std::to_string(o.jobs),
                                  "--job-name=" + jobName(c),
                                  "--output=" + logDir(c) + "/shard-%a.%A.log"};
  cmd.insert(cmd.end(), o.sbatchArgs.begin(), o.sbatchArgs.end());
  cmd.push_back((c.slurmDir() / "shards.sbatch").string());
  return cmd;
}

std::vector<std::string> mergeSubmitCommand(const Campaign& c, const SlurmOptions& o,
                                            const std::string& afterJob) {
  std::vector<std::string> cmd = {"sbatch", "--parsable"};
  if (!afterJob.empty()) {
    // Without --kill-on-invalid-dep a merge after a failed shard would wait forever.
    cmd.push_back("--dependency=afterok:" + afterJob);
    cmd.push_back("--kill-on-invalid-dep=yes");
  }
  cmd.push_back("--job-name=" + jobName(c) + "-merge");
  cmd.push_back("--output=" + logDir(c) + "/merge.%j.log");
  cmd.insert(cmd.end(), o.sbatchArgs.begin(), o.sbatchArgs.end());
  cmd.push_back((c.slurmDir() / "merge.sbatch").string());
  return cmd;
}

std::string submitScript(const Campaign& c, const SlurmOptions& o,
                         const std::vector<std::size_t>& shards) {
  std::ostringstream os;
  os << "#!/bin/sh\n"
     << "# Submits " << (shards.empty() ? "the merge job" : "shards " + arraySpec(shards))
     << " of the campaign in " << c.dir.string() << (shards.empty() ? "" : " and its merge job")
     << ".\n"
     << "# Written by jitstar bench --slurm; the same command submits again and skips the\n"
     << "# shards that are complete.\n"
     << "set -eu\n"
     << "mkdir -p " << quoteForShell(logDir(c)) << "\n";
  if (shards.empty()) {
    os << "merge=$(" << quoteAll(mergeSubmitCommand(c, o, "")) << ")\n";
  } else {
    os << "shards=$(" << quoteAll(shardSubmitCommand(c, o, shards)) << ")\n"
       << "shards=${shards%%;*}\n"
       << "echo \"shards: job $shards (array " << arraySpec(shards) << ")\"\n";
    // The job id is known only when the script runs: splice it into the dependency.
    std::string merge = quoteAll(mergeSubmitCommand(c, o, "SHARDS"));
    const std::string token = "--dependency=afterok:SHARDS";
    merge.replace(merge.find(token), token.size(), "--dependency=afterok:\"$shards\"");
    os << "merge=$(" << merge << ")\n";
  }
  os << "echo \"merge: job ${merge%%;*}\"\n";
  return os.str();
}

}  // namespace jitstar::bench
