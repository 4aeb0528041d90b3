// Test helpers for benchmark campaigns run through the CLI.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace jitstar::testing {

// Iteration budgets make runs repeatable (the time limit only guards against a hang).
inline const std::string kCampaign =
    "--problems np4,rr4@2 --planners JITstar,JITstar-noJIT,RRTConnect --runs 2 "
    "--max-iterations 1500 --time 30 --warmup 0 --no-figures";

/** kpi.csv without the time columns (wall-clock times differ between two executions). */
inline std::string costColumns(const std::string& csv) {
  std::istringstream in(csv);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() != 13) return "bad row: " + line;
    for (std::size_t i : {0, 1, 2, 3, 7, 8, 9, 10, 11, 12}) out << cells[i] << ',';
    out << '\n';
  }
  return out.str();
}

}  // namespace jitstar::testing
