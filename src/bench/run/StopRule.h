// Stopping a run before its budget (StopCriteria, jitstar/Run.h): the watcher that a
// run's termination condition polls.
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <string>

#include "bench/run/CostLogger.h"
#include "jitstar/Run.h"

namespace jitstar::bench {

/** A stop criterion's bad value (parseStopRule, checkStopCriteria): what() names the field
 *  as the caller asked (as configs spell it, "cost_threshold", or with optionNames as the
 *  CLI does, "--cost-threshold"); field() and rest() keep the name and the rest of the
 *  message apart for callers that name fields their own way (a plan's PlanError). */
class StopRuleError : public BenchError {
 public:
  StopRuleError(const std::string& field, const std::string& rest, bool optionNames);
  const std::string& field() const { return field_; }
  const std::string& rest() const { return rest_; }

 private:
  std::string field_;
  std::string rest_;
};

/** Decides from a run's cost history whether its stop criteria are met. Thread-safe:
 *  OMPL evaluates it on its own thread (termination(), below) while the planner runs. */
class StopWatcher {
 public:
  StopWatcher(const CostHistory& history, const StopCriteria& criteria, double timeLimit)
      : history_(history), criteria_(criteria), timeLimit_(timeLimit) {}

  /** Whether the run has criteria beyond its budget. */
  bool active() const {
    return criteria_.rule != StopRule::Budget || criteria_.costThreshold.has_value();
  }
  /** Checks the criteria now; once met, stays met. */
  bool check();
  /** The criterion that was met ("first solution", "cost threshold", "converged"), or
   *  null. */
  const char* reason() const { return reason_.load(); }
  /** A termination condition that checks every millisecond (never true when !active()). */
  ompl::base::PlannerTerminationCondition termination();

 private:
  const CostHistory& history_;
  StopCriteria criteria_;
  double timeLimit_;
  std::atomic<const char*> reason_{nullptr};
};

}  // namespace jitstar::bench
