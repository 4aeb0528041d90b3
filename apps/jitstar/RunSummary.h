// The lines of a planning run's summary that abstract and robot problems share.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "jitstar/Run.h"

namespace jitstar::cli {

/** Status, kind of solution and first solution of a run. */
inline void printOutcome(std::ostream& os, const bench::RunRecord& r) {
  os << "status:           " << r.status << " after " << r.elapsed << " s";
  if (r.cpuTime) os << " (CPU " << *r.cpuTime << " s)";
  if (!r.stoppedBy.empty()) os << ", stopped by " << r.stoppedBy;
  os << "\n";
  os << "solution:         ";
  if (r.exact) {
    os << "exact";
  } else if (bench::pathRejected(r)) {
    os << "none (the planner's path failed re-validation)";
  } else if (r.approximate) {
    os << "none: an approximate path only";
    if (r.goalDistance) os << ", ending " << *r.goalDistance << " from the goal";
  } else {
    os << "none";
  }
  os << " -> " << bench::outcomeName(bench::outcome(r)) << "\n";
  if (r.initialTime && r.initialCost) {
    os << "first solution:   " << *r.initialTime << " s, cost " << *r.initialCost << "\n";
  } else {
    os << "first solution:   none\n";
  }
}

/** The exit status of a plan (bench::exitStatus), with a one-line reason on stderr when
 *  it is not solved. */
inline int planExitStatus(std::ostream& err, const bench::RunRecord& r) {
  const bench::Outcome o = bench::outcome(r);
  if (o == bench::Outcome::Failed) {
    err << "error: the planner returned status '" << r.status << "'\n";
  } else if (o == bench::Outcome::NotSolved) {
    err << "not solved: "
        << (bench::pathRejected(r) ? r.status
            : r.approximate        ? std::string("the planner returned an approximate path only")
                                   : "no solution within the budget (" + r.status + ")")
        << " (exit status " << bench::exitStatus(o) << ")\n";
  }
  return bench::exitStatus(o);
}

}  // namespace jitstar::cli
