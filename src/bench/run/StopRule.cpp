// Stop rules of a run (see jitstar/Run.h and bench/run/StopRule.h).
#include "bench/run/StopRule.h"

#include <cmath>
#include <limits>
#include <string>

#include "jitstar/Files.h"
#include "jitstar/Plan.h"

namespace jitstar::bench {

const char* stopRuleName(StopRule rule) {
  switch (rule) {
    case StopRule::Budget:
      return "budget";
    case StopRule::First:
      return "first";
    case StopRule::Converged:
      return "converged";
  }
  return "budget";
}

namespace {

/** A field's name as configs ("cost_threshold") or the CLI ("--cost-threshold") spell it. */
std::string fieldName(std::string name, bool optionNames) {
  if (!optionNames) return name;
  for (char& c : name) {
    if (c == '_') c = '-';
  }
  return "--" + name;
}

}  // namespace

StopRuleError::StopRuleError(const std::string& field, const std::string& rest, bool optionNames)
    : BenchError(fieldName(field, optionNames) + " " + rest), field_(field), rest_(rest) {}

StopRule parseStopRule(const std::string& name, bool optionNames) {
  for (const StopRule rule : {StopRule::Budget, StopRule::First, StopRule::Converged}) {
    if (name == stopRuleName(rule)) return rule;
  }
  throw StopRuleError("stop",
                      "must be 'budget', 'first' or 'converged' (got '" + printable(name) + "')",
                      optionNames);
}

void checkStopCriteria(const StopCriteria& stop, bool optionNames) {
  if (stop.costThreshold && !(std::isfinite(*stop.costThreshold) && *stop.costThreshold > 0.0)) {
    throw StopRuleError(
        "cost_threshold",
        "must be a finite positive cost (got " + formatNumber(*stop.costThreshold) + ")",
        optionNames);
  }
  if (!(stop.convergeFraction > 0.0 && stop.convergeFraction < 1.0)) {
    throw StopRuleError("converge_fraction",
                        "must be in (0, 1) (got " + formatNumber(stop.convergeFraction) + ")",
                        optionNames);
  }
  if (!(stop.convergeWindow > 0.0 && stop.convergeWindow <= 1.0)) {
    throw StopRuleError("converge_window",
                        "must be in (0, 1] (got " + formatNumber(stop.convergeWindow) + ")",
                        optionNames);
  }
}

bool StopWatcher::check() {
  if (reason_.load() != nullptr) return true;
  const std::optional<double> best = history_.bestAt(std::numeric_limits<double>::infinity());
  if (!best) return false;
  const char* met = nullptr;
  if (criteria_.costThreshold && *best <= *criteria_.costThreshold) {
    met = "cost threshold";
  } else if (criteria_.rule == StopRule::First) {
    met = "first solution";
  } else if (criteria_.rule == StopRule::Converged) {
    // Converged once a whole window has passed since the first solution and the best
    // cost a window ago is within the fraction of today's.
    const double window = criteria_.convergeWindow * timeLimit_;
    const double now = history_.now();
    const std::optional<double> first = history_.firstTime();
    if (first && now - *first >= window) {
      const std::optional<double> before = history_.bestAt(now - window);
      if (before && *before - *best <= criteria_.convergeFraction * *best) met = "converged";
    }
  }
  if (met == nullptr) return false;
  const char* expected = nullptr;
  reason_.compare_exchange_strong(expected, met);
  return true;
}

ompl::base::PlannerTerminationCondition StopWatcher::termination() {
  if (!active()) return ompl::base::plannerNonTerminatingCondition();
  return ompl::base::PlannerTerminationCondition([this] { return check(); }, 0.001);
}

}  // namespace jitstar::bench
