// The checked inputs of `jitstar bench` (jitstar/Bench.h: CampaignOptions), for the CLI
// and the Python module alike.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "jitstar/Bench.h"
#include "jitstar/Plan.h"

namespace jitstar::bench {

std::vector<std::string> splitNames(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) throw BenchError("empty name in list '" + s + "'");
    out.push_back(item.substr(b, e - b + 1));
  }
  if (out.empty()) throw BenchError("empty list");
  return out;
}

std::pair<std::size_t, std::size_t> parseShard(const std::string& s) {
  const auto slash = s.find('/');
  const auto bad = [&] {
    return BenchError("--shard must be K/N with 1 <= K <= N (got '" + s + "')");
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

std::size_t checkJobs(std::int64_t jobs) {
  if (jobs < 1 || jobs > 1024) {
    throw BenchError("--jobs must be between 1 and 1024 (got " + std::to_string(jobs) + ")");
  }
  return static_cast<std::size_t>(jobs);
}

BenchConfig buildConfig(const CampaignOptions& o) {
  BenchConfig c;
  bool any = false;
  if (!o.configFile.empty()) {
    c = loadConfig(o.configFile);
    any = true;
  } else if (o.config) {
    c = configFromJson(*o.config);
    any = true;
  }
  if (o.preset) {
    c = preset(*o.preset);
    any = true;
  }
  if (o.problems) c.problems = splitNames(*o.problems), any = true;
  if (o.planners) c.planners = splitNames(*o.planners), any = true;
  if (!any) {
    throw BenchError("give --preset quick|paper, --config FILE, or --problems and --planners");
  }
  if (o.runs) {
    if (*o.runs < 1 || *o.runs > static_cast<std::int64_t>(kMaxRuns)) {
      throw BenchError("--runs must be between 1 and " + std::to_string(kMaxRuns) + " (got " +
                       std::to_string(*o.runs) + ")");
    }
    c.runs = static_cast<std::size_t>(*o.runs);
  }
  if (c.runs == 0) throw BenchError("give the number of runs (--runs N, at least 1)");
  if (o.time) {
    if (!(std::isfinite(*o.time) && *o.time > 0.0)) {
      throw BenchError("--time must be a positive number of seconds (got " + formatNumber(*o.time) +
                       ")");
    }
    c.time = *o.time;
  }
  if (o.maxIterations) {
    if (*o.maxIterations < 1 || static_cast<std::uint64_t>(*o.maxIterations) > kMaxIterations) {
      throw BenchError("--max-iterations must be between 1 and " + std::to_string(kMaxIterations) +
                       " (got " + std::to_string(*o.maxIterations) + ")");
    }
    c.maxIterations = static_cast<std::uint64_t>(*o.maxIterations);
  }
  if (o.logFrequency) c.logFrequency = *o.logFrequency;
  if (o.seed) {
    if (*o.seed < 1 || *o.seed > static_cast<std::int64_t>(kMaxSeed)) {
      throw BenchError("--seed must be between 1 and " + std::to_string(kMaxSeed) + " (got " +
                       std::to_string(*o.seed) + ")");
    }
    c.seed = static_cast<std::uint32_t>(*o.seed);
  }
  if (o.warmup) c.warmupTime = *o.warmup;
  if (o.goalAsPose) c.goalAsPose = *o.goalAsPose;
  if (o.motionCheck) {
    checkMotionCheckName(*o.motionCheck, "--motion-check");
    c.motionCheck = *o.motionCheck;
  }
  if (o.stop) c.stop.rule = parseStopRule(*o.stop, true);
  if (o.costThreshold) c.stop.costThreshold = *o.costThreshold;
  if (o.convergeFraction) c.stop.convergeFraction = *o.convergeFraction;
  if (o.convergeWindow) c.stop.convergeWindow = *o.convergeWindow;
  if ((o.convergeFraction || o.convergeWindow) && c.stop.rule != StopRule::Converged) {
    throw BenchError("--converge-fraction and --converge-window go with --stop converged");
  }
  checkStopCriteria(c.stop, true);
  return c;
}

}  // namespace jitstar::bench
