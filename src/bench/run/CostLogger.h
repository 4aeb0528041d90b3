// The best-cost log of one run: improvements seen by the intermediate-solution
// callback and by a thread polling the planner at a fixed rate, as PDT logs them.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace jitstar::bench {

/** Best cost over time: improvements only, times in seconds since t0. Costs polled from
 *  progress properties are printed by OMPL with about 6 significant digits; an exact
 *  cost of the same solution arriving later replaces the rounded one. */
class CostHistory {
 public:
  explicit CostHistory(std::chrono::steady_clock::time_point t0) : t0_(t0) {}
  double now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  void record(double cost, bool exact) { recordAt(now(), cost, exact); }
  void recordAt(double t, double cost, bool exact);
  std::vector<std::pair<double, double>> points() const;
  /** Whether a cost is recorded, and the best one recorded at or before time t (the
   *  newest when t is infinite). */
  std::optional<double> bestAt(double t) const;
  /** The time of the first recorded cost. */
  std::optional<double> firstTime() const;

 private:
  std::chrono::steady_clock::time_point t0_;
  mutable std::mutex mutex_;
  std::vector<std::pair<double, double>> points_;
  bool lastExact_{true};
};

/** A best-cost reader: the cost, and whether it is exact (not parsed from text). */
struct BestCostReader {
  std::function<double()> read;
  bool exact{false};
  explicit operator bool() const { return static_cast<bool>(read); }
};

/** Reads a planner's best cost while it runs, or an empty reader when there is no safe
 *  way to (BIT* and ABIT* on OMPL 1.5.2: OMPL issue 779). */
BestCostReader bestCostReader(const ompl::base::PlannerPtr& planner);

/** Reads the best exact solution that the problem definition holds, for path-length
 *  objectives (an empty reader otherwise). Some planners (AORRTC) report solutions only by
 *  adding them there, without the intermediate-solution callback or a cost accessor; every
 *  run watches it so that all planners' first solutions are timed the same way. Only the
 *  lengths that OMPL stores when a solution is added are read (the paths themselves may be
 *  simplified in place by the planning thread). */
BestCostReader solutionReader(const ompl::base::ProblemDefinitionPtr& pdef);

/** Polls readers at a fixed rate on its own thread until destroyed. */
class CostPoller {
 public:
  CostPoller(CostHistory& history, std::vector<BestCostReader> readers, double frequency);
  ~CostPoller() { stop(); }
  CostPoller(const CostPoller&) = delete;
  CostPoller& operator=(const CostPoller&) = delete;
  void stop();

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace jitstar::bench
