// The lines of a planning run's summary that abstract and robot problems share.
#pragma once

#include <optional>
#include <ostream>

#include "jitstar/Run.h"

namespace jitstar::cli {

/** Status, kind of solution and first solution of a run. */
inline void printOutcome(std::ostream& os, const bench::RunRecord& r) {
  os << "status:           " << r.status << " after " << r.elapsed << " s";
  if (r.cpuTime) os << " (CPU " << *r.cpuTime << " s)";
  os << "\n";
  os << "solution:         "
     << (r.exact                  ? "exact"
         : bench::pathRejected(r) ? "none (the planner's path failed re-validation)"
         : !r.path.empty()        ? "approximate only (does not reach the goal)"
                                  : "none")
     << "\n";
  if (r.initialTime && r.initialCost) {
    os << "first solution:   " << *r.initialTime << " s, cost " << *r.initialCost << "\n";
  } else {
    os << "first solution:   none\n";
  }
}

}  // namespace jitstar::cli
