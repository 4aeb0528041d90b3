#include "bench/report/OmplLog.h"

#include <ompl/base/PlannerStatus.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <optional>
#include <sstream>

#include "jitstar/Version.h"

namespace jitstar::bench {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

std::string isoNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

/** OMPL's status enum value for a record's status text. */
int statusCode(const RunRecord& r) {
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i) {
    const auto s = static_cast<ompl::base::PlannerStatus::StatusType>(i);
    if (ompl::base::PlannerStatus(s).asString() == r.status) return i;
  }
  return r.status.rfind("crashed", 0) == 0 || r.status.rfind("killed", 0) == 0
             ? ompl::base::PlannerStatus::CRASH
             : ompl::base::PlannerStatus::UNKNOWN;
}

std::string line(std::istream& in, const char* what) {
  std::string l;
  if (!std::getline(in, l)) throw BenchError(std::string("OMPL log: missing ") + what);
  return l;
}

std::size_t leadingCount(const std::string& l, const std::string& suffix, const char* what) {
  std::istringstream is(l);
  long long n = -1;
  std::string rest;
  is >> n;
  std::getline(is, rest);
  if (n < 0 || rest.find(suffix) == std::string::npos) {
    throw BenchError(std::string("OMPL log: expected ") + what + ", got '" + l + "'");
  }
  return static_cast<std::size_t>(n);
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t pos; (pos = s.find(sep, start)) != std::string::npos; start = pos + sep.size()) {
    out.push_back(s.substr(start, pos - start));
  }
  return out;  // the text after the last separator is not a value (as OMPL writes it)
}

}  // namespace

std::string omplLog(const std::string& problem, const std::vector<RunRecord>& records,
                    const std::vector<std::string>& planners, const std::string& host) {
  std::vector<std::pair<std::string, std::vector<const RunRecord*>>> groups;
  double timeLimit = 0.0;
  double totalTime = 0.0;
  std::size_t runsPerPlanner = 0;
  // The campaign's first seed: run r of every planner uses seed + r (each run's seed is
  // its "seed" property). OMPL writes the seed of its random number generators here.
  std::optional<std::uint32_t> firstSeed;
  for (const auto& r : records) {
    if (r.problem == problem && r.run <= r.seed) {
      const auto seed = static_cast<std::uint32_t>(r.seed - r.run);
      firstSeed = firstSeed ? std::min(*firstSeed, seed) : seed;
    }
  }
  for (const auto& planner : planners) {
    std::vector<const RunRecord*> runs;
    for (const auto& r : records) {
      if (r.problem == problem && r.planner == planner) runs.push_back(&r);
    }
    if (runs.empty()) continue;
    std::sort(runs.begin(), runs.end(),
              [](const RunRecord* a, const RunRecord* b) { return a->run < b->run; });
    for (const RunRecord* r : runs) {
      timeLimit = std::max(timeLimit, r->timeLimit);
      totalTime += r->elapsed;
    }
    runsPerPlanner = std::max(runsPerPlanner, runs.size());
    groups.emplace_back(planner, std::move(runs));
  }
  std::ostringstream os;
  os << "OMPL version " << omplVersion() << "\n"
     << "Experiment " << problem << "\n"
     << "Running on " << (host.empty() ? "UNKNOWN" : host) << "\n"
     << "Starting at " << isoNow() << "\n"
     << "<<<|\njitstar bench: problem " << problem;
  if (firstSeed) os << "; run r of every planner uses seed " << *firstSeed << " + r";
  os << "\n|>>>\n"
     << "<<<|\n|>>>\n"
     << (firstSeed ? *firstSeed : 0u) << " is the random seed\n"
     << num(timeLimit) << " seconds per run\n"
     << "4096 MB per run\n"
     << runsPerPlanner << " runs per planner\n"
     << num(totalTime) << " seconds spent to collect the data\n"
     << "1 enum type\nstatus";
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i) {
    os << '|'
       << ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
              .asString();
  }
  os << "\n" << groups.size() << " planners\n";
  // Property names in sorted order, as OMPL writes them.
  const std::vector<std::string> properties = {
      "best cost REAL",
      "edge collision checks INTEGER",
      "initial solution cost REAL",
      "seed INTEGER",
      "solved BOOLEAN",
      "state collision checks INTEGER",
      "status ENUM",
      "time REAL",
      "time to first solution REAL",
  };
  for (const auto& [planner, runs] : groups) {
    // The planner's parameters, as OMPL's Benchmark lists them (sorted "name = value"),
    // from its first run; the seed is a property of each run instead.
    std::map<std::string, std::string> common = runs.front()->params;
    common.erase("seed");
    os << "geometric_" << planner << "\n" << common.size() << " common properties\n";
    for (const auto& [name, value] : common) os << name << " = " << value << "\n";
    os << properties.size() << " properties for each run\n";
    for (const auto& p : properties) os << p << "\n";
    os << runs.size() << " runs\n";
    for (const RunRecord* r : runs) {
      const auto opt = [](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
      const auto count = [](const std::optional<std::uint64_t>& v) {
        return v ? std::to_string(*v) : std::string();
      };
      os << (r->exact ? opt(r->finalCost) : "") << "; " << count(r->edgeChecks) << "; "
         << (r->exact ? opt(r->initialCost) : "") << "; " << r->seed << "; " << (r->exact ? 1 : 0)
         << "; " << count(r->stateChecks) << "; " << statusCode(*r) << "; " << num(r->elapsed)
         << "; " << (r->exact ? opt(r->initialTime) : "") << "; \n";
    }
    // Progress: the best cost at each improvement (values in name order: best cost, time).
    os << "2 progress properties for each run\nbest cost REAL\ntime REAL\n"
       << runs.size() << " runs\n";
    for (const RunRecord* r : runs) {
      if (r->exact) {
        for (const auto& [t, c] : r->costHistory) os << num(c) << ',' << num(t) << ",;";
      }
      os << "\n";
    }
    os << ".\n";
  }
  return os.str();
}

OmplLogData parseOmplLog(const std::string& text) {
  std::istringstream in(text);
  OmplLogData d;
  std::string l = line(in, "header");
  if (l.rfind("OMPL version", 0) == 0) {
    d.omplVersion = l.size() > 13 ? l.substr(13) : std::string();
    l = line(in, "experiment name");
  }
  if (l.rfind("Experiment ", 0) != 0) throw BenchError("OMPL log: expected 'Experiment NAME'");
  d.experiment = l.substr(11);
  l = line(in, "host");
  if (l.find("experiment properties") != std::string::npos) {
    const std::size_t n = leadingCount(l, "experiment properties", "experiment properties");
    for (std::size_t i = 0; i < n; ++i) line(in, "experiment property");
    l = line(in, "host");
  }
  if (l.rfind("Running on", 0) != 0) throw BenchError("OMPL log: expected 'Running on HOST'");
  if (line(in, "date").rfind("Starting at", 0) != 0) {
    throw BenchError("OMPL log: expected 'Starting at DATE'");
  }
  for (int block = 0; block < 2; ++block) {  // setup info, then CPU info
    if (line(in, "<<<|") != "<<<|") throw BenchError("OMPL log: expected '<<<|'");
    while (line(in, "|>>>").find("|>>>") == std::string::npos) {
    }
  }
  d.seed = leadingCount(line(in, "seed"), "is the random seed", "the random seed");
  {
    std::istringstream is(line(in, "time limit"));
    is >> d.timeLimit;
    if (!is) throw BenchError("OMPL log: expected 'T seconds per run'");
  }
  line(in, "memory limit");
  d.runsPerPlanner = leadingCount(line(in, "run count"), "runs per planner", "runs per planner");
  line(in, "total time");
  const std::size_t enums = leadingCount(line(in, "enums"), "enum", "the enum count");
  for (std::size_t i = 0; i < enums; ++i) line(in, "enum");
  const std::size_t planners = leadingCount(line(in, "planners"), "planners", "planner count");
  for (std::size_t p = 0; p < planners; ++p) {
    OmplLogData::Planner planner;
    planner.name = line(in, "planner name");
    const std::size_t common = leadingCount(line(in, "common"), "common properties", "common");
    for (std::size_t i = 0; i < common; ++i) {
      const std::string property = line(in, "common property");
      const auto eq = property.find(" = ");
      if (eq == std::string::npos) {
        throw BenchError("OMPL log: expected 'name = value', got '" + property + "'");
      }
      planner.common[property.substr(0, eq)] = property.substr(eq + 3);
    }
    const std::size_t props =
        leadingCount(line(in, "properties"), "properties for each run", "property count");
    for (std::size_t i = 0; i < props; ++i) planner.properties.push_back(line(in, "property"));
    const std::size_t runs = leadingCount(line(in, "runs"), "runs", "run count");
    for (std::size_t r = 0; r < runs; ++r) {
      auto values = split(line(in, "run"), "; ");
      if (values.size() != props) {
        throw BenchError("OMPL log: a run of " + planner.name + " has " +
                         std::to_string(values.size()) + " values for " + std::to_string(props) +
                         " properties");
      }
      planner.runs.push_back(std::move(values));
    }
    l = line(in, "end of planner");
    if (l != ".") {
      const std::size_t n =
          leadingCount(l, "progress properties for each run", "progress property count");
      for (std::size_t i = 0; i < n; ++i) {
        planner.progressProperties.push_back(line(in, "progress property"));
      }
      const std::size_t progressRuns = leadingCount(line(in, "progress runs"), "runs", "runs");
      for (std::size_t r = 0; r < progressRuns; ++r) {
        std::vector<std::vector<std::string>> samples;
        for (const auto& sample : split(line(in, "progress run"), ";")) {
          auto values = split(sample, ",");
          if (values.size() != n) throw BenchError("OMPL log: a progress sample has wrong size");
          samples.push_back(std::move(values));
        }
        planner.progress.push_back(std::move(samples));
      }
      if (line(in, "end of planner") != ".") throw BenchError("OMPL log: expected '.'");
    }
    d.planners.push_back(std::move(planner));
  }
  return d;
}

}  // namespace jitstar::bench
