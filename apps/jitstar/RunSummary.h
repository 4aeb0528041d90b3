// The lines of a planning run's summary that abstract and robot problems share.
#pragma once

#include <ostream>

#include "jitstar/Bench.h"

namespace jitstar::cli {

/** Status, kind of solution and first solution of a run. */
inline void printOutcome(std::ostream& os, const bench::RunRecord& r) {
  os << "status:           " << r.status << " after " << r.elapsed << " s\n";
  os << "solution:         "
     << (r.exact             ? "exact"
         : !r.path.empty() ? "approximate only (does not reach the goal)"
                           : "none")
     << "\n";
  if (r.initialTime && r.initialCost) {
    os << "first solution:   " << *r.initialTime << " s, cost " << *r.initialCost << "\n";
  } else {
    os << "first solution:   none\n";
  }
}

}  // namespace jitstar::cli
