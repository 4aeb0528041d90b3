// One JIT* object used again and again: 1,000 solve/clear cycles (memory, parameters,
// counters, determinism), repeated solves without clear, and switching problem
// definitions back and forth.
#include <gtest/gtest.h>
#include <malloc.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "hardening/Sanitizers.h"
#include "planner/PlannerHarness.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using Points = std::vector<std::vector<double>>;

Points solutionPoints(const ob::ProblemDefinitionPtr& pdef, std::size_t dim) {
  return testing::toPoints(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), dim);
}

/** Bytes handed out by malloc and not yet freed (all arenas, mmapped chunks included). */
std::uint64_t heapInUse() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

/** Resident set size of this process, in bytes. */
std::uint64_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t sizePages = 0, residentPages = 0;
  statm >> sizePages >> residentPages;
  return residentPages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

/** NP in R^4 with a coarser collision resolution than PDT's, so that a cycle costs about
 *  a millisecond: the cycles test the planner's state, not the collision checker. */
Problem reuseProblem() {
  Problem problem = makeNarrowPassage(4);
  problem.resolution = 1e-4;
  return problem;
}

TEST(JITstarReuse, ThousandSolveClearCycles) {
  // Sanitized builds are several times slower and their allocators keep freed memory in
  // quarantine: fewer cycles there, and no memory figures (LeakSanitizer covers leaks).
  const int cycles = testing::kUnderSanitizer ? 150 : 1000;
  constexpr int kFirstMeasuredCycle = 100;
  constexpr unsigned int kIterations = 200;
  const Problem problem = reuseProblem();
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  auto& params = planner.params();
  ASSERT_TRUE(params.setParam("seed", "4"));
  ASSERT_TRUE(params.setParam("batch_size", "80"));
  ASSERT_TRUE(params.setParam("rewire_factor", "1.2"));
  ASSERT_TRUE(params.setParam("ancestor_threshold", "6"));
  ASSERT_TRUE(params.setParam("max_jit_samples", "30"));
  ASSERT_TRUE(params.setParam("use_graph_pruning", "0"));
  // Few enough shortcuts that no cycle reaches the straight line (a proven optimum ends
  // a solve early): every cycle takes all kIterations.
  ASSERT_TRUE(params.setParam("shortcut_attempts", "100"));
  planner.setProblemDefinition(setup.pdef);
  planner.setup();

  Points first;
  JITstarStatistics firstStats;
  std::uint64_t heapAtFirst = 0, heapAtLast = 0, rssAtFirst = 0, rssAtLast = 0;
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    const auto status = planner.solve(ob::IterationTerminationCondition(kIterations));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "cycle " << cycle;
    const Points path = solutionPoints(setup.pdef, 4);
    const JITstarStatistics stats = planner.statistics();
    if (cycle == 1) {
      first = path;
      firstStats = stats;
      ASSERT_TRUE(testing::pathIsValid(problem, path));
      ASSERT_NEAR(validatePath(problem, path).length, stats.bestCost, 1e-9);
      ASSERT_EQ(stats.iterations, kIterations);
    } else {
      // Same seed, same problem: the very same search every cycle.
      ASSERT_EQ(path, first) << "cycle " << cycle;
      ASSERT_EQ(stats.bestCost, firstStats.bestCost) << "cycle " << cycle;
      ASSERT_EQ(stats.stateCollisionChecks, firstStats.stateCollisionChecks) << "cycle " << cycle;
      ASSERT_EQ(stats.edgeCollisionChecks, firstStats.edgeCollisionChecks) << "cycle " << cycle;
      ASSERT_EQ(stats.samples, firstStats.samples) << "cycle " << cycle;
      ASSERT_EQ(stats.vertices, firstStats.vertices) << "cycle " << cycle;
    }

    planner.clear();
    setup.pdef->clearSolutionPaths();

    // Parameters survive clear(); counters, progress properties and the best cost restart.
    ASSERT_EQ(planner.getSeed(), 4u);
    ASSERT_EQ(planner.getBatchSize(), 80u);
    ASSERT_EQ(planner.getRewireFactor(), 1.2);
    ASSERT_EQ(planner.getAncestorThreshold(), 6u);
    ASSERT_EQ(planner.getMaxJitSamples(), 30u);
    ASSERT_FALSE(planner.getUseGraphPruning());
    ASSERT_EQ(params.getParams().at("batch_size")->getValue(), "80");
    for (const auto& [name, read] : planner.getPlannerProgressProperties()) {
      ASSERT_EQ(read(), name == "best cost DOUBLE" ? "inf" : "0") << name << ", cycle " << cycle;
    }
    const JITstarStatistics cleared = planner.statistics();
    ASSERT_EQ(cleared.batches + cleared.reverseRestarts + cleared.jitEdgeShortcuts +
                  cleared.jitEdgeSurrogates + cleared.jitSamples,
              0u);
    ASSERT_FALSE(setup.pdef->hasSolution());

    if (cycle == kFirstMeasuredCycle) {
      heapAtFirst = heapInUse();
      rssAtFirst = residentBytes();
    }
    if (cycle == cycles) {
      heapAtLast = heapInUse();
      rssAtLast = residentBytes();
    }
  }
  if (testing::kUnderSanitizer) return;

  const auto growth = [](std::uint64_t a, std::uint64_t b) {
    return static_cast<double>(b) - static_cast<double>(a);
  };
  std::cout << "[ MEMORY   ] heap in use after cycle " << kFirstMeasuredCycle << ": " << heapAtFirst
            << " B, after cycle " << cycles << ": " << heapAtLast << " B (growth "
            << growth(heapAtFirst, heapAtLast) << " B); RSS " << rssAtFirst << " B -> " << rssAtLast
            << " B\n";
  RecordProperty("heap_after_cycle_100", std::to_string(heapAtFirst));
  RecordProperty("heap_after_cycle_1000", std::to_string(heapAtLast));
  // Everything a solve allocates is freed by clear(), so the heap in use at the same point
  // of cycle 100 and cycle 1,000 should be equal. The slack allows for one-off lazily
  // grown buffers (gtest, iostreams) and is below 900 cycles x 32 bytes: any per-cycle
  // leak of a state, a vertex or a path fails it.
  EXPECT_LT(growth(heapAtFirst, heapAtLast), 900.0 * 32.0)
      << "heap in use grew over " << cycles - kFirstMeasuredCycle << " solve/clear cycles";
  // Fragmentation may keep a few pages resident; a leak or an unbounded cache would not
  // stop at 4 MiB.
  EXPECT_LT(growth(rssAtFirst, rssAtLast), 4.0 * 1024 * 1024);
}

TEST(JITstarReuse, RepeatedSolvesWithoutClearNeverIncreaseTheCost) {
  // Random rectangles leave more room for improvement after the first solution than NP.
  Problem problem = makeRandomRectangles(4, 3);
  problem.resolution = 1e-4;
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(12);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  std::vector<double> reported;  // every cost the intermediate-solution callback reports
  setup.pdef->setIntermediateSolutionCallback(
      [&reported](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost c) {
        reported.push_back(c.value());
      });

  double previous = std::numeric_limits<double>::infinity();
  std::uint64_t previousIterations = 0;
  double firstCost = 0.0;
  int improvements = 0;
  for (int call = 1; call <= 25; ++call) {
    SCOPED_TRACE("solve call " + std::to_string(call));
    const auto status = planner.solve(ob::IterationTerminationCondition(400));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    const double cost = planner.bestCost();
    ASSERT_LE(cost, previous);
    if (call == 1) firstCost = cost;
    improvements += cost < previous && std::isfinite(previous);
    // The problem definition's best solution is the planner's best.
    const Points path = solutionPoints(setup.pdef, 4);
    ASSERT_TRUE(testing::pathIsValid(problem, path));
    ASSERT_NEAR(validatePath(problem, path).length, cost, 1e-9);
    // The search goes on where it stopped: counters keep growing.
    const auto iterations = planner.statistics().iterations;
    ASSERT_EQ(iterations, previousIterations + 400);
    previous = cost;
    previousIterations = iterations;
  }
  // Improvements come with new batches of samples, so not every call brings one.
  EXPECT_LT(previous, firstCost);
  EXPECT_GE(improvements, 2) << "24 further solves of 400 iterations improved the cost only "
                             << improvements << " times";
  ASSERT_FALSE(reported.empty());
  for (std::size_t i = 1; i < reported.size(); ++i) EXPECT_LT(reported[i], reported[i - 1]);
  EXPECT_DOUBLE_EQ(reported.back(), planner.bestCost());
}

TEST(JITstarReuse, SwitchingProblemDefinitionsForgetsTheOldQuery) {
  const Problem a = reuseProblem();
  Problem b = a;
  b.start = {-0.3, 0.2, 0.1, 0.0};
  b.goal = {0.3, -0.2, 0.0, 0.1};
  auto setupA = makeSetup(a);
  auto pdefB = std::make_shared<ob::ProblemDefinition>(setupA.si);
  ob::ScopedState<> start(setupA.si), goal(setupA.si);
  for (std::size_t d = 0; d < 4; ++d) {
    start[d] = b.start[d];
    goal[d] = b.goal[d];
  }
  pdefB->setStartAndGoalStates(start, goal);
  pdefB->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(setupA.si));

  JITstar planner(setupA.si);
  planner.setSeed(21);
  const auto solveOn = [&planner](const ob::ProblemDefinitionPtr& pdef) {
    pdef->clearSolutionPaths();
    planner.setProblemDefinition(pdef);
    planner.setup();
    // A new problem definition restarts the counters before any work.
    EXPECT_EQ(planner.statistics().iterations, 0u);
    EXPECT_TRUE(std::isinf(planner.bestCost()));
    EXPECT_EQ(planner.solve(ob::IterationTerminationCondition(1500)),
              ob::PlannerStatus::EXACT_SOLUTION);
    return std::make_pair(solutionPoints(pdef, 4), planner.statistics());
  };
  const auto firstA = solveOn(setupA.pdef);
  const auto firstB = solveOn(pdefB);
  const auto againA = solveOn(setupA.pdef);
  const auto againB = solveOn(pdefB);
  EXPECT_TRUE(testing::pathIsValid(a, firstA.first));
  EXPECT_TRUE(testing::pathIsValid(b, firstB.first));
  // Nothing of one query leaks into the next: each repeats exactly.
  EXPECT_EQ(againA.first, firstA.first);
  EXPECT_EQ(againB.first, firstB.first);
  EXPECT_EQ(againA.second.stateCollisionChecks, firstA.second.stateCollisionChecks);
  EXPECT_EQ(againB.second.stateCollisionChecks, firstB.second.stateCollisionChecks);
  EXPECT_EQ(againB.second.samples, firstB.second.samples);
}

}  // namespace
}  // namespace jitstar
