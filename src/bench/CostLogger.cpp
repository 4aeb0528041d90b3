#include "bench/CostLogger.h"

#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <cmath>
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

CostPoller::CostPoller(CostHistory& history, BestCostReader reader, double frequency) {
  if (!reader) return;
  const auto period = std::chrono::duration<double>(1.0 / std::max(frequency, 1e-3));
  thread_ = std::thread([this, &history, reader = std::move(reader), period] {
    auto next = std::chrono::steady_clock::now();
    while (!stop_.load(std::memory_order_relaxed)) {
      history.record(reader.read(), reader.exact);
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
