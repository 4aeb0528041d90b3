// OMPL benchmark log files (the format of ompl::tools::Benchmark::saveResultsToStream),
// which ompl_benchmark_statistics turns into a Planner Arena database.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "jitstar/Bench.h"

namespace jitstar::bench {

/** One problem's runs as an OMPL log. */
std::string omplLog(const std::string& problem, const std::vector<RunRecord>& records,
                    const std::vector<std::string>& planners, const std::string& host);

/** What a log holds, read back by parseOmplLog. */
struct OmplLogData {
  std::string omplVersion;  ///< of the "OMPL version X" line
  std::string experiment;
  std::size_t seed{0};  ///< of the "S is the random seed" line
  double timeLimit{0.0};
  std::size_t runsPerPlanner{0};
  struct Planner {
    std::string name;
    std::map<std::string, std::string> common;                    ///< "name = value" lines
    std::vector<std::string> properties;                          ///< "name TYPE"
    std::vector<std::vector<std::string>> runs;                   ///< values in property order
    std::vector<std::string> progressProperties;                  ///< "name TYPE"
    std::vector<std::vector<std::vector<std::string>>> progress;  ///< run -> sample -> values
  };
  std::vector<Planner> planners;
};

/** Parses a log as ompl_benchmark_statistics does; throws BenchError on malformed input. */
OmplLogData parseOmplLog(const std::string& text);

}  // namespace jitstar::bench
