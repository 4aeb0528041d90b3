#include "bench/run/CostLogger.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <string>

#include "jitstar/JITstar.h"

namespace og = ompl::geometric;

namespace jitstar::bench {

void CostHistory::recordAt(double t, double cost, bool exact) {
  if (!std::isfinite(cost)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!points_.empty()) {
    const double last = points_.back().second;
    const bool sameSolution = std::abs(cost - last) <= 1e-5 * std::max(1.0, std::abs(cost));
    if (exact && !lastExact_ && sameSolution) {
      points_.back().second = cost;
      lastExact_ = true;
      return;
    }
    if (!(cost < last) || (!exact && sameSolution)) return;
    t = std::max(t, points_.back().first);
  }
  points_.emplace_back(t, cost);
  lastExact_ = exact;
}

std::vector<std::pair<double, double>> CostHistory::points() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return points_;
}

std::optional<double> CostHistory::bestAt(double t) const {
  std::lock_guard<std::mutex> lock(mutex_);
  // Times never decrease: the last point at or before t holds the best cost then.
  const auto after = std::upper_bound(
      points_.begin(), points_.end(), t,
      [](double time, const std::pair<double, double>& p) { return time < p.first; });
  if (after == points_.begin()) return std::nullopt;
  return std::prev(after)->second;
}

std::optional<double> CostHistory::firstTime() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (points_.empty()) return std::nullopt;
  return points_.front().first;
}

BestCostReader bestCostReader(const ompl::base::PlannerPtr& planner) {
  if (auto jit = std::dynamic_pointer_cast<JITstar>(planner)) {
    return {[jit] { return jit->bestCost(); }, true};
  }
  // BIT*'s (and ABIT*'s) progress properties crash when read from another thread on
  // OMPL 1.5.2 (OMPL issue 779); they report through the intermediate solution callback.
  if (std::dynamic_pointer_cast<og::BITstar>(planner)) return {};
  // Typed accessors give exact costs (the properties print about 6 digits).
  if (auto ait = std::dynamic_pointer_cast<og::AITstar>(planner)) {
    return {[ait] { return ait->bestCost().value(); }, true};
  }
  if (auto rrt = std::dynamic_pointer_cast<og::RRTstar>(planner)) {
    return {[rrt] { return rrt->bestCost().value(); }, true};
  }
  if (auto rrtx = std::dynamic_pointer_cast<og::RRTXstatic>(planner)) {
    return {[rrtx] { return rrtx->bestCost().value(); }, true};
  }
  const auto& props = planner->getPlannerProgressProperties();
  for (const char* key : {"best cost DOUBLE", "best cost REAL"}) {
    if (auto it = props.find(key); it != props.end()) {
      auto fn = it->second;
      return {[fn] {
                try {
                  return std::stod(fn());
                } catch (...) {
                  return std::numeric_limits<double>::infinity();
                }
              },
              false};
    }
  }
  return {};
}

BestCostReader solutionReader(const ompl::base::ProblemDefinitionPtr& pdef) {
  namespace ob = ompl::base;
  if (!pdef || !std::dynamic_pointer_cast<const ob::PathLengthOptimizationObjective>(
                   pdef->getOptimizationObjective())) {
    return {};
  }
  // Called from the polling thread only: the cached count and best length are its own.
  struct Seen {
    std::size_t count{0};
    double best{std::numeric_limits<double>::infinity()};
  };
  auto seen = std::make_shared<Seen>();
  return {[pdef, seen] {
            const std::size_t count = pdef->getSolutionCount();
            if (count != seen->count) {
              seen->count = count;
              seen->best = std::numeric_limits<double>::infinity();
              for (const ob::PlannerSolution& s : pdef->getSolutions()) {
                if (!s.approximate_) seen->best = std::min(seen->best, s.length_);
              }
            }
            return seen->best;
          },
          true};
}

CostPoller::CostPoller(CostHistory& history, std::vector<BestCostReader> readers,
                       double frequency) {
  readers.erase(
      std::remove_if(readers.begin(), readers.end(), [](const BestCostReader& r) { return !r; }),
      readers.end());
  if (readers.empty()) return;
  const auto period = std::chrono::duration<double>(1.0 / std::max(frequency, 1e-3));
  thread_ = std::thread([this, &history, readers = std::move(readers), period] {
    auto next = std::chrono::steady_clock::now();
    while (!stop_.load(std::memory_order_relaxed)) {
      for (const BestCostReader& reader : readers) history.record(reader.read(), reader.exact);
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
  });
}

void CostPoller::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

}  // namespace jitstar::bench
