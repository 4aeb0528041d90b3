// The time budget holds inside solution shortcutting: once the termination condition
// fires, the shortcut attempts of the running iteration stop (they look at it every
// kInIterationTerminationPeriod). With expensive checks (a robot of many spheres) the
// attempts of one solution used to run several times past a budget.
#include <gtest/gtest.h>
#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <chrono>
#include <memory>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using Clock = std::chrono::steady_clock;

/** Delegates to the problem's checker (clearance included, so the shortcuts' clearance
 *  certificate still applies), counts the calls made after `fired` is set, and burns
 *  `cost` of busy time per call (only after `fired` with `slowAfterFired`). */
class CountingChecker : public ob::StateValidityChecker {
 public:
  CountingChecker(const ob::SpaceInformationPtr& si, ob::StateValidityCheckerPtr inner,
                  const std::atomic<bool>& fired, std::chrono::microseconds cost,
                  bool slowAfterFired)
      : ob::StateValidityChecker(si),
        inner_(std::move(inner)),
        fired_(fired),
        cost_(cost),
        slowAfterFired_(slowAfterFired) {
    specs_ = inner_->getSpecs();
  }
  bool isValid(const ob::State* s) const override {
    work();
    return inner_->isValid(s);
  }
  double clearance(const ob::State* s) const override {
    work();
    return inner_->clearance(s);
  }
  std::uint64_t callsAfterFired() const { return after_; }

 private:
  void work() const {
    const bool fired = fired_.load();
    if (fired) ++after_;
    if (cost_.count() == 0 || (slowAfterFired_ && !fired)) return;
    const auto until = Clock::now() + cost_;
    while (Clock::now() < until) {
    }
  }
  ob::StateValidityCheckerPtr inner_;
  const std::atomic<bool>& fired_;
  std::chrono::microseconds cost_;
  bool slowAfterFired_;
  mutable std::uint64_t after_{0};
};

TEST(ShortcutBudget, FewChecksAfterTheTerminationConditionFires) {
  // The condition fires with the first solution, which JIT* reports before it shortens
  // it; from then on each check takes 1 ms. The 5,000 attempts of that solution used to
  // run to the end all the same (thousands of checks); the attempts look at the
  // condition every kInIterationTerminationPeriod (250 ms of CPU time) of their work.
  const Problem problem = makeRandomRectangles(8, 1);
  auto setup = makeSetup(problem);
  std::atomic<bool> fired{false};
  auto checker = std::make_shared<CountingChecker>(setup.si, setup.si->getStateValidityChecker(),
                                                   fired, std::chrono::microseconds(1000), true);
  setup.si->setStateValidityChecker(checker);
  Clock::time_point firedAt;
  setup.pdef->setIntermediateSolutionCallback(
      [&fired, &firedAt](const ob::Planner*, const std::vector<const ob::State*>&,
                         const ob::Cost&) {
        if (!fired) firedAt = Clock::now();
        fired = true;
      });
  JITstar planner(setup.si);
  planner.setSeed(1);
  planner.setShortcutAttempts(5000);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto safety = Clock::now() + std::chrono::seconds(120);
  const auto status = planner.solve(
      ob::PlannerTerminationCondition([&] { return fired.load() || Clock::now() > safety; }));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  const double after = std::chrono::duration<double>(Clock::now() - firedAt).count();
  // 250 ms of 1 ms checks, and the rest of the attempt that crossed them (before:
  // 224,983 checks, 255 s).
  EXPECT_LT(checker->callsAfterFired(), 1000u);
  EXPECT_LT(after, 5.0);
}

}  // namespace
}  // namespace jitstar
