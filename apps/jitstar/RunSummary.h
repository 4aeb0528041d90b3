// The lines of a planning run's summary that abstract and robot problems share.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "jitstar/Bench.h"

namespace jitstar::cli {

/** Status, kind of solution and first solution of a run. */
inline void printOutcome(std::ostream& os, const bench::RunRecord& r) {
  os << "status:           " << r.status << " after " << r.elapsed << " s";
  if (r.cpuTime) os << " (CPU " << *r.cpuTime << " s)";
  os << "\n";
  os << "solution:         "
     << (r.exact           ? "exact"
         : !r.path.empty() ? "approximate only (does not reach the goal)"
                           : "none")
     << "\n";
  if (r.initialTime && r.initialCost) {
    os << "first solution:   " << *r.initialTime << " s, cost " << *r.initialCost << "\n";
  } else {
    os << "first solution:   none\n";
  }
}

/** The result fields of a run that `plan` writes for abstract and robot problems alike
 *  (after "problem" and "seed"), in their order. */
inline void addRunFields(nlohmann::ordered_json& j, const bench::RunRecord& r, double timeLimit) {
  using nlohmann::ordered_json;
  const auto orNull = [](const std::optional<double>& v) {
    return v ? ordered_json(*v) : ordered_json(nullptr);
  };
  const auto countOrNull = [](const std::optional<std::uint64_t>& v) {
    return v ? ordered_json(*v) : ordered_json(nullptr);
  };
  j["solved"] = !r.path.empty();
  j["exact"] = r.exact;
  j["time_limit"] = timeLimit;
  j["elapsed"] = r.elapsed;
  j["cpu_time"] = orNull(r.cpuTime);
  j["initial_solution_time"] = orNull(r.initialTime);
  j["initial_solution_cost"] = orNull(r.initialCost);
  j["final_cost"] = orNull(r.finalCost);
  ordered_json history = ordered_json::array();
  for (const auto& [t, c] : r.costHistory) history.push_back({t, c});
  j["cost_history"] = history;
  j["path"] = r.path.empty() ? ordered_json(nullptr) : ordered_json(r.path);
  j["state_collision_checks"] = countOrNull(r.stateChecks);
  j["edge_collision_checks"] = countOrNull(r.edgeChecks);
  j["samples"] = countOrNull(r.samples);
}

}  // namespace jitstar::cli
