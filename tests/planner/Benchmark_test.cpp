// JIT* inside ompl::tools::Benchmark, with progress properties read while it solves.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

TEST(JITstarBenchmark, RunsInOmplBenchmarkWithProgressProperties) {
  const Problem problem = makeNarrowPassage(4);
  auto setup = makeSetup(problem);
  ompl::geometric::SimpleSetup ss(setup.si);
  ss.setStartState(
      ompl::base::ScopedState<>(setup.si->getStateSpace(), setup.pdef->getStartState(0)));
  ss.setGoalState(ompl::base::ScopedState<>(
      setup.si->getStateSpace(), setup.pdef->getGoal()->as<ompl::base::GoalState>()->getState()));
  ss.setOptimizationObjective(setup.pdef->getOptimizationObjective());
  ompl::tools::Benchmark benchmark(ss, "jitstar");
  benchmark.addPlanner(std::make_shared<JITstar>(ss.getSpaceInformation()));
  ompl::tools::Benchmark::Request request;
  request.maxTime = 0.2;
  request.maxMem = 4096;
  request.runCount = 3;
  request.timeBetweenUpdates = 0.002;
  request.displayProgress = false;
  request.simplify = false;
  request.saveConsoleOutput = false;
  benchmark.benchmark(request);

  const auto& experiment = benchmark.getRecordedExperimentData();
  ASSERT_EQ(experiment.planners.size(), 1u);
  const auto& planner = experiment.planners.front();
  EXPECT_EQ(planner.name, "geometric_JITstar");
  ASSERT_EQ(planner.runs.size(), 3u);
  for (const auto& run : planner.runs) EXPECT_EQ(run.at("solved BOOLEAN"), "1");
  ASSERT_EQ(planner.runsProgressData.size(), 3u);
  for (const auto& progress : planner.runsProgressData) {
    ASSERT_FALSE(progress.empty());
    const auto& last = progress.back();
    for (const char* key :
         {"best cost DOUBLE", "iterations INTEGER", "state collision checks INTEGER",
          "edge collision checks INTEGER", "samples INTEGER", "vertices INTEGER"})
      EXPECT_EQ(last.count(key), 1u) << key;
    EXPECT_LT(std::stod(last.at("best cost DOUBLE")), 1.0);
    EXPECT_GT(std::stoull(last.at("iterations INTEGER")), 0u);
  }
}

}  // namespace
}  // namespace jitstar
