#include "bench/campaign/Storage.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "jitstar/Files.h"
#include "jitstar/Log.h"
#include "jitstar/Version.h"

namespace fs = std::filesystem;

namespace jitstar::bench {
namespace {

constexpr const char* kIdentityFile = "benchmark.json";
constexpr const char* kFormat = "jitstar-benchmark-1";

}  // namespace

nlohmann::ordered_json buildJson() {
  nlohmann::ordered_json j;
  j["jitstar"] = projectVersion();
  j["commit"] = gitCommit();
  j["ompl"] = omplVersion();
  return j;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw BenchError("cannot read '" + path.string() + "': " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFileAtomically(const fs::path& path, const std::string& text) {
  try {
    jitstar::writeFileAtomically(path.string(), text);
  } catch (const FileError& e) {
    throw BenchError(e.what());
  }
}

void Storage::open(const nlohmann::ordered_json& identity, bool resume) const {
  nlohmann::ordered_json wanted;
  wanted["format"] = kFormat;
  for (const auto& [k, v] : identity.items()) wanted[k] = v;
  // The build measuring the runs; a resumed campaign keeps the one it started with.
  if (!wanted.contains("build")) wanted["build"] = buildJson();
  const fs::path idFile = dir_ / kIdentityFile;
  std::error_code ec;
  if (fs::exists(idFile, ec)) {
    nlohmann::ordered_json existing;
    try {
      existing = nlohmann::ordered_json::parse(readText(idFile));
    } catch (const nlohmann::json::exception&) {
      throw BenchError("'" + dir_.string() + "' holds an unreadable " + kIdentityFile +
                       "; nothing was overwritten: choose another output folder");
    }
    nlohmann::ordered_json existingBenchmark = existing, wantedBenchmark = wanted;
    existingBenchmark.erase("build");
    wantedBenchmark.erase("build");
    if (existingBenchmark != wantedBenchmark) {
      throw BenchError("'" + dir_.string() +
                       "' holds another benchmark (different problems, planners, runs, budgets "
                       "or shard); nothing was overwritten: choose another output folder");
    }
    if (existing.value("build", nlohmann::ordered_json()) != wanted["build"]) {
      logMessage(LogLevel::Warning, "'" + dir_.string() + "' was started by build " +
                                        existing.value("build", nlohmann::ordered_json()).dump() +
                                        "; its runs now come from build " + wanted["build"].dump());
    }
    if (!resume && !readRuns().empty()) {
      throw BenchError("'" + dir_.string() +
                       "' already holds results of this benchmark; pass --resume to continue "
                       "it, or choose another output folder");
    }
    return;
  }
  if (fs::exists(dir_, ec)) {
    if (!fs::is_directory(dir_, ec)) {
      throw BenchError("'" + dir_.string() + "' exists and is not a folder");
    }
    if (!fs::is_empty(dir_, ec)) {
      throw BenchError("'" + dir_.string() +
                       "' is not empty and holds no benchmark; nothing was overwritten: choose "
                       "another output folder");
    }
  }
  fs::create_directories(dir_ / "runs", ec);
  if (ec) {
    throw BenchError("cannot create '" + (dir_ / "runs").string() + "': " + ec.message());
  }
  // Writing the identity first also tells at once whether the folder is writable.
  writeFileAtomically(idFile, wanted.dump(2) + "\n");
}

fs::path Storage::runFile(const RunKey& key) const {
  return dir_ / "runs" / key.problem / key.planner / (std::to_string(key.run) + ".json");
}

void Storage::writeRun(const RunRecord& record) const {
  const fs::path file = runFile({record.problem, record.planner, record.run});
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) throw BenchError("cannot create '" + file.parent_path().string() + "': " + ec.message());
  writeFileAtomically(file, toJson(record).dump() + "\n");
}

std::vector<RunRecord> Storage::readRuns() const {
  std::vector<RunRecord> out;
  const fs::path runs = dir_ / "runs";
  std::error_code ec;
  if (!fs::is_directory(runs, ec)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(runs, ec)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
    try {
      out.push_back(runRecordFromJson(nlohmann::json::parse(readText(entry.path()))));
    } catch (const std::exception& e) {
      logMessage(LogLevel::Warning,
                 "skipping unreadable run file '" + entry.path().string() + "': " + e.what());
    }
  }
  return out;
}

nlohmann::ordered_json Storage::identity() const {
  const fs::path idFile = dir_ / kIdentityFile;
  std::error_code ec;
  if (!fs::exists(idFile, ec)) return nlohmann::ordered_json::object();
  try {
    return nlohmann::ordered_json::parse(readText(idFile));
  } catch (const nlohmann::json::exception&) {
    throw BenchError("'" + idFile.string() + "' is not valid JSON");
  }
}

}  // namespace jitstar::bench
