// The motion-performance module's effect on the paper-style tasks, as a property of seeded
// runs with an iteration budget (no timing): over 20 runs, JIT* with the module finds
// paths whose mean smallest sigma_min (over the arms and along the path) is higher than
// without it, on GPIT (one arm) and PWT (two arms, five stages) at 2,000 iterations and on
// DOPOT (two arms, two stages) at 5,000. The mean, not the median: the smallest sigma_min
// of a path is at most its start's, and on PWT the pour stage and the last stage start at
// a configuration whose sigma_min is 0.142, which bounds 8 of the 20 runs for every
// planner, so that both medians were 0.142209 once the grasp and place stages became pose
// goals. Measured with these runs: GPIT 0.161 against 0.137, PWT 0.156 against 0.137,
// DOPOT 0.107 against 0.069.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "hardening/Sanitizers.h"
#include "jitstar/Bench.h"
#include "robot/RobotData.h"

namespace jitstar::testing {
namespace {

double meanMinSigma(const std::string& spec, const std::string& planner,
                      unsigned int iterations) {
  bench::BenchConfig config;
  config.problems = {spec};
  config.planners = {planner};
  config.runs = 20;
  const bench::NamedProblem problem = bench::resolveProblems(config).at(0);
  std::vector<double> sigma;
  for (std::size_t run = 0; run < config.runs; ++run) {
    const bench::Instance instance = problem.make(run % problem.instances);
    bench::RunRequest request;
    request.planner = planner;
    request.seed = static_cast<std::uint32_t>(config.seed + run);
    request.timeLimit = 600.0;
    request.maxIterations = iterations;
    const bench::RunRecord r = bench::runPlanner(instance, request);
    EXPECT_TRUE(r.exact) << spec << " " << planner << " run " << run << ": " << r.status;
    if (!r.exact) continue;  // the path re-validated: runPlanner checks it
    const auto perArm = r.metrics.at("min_sigma_min").get<std::vector<double>>();
    sigma.push_back(*std::min_element(perArm.begin(), perArm.end()));
  }
  if (sigma.empty()) return 0.0;
  double sum = 0.0;
  for (const double s : sigma) sum += s;
  return sum / static_cast<double>(sigma.size());
}

TEST(MotionPerformanceEffect, RaisesTheMeanMinSigmaOnAllThreeTasks) {
  // A property of the planner's choices, not of memory safety (RobotBench and
  // CliRobotPlan run the same code under the sanitizers): about 15 s in a Release build,
  // minutes under ASan.
  if (kUnderSanitizer) GTEST_SKIP() << "statistical planner property; slow under sanitizers";
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const std::pair<std::string, unsigned int> tasks[] = {
      {"panda:" + repoData("tasks/gpit"), 2000},
      {"two-pandas:" + repoData("tasks/pwt"), 2000},
      {"two-pandas:" + repoData("tasks/dopot"), 5000}};
  for (const auto& [spec, iterations] : tasks) {
    SCOPED_TRACE(spec);
    const double with = meanMinSigma(spec, "JITstar", iterations);
    const double without = meanMinSigma(spec, "JITstar-noMP", iterations);
    EXPECT_GT(with, without);
  }
}

}  // namespace
}  // namespace jitstar::testing
