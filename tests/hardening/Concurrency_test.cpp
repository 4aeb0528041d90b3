// Progress properties polled from other threads while JIT* solves: under OMPL's threaded
// time-limit condition, across solve/clear cycles, and with several readers at once.
// These tests (with the ompl::tools::Benchmark run and the two-planner test) are what
// the ThreadSanitizer build runs (tests/hardening/CMakeLists.txt).
#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "planner/PlannerHarness.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;

/** Reads every progress property, the statistics and the best cost in a loop until
 *  stopped, and checks what it reads: integers that parse, counters that never go down
 *  within one solve (the vertex count does, when pruning), and a best cost that is "inf"
 *  or positive and never goes up. */
class Poller {
 public:
  explicit Poller(const JITstar& planner) : planner_(planner) {
    thread_ = std::thread([this] { run(); });
  }
  ~Poller() { stop(); }
  Poller(const Poller&) = delete;
  Poller& operator=(const Poller&) = delete;

  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  std::uint64_t reads() const { return reads_; }
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  void run() {
    const auto& properties = planner_.getPlannerProgressProperties();
    std::map<std::string, std::uint64_t> last;
    double lastCost = std::numeric_limits<double>::infinity();
    do {
      for (const auto& [name, read] : properties) {
        const std::string value = read();
        ++reads_;
        if (name == "best cost DOUBLE") {
          const double cost = value == "inf" ? lastCost : std::stod(value);
          if (!(cost > 0.0)) problems_.push_back("best cost " + value);
          continue;
        }
        const std::uint64_t n = std::stoull(value);
        if (n < last[name] && name != "vertices INTEGER")
          problems_.push_back(name + " went down to " + value);
        last[name] = n;
      }
      const JITstarStatistics s = planner_.statistics();
      if (s.bestCost > lastCost) problems_.push_back("statistics().bestCost went up");
      lastCost = s.bestCost;
      if (planner_.bestCost() > lastCost) problems_.push_back("bestCost() above statistics()");
    } while (!stop_.load() && problems_.size() < 10);
  }

  const JITstar& planner_;
  std::atomic<bool> stop_{false};
  std::uint64_t reads_{0};
  std::vector<std::string> problems_;
  std::thread thread_;
};

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST(JITstarConcurrency, PollingUnderOmplsThreadedTimeLimit) {
  // OMPL's timed condition with a check interval evaluates the clock in its own thread:
  // the planner, that thread and the poller all run at once.
  const Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(3);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  Poller poller(planner);
  const auto ptc = ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(0.15, 0.005), ob::IterationTerminationCondition(20000));
  const auto status = planner.solve(ptc);
  poller.stop();
  EXPECT_NE(status, ob::PlannerStatus::CRASH);
  EXPECT_GT(poller.reads(), 0u);
  EXPECT_TRUE(poller.problems().empty()) << joined(poller.problems());
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    const auto path =
        testing::toPoints(*setup.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), 4);
    EXPECT_TRUE(testing::pathIsValid(problem, path));
  }
}

TEST(JITstarConcurrency, PollingAcrossSolveAndClearCycles) {
  // clear() resets the counters while a reader may be between two reads; each cycle has
  // its own poller so that "never goes down" holds within one solve.
  Problem problem = makeNarrowPassage(4);
  problem.resolution = 1e-4;
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(8);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  double firstCost = 0.0;
  for (int cycle = 0; cycle < 5; ++cycle) {
    SCOPED_TRACE("cycle " + std::to_string(cycle));
    Poller poller(planner);
    ASSERT_EQ(planner.solve(ob::IterationTerminationCondition(1500)),
              ob::PlannerStatus::EXACT_SOLUTION);
    poller.stop();
    EXPECT_TRUE(poller.problems().empty()) << joined(poller.problems());
    if (cycle == 0) firstCost = planner.bestCost();
    EXPECT_EQ(planner.bestCost(), firstCost);
    planner.clear();
    setup.pdef->clearSolutionPaths();
  }
}

TEST(JITstarConcurrency, SeveralReadersAndOneSolver) {
  Problem problem = makeRandomRectangles(4, 2);
  problem.resolution = 1e-4;
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(5);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  std::vector<std::unique_ptr<Poller>> pollers;
  for (int i = 0; i < 3; ++i) pollers.push_back(std::make_unique<Poller>(planner));
  const auto status = planner.solve(ob::IterationTerminationCondition(2000));
  for (auto& p : pollers) p->stop();
  EXPECT_NE(status, ob::PlannerStatus::CRASH);
  for (const auto& p : pollers) EXPECT_TRUE(p->problems().empty()) << joined(p->problems());
  // After the solve, every reader sees the final counters.
  const JITstarStatistics stats = planner.statistics();
  const auto& properties = planner.getPlannerProgressProperties();
  EXPECT_EQ(properties.at("iterations INTEGER")(), std::to_string(stats.iterations));
  EXPECT_EQ(properties.at("vertices INTEGER")(), std::to_string(stats.vertices));
}

}  // namespace
}  // namespace jitstar
