// Solution shortcutting inside JIT*: deterministic runs by iteration budget, paths
// re-validated independently (exact segment-box tests), with the clearance certificate of
// the shortcuts and without it.
#include <gtest/gtest.h>
#include <ompl/base/StateValidityChecker.h>

#include "hardening/Sanitizers.h"
#include "jitstar/Problem.h"
#include "planner/PlannerHarness.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

using testing::solve;

/** Iterations of the runs that compare the certificate with discrete checks. */
constexpr unsigned int kIterations = 10000;

TEST(SolutionShortcut, LowersTheFinalCostOnTheSameIterationBudget) {
  // RR R^8 instance 2: without shortcuts JIT* keeps one any-angle path (cost 1.599) from
  // 10^4 to 10^6 iterations.
  const Problem problem = makeRandomRectangles(8, 2);
  const auto without = solve(problem, 10000, 2, [](JITstar& p) { p.setShortcutAttempts(0); });
  const auto with = solve(problem, 10000, 2, [](JITstar& p) { p.setShortcutAttempts(10); });
  ASSERT_EQ(with.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(without.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(testing::pathIsValid(problem, with.path));
  EXPECT_TRUE(testing::pathIsValid(problem, without.path));
  EXPECT_GT(with.stats.solutionShortcuts, 0u);
  EXPECT_EQ(without.stats.solutionShortcuts, 0u);
  EXPECT_LT(with.cost, 0.97 * without.cost) << "with " << with.cost << ", without " << without.cost;
}

TEST(SolutionShortcut, CertifiedPathsPassTheExactRevalidationWhereDiscreteChecksFail) {
  // The shortened paths hug the boxes. Checked at the resolution, a taut segment cuts a
  // corner between two check points and the exact re-validation (segment against box)
  // rejects the path; certified by clearance (the box checker's is exact), every path
  // passes it.
  struct Case {
    Problem problem;
    std::vector<std::uint32_t> seeds;
  };
  // RR R^8 and R^16 (instance 1) with 100 attempts: seeds whose discretely checked path
  // was rejected at this budget (6 of 16 seeds 1-8 were).
  // Under the sanitizers one of them (the discrete checks of 25,000 points per shortcut
  // dominate there).
  const std::vector<Case> cases = testing::kUnderSanitizer
                                      ? std::vector<Case>{{makeRandomRectangles(8, 1), {1}}}
                                      : std::vector<Case>{{makeRandomRectangles(8, 1), {1, 5}},
                                                          {makeRandomRectangles(16, 1), {5}}};
  int rejectedWithout = 0;
  for (const auto& [problem, seeds] : cases) {
    for (std::uint32_t seed : seeds) {
      const auto with =
          solve(problem, kIterations, seed, [](JITstar& p) { p.setShortcutAttempts(100); });
      const auto without = solve(problem, kIterations, seed, [](JITstar& p) {
        p.setShortcutAttempts(100);
        p.setShortcutCertificate(false);
      });
      ASSERT_EQ(with.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
      ASSERT_EQ(without.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
      EXPECT_TRUE(testing::pathIsValid(problem, with.path)) << problem.type << " seed " << seed;
      EXPECT_GT(with.stats.solutionShortcuts, 0u);
      EXPECT_GT(with.stats.certifiedMotions, 0u);
      EXPECT_EQ(without.stats.certifiedMotions, 0u);
      // Without the certificate the paths still pass the checks at the resolution.
      EXPECT_TRUE(testing::validAtResolution(problem, without.path));
      if (!validatePath(problem, without.path).valid) ++rejectedWithout;
    }
  }
  EXPECT_GT(rejectedWithout, 0) << "no discretely checked path cuts a corner: a weak test";
}

TEST(SolutionShortcut, DearerGraphPathsAreShortenedAsCandidates) {
  // NP R^16: once the best path is a shortened one, no path of the graph is cheaper than
  // it. Without candidates the searches stop at that bound and only the shortcuts on the
  // best path go on (0.79 after 10^4 iterations); with them, each new graph path since
  // the last pruning is shortened too, and one through the passage ends far lower.
  // Partial shortcuts are off in both: they straighten this problem's detour on the one
  // best path already (0.424 either way), which is not what this test is about.
  const Problem problem = makeNarrowPassage(16);
  const auto with = solve(problem, kIterations, 1, [](JITstar& p) {
    p.setShortcutAttempts(30);
    p.setShortcutPartialShare(0.0);
  });
  const auto without = solve(problem, kIterations, 1, [](JITstar& p) {
    p.setShortcutAttempts(30);
    p.setShortcutPartialShare(0.0);
    p.setShortcutCandidates(false);
  });
  ASSERT_EQ(with.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(without.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(testing::pathIsValid(problem, with.path));
  EXPECT_TRUE(testing::pathIsValid(problem, without.path));
  EXPECT_GT(with.stats.candidatePaths, 0u);
  EXPECT_EQ(without.stats.candidatePaths, 0u);
  EXPECT_LT(with.cost, 0.8 * without.cost) << "with " << with.cost << ", without " << without.cost;
  // Without shortcutting there are no candidates either.
  const auto plain = solve(problem, 2000, 1, [](JITstar& p) { p.setShortcutAttempts(0); });
  EXPECT_EQ(plain.stats.candidatePaths, 0u);
}

TEST(SolutionShortcut, ChecksAtTheResolutionWhereTheCheckerHasNoExactClearance) {
  // The same problem through a checker that declares no clearance (as the robots'): the
  // shortcuts are checked at the resolution, none is certified.
  const Problem problem = makeRandomRectangles(8, 2);
  auto setup = makeSetup(problem);
  const auto boxes = setup.si->getStateValidityChecker();
  setup.si->setStateValidityChecker(
      [boxes](const ompl::base::State* s) { return boxes->isValid(s); });
  ASSERT_NE(setup.si->getStateValidityChecker()->getSpecs().clearanceComputationType,
            ompl::base::StateValidityCheckerSpecs::EXACT);
  JITstar planner(setup.si);
  planner.setSeed(2);
  planner.setShortcutAttempts(10);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto status = planner.solve(ompl::base::IterationTerminationCondition(2000));
  ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(planner.statistics().solutionShortcuts, 0u);
  EXPECT_EQ(planner.statistics().certifiedMotions, 0u);
}

TEST(SolutionShortcut, ParametersAreDeclaredWithTheirDefaults) {
  const auto setup = makeSetup(makeNarrowPassage(4));
  JITstar planner(setup.si);
  EXPECT_EQ(planner.getShortcutAttempts(), 1000u);
  EXPECT_TRUE(planner.params().setParam("shortcut_attempts", "10"));
  EXPECT_EQ(planner.getShortcutAttempts(), 10u);
  EXPECT_TRUE(planner.getShortcutCertificate());
  EXPECT_TRUE(planner.params().setParam("shortcut_certificate", "0"));
  EXPECT_FALSE(planner.getShortcutCertificate());
  EXPECT_TRUE(planner.getShortcutCandidates());
  EXPECT_TRUE(planner.params().setParam("shortcut_candidates", "0"));
  EXPECT_FALSE(planner.getShortcutCandidates());
}

}  // namespace
}  // namespace jitstar
