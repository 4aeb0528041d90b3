// A benchmark's output folder: its identity file, one file per finished run (written
// atomically, so an interrupted campaign loses nothing that finished), and reports.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "jitstar/Bench.h"

namespace jitstar::bench {

/** jitstar::writeFileAtomically (an exclusive temporary file beside PATH, renamed over
 *  it: readers never see a partial file); throws BenchError. */
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

/** The build measuring a campaign (project version, commit, OMPL version), as
 *  benchmark.json records it: {"jitstar", "commit", "ompl"}. */
nlohmann::ordered_json buildJson();

/** The whole text of a file the campaign wrote; throws BenchError naming it. */
std::string readText(const std::filesystem::path& path);

/** The folder of a campaign. */
class Storage {
 public:
  explicit Storage(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const { return dir_; }

  /** Creates the folder or checks that it holds this very benchmark (identity = config
   *  and shard; the identity file also records buildJson(), unless identity has "build",
   *  and a resume by another build keeps the first one, with a warning). Throws BenchError,
   * touching nothing, if it holds another benchmark, or results of this one without `resume`, or
   * unrelated files. */
  void open(const nlohmann::ordered_json& identity, bool resume) const;

  std::filesystem::path runFile(const RunKey& key) const;
  void writeRun(const RunRecord& record) const;
  /** Finished runs of the folder; unreadable run files are skipped (and so run again). */
  std::vector<RunRecord> readRuns() const;
  /** The identity written by open(), or an empty object. */
  nlohmann::ordered_json identity() const;

 private:
  std::filesystem::path dir_;
};

}  // namespace jitstar::bench
