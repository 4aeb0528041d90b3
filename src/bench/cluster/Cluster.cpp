// A campaign folder of N shard folders: creating it, finding the runs that a failed or
// killed shard did not store, and merging the shards once all of them are complete.
#include "jitstar/Cluster.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/campaign/Storage.h"

namespace fs = std::filesystem;

namespace jitstar::bench {
namespace {

constexpr const char* kCampaignFile = "campaign.json";
constexpr const char* kFormat = "jitstar-campaign-1";

nlohmann::ordered_json campaignJson(const BenchConfig& config, std::size_t shards) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["shards"] = shards;
  j["config"] = toJson(config);
  return j;
}

std::string configText(const BenchConfig& config) { return toJson(config).dump(2) + "\n"; }

/** Writes config.json unless it already holds this text (a campaign may be reopened while
 *  its shards read the file). */
void writeConfig(const Campaign& campaign) {
  const std::string text = configText(campaign.config);
  std::error_code ec;
  if (fs::exists(campaign.configFile(), ec) && readText(campaign.configFile()) == text) return;
  writeFileAtomically(campaign.configFile(), text);
}

std::string describe(const RunKey& k) {
  return k.problem + " / " + k.planner + " #" + std::to_string(k.run);
}

}  // namespace

Campaign openCampaign(const std::string& dir, BenchConfig config, std::size_t shards) {
  if (dir.empty()) throw BenchError("no campaign folder given");
  if (shards < 1) throw BenchError("a campaign needs at least one shard");
  Campaign campaign;
  campaign.dir = fs::absolute(dir).lexically_normal();
  campaign.config = std::move(config);
  campaign.shards = shards;
  const fs::path idFile = campaign.dir / kCampaignFile;
  const auto wanted = campaignJson(campaign.config, shards);
  std::error_code ec;
  if (fs::exists(idFile, ec)) {
    nlohmann::ordered_json existing;
    try {
      existing = nlohmann::ordered_json::parse(readText(idFile));
    } catch (const nlohmann::json::exception&) {
      throw BenchError("'" + idFile.string() + "' is not valid JSON; nothing was overwritten");
    }
    if (existing != wanted) {
      throw BenchError("'" + campaign.dir.string() +
                       "' holds another campaign (different problems, planners, runs, budgets "
                       "or shard count); nothing was overwritten: choose another --out");
    }
    writeConfig(campaign);
    return campaign;
  }
  if (fs::exists(campaign.dir, ec)) {
    if (!fs::is_directory(campaign.dir, ec)) {
      throw BenchError("'" + campaign.dir.string() + "' exists and is not a folder");
    }
    if (!fs::is_empty(campaign.dir, ec)) {
      throw BenchError("'" + campaign.dir.string() +
                       "' is not empty and holds no campaign; nothing was overwritten: choose "
                       "another --out");
    }
  }
  fs::create_directories(campaign.dir / "shards", ec);
  if (ec) throw BenchError("cannot create '" + campaign.dir.string() + "': " + ec.message());
  writeConfig(campaign);
  writeFileAtomically(idFile, wanted.dump(2) + "\n");
  return campaign;
}

Campaign readCampaign(const std::string& dir) {
  Campaign campaign;
  campaign.dir = fs::absolute(dir).lexically_normal();
  const fs::path idFile = campaign.dir / kCampaignFile;
  std::error_code ec;
  if (!fs::exists(idFile, ec)) {
    throw BenchError("'" + campaign.dir.string() + "' holds no campaign (no " + kCampaignFile +
                     "; create one with jitstar bench ... --slurm N --out DIR)");
  }
  try {
    const auto j = nlohmann::json::parse(readText(idFile));
    if (j.value("format", "") != kFormat) {
      throw BenchError("'" + idFile.string() + "' is not a campaign file (format is not " +
                       kFormat + ")");
    }
    campaign.shards = j.at("shards").get<std::size_t>();
    if (campaign.shards < 1) throw BenchError("'" + idFile.string() + "': 'shards' must be >= 1");
    campaign.config = configFromJson(j.at("config"));
  } catch (const nlohmann::json::exception& e) {
    throw BenchError("'" + idFile.string() + "' is not a valid campaign file: " + e.what());
  }
  return campaign;
}

std::vector<ShardStatus> campaignStatus(const Campaign& campaign) {
  const std::vector<RunKey> all = runList(campaign.config);
  const auto configJson = toJson(campaign.config);
  std::vector<ShardStatus> out;
  for (std::size_t k = 1; k <= campaign.shards; ++k) {
    ShardStatus s;
    s.shard = k;
    const Storage storage(campaign.shardDir(k));
    std::error_code ec;
    s.started = fs::exists(storage.dir(), ec);
    std::set<std::tuple<std::string, std::string, std::size_t>> stored;
    if (s.started) {
      const auto id = storage.identity();
      if (!id.empty()) {
        const nlohmann::ordered_json shard = {k, campaign.shards};
        if (id.value("config", nlohmann::ordered_json()) != configJson ||
            id.value("shard", nlohmann::ordered_json()) != shard) {
          throw BenchError("shard folder '" + storage.dir().string() +
                           "' holds another benchmark than its campaign");
        }
      }
      for (const auto& r : storage.readRuns()) stored.insert({r.problem, r.planner, r.run});
    }
    // The same slicing as runCampaign: run i belongs to shard i mod N + 1.
    for (std::size_t i = k - 1; i < all.size(); i += campaign.shards) {
      ++s.expected;
      if (stored.count({all[i].problem, all[i].planner, all[i].run})) {
        ++s.done;
      } else {
        s.missing.push_back(all[i]);
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::size_t> incompleteShards(const std::vector<ShardStatus>& status) {
  std::vector<std::size_t> out;
  for (const auto& s : status) {
    if (!s.complete()) out.push_back(s.shard);
  }
  return out;
}

std::string statusReport(const Campaign& campaign, const std::vector<ShardStatus>& status) {
  std::ostringstream os;
  std::size_t done = 0, expected = 0, complete = 0;
  const std::string of = "/" + std::to_string(campaign.shards);
  for (const auto& s : status) {
    done += s.done;
    expected += s.expected;
    if (s.complete()) {
      ++complete;
      continue;
    }
    os << "shard " << s.shard << of << ": ";
    if (!s.started) {
      os << "missing (no folder " << campaign.shardDir(s.shard).string() << "), " << s.expected
         << " runs to do\n";
      continue;
    }
    os << "incomplete, " << s.done << " of " << s.expected << " runs stored; missing: ";
    constexpr std::size_t kShown = 4;
    for (std::size_t i = 0; i < s.missing.size() && i < kShown; ++i) {
      os << (i ? ", " : "") << describe(s.missing[i]);
    }
    if (s.missing.size() > kShown) os << " and " << s.missing.size() - kShown << " more";
    os << "\n";
  }
  os << "campaign " << campaign.dir.string() << ": " << complete << " of " << campaign.shards
     << " shards complete, " << done << " of " << expected << " runs stored\n";
  return os.str();
}

void mergeCampaign(const Campaign& campaign, const bool figures) {
  const auto status = campaignStatus(campaign);
  if (!incompleteShards(status).empty()) {
    throw BenchError("cannot merge: shards are missing or incomplete\n" +
                     statusReport(campaign, status) +
                     "resubmit the campaign with the same command to rerun only the missing "
                     "runs (each shard resumes its folder)");
  }
  std::error_code ec;
  if (fs::exists(campaign.mergedDir(), ec)) {
    throw BenchError("'" + campaign.mergedDir().string() +
                     "' exists: the campaign is merged already (remove the folder to merge "
                     "again)");
  }
  std::vector<std::string> inputs;
  for (std::size_t k = 1; k <= campaign.shards; ++k)
    inputs.push_back(campaign.shardDir(k).string());
  mergeCampaigns(inputs, campaign.mergedDir().string(), figures);
}

}  // namespace jitstar::bench
