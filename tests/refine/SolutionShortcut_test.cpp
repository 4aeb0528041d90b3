// Solution shortcutting inside JIT*: deterministic runs by iteration budget, paths
// re-validated independently (exact segment-box tests).
#include <gtest/gtest.h>

#include "jitstar/Problem.h"
#include "planner/PlannerHarness.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

using testing::solve;

TEST(SolutionShortcut, LowersTheFinalCostOnTheSameIterationBudget) {
  // RR R^8 instance 2: without shortcuts JIT* keeps one any-angle path (cost 1.599) from
  // 10^4 to 10^6 iterations.
  const Problem problem = makeRandomRectangles(8, 2);
  const auto without = solve(problem, 10000, 2);
  const auto with = solve(problem, 10000, 2, [](JITstar& p) { p.setShortcutAttempts(10); });
  ASSERT_EQ(with.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(without.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(testing::validAtResolution(problem, with.path));
  EXPECT_TRUE(testing::pathIsValid(problem, without.path));
  EXPECT_GT(with.stats.solutionShortcuts, 0u);
  EXPECT_EQ(without.stats.solutionShortcuts, 0u);
  EXPECT_LT(with.cost, 0.97 * without.cost) << "with " << with.cost << ", without " << without.cost;
}

TEST(SolutionShortcut, KeepsNarrowPassagePathsValidAtTheResolutionInSixteenDimensions) {
  const Problem problem = makeNarrowPassage(16);
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const auto run = solve(problem, 4000, seed, [](JITstar& p) { p.setShortcutAttempts(30); });
    ASSERT_EQ(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
    EXPECT_TRUE(testing::validAtResolution(problem, run.path)) << "seed " << seed;
    EXPECT_GT(run.stats.solutionShortcuts, 0u) << "seed " << seed;
  }
}

TEST(SolutionShortcut, ParameterIsDeclaredAndDefaultsOff) {
  const auto setup = makeSetup(makeNarrowPassage(4));
  JITstar planner(setup.si);
  EXPECT_EQ(planner.getShortcutAttempts(), 0u);
  EXPECT_TRUE(planner.params().setParam("shortcut_attempts", "10"));
  EXPECT_EQ(planner.getShortcutAttempts(), 10u);
}

}  // namespace
}  // namespace jitstar
