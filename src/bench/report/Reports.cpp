// Writes a campaign's reports, and merges shard folders into one campaign.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "bench/campaign/Storage.h"
#include "bench/report/OmplLog.h"
#include "bench/report/Report.h"
#include "jitstar/Bench.h"
#include "jitstar/DataFiles.h"
#include "jitstar/Log.h"

namespace fs = std::filesystem;

namespace jitstar::bench {
namespace {

/** Problem names in campaign order. */
std::vector<std::string> problemNames(const BenchConfig& config) {
  std::vector<std::string> names;
  BenchConfig one = config;
  one.runs = 1;
  for (const auto& key : runList(one)) {
    if (std::find(names.begin(), names.end(), key.problem) == names.end()) {
      names.push_back(key.problem);
    }
  }
  return names;
}

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "UNKNOWN";
  return buf;
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void renderFigures(const fs::path& figures) {
  const std::string script = plotScriptPath();
  std::error_code ec;
  if (script.empty() || !fs::exists(script, ec)) {
    logMessage(LogLevel::Note,
               "figures not rendered (plot script not found); the data is in " + figures.string());
    return;
  }
  // Debian's interpreter has Debian's matplotlib; another python3 on PATH may not.
  const std::string python = fs::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " " + shellQuote(script) + " " + shellQuote(figures.string());
  if (std::system(cmd.c_str()) != 0) {
    logMessage(LogLevel::Note,
               "figures not rendered (python3 with matplotlib is needed: apt-get install "
               "python3-matplotlib); the data is in " +
                   figures.string());
  }
}

}  // namespace

void writeReports(const std::string& outDir, const BenchConfig& config,
                  const std::vector<RunRecord>& input, bool figures) {
  const fs::path dir(outDir);
  const auto problems = problemNames(config);
  std::vector<RunRecord> records = input;
  const auto rank = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) - v.begin();
  };
  std::sort(records.begin(), records.end(), [&](const RunRecord& a, const RunRecord& b) {
    const auto ka =
        std::make_tuple(rank(problems, a.problem), rank(config.planners, a.planner), a.run);
    const auto kb =
        std::make_tuple(rank(problems, b.problem), rank(config.planners, b.planner), b.run);
    return ka < kb;
  });

  nlohmann::json results;
  results["benchmark"] = toJson(config);
  {
    const auto id = Storage(dir).identity();
    results["build"] =
        id.contains("build") ? nlohmann::json(id.at("build")) : nlohmann::json(buildJson());
  }
  results["host"] = hostName();
  results["runs"] = nlohmann::json::array();
  for (const auto& r : records) results["runs"].push_back(toJson(r));
  writeFileAtomically(dir / "results.json", results.dump(1) + "\n");

  const auto rows = kpiRows(records, problems, config.planners);
  writeFileAtomically(dir / "kpi.csv", kpiCsv(rows));
  writeFileAtomically(dir / "kpi.md", kpiMarkdown(rows, problems) +
                                          metricsMarkdown(records, problems, config.planners) +
                                          meshCheckMarkdown(records, problems, config.planners));

  std::error_code ec;
  fs::create_directories(dir / "figures", ec);
  fs::create_directories(dir / "ompl", ec);
  if (ec) throw BenchError("cannot create report folders in '" + outDir + "': " + ec.message());
  const double period = 1.0 / config.logFrequency;
  bool any = false;
  for (const auto& problem : problems) {
    const bool has = std::any_of(records.begin(), records.end(),
                                 [&](const RunRecord& r) { return r.problem == problem; });
    if (!has) continue;
    any = true;
    writeFileAtomically(dir / "figures" / (problem + ".json"),
                        curvesJson(records, problem, config.planners, period).dump(1) + "\n");
    writeFileAtomically(dir / "ompl" / (problem + ".log"),
                        omplLog(problem, records, config.planners, hostName()));
  }
  if (figures && any) renderFigures(dir / "figures");
}

void mergeCampaigns(const std::vector<std::string>& inputs, const std::string& outDir,
                    bool figures) {
  if (inputs.empty()) throw BenchError("merge: no shard folders given");
  std::optional<nlohmann::ordered_json> config, build;
  std::set<std::size_t> shardsSeen;
  std::size_t shardCount = 0;
  std::vector<RunRecord> all;
  std::set<std::tuple<std::string, std::string, std::size_t>> keys;
  for (const auto& input : inputs) {
    const Storage storage(input);
    const auto id = storage.identity();
    if (id.empty() || !id.contains("config")) {
      throw BenchError("merge: '" + input + "' holds no benchmark (no benchmark.json)");
    }
    if (!build && id.contains("build")) build = id.at("build");
    if (!config) {
      config = id.at("config");
    } else if (*config != id.at("config")) {
      throw BenchError("merge: '" + input +
                       "' holds a different benchmark (problems, planners, runs or budgets "
                       "differ from '" +
                       inputs.front() + "')");
    }
    const auto shard = id.at("shard").at(0).get<std::size_t>();
    shardCount = id.at("shard").at(1).get<std::size_t>();
    if (!shardsSeen.insert(shard).second) {
      throw BenchError("merge: shard " + std::to_string(shard) + " is given twice");
    }
    for (auto& r : storage.readRuns()) {
      if (!keys.insert({r.problem, r.planner, r.run}).second) {
        throw BenchError("merge: run " + r.problem + " / " + r.planner + " #" +
                         std::to_string(r.run) + " appears in more than one folder");
      }
      all.push_back(std::move(r));
    }
  }
  if (shardsSeen.size() != shardCount) {
    logMessage(LogLevel::Warning, "merging " + std::to_string(shardsSeen.size()) + " of " +
                                      std::to_string(shardCount) +
                                      " shards; the report is partial");
  }
  const BenchConfig merged = configFromJson(nlohmann::json::parse(config->dump()));
  nlohmann::ordered_json identity;
  identity["config"] = *config;
  identity["shard"] = {1, 1};
  if (build) identity["build"] = *build;
  const Storage out(outDir);
  out.open(identity, false);
  for (const auto& r : all) out.writeRun(r);
  writeReports(outDir, merged, all, figures);
}

}  // namespace jitstar::bench
