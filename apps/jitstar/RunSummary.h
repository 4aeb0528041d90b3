// The lines of a planning run's summary that abstract and robot problems share.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "jitstar/Bench.h"

namespace jitstar::cli {

/** Whether the run's path failed the independent re-validation (runPlanner keeps it, for
 *  the summary to say where it fails). */
inline bool pathRejected(const bench::RunRecord& r) {
  return r.status.rfind("invalid path", 0) == 0;
}

/** A path that counts as a solution: exact, or approximate; never a rejected one. */
inline bool solved(const bench::RunRecord& r) { return !r.path.empty() && !pathRejected(r); }

/** Status, kind of solution and first solution of a run. */
inline void printOutcome(std::ostream& os, const bench::RunRecord& r) {
  os << "status:           " << r.status << " after " << r.elapsed << " s";
  if (r.cpuTime) os << " (CPU " << *r.cpuTime << " s)";
  os << "\n";
  os << "solution:         "
     << (r.exact           ? "exact"
         : pathRejected(r) ? "none (the planner's path failed re-validation)"
         : !r.path.empty() ? "approximate only (does not reach the goal)"
                           : "none")
     << "\n";
  if (r.initialTime && r.initialCost) {
    os << "first solution:   " << *r.initialTime << " s, cost " << *r.initialCost << "\n";
  } else {
    os << "first solution:   none\n";
  }
}

/** A value, or JSON null when there is none. */
template <typename T>
nlohmann::ordered_json orNull(const std::optional<T>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

/** The result fields of a run that `plan` writes for abstract and robot problems alike
 *  (after "problem" and "seed"), in their order. */
inline void addRunFields(nlohmann::ordered_json& j, const bench::RunRecord& r, double timeLimit) {
  using nlohmann::ordered_json;
  j["solved"] = solved(r);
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
  j["state_collision_checks"] = orNull(r.stateChecks);
  j["edge_collision_checks"] = orNull(r.edgeChecks);
  j["samples"] = orNull(r.samples);
}

}  // namespace jitstar::cli
